# The sensor gateway paused with SIGSTOP for 4 s mid-walk and resumed: each
# wearer's step deadline (2 s, deploy/dds/wns-qos.xml) is missed, the fusion
# says so in its log and in the wearer's status; after SIGCONT the reliable
# writer delivers the held steps and every step still gets its pose. At
# --rate 5 the pause holds back 20 s of walk (40 steps per wearer), inside
# the 64-sample history of the step and pose writers (32 s of steps): a
# longer outage than that history is not covered by the reliable topics (at
# --rate 10, 80 steps per wearer, one pose in 1000 was once lost).
source "$(dirname "$0")/lib.sh"
S=$SCENARIOS/paper_b.json
T0=$(start_at 4)
start echo "$BIN/wns-echo" --format json --status true
start fusion "$BIN/wns-fusion" --scenario "$S" --exit-after-idle 4 --set fusion.status_period_s=0.5
start gnss "$BIN/wns-gnss-gateway" --scenario "$S" --wearers 2 --rate 5 --start-at "$T0"
# A resumed simulated gateway sends what fell due while it was stopped, with
# the defaults: sim.skip_past skips only what is past at a late start.
start sensor "$BIN/wns-sensor-gateway" --scenario "$S" --wearers 2 --rate 5 --start-at "$T0"
sleep $(( T0 - $(date +%s) + 6 ))
kill -STOP "$PID_sensor"
sleep 4
kill -CONT "$PID_sensor"
wait "$PID_sensor" "$PID_gnss" || fail "a gateway failed"
wait "$PID_fusion" || fail "fusion failed"
stop echo || fail "wns-echo failed"
misses=$(grep -c "deadline missed: no step" "$WORK/fusion.log" || true)
named=$(sed -n 's/.*warn: \([^:]*\): deadline missed: no step.*/\1/p' "$WORK/fusion.log" | sort -u | wc -l)
echo "fusion log: $misses step deadline warnings naming $named wearers"
[ "$named" -eq 2 ] || fail "the paused gateway's deadline was reported for $named of 2 wearers"
grep '"status": true' "$WORK/echo.out" | grep -c 'deadline missed: no step' > /dev/null ||
  fail "no status carried the missed deadline"
for d in $(sed -n 's/.*"device_id": "\([^"]*\)", "gps_week".*/\1/p' "$WORK/echo.out" | sort -u); do
  n=$(sed -n "s/.*\"device_id\": \"$d\", \"gps_week\".*\"step\": \([0-9]*\),.*/\1/p" "$WORK/echo.out" | sort -nu | wc -l)
  echo "$d: poses for $n distinct steps"
  [ "$n" -eq 500 ] || fail "$d: $n of 500 steps with a pose after the pause"
done
echo "PASS: the pause missed the step deadline ($misses warnings, in status too) and lost no step"
