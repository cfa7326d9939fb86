#!/usr/bin/env bash
# Recording throughput in a private network namespace: wns-record takes every
# project topic while bench_record_publisher sends WEARERS wearers at RATE
# times their live rates; afterwards wns-info counts what the file holds per
# topic. Prints one JSON line: sent and recorded per topic, messages/s, MB/s
# of payload and of file, the recorder's CPU time (in all, as a share of a
# core, and per 1,000 messages recorded) and peak memory.
# usage: run_record_bench.sh BUILD_BIN_DIR [WEARERS] [RATE] [SECONDS] [COMPRESSION]
set -euo pipefail
bin=$(realpath "$1")
export bin wearers=${2:-100} rate=${3:-10} seconds=${4:-20} compression=${5:-zstd}
work=$(mktemp -d)
export work
trap '[ "${KEEP_WORK:-0}" = 1 ] && echo "kept $work" >&2 || rm -rf "$work"' EXIT
rmem_max=$(cat /proc/sys/net/core/rmem_max)
[ "$rmem_max" -ge 4194304 ] || echo "run_record_bench: net.core.rmem_max is $rmem_max, below the 4194304 the profiles ask for \
(deploy/sysctl/60-wns-gps.conf): expect best-effort samples lost on full sockets" >&2
export FASTRTPS_DEFAULT_PROFILES_FILE=$(realpath "$(dirname "$0")/../../deploy/dds/loopback.xml")
unshare -n bash -c '
set -euo pipefail
ip link set lo up
/usr/bin/time -o "$work/rec.time" -f "%U %S %M" "$bin/wns-record" --output "$work/bench.mcap" \
  --compression "$compression" --exit-after-idle 4 --log-level warn 2> "$work/rec.log" &
rec=$!
sleep 1
"$bin/bench_record_publisher" --wearers "$wearers" --rate "$rate" --seconds "$seconds" > "$work/sent.json"
wait $rec
'
"$bin/wns-info" "$work/bench.mcap" > "$work/info.txt"
count() { awk -v t="$1" '$1 == t { for (i = 1; i <= NF; ++i) if ($i == "msgs") print $(i - 1) }' "$work/info.txt"; }
sent=$(cat "$work/sent.json")
get() { echo "$sent" | sed -n "s/.*\"$1\":\([0-9.]*\).*/\1/p"; }
read -r user sys rss_kb < "$work/rec.time"
bytes=$(stat -c %s "$work/bench.mcap")
payload=$("$bin/wns-info" --list-messages "$work/bench.mcap" | awk '{ s += $5 } END { print s + 0 }')
awk -v s="$(get seconds)" -v si="$(get sent_imu)" -v ss="$(get sent_steps)" -v se="$(get sent_epochs)" \
    -v sp="$(get sent_poses)" -v ri="$(count wns_imu_batch)" -v rs="$(count wns_step_event)" \
    -v re="$(count wns_gnss_epoch)" -v rp="$(count wns_nav_pose)" -v b="$bytes" -v pl="$payload" \
    -v cpu="$(awk -v u="$user" -v y="$sys" "BEGIN { print u + y }")" -v rss="$rss_kb" \
    -v w="$wearers" -v r="$rate" -v c="$compression" 'BEGIN {
  sent = si + ss + se + sp; rec = ri + rs + re + rp
  printf "{\"bench\":\"record_throughput\",\"wearers\":%d,\"rate\":%s,\"compression\":\"%s\",\"seconds\":%.2f,", w, r, c, s
  printf "\"sent\":{\"imu\":%d,\"steps\":%d,\"epochs\":%d,\"poses\":%d},", si, ss, se, sp
  printf "\"recorded\":{\"imu\":%d,\"steps\":%d,\"epochs\":%d,\"poses\":%d},\"lost\":%d,", ri, rs, re, rp, sent - rec
  printf "\"messages_per_s\":%.0f,\"payload_mb_per_s\":%.2f,\"file_mb_per_s\":%.2f,", rec / s, pl / s / 1e6, b / s / 1e6
  printf "\"recorder_cpu_s\":%.2f,\"recorder_core_share\":%.2f,\"recorder_cpu_ms_per_1000\":%.2f,", cpu, cpu / s, (rec > 0 ? cpu * 1e6 / rec : 0)
  printf "\"recorder_peak_rss_mb\":%.1f}\n", rss / 1024 }'
