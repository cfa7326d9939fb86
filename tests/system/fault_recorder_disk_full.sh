# The recorder's disk fills up mid-walk and then has room again. wns-record
# writes onto a 1 MB tmpfs (in a mount namespace of this test) that a filler
# file fills; the write that fails names the file, the chunk it held is
# dropped and the file closed with its summary (or, without room for it,
# left as NAME.part ending with its last complete chunk); the recorder keeps
# taking samples (counting them as dropped, per topic) and tells systemd
# (STATUS=) that it is not recording. When the filler is deleted it starts
# NAME_001.mcap within its retry period and records to the end of the walk.
# What is lost: the samples that arrived while the disk was full, no more:
# every step of the walk is either in a file or counted as dropped, and
# nothing is dropped after the resume.
if [ -z "${WNS_MOUNT_NS:-}" ]; then  # the tmpfs needs a mount namespace of our own
  export WNS_MOUNT_NS=1
  exec unshare -m --propagation private bash "$0" "$@"
fi
source "$(dirname "$0")/lib.sh"
S=$SCENARIOS/paper_b.json
DISK=$WORK/disk
mkdir "$DISK"
mount -t tmpfs -o size=1m tmpfs "$DISK"
trap 'umount "$DISK" 2>/dev/null || true; cleanup' EXIT

# A stand-in for systemd's notification socket: every datagram, one per line.
python3 -c '
import socket, sys
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
s.bind(sys.argv[1])
with open(sys.argv[2], "a") as out:
    while True:
        out.write(s.recv(65536).decode().replace("\n", " | ") + "\n")
        out.flush()
' "$WORK/notify.sock" "$WORK/notify.txt" &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$WORK/notify.sock" ] && break; sleep 0.1; done

T0=$(start_at 4)
NOTIFY_SOCKET=$WORK/notify.sock start rec "$BIN/wns-record" --output "$DISK/rec.mcap" \
  --topics wns_step_event,wns_gnss_epoch --compression none --exit-after-idle 4 \
  --set record.chunk_size_kib=4 --set record.flush_period_s=0.25 --set record.retry_period_s=0.5
start gnss "$BIN/wns-gnss-gateway" --scenario "$S" --rate 10 --start-at "$T0"
start sensor "$BIN/wns-sensor-gateway" --scenario "$S" --rate 10 --start-at "$T0"
for _ in $(seq 50); do [ -f "$DISK/rec.mcap.part" ] && break; sleep 0.1; done
[ -f "$DISK/rec.mcap.part" ] || fail "the recorder did not start its file"

# At T0 + 4 s: fill the disk but for 32 KiB, enough for a few seconds of samples, in one go: a disk
# filled whole and then given 32 KiB back could fail the recorder in between and have it resume, rightly,
# into the 32 KiB.
sleep $(( T0 - $(date +%s) + 4 ))
avail_kib=$(df -k --output=avail "$DISK" | tail -n 1)
dd if=/dev/zero of="$DISK/filler" bs=4k count=$(( (avail_kib - 32) / 4 )) 2> /dev/null ||
  fail "cannot fill the disk but for 32 KiB ($avail_kib KiB free)"
filled=$(date +%s.%N)
for _ in $(seq 100); do grep -q "writing the recording failed" "$WORK/rec.log" && break; sleep 0.1; done
grep -q "writing the recording failed" "$WORK/rec.log" || fail "the recorder did not report the full disk"
sleep 5
kill -0 "$PID_rec" || fail "the recorder died on a full disk"
rm "$DISK/filler"
freed=$(date +%s.%N)
wait "$PID_sensor" "$PID_gnss" || fail "a gateway failed"
set +e
wait "$PID_rec"
rec_status=$?
set -e
cat "$WORK/rec.log"
[ "$rec_status" -eq 1 ] || fail "a recorder that dropped samples exited with $rec_status, not 1"

# The failure: named file, the reason, the file left readable.
grep "writing the recording failed" "$WORK/rec.log" | grep -c "$DISK/rec.mcap.part: No space left on device" > /dev/null ||
  fail "the error does not name the file and the full disk"
failed_at=$(awk '/writing the recording failed/ { print $1; exit }' "$WORK/rec.log")
grep -q "STATUS=not recording: .*No space left on device" "$WORK/notify.txt" || fail "systemd was not told: $(cat "$WORK/notify.txt")"
if [ -f "$DISK/rec.mcap" ]; then
  first=$DISK/rec.mcap
