# Record a simulated walk (paper_b) with wns-record beside the live fusion,
# replay the recording and record it again: the same samples byte for byte,
# in the same order, on every topic. Replay timing at --rate 1 and 10 against the
# recording, and offline reprocessing (wns-replay --offline) against the
# live fusion's poses.
source "$(dirname "$0")/lib.sh"
S=$SCENARIOS/paper_b.json
T0=$(start_at 4)
start rec_live "$BIN/wns-record" --output "$WORK/live.mcap" --exit-after-idle 5
# A reorder window makes the fusion's result independent of the order in which steps and epochs
# arrive (without one, an epoch and a step arriving within microseconds reach the live fusion and the
# recorder in different orders, and 3 to 5 of 500 poses then differ by up to 0.3 m). An input that
# reaches one of them later than the window (50 ms of wall time at --rate 20) can still differ, so:
# the same steps, at least 99% of the poses identical, none off by more than 0.1 m or 0.5 deg.
WINDOW="--set fusion.reorder_window_s=1.0"
start fusion "$BIN/wns-fusion" --scenario "$S" --exit-after-idle 3 $WINDOW
start echo "$BIN/wns-echo" --format json --timeout 10
start gnss "$BIN/wns-gnss-gateway" --scenario "$S" --rate 20 --start-at "$T0"
start sensor "$BIN/wns-sensor-gateway" --scenario "$S" --rate 20 --start-at "$T0"
wait "$PID_sensor" "$PID_gnss" "$PID_fusion" || fail "a service failed"
wait "$PID_echo" || true
wait "$PID_rec_live" || fail "wns-record failed"
[ -f "$WORK/live.mcap" ] || fail "no live.mcap (still $(ls "$WORK"))"
[ ! -e "$WORK/live.mcap.part" ] || fail "the temporary file is left after a clean close"
"$BIN/wns-info" "$WORK/live.mcap" > "$WORK/info_live.txt" || fail "wns-info refused the live recording"
cat "$WORK/info_live.txt"
n_live_poses=$(wc -l < "$WORK/echo.out")
[ "$n_live_poses" -eq 500 ] || fail "the live run gave $n_live_poses poses, not 500"

# Replay everything into a second recorder (nothing else publishes now).
start rec_again "$BIN/wns-record" --output "$WORK/again.mcap" --exit-after-idle 5
"$BIN/wns-replay" "$WORK/live.mcap" --rate 1 > "$WORK/replay.out" 2> "$WORK/replay.log" || fail "wns-replay failed"
wait "$PID_rec_again" || fail "the second wns-record failed"
"$BIN/wns-info" "$WORK/again.mcap" > "$WORK/info_again.txt" || fail "wns-info refused the second recording"

"$BIN/wns-info" --list-messages "$WORK/live.mcap" > "$WORK/live.txt"
"$BIN/wns-info" --list-messages "$WORK/again.mcap" > "$WORK/again.txt"
for topic in wns_imu_batch wns_step_event wns_gnss_epoch wns_nav_pose wns_fusion_status; do
  awk -v t=$topic '$3 == t { print $5, $6 }' "$WORK/live.txt" > "$WORK/live_$topic.txt"
  awk -v t=$topic '$3 == t { print $5, $6 }' "$WORK/again.txt" > "$WORK/again_$topic.txt"
  a=$(wc -l < "$WORK/live_$topic.txt"); b=$(wc -l < "$WORK/again_$topic.txt")
  # The simulated wearers send steps, not raw IMU batches: that topic may be empty here.
  [ "$a" -gt 0 ] || [ "$topic" = wns_imu_batch ] || fail "nothing recorded on $topic"
  cmp -s "$WORK/live_$topic.txt" "$WORK/again_$topic.txt" ||
    fail "$topic: $a samples recorded live, $b after replay, or different bytes or order (first difference: $(diff "$WORK/live_$topic.txt" "$WORK/again_$topic.txt" | head -c 300))"
  echo "$topic: $a samples, identical byte for byte and in order"
done

# Replay timing at --rate 1: each sample's offset from the first, replayed against recorded (steps and epochs).
paste -d ' ' <(awk '$3 == "wns_step_event" || $3 == "wns_gnss_epoch" { print $1 }' "$WORK/live.txt") \
             <(awk '$3 == "wns_step_event" || $3 == "wns_gnss_epoch" { print $1 }' "$WORK/again.txt") |
  awk 'NR == 1 { a0 = $1; b0 = $2 } { e = ($2 - b0) - ($1 - a0); if (e < 0) e = -e; print e / 1e6 }' |
  sort -n > "$WORK/timing_ms.txt"
p99=$(awk '{ v[NR] = $1 } END { i = int(NR * 0.99); if (i < 1) i = 1; print v[i] }' "$WORK/timing_ms.txt")
echo "replay timing error at --rate 1: p99 $p99 ms over $(wc -l < "$WORK/timing_ms.txt") samples"
awk -v p="$p99" 'BEGIN { exit !(p <= 20.0) }' || fail "replay timing error p99 $p99 ms (limit 20 ms)"

# Replay timing at --rate 10: each sample's offset from the first is a tenth of the recorded one.
start rec_fast "$BIN/wns-record" --output "$WORK/fast.mcap" --topics wns_step_event,wns_gnss_epoch --exit-after-idle 3
"$BIN/wns-replay" "$WORK/live.mcap" --rate 10 --topics wns_step_event,wns_gnss_epoch > "$WORK/replay_fast.out" \
  2> "$WORK/replay_fast.log" || fail "wns-replay --rate 10 failed"
