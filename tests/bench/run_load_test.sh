#!/usr/bin/env bash
# Load test in a private network namespace: WEARERS simulated wearers (steps
# at 2 Hz, 1 Hz epochs of 8 satellites) through wns-fusion for SECONDS; one
# JSON line with steps sent and poses received (lost = steps without a pose),
# latency percentiles, the fusion's CPU share and its resident memory every
# 10 s with the growth after warm-up. With MASSIF_WEARERS > 0, a second,
# shorter run of the fusion under valgrind massif prints its heap over time.
# usage: run_load_test.sh BUILD_BIN_DIR [WEARERS] [SECONDS]
set -euo pipefail
bin=$(realpath "$1")
export bin wearers=${2:-1000} seconds=${3:-300} massif_wearers=${MASSIF_WEARERS:-0}
work=$(mktemp -d)
export work
trap 'rm -rf "$work"' EXIT
export FASTRTPS_DEFAULT_PROFILES_FILE=$(realpath "$(dirname "$0")/../../deploy/dds/loopback.xml")
unshare -n bash -c '
set -euo pipefail
ip link set lo up
start="--set start.lat_deg=37.6195 --set start.lon_deg=127.0586 --set start.height_m=50 --set start.heading_deg=5"
taskset -c 0 "$bin/wns-fusion" $start --log-level warn & fusion=$!
sleep 1
taskset -c 1 "$bin/bench_pipeline" measure --target fusion --wearers "$wearers" --seconds "$seconds" \
  --fusion-pid $fusion --rss-every 10
kill $fusion; wait $fusion || true
if [ "$massif_wearers" -gt 0 ]; then
  valgrind --tool=massif --time-unit=ms --max-snapshots=60 --massif-out-file="$work/massif.out" \
    "$bin/wns-fusion" $start --log-level warn 2> "$work/valgrind.log" & fusion=$!
  sleep 5
  "$bin/bench_pipeline" measure --target fusion --wearers "$massif_wearers" --seconds 120 > "$work/massif_run.json"
  kill -INT $fusion; wait $fusion || true
  awk -F= "/^time=/ { t = \$2 } /^mem_heap_B=/ { h = \$2 } /^mem_heap_extra_B=/ { printf \"%d:%.2f \", t / 1000, (h + \$2) / 1e6 }" \
    "$work/massif.out" > "$work/heap.txt"
  echo "{\"massif_wearers\": $massif_wearers, \"heap_mb_by_s\": \"$(cat "$work/heap.txt")\", \"run\": $(cat "$work/massif_run.json")}"
fi
'