else
  [ -f "$DISK/rec.mcap.part" ] || fail "the first file is gone"
  "$BIN/wns-info" --recover "$DISK/rec.mcap.part" "$WORK/rec_recovered.mcap" > /dev/null || fail "the first file cannot be recovered"
  first=$WORK/rec_recovered.mcap
fi
"$BIN/wns-info" "$first" > "$WORK/info_first.txt" || fail "the first file is not valid"
before=$(awk '/^messages:/ { print $2 }' "$WORK/info_first.txt")
[ "$before" -gt 0 ] || fail "nothing kept from before the disk filled"

# The resume: within the retry period of the free space, into a valid file.
grep -q "writing again, to $DISK/rec_001.mcap" "$WORK/rec.log" || fail "the recorder did not resume into rec_001.mcap"
resumed_at=$(awk '/writing again/ { print $1; exit }' "$WORK/rec.log")
"$BIN/wns-info" "$DISK/rec_001.mcap" > "$WORK/info_after.txt" || fail "the file after the resume is not valid"
after=$(awk '/^messages:/ { print $2 }' "$WORK/info_after.txt")
[ "$after" -gt 0 ] || fail "nothing recorded after the resume"
resume_s=$(awk -v a="$freed" -v b="$resumed_at" 'BEGIN { printf "%.2f", b - a }')
full_s=$(awk -v a="$failed_at" -v b="$resumed_at" 'BEGIN { printf "%.2f", b - a }')
awk -v s="$resume_s" 'BEGIN { exit !(s > -0.5 && s < 2.0) }' || fail "resumed $resume_s s after the space came back (retry period 0.5 s)"
[ ! -e "$DISK/rec_002.mcap" ] && [ ! -e "$DISK/rec_002.mcap.part" ] || fail "more than one resume"

# The counts: recorded and dropped add up to the walk; nothing dropped after the resume.
final=$(grep "recorded .* samples" "$WORK/rec.log" | tail -n 1)
recorded=$(echo "$final" | sed -n 's/.*recorded \([0-9]*\) samples.*/\1/p')
dropped=$(echo "$final" | sed -n 's/.* \([0-9]*\) dropped on write errors.*/\1/p')
steps_kept=$(echo "$final" | sed -n 's/.*samples (wns_step_event \([0-9]*\), .*/\1/p')
epochs_kept=$(echo "$final" | sed -n 's/.*samples (wns_step_event [0-9]*, wns_gnss_epoch \([0-9]*\)).*/\1/p')
epochs_dropped=$(echo "$final" | sed -n 's/.*dropped on write errors (wns_step_event [0-9]*, wns_gnss_epoch \([0-9]*\)).*/\1/p')
epochs_sent=$(sed -n 's/.*epochs sent \([0-9]*\),.*/\1/p' "$WORK/gnss.log")
steps_dropped=$(echo "$final" | sed -n 's/.*dropped on write errors (wns_step_event \([0-9]*\),.*/\1/p')
dropped_by_resume=$(sed -n 's/.*writing again.*, \([0-9]*\) in all.*/\1/p' "$WORK/rec.log")
echo "disk full for $full_s s: $dropped samples dropped ($steps_dropped steps), $before kept before, $after after; resumed $resume_s s after the space came back"
[ "$(( before + after ))" -eq "$recorded" ] || fail "the files hold $before + $after samples, the recorder says $recorded"
[ "$(( steps_kept + steps_dropped ))" -eq 500 ] || fail "$steps_kept steps recorded and $steps_dropped dropped: not the walk's 500"
[ "$(( epochs_kept + epochs_dropped ))" -eq "$epochs_sent" ] ||
  fail "$epochs_kept epochs recorded and $epochs_dropped dropped: not the $epochs_sent sent"
[ "$dropped" -gt 0 ] || fail "nothing dropped while the disk was full"
[ "$dropped" -eq "$dropped_by_resume" ] || fail "$dropped dropped in all but $dropped_by_resume by the resume: drops after it"
# At --rate 10 the walk offers 20 steps a second: the full period bounds the steps dropped.
max_steps=$(awk -v s="$full_s" 'BEGIN { printf "%d", (s + 1.0) * 25 }')
[ "$steps_dropped" -le "$max_steps" ] || fail "$steps_dropped steps dropped in $full_s s of full disk (at most $max_steps)"
echo "PASS: disk full: named, counted ($dropped dropped), first file valid ($before), resumed in $resume_s s into a valid file ($after)"
