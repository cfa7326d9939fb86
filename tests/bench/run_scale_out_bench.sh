#!/usr/bin/env bash
# Scale-out benchmark in a private network namespace: WEARERS simulated
# wearers (steps at 2 Hz, 1 Hz epochs of 8 satellites) for SECONDS, first
# through one wns-fusion alone (the baseline), then through two instances
# sharing the wearers (fusion.instance_id set: heartbeats, a checkpoint after
# every step, standby inputs), then the same with a checkpoint after every
# 10th step (fusion.checkpoint_every_steps). Prints one JSON line per run with the
# pipeline's figures (lost = steps without a pose, latency percentiles) and
# each instance's CPU share (CPU seconds per wall second) and resident memory,
# then one line comparing them. Fusions on CPU 0, the load generator on CPU 1.
# usage: run_scale_out_bench.sh BUILD_BIN_DIR [WEARERS] [SECONDS]
set -euo pipefail
bin=$(realpath "$1")
# SHARDS (default 32, the dds.shards default) is the gateways' and the fusions' shard count.
# THREE=1 adds one instance alone and three sharing (a checkpoint after every
# step) with 1.5 times the wearers.
export bin wearers=${2:-500} seconds=${3:-60} shards=${SHARDS:-32} three=${THREE:-0}
export FASTRTPS_DEFAULT_PROFILES_FILE=$(realpath "$(dirname "$0")/../../deploy/dds/loopback.xml")
unshare -n bash -c '
set -euo pipefail
ip link set lo up
start="--set start.lat_deg=37.6195 --set start.lon_deg=127.0586 --set start.height_m=50 --set start.heading_deg=5"
cpu_s() { awk -v hz=$(getconf CLK_TCK) "{ print (\$14 + \$15) / hz }" /proc/$1/stat; }
rss_mb() { awk "/^VmRSS/ { print \$2 / 1024 }" /proc/$1/status; }
run() {  # run NAME CHECKPOINT_EVERY INSTANCE_IDS...: one measured run with that many fusion instances
  local name=$1 every=$2; shift 2
  local pids=() ids=("$@")
  for id in "${ids[@]}"; do
    if [ "$id" = alone ]; then
      taskset -c 0 "$bin/wns-fusion" $start --log-level error --set dds.shards=$shards & pids+=($!)
    else
      taskset -c 0 "$bin/wns-fusion" $start --log-level error --set dds.shards=$shards --set fusion.instance_id=$id \
        --set fusion.checkpoint_every_steps=$every & pids+=($!)
    fi
  done
  sleep 3
  local before=() i
  for i in "${!pids[@]}"; do before[$i]=$(cpu_s ${pids[$i]}); done
  local t0=$(date +%s.%N)
  local result
  result=$(taskset -c 1 "$bin/bench_pipeline" measure --target fusion --wearers "${run_wearers:-$wearers}" --seconds "$seconds" --shards "$shards")
  local t1=$(date +%s.%N)
  local shares="" rss=""
  for i in "${!pids[@]}"; do
    shares+="${shares:+, }$(echo "$(cpu_s ${pids[$i]}) ${before[$i]} $t0 $t1" | awk "{ printf \"%.3f\", (\$1 - \$2) / (\$4 - \$3) }")"
    rss+="${rss:+, }$(rss_mb ${pids[$i]})"
  done
  for p in "${pids[@]}"; do kill $p; done
  wait "${pids[@]}" || true
  echo "{\"run\": \"$name\", \"instances\": ${#pids[@]}, \"cpu_share\": [$shares], \"rss_mb\": [$rss], \"pipeline\": $result}"
}
single=$(run alone 1 alone)
echo "$single"
shared=$(run shared 1 fusion-1 fusion-2)
echo "$shared"
sparse=$(run shared_checkpoint_every_10 10 fusion-1 fusion-2)
echo "$sparse"
python3 -c "
import json, sys
a = json.loads(sys.argv[1])
one = a[\"cpu_share\"][0]
for b in map(json.loads, sys.argv[2:]):
    two = b[\"cpu_share\"]
    print(json.dumps({\"run\": b[\"run\"], \"wearers\": a[\"pipeline\"][\"wearers\"], \"alone_cpu\": one,
                      \"shared_cpu_per_instance\": two, \"busiest_instance_vs_alone\": round(max(two) / one, 3),
                      \"sum_vs_alone\": round(sum(two) / one, 3), \"lost_alone\": a[\"pipeline\"][\"lost\"],
                      \"lost_shared\": b[\"pipeline\"][\"lost\"]}))
" "$single" "$shared" "$sparse"
if [ "$three" = 1 ]; then
  export run_wearers=$((wearers * 3 / 2))
  single3=$(run alone 1 alone)
  echo "$single3"
  shared3=$(run three_sharing 1 fusion-1 fusion-2 fusion-3)
  echo "$shared3"
  python3 -c "
import json, sys
a, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
one, three = a[\"cpu_share\"][0], b[\"cpu_share\"]
print(json.dumps({\"run\": b[\"run\"], \"wearers\": a[\"pipeline\"][\"wearers\"], \"alone_cpu\": one,
                  \"shared_cpu_per_instance\": three, \"busiest_instance_vs_alone\": round(max(three) / one, 3),
                  \"sum_vs_alone\": round(sum(three) / one, 3), \"lost_alone\": a[\"pipeline\"][\"lost\"],
                  \"lost_shared\": b[\"pipeline\"][\"lost\"]}))
" "$single3" "$shared3"
fi
'
