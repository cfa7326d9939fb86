# Epoch injection into the secured pipeline, three writers on wns_gnss_epoch
# in one run, each with its own device id:
#   rogue-000 from a second gnss-gateway identity (allowed to publish epochs):
#     the control, it must reach the fusion (a wearer of its own in the status);
#   rogue-001 from the recorder identity (valid certificate, permissions
#     without publish on wns_gnss_epoch): the writer must be refused locally;
#   rogue-002 from the intruder (other CA, its own grant of everything): the
#     writer is created but never matched.
# The fusion must end with two wearers (wearer-000 and rogue-000) and the
# dashboard's status must never name rogue-001 or rogue-002.
source "$(dirname "$0")/lib.sh"
probe allowed write "$SECURE_FILES" secure_gnss_gateway "$DOMAIN" wns_gnss_epoch 25 "$SCENARIO" rogue-000
probe denied write "$SECURE_FILES" secure_recorder "$DOMAIN" wns_gnss_epoch 25 "$SCENARIO" rogue-001
probe intruder write "$SECURE_FILES" secure_test_intruder "$DOMAIN" wns_gnss_epoch 25 "$SCENARIO" rogue-002
start_pipeline "$SECURE_FILES" secure
wait_pipeline
wait "$PID_allowed" "$PID_denied" "$PID_intruder" || fail "a probe failed"
check_poses "$WORK/echo.out" "secured run"
# Control: the permitted writer matched the fusion and its wearer appears.
[ "$(value allowed 'wns_gnss_epoch matched')" -ge 1 ] || fail "the permitted epoch writer matched no reader"
[ "$(value allowed 'wns_gnss_epoch written')" -gt 0 ] || fail "the permitted epoch writer wrote nothing"
grep -q '"device_id": "rogue-000"' "$WORK/echo.out" || fail "the fusion status never named rogue-000 (the control)"
grep -q 'wearers 2$' "$WORK/fusion.log" || fail "the fusion did not end with 2 wearers: $(grep 'wearers' "$WORK/fusion.log")"
# The recorder identity may not publish epochs: the writer is refused at creation.
[ "$(fact denied '^wns_gnss_epoch endpoint refused')" -eq 1 ] || fail "the recorder identity could create an epoch writer"
[ "$(value denied 'wns_gnss_epoch written')" -eq 0 ] || fail "the recorder identity wrote epochs"
# The intruder's writer matches nothing.
[ "$(fact intruder '^wns_gnss_epoch endpoint created')" -eq 1 ] || fail "the intruder's own permissions should let it create its writer"
[ "$(value intruder 'wns_gnss_epoch matched')" -eq 0 ] || fail "the intruder's epoch writer matched a reader"
for id in rogue-001 rogue-002; do
  if grep -q "\"device_id\": \"$id\"" "$WORK/echo.out"; then fail "the fusion took epochs of $id"; fi
done
echo "PASS: $(poses "$WORK/echo.out") poses; permitted injector matched $(value allowed 'wns_gnss_epoch matched'), its wearer in the status;" \
  "recorder identity's writer refused; intruder's writer matched $(value intruder 'wns_gnss_epoch matched'); fusion:" \
  "$(sed -n 's/.*\(steps [0-9]*, epochs [0-9]*\).*wearers \([0-9]*\)$/\1, wearers \2/p' "$WORK/fusion.log")"