wait "$PID_rec_fast" || fail "the --rate 10 wns-record failed"
"$BIN/wns-info" --list-messages "$WORK/fast.mcap" > "$WORK/fast.txt"
n_fast=$(awk '$3 == "wns_step_event" || $3 == "wns_gnss_epoch"' "$WORK/fast.txt" | wc -l)
[ "$n_fast" -eq "$(wc -l < "$WORK/timing_ms.txt")" ] || fail "--rate 10 replay: $n_fast samples recorded"
paste -d ' ' <(awk '$3 == "wns_step_event" || $3 == "wns_gnss_epoch" { print $1 }' "$WORK/live.txt") \
             <(awk '$3 == "wns_step_event" || $3 == "wns_gnss_epoch" { print $1 }' "$WORK/fast.txt") |
  awk 'NR == 1 { a0 = $1; b0 = $2 } { e = ($2 - b0) - ($1 - a0) / 10; if (e < 0) e = -e; print e / 1e6 }' |
  sort -n > "$WORK/timing_fast_ms.txt"
p99_fast=$(awk '{ v[NR] = $1 } END { i = int(NR * 0.99); if (i < 1) i = 1; print v[i] }' "$WORK/timing_fast_ms.txt")
echo "replay timing error at --rate 10: p99 $p99_fast ms over $n_fast samples"
awk -v p="$p99_fast" 'BEGIN { exit !(p <= 20.0) }' || fail "replay timing error at --rate 10: p99 $p99_fast ms (limit 20 ms)"

# Offline: the fusion over the recording's steps and epochs gives the live poses.
"$BIN/wns-replay" "$WORK/live.mcap" --offline --scenario "$S" $WINDOW --out "$WORK/offline.jsonl" 2> "$WORK/offline.log" ||
  fail "wns-replay --offline failed"
fields() { sed -E 's/.*"step": ([0-9]+).*"north_m": ([-0-9.]+), "east_m": ([-0-9.]+), "heading_deg": ([-0-9.]+).*/\1 \2 \3 \4/' "$1" | sort -n; }
fields "$WORK/echo.out" > "$WORK/live_fields.txt"
fields "$WORK/offline.jsonl" > "$WORK/offline_fields.txt"
n_offline=$(wc -l < "$WORK/offline_fields.txt")
[ "$n_offline" -eq "$n_live_poses" ] || fail "$n_offline offline poses, $n_live_poses live"
identical=$(comm -12 <(sort "$WORK/echo.out") <(sort "$WORK/offline.jsonl") | wc -l)
worst=$(paste -d ' ' "$WORK/live_fields.txt" "$WORK/offline_fields.txt" | awk '
  $1 != $5 { print "step " $1 " against " $5; exit }
  { d = sqrt(($2 - $6) ^ 2 + ($3 - $7) ^ 2); h = $4 - $8; if (h < 0) h = -h
    if (d > dmax) dmax = d; if (h > hmax) hmax = h }
  END { printf "%.4f %.4f\n", dmax, hmax }')
echo "offline against live: $identical of $n_offline poses identical, largest difference $worst (m, deg)"
awk -v w="$worst" -v i="$identical" -v n="$n_offline" 'BEGIN { split(w, a, " "); exit !(a[1] <= 0.1 && a[2] <= 0.5 && i >= 0.99 * n) }' ||
  fail "offline poses: $identical of $n_offline identical, largest difference $worst (m, deg; limits 99%, 0.1 m, 0.5 deg)"
# Offline and smoothed: a pose for every step, closer to the simulated truth than the forward filter run offline.
"$BIN/wns-replay" "$WORK/live.mcap" --offline --smooth --scenario "$S" $WINDOW --out "$WORK/smoothed.jsonl" \
  2> "$WORK/smoothed.log" || fail "wns-replay --offline --smooth failed"
n_smoothed=$(wc -l < "$WORK/smoothed.jsonl")
[ "$n_smoothed" -eq "$n_offline" ] || fail "$n_smoothed smoothed poses, $n_offline offline"
"$BIN/wns-sim" --scenario "$S" --compare "$WORK/smoothed.jsonl" > "$WORK/compare_smoothed.txt" || fail "compare failed"
cat "$WORK/compare_smoothed.txt"
smoothed_ratio=$(sed -n 's/.*ratio \([0-9.]*\).*/\1/p' "$WORK/compare_smoothed.txt")
awk -v r="$smoothed_ratio" 'BEGIN { exit !(r <= 0.9) }' ||
  fail "smoothed rms is $smoothed_ratio times the forward filter's offline (limit 0.9)"
# The same smoothed run as a new recording: wns-info opens it, wns-export turns it into a track of every step.
"$BIN/wns-replay" "$WORK/live.mcap" --offline --smooth --scenario "$S" $WINDOW --out "$WORK/smoothed.mcap" \
  2> "$WORK/smoothed_mcap.log" || fail "wns-replay --offline --smooth --out X.mcap failed"
"$BIN/wns-info" "$WORK/smoothed.mcap" > "$WORK/info_smoothed.txt" || fail "wns-info refused the smoothed recording"
"$BIN/wns-export" "$WORK/smoothed.mcap" --format csv --out "$WORK/smoothed.csv" 2> "$WORK/export_smoothed.log" ||
  fail "wns-export of the smoothed recording failed"
n_csv=$(grep -c '^wearer' "$WORK/smoothed.csv" || true)
[ "$n_csv" -eq "$n_smoothed" ] || fail "the smoothed recording exported $n_csv poses, not $n_smoothed"
echo "PASS: round trip identical on 5 topics, replay p99 $p99 ms (--rate 1) and $p99_fast ms (--rate 10), $identical of $n_offline offline poses identical to the live ones, smoothed rms $smoothed_ratio times the forward filter's"
