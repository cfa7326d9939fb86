# Nothing of a secured walk is in shared memory. The secured profiles leave
# the SHM transport out (deploy/dds/secure.xml says why), so the secured run
# must create no Fast DDS transport segment in /dev/shm and leave the device
# id in none of its files; the unsecured control run, on the default
# loopback profile (UDP and SHM), must show segments carrying RTPS messages
# and the device id, so that the search is shown to find what is there. The
# secured run goes first, in an empty private /dev/shm (its own mount
# namespace, so no other test's segments are searched); during each walk
# /dev/shm is searched once a second. Both dashboards must get the poses (lib.sh,
# check_poses).
if [ "${WNS_PRIVATE_SHM:-0}" != 1 ]; then
  exec env WNS_PRIVATE_SHM=1 unshare -m --propagation private \
    bash -c 'mount -t tmpfs -o mode=1777 tmpfs /dev/shm && exec bash "$0"' "$0"
fi
source "$(dirname "$0")/lib.sh"
look() {  # look NAME FILES KIND: one run; the segments holding the device id during the walk, in $WORK/NAME.shm
  start_pipeline "$2" "$3"
  # start_pipeline took 3 s of the 10 s to the start: the searches run from 2 s to 14 s into the 22 s
  # walk, once a second, and gather what any of them found (a segment's buffers are reused, so one
  # search may come when no buffer holds a step: the control run failed so once in a fresh-clone CI).
  sleep 9
  : > "$WORK/$1.segments"
  : > "$WORK/$1.shm"
  : > "$WORK/$1.rtps"
  for _ in $(seq 13); do
    ls /dev/shm >> "$WORK/$1.segments"
    grep -a -l -F wearer-000 /dev/shm/* >> "$WORK/$1.shm" 2>/dev/null || true
    # RTPS messages keep their plain "RTPS" header under rtps_protection: segments holding it carry traffic.
    grep -a -l -F RTPS /dev/shm/* >> "$WORK/$1.rtps" 2>/dev/null || true
    sleep 1
  done
  for f in segments shm rtps; do sort -u -o "$WORK/$1.$f" "$WORK/$1.$f"; done
  wait_pipeline
  mv "$WORK/echo.out" "$WORK/echo-$1.out"
}
look secure "$SECURE_FILES" secure
look plain "$PLAIN_FILES" plain:loopback
for run in secure plain; do
  check_poses "$WORK/echo-$run.out" "$run run"
done
grep -q '^fastrtps_' "$WORK/plain.segments" || fail "control: no Fast DDS segment in /dev/shm (SHM not in use)"
[ -s "$WORK/plain.rtps" ] || fail "control: no RTPS message in the segments (SHM not carrying traffic)"
[ -s "$WORK/plain.shm" ] || fail "control: the device id is in no segment of the unsecured run"
! grep -q '^fastrtps_' "$WORK/secure.segments" \
  || fail "the secured run created shared-memory segments: $(tr '\n' ' ' < "$WORK/secure.segments")"
[ ! -s "$WORK/secure.shm" ] || fail "the device id is in plaintext in /dev/shm: $(tr '\n' ' ' < "$WORK/secure.shm")"
echo "PASS: poses $(poses "$WORK/echo-secure.out")/$(poses "$WORK/echo-plain.out") (secured/unsecured);" \
  "files in /dev/shm $(wc -l < "$WORK/secure.segments")/$(wc -l < "$WORK/plain.segments"), with RTPS messages" \
  "$(wc -l < "$WORK/secure.rtps")/$(wc -l < "$WORK/plain.rtps"), with the device id 0/$(wc -l < "$WORK/plain.shm")"
