# An outsider with a certificate of another CA (make-pki.sh's test-intruder:
# its own CA, governance and a grant of every topic) and an unsecured
# participant read wns_nav_pose while the secured pipeline runs: neither
# authenticates, matches or receives anything. The control, a probe with a
# valid identity (recorder) on the same topic in the same run, receives the
# wearer's poses, and so does the dashboard.
source "$(dirname "$0")/lib.sh"
probe intruder read "$SECURE_FILES" secure_test_intruder "$DOMAIN" wns_nav_pose 40
probe plain read "$PLAIN_FILES" loopback "$DOMAIN" wns_nav_pose 40
probe insider read "$SECURE_FILES" secure_recorder "$DOMAIN" wns_nav_pose 40
start_pipeline "$SECURE_FILES" secure
wait_pipeline
wait "$PID_intruder" "$PID_plain" "$PID_insider" || fail "a probe failed"
check_poses "$WORK/echo.out" "secured run"
# Control: a valid identity authenticates, matches the fusion's writer, gets the poses.
[ "$(fact insider '^authorized ')" -ge 4 ] || fail "the insider probe authenticated fewer than the 4 pipeline participants"
[ "$(value insider 'wns_nav_pose matched')" -ge 1 ] || fail "the insider probe matched no pose writer"
[ "$(value insider 'wns_nav_pose received')" -gt 0 ] || fail "the insider probe received no pose"
grep -q '^wns_nav_pose device wearer-000$' "$WORK/insider.out" || fail "the insider probe saw no pose of wearer-000"
# The intruder: it sees the plaintext participant announcements (SPDP), but
# every handshake is refused, so it matches and receives nothing.
[ "$(fact intruder '^wns_nav_pose endpoint created')" -eq 1 ] || fail "the intruder's own permissions should let it create its reader"
[ "$(fact intruder '^authorized ')" -eq 0 ] || fail "the intruder was authorized by a participant"
[ "$(value intruder 'wns_nav_pose matched')" -eq 0 ] || fail "the intruder matched a pose writer"
[ "$(value intruder 'wns_nav_pose received')" -eq 0 ] || fail "the intruder received poses"
# The unsecured participant: announcements seen, never matched.
[ "$(value plain 'wns_nav_pose matched')" -eq 0 ] || fail "the unsecured probe matched a pose writer"
[ "$(value plain 'wns_nav_pose received')" -eq 0 ] || fail "the unsecured probe received poses"
echo "PASS: $(poses "$WORK/echo.out") secured poses; insider: $(fact insider '^authorized ') authorized, matched $(value insider 'wns_nav_pose matched')," \
  "received $(value insider 'wns_nav_pose received'); intruder: $(fact intruder '^unauthorized ') handshakes refused, nothing received;" \
  "unsecured probe: $(fact plain '^participant ') participants seen, nothing matched"
