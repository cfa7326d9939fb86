# Data over shared memory is protected too: the crypto plugin encodes each
# RTPS message before any transport takes it. The pipeline runs on the
# default profiles (UDP and SHM) with a private /dev/shm (its own mount
# namespace, so no other test's segments are searched); halfway through the
# walk the Fast DDS segments are searched for the device id. The unsecured
# control run must show it there, the secured run must not, and both
# dashboards must get the poses (lib.sh, check_poses).
if [ "${WNS_PRIVATE_SHM:-0}" != 1 ]; then
  exec env WNS_PRIVATE_SHM=1 unshare -m --propagation private \
    bash -c 'mount -t tmpfs -o mode=1777 tmpfs /dev/shm && exec bash "$0"' "$0"
fi
source "$(dirname "$0")/lib.sh"
look() {  # look NAME FILES KIND: one run; the segments holding the device id halfway, in $WORK/NAME.shm
  start_pipeline "$2" "$3"
  sleep 15  # start_pipeline took 3 s of the 10 s to the start: then about 8 s of the 22 s walk
  ls /dev/shm > "$WORK/$1.segments"
  grep -a -l -F wearer-000 /dev/shm/* > "$WORK/$1.shm" 2>/dev/null || true
  # RTPS messages keep their plain "RTPS" header under rtps_protection: segments holding it carry traffic.
  grep -a -l -F RTPS /dev/shm/* > "$WORK/$1.rtps" 2>/dev/null || true
  wait_pipeline
  mv "$WORK/echo.out" "$WORK/echo-$1.out"
}
look plain "$PLAIN_FILES" plain:loopback
look secure "$SECURE_FILES" secure
for run in plain secure; do
  check_poses "$WORK/echo-$run.out" "$run run"
  grep -q '^fastrtps_' "$WORK/$run.segments" || fail "$run run: no Fast DDS segment in /dev/shm (SHM not in use)"
  [ -s "$WORK/$run.rtps" ] || fail "$run run: no RTPS message in the segments (SHM not carrying traffic)"
done
[ -s "$WORK/plain.shm" ] || fail "control: the device id is in no segment of the unsecured run"
[ ! -s "$WORK/secure.shm" ] || fail "the device id is in plaintext in SHM segments: $(tr '\n' ' ' < "$WORK/secure.shm")"
echo "PASS: poses $(poses "$WORK/echo-plain.out")/$(poses "$WORK/echo-secure.out") (unsecured/secured);" \
  "segments with RTPS messages $(wc -l < "$WORK/plain.rtps")/$(wc -l < "$WORK/secure.rtps"), with the device id" \
  "$(wc -l < "$WORK/plain.shm")/0 (of $(wc -l < "$WORK/plain.segments")/$(wc -l < "$WORK/secure.segments"))"
