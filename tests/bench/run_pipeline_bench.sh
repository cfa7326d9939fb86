#!/usr/bin/env bash
# Pipeline benchmarks in a private network namespace, one JSON line each:
# for 20 and for 1000 wearers, the plain DDS round trip of the same samples
# (a step out, a pose back through bench_pipeline's relay, same QoS) beside
# the pipeline (wns-fusion), each pinned like the other (the process under
# test on CPU 0, the load generator on CPU 1), then one line of their ratios;
# then how many wearers one fusion process pinned to one core serves.
# usage: run_pipeline_bench.sh BUILD_BIN_DIR [WEARER_COUNTS...]
set -euo pipefail
bin=$(realpath "$1"); shift
counts=${*:-"500 1000 2000 4000"}
export bin counts
unshare -n bash -c '
set -euo pipefail
ip link set lo up
start="--set start.lat_deg=37.6195 --set start.lon_deg=127.0586 --set start.height_m=50 --set start.heading_deg=5"
for n in 20 1000; do
  taskset -c 0 "$bin/bench_pipeline" relay & relay=$!
  sleep 1
  floor=$(taskset -c 1 "$bin/bench_pipeline" measure --target relay --wearers $n --seconds 15)
  kill $relay 2>/dev/null || true; wait $relay 2>/dev/null || true
  echo "$floor"
  taskset -c 0 "$bin/wns-fusion" $start --log-level warn & fusion=$!
  sleep 1
  pipe=$(taskset -c 1 "$bin/bench_pipeline" measure --target fusion --wearers $n --seconds 15 --fusion-pid $fusion)
  kill $fusion; wait $fusion || true
  echo "$pipe"
  python3 -c "
import json, sys
f, p = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(json.dumps({\"compare\": \"pipeline_vs_dds_round_trip\", \"wearers\": f[\"wearers\"],
                  \"p50_ratio\": round(p[\"latency_ms_p50\"] / f[\"latency_ms_p50\"], 2),
                  \"p99_ratio\": round(p[\"latency_ms_p99\"] / f[\"latency_ms_p99\"], 2),
                  \"lost_relay\": f[\"lost\"], \"lost_pipeline\": p[\"lost\"]}))
" "$floor" "$pipe"
done
for n in $counts; do
  taskset -c 0 "$bin/wns-fusion" $start --log-level warn & fusion=$!
  sleep 1
  taskset -c 1 "$bin/bench_pipeline" measure --target fusion --wearers $n --seconds 20 --fusion-pid $fusion
  kill $fusion; wait $fusion || true
done
'
