#!/usr/bin/env bash
# Pipeline benchmarks in a private network namespace, one JSON line each:
# the plain DDS round trip of the same samples (relay) beside the pipeline
# (wns-fusion), then how many wearers one fusion process pinned to one core serves.
# usage: run_pipeline_bench.sh BUILD_BIN_DIR [WEARER_COUNTS...]
set -euo pipefail
bin=$(realpath "$1"); shift
counts=${*:-"500 1000 2000 4000"}
export bin counts
unshare -n bash -c '
set -euo pipefail
ip link set lo up
"$bin/bench_pipeline" relay & relay=$!
"$bin/bench_pipeline" measure --target relay --wearers 20 --seconds 15
kill $relay 2>/dev/null || true; wait $relay 2>/dev/null || true
start="--set start.lat_deg=37.6195 --set start.lon_deg=127.0586 --set start.height_m=50 --set start.heading_deg=5"
taskset -c 0 "$bin/wns-fusion" $start --log-level warn & fusion=$!
sleep 1
taskset -c 1 "$bin/bench_pipeline" measure --target fusion --wearers 20 --seconds 15 --fusion-pid $fusion
kill $fusion; wait $fusion || true
for n in $counts; do
  taskset -c 0 "$bin/wns-fusion" $start --log-level warn & fusion=$!
  sleep 1
  taskset -c 1 "$bin/bench_pipeline" measure --target fusion --wearers $n --seconds 20 --fusion-pid $fusion
  kill $fusion; wait $fusion || true
done
'
