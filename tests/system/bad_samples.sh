# Malformed and out-of-order steps and epochs: rejected and counted in the
# wearer's status, and every good step still gives its pose.
source "$(dirname "$0")/lib.sh"
S=$SCENARIOS/paper_a.json
# No idle timeouts: the fusion and the observer run until the test stops them,
# once the injector's writes are acknowledged and the poses are out (or a
# bound of 30 s after that), so a stall of the injector on a loaded machine
# cannot end the run early.
start fusion "$BIN/wns-fusion" --scenario "$S" --set fusion.status_period_s=0.25
start echo "$BIN/wns-echo" --format json --status true
sleep 1
"$BIN/inject_bad" "$S" 120 > "$WORK/inject.out" 2> "$WORK/inject.log" || fail "injector failed"
read -r _ good _ bad_steps _ bad_epochs < "$WORK/inject.out"
poses_at_least() {  # poses_at_least N TENTHS: waits up to TENTHS/10 s for N poses in echo.out
  for _ in $(seq 1 "$2"); do
    [ "$(grep -c '"step":' "$WORK/echo.out" || true)" -ge "$1" ] && return 0
    sleep 0.1
  done
  return 1
}
# The last step's pose may wait for the fusion's flush when it stops.
poses_at_least "$good" 300 || true
sleep 1  # a status sample after the last pose (status_period_s 0.25)
stop fusion || fail "fusion failed"
poses_at_least "$good" 100 || true
stop echo || fail "wns-echo failed"
poses=$(grep -c '"step":' "$WORK/echo.out")
[ "$poses" -eq "$good" ] || fail "expected $good poses, got $poses"
last_status=$(grep '"status": true' "$WORK/echo.out" | tail -n 1)
echo "$last_status"
echo "$last_status" | grep -q "\"steps_rejected\": $bad_steps," || fail "steps_rejected is not $bad_steps"
echo "$last_status" | grep -q "\"epochs_rejected\": $bad_epochs," || fail "epochs_rejected is not $bad_epochs"
grep -q "rejected: t_s is not finite" "$WORK/fusion.log" || fail "no clear message for the NaN time"
echo "PASS: $good poses, $bad_steps bad steps and $bad_epochs bad epochs rejected and counted"
