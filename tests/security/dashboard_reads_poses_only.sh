# The dashboard identity reads wns_nav_pose but may not read the raw
# measurements: its readers on wns_imu_batch and wns_step_event are refused.
# The control, the recorder identity (subscribes to every topic) in the same
# run, creates both readers and receives the wearer's steps and the IMU
# batches of a second sensor-gateway identity (the simulated sensor gateway
# publishes steps only).
source "$(dirname "$0")/lib.sh"
probe imu_source write "$SECURE_FILES" secure_sensor_gateway "$DOMAIN" wns_imu_batch 25 "$SCENARIO" imu-000
probe dash read "$SECURE_FILES" secure_dashboard "$DOMAIN" wns_nav_pose,wns_imu_batch,wns_step_event 40
probe rec read "$SECURE_FILES" secure_recorder "$DOMAIN" wns_imu_batch,wns_step_event 40
start_pipeline "$SECURE_FILES" secure
wait_pipeline
wait "$PID_imu_source" "$PID_dash" "$PID_rec" || fail "a probe failed"
check_poses "$WORK/echo.out" "secured run"
[ "$(value dash 'wns_nav_pose received')" -gt 0 ] || fail "the dashboard identity received no pose"
# Control: the recorder identity reads both topics and gets their samples.
[ "$(value imu_source 'wns_imu_batch matched')" -ge 1 ] || fail "the IMU batch writer matched no reader"
for t in wns_imu_batch wns_step_event; do
  [ "$(fact rec "^$t endpoint created")" -eq 1 ] || fail "the recorder identity could not create its reader on $t"
done
grep -q '^wns_imu_batch device imu-000$' "$WORK/rec.out" || fail "the recorder identity got no IMU batch of imu-000"
grep -q '^wns_step_event device wearer-000$' "$WORK/rec.out" || fail "the recorder identity got no step of wearer-000"
# The dashboard identity: refused at reader creation, nothing received.
for t in wns_imu_batch wns_step_event; do
  [ "$(fact dash "^$t endpoint refused")" -eq 1 ] || fail "the dashboard identity could create a reader on $t"
  [ "$(value dash "$t received")" -eq 0 ] || fail "the dashboard identity received samples of $t"
done
echo "PASS: dashboard identity: $(value dash 'wns_nav_pose received') poses, readers on wns_imu_batch and" \
  "wns_step_event refused; recorder identity: $(value rec 'wns_imu_batch received') IMU batches," \
  "$(value rec 'wns_step_event received') steps"
