# A corrupted configuration at start-up (each service with its deployed
# file, deploy/config/*.json, cut in half, garbled, or with a bad value):
# the service exits at once with the configuration exit status, naming the
# file and the line or the key, before it creates a DDS participant (its
# shared-memory files would appear in /dev/shm, private to this test); the
# systemd units do not restart a service that exits with that status.
if [ -z "${WNS_MOUNT_NS:-}" ]; then  # a private /dev/shm needs a mount namespace of our own
  export WNS_MOUNT_NS=1
  exec unshare -m --propagation private bash "$0" "$@"
fi
source "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
mount -t tmpfs -o size=8m tmpfs /dev/shm
shm_files() { find /dev/shm -mindepth 1 | wc -l; }

# The check can fail: a service with a good configuration does create its participant here.
start control "$BIN/wns-record" --output "$WORK/control.mcap" --duration 5
for _ in $(seq 50); do [ "$(shm_files)" -gt 0 ] && break; sleep 0.1; done
[ "$(shm_files)" -gt 0 ] || fail "a running wns-record left no trace in /dev/shm: the participant check cannot fail"
kill -TERM "$PID_control"
wait "$PID_control" || fail "the control recorder failed"
umount /dev/shm
mount -t tmpfs -o size=8m tmpfs /dev/shm

# run_bad NAME SERVICE CONFIG EXPECTED_TEXT: the service's exit status, message and time on one bad file.
run_bad() {
  local name=$1 svc=$2 cfg=$3 expect=$4 status=0 t0 t1
  t0=$(date +%s%N)
  timeout 20 "$BIN/$svc" --config "$cfg" > "$WORK/$name.out" 2> "$WORK/$name.err" || status=$?
  t1=$(date +%s%N)
  local ms=$(( (t1 - t0) / 1000000 ))
  local err
  err=$(tr '\n' ' ' < "$WORK/$name.err")
  echo "$svc $name: exit $status in $ms ms: $err"
  [ "$status" -eq 3 ] || fail "$svc on $name: exit status $status, not 3 (configuration)"
  grep -qF "$cfg" "$WORK/$name.err" || fail "$svc on $name: the message does not name $cfg"
  grep -qE "$expect" "$WORK/$name.err" || fail "$svc on $name: the message does not say /$expect/"
  [ "$ms" -lt 3000 ] || fail "$svc on $name: took $ms ms to give up"
  [ "$(shm_files)" -eq 0 ] || fail "$svc on $name: a DDS participant was created ($(ls /dev/shm))"
  echo "$status" >> "$WORK/statuses.txt"
}

for svc in wns-sensor-gateway wns-gnss-gateway wns-fusion wns-record wns-dashboard; do
  deployed=$ROOT/deploy/config/$svc.json
  [ -f "$deployed" ] || fail "no deployed configuration $deployed"
  # The deployed file with the QoS profiles of this tree, so that only the damage below is wrong.
  sed "s|/usr/share/wns-gps/dds/wns-qos.xml|$ROOT/deploy/dds/wns-qos.xml|" "$deployed" > "$WORK/$svc.good.json"
  good=$WORK/$svc.good.json
  size=$(wc -c < "$good")
  head -c $(( size / 2 )) "$good" > "$WORK/$svc.cut.json"
  run_bad cut "$svc" "$WORK/$svc.cut.json" "line [0-9]+"
  sed '0,/":/s//" =/' "$good" > "$WORK/$svc.garbled.json"  # the first key's colon becomes " ="
  cmp -s "$good" "$WORK/$svc.garbled.json" && fail "the garbling of $svc.json changed nothing"
  run_bad garbled "$svc" "$WORK/$svc.garbled.json" "line [0-9]+"
  sed 's/"level": "info"/"level": "verbose"/' "$good" > "$WORK/$svc.level.json"
  cmp -s "$good" "$WORK/$svc.level.json" && fail "$svc.json has no log level to spoil"
  run_bad level "$svc" "$WORK/$svc.level.json" "log\.level"
  sed 's/^{/{"dds_typo": 1, /' "$good" > "$WORK/$svc.unknown.json"
  run_bad unknown "$svc" "$WORK/$svc.unknown.json" "dds_typo"
  sed 's/"dds": {/"dds": {"domain_id": 400, /' "$good" > "$WORK/$svc.domain.json"
  run_bad domain "$svc" "$WORK/$svc.domain.json" "dds\.domain_id"

  # systemd: restarts on failure, but not on the status just seen.
  unit=$ROOT/deploy/systemd/$svc.service
  [ -f "$unit" ] || fail "no unit file $unit"
  grep -q "^Restart=on-failure" "$unit" || fail "$unit does not restart on failure"
  code=$(sort -u "$WORK/statuses.txt")
  prevent=$(sed -n 's/^RestartPreventExitStatus=//p' "$unit")
  echo " $prevent " | grep -q " $code " ||
    fail "$unit: RestartPreventExitStatus=$prevent lacks $code, so systemd would restart-loop on a bad configuration"
  grep -qF -- "--config /etc/wns-gps/$svc.json" "$unit" || fail "$unit does not start with its configuration file"
done
runs=$(wc -l < "$WORK/statuses.txt")
echo "PASS: $runs bad configurations over 5 services: exit status $(sort -u "$WORK/statuses.txt"), file and place named, no participant, no restart by systemd"
