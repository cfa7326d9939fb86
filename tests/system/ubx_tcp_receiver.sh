# A u-blox receiver live over TCP: the Longmont UBX log served in pieces of
# varying size to wns-gnss-gateway --input ubx-tcp, which publishes each
# epoch as its RXM-RAWX frame completes; a recorder on wns_gnss_epoch counts
# them. Every epoch that has satellites with ephemerides decoded before it
# is published (the first ~100 s of the log come before the first complete
# ephemerides), as many as from the file input, and a closed stream is
# retried, not fatal.
source "$(dirname "$0")/lib.sh"
UBX=$DATA/walk-longmont-2025/gnss_1730.ubx
"$BIN/wns-gnss-gateway" --input ubx --ubx "$UBX" --rate 1000 --set run.linger_s=0 > "$WORK/file.log" 2>&1 ||
  fail "the file input failed"
file_epochs=$(sed -n 's/.*epochs sent \([0-9]*\).*/\1/p' "$WORK/file.log")
read -r total unusable < <(sed -n 's/.*, epochs \([0-9]*\), unusable \([0-9]*\),.*/\1 \2/p' "$WORK/file.log")
start rec "$BIN/wns-record" --output "$WORK/live.mcap" --topics wns_gnss_epoch --exit-after-idle 6
# The gateway first, retrying the closed port; the bytes only once the
# recorder has matched its writer (at most 30 s): epochs published before
# would reach the recorder only as far as the writer's history goes.
start gateway "$BIN/wns-gnss-gateway" --input ubx-tcp --ubx-tcp 127.0.0.1:47011
for _ in $(seq 1 300); do
  grep -q "wns_gnss_epoch: 1 writer(s) matched" "$WORK/rec.log" && break
  sleep 0.1
done
grep -q "wns_gnss_epoch: 1 writer(s) matched" "$WORK/rec.log" || fail "the recorder never matched the gateway"
start server "$BIN/serve_bytes" "$UBX" 47011 400000
wait "$PID_server" || fail "the byte server failed"
sleep 3
grep -q "End of file; reopening in 1 s" "$WORK/gateway.log" || fail "the closed stream was not retried"
kill -TERM "$PID_gateway"
wait "$PID_gateway" || fail "the gateway did not stop cleanly on SIGTERM"
wait "$PID_rec" || fail "wns-record failed"
"$BIN/wns-info" "$WORK/live.mcap" > "$WORK/info.txt" || fail "wns-info refused the recording"
live=$(awk '$1 == "wns_gnss_epoch" { for (i = 1; i <= NF; ++i) if ($i == "msgs") print $(i - 1) }' "$WORK/info.txt")
sent=$(sed -n 's/.*epochs sent \([0-9]*\) of.*/\1/p' "$WORK/gateway.log")
echo "file input: $file_epochs epochs; live TCP: $sent published, $live recorded"
[ -n "$file_epochs" ] && [ "$file_epochs" -eq $((total - unusable)) ] ||
  fail "file input published ${file_epochs:-no} epochs of $total with $unusable unusable"
[ "$file_epochs" -gt 400 ] || fail "only $file_epochs usable epochs"
[ "$sent" = "$file_epochs" ] || fail "live input published $sent epochs, the file input $file_epochs"
[ "$live" = "$sent" ] || fail "$live epochs recorded of $sent published"
echo "PASS: $live epochs live over TCP, as many as from the file"
