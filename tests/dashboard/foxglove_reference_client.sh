# The Foxglove WebSocket protocol's reference client (npm @foxglove/ws-protocol
# with ws) against wns-dashboard serving a recording of 50 poses of wearer-7 as
# a smoothed track (--smoothed): the channels advertised, and the whole track
# from step 1 on subscribe. Run inside its network namespace by
# foxglove_reference_client_outer.sh, which installs the packages first.
source "$(dirname "$0")/../system/lib.sh"
NODE_DIR=${NODE_DIR:?}
PORT=8765
"$BIN/sample_navpose_files" "$WORK" || fail "sample_navpose_files failed"
start dashboard "$BIN/wns-dashboard" --port "$PORT" --smoothed "$WORK/pose_none.mcap"
for _ in $(seq 100); do grep -q listening "$WORK/dashboard.out" && break; sleep 0.1; done
grep -q listening "$WORK/dashboard.out" || fail "dashboard did not start"
(cd "$NODE_DIR" && node check_history.mjs "$PORT" wearer-7 50) > "$WORK/client.out" 2>&1 ||
  fail "the reference client: $(cat "$WORK/client.out")"
cat "$WORK/client.out"
echo "PASS: the Foxglove reference client got the smoothed track on subscribe"
