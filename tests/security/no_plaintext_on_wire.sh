# What crosses loopback: the pipeline is run twice with shared memory off
# (every RTPS message then goes over UDP on lo, where tcpdump sees it; with
# shared memory on, data between local processes would bypass lo and the
# capture would prove nothing), once unsecured as the control and once
# secured, each captured with tcpdump -i lo. The control capture must carry
# the plaintext markers (the device id in every sample, the pose type name
# and the topic name in discovery); the secured one must carry none. Both
# dashboards must get the poses (lib.sh, check_poses). no_plaintext_in_shm.sh
# covers SHM.
source "$(dirname "$0")/lib.sh"
command -v tcpdump > /dev/null || fail "tcpdump is missing (deploy/install-deps.sh installs it)"
# The profiles without shared memory: the SHM transport left out of every userTransports list.
udp_only() { sed '/<userTransports>/,/<\/userTransports>/{/<transport_id>shm/d}' "$1" > "$2"; }
udp_only "$REPO/deploy/dds/loopback.xml" "$WORK/loopback-udp.xml"
udp_only "$PKI/secure-profiles.xml" "$WORK/secure-udp.xml"
grep -q shm_secure "$WORK/secure-udp.xml" && ! sed -n '/<userTransports>/,/<\/userTransports>/p' "$WORK/secure-udp.xml" | grep -q shm \
  || fail "the UDP-only variant still lists shared memory"
markers=(wearer-000 'wns::msg::NavPose' wns_nav_pose)
capture() {  # capture NAME FILES KIND: one pipeline run under tcpdump, capture in $WORK/NAME.pcap
  tcpdump -i lo -U -s 0 -w "$WORK/$1.pcap" > "$WORK/tcpdump-$1.log" 2>&1 &
  local tpid=$!
  sleep 1
  start_pipeline "$2" "$3"
  wait_pipeline
  sleep 1
  kill -INT "$tpid"
  wait "$tpid" || true
  mv "$WORK/echo.out" "$WORK/echo-$1.out"
}
capture plain "$QOS,$WORK/loopback-udp.xml" plain:loopback
capture secure "$QOS,$WORK/secure-udp.xml" secure
for run in plain secure; do
  check_poses "$WORK/echo-$run.out" "$run run"
done
summary=""
for m in "${markers[@]}"; do
  in_plain=$(grep -a -c -F "$m" "$WORK/plain.pcap" || true)
  in_secure=$(grep -a -c -F "$m" "$WORK/secure.pcap" || true)
  [ "$in_plain" -gt 0 ] || fail "control: '$m' is not in the unsecured capture, so the search finds nothing"
  [ "$in_secure" -eq 0 ] || fail "'$m' is in plaintext in the secured capture ($in_secure lines)"
  summary+=" '$m' $in_plain/$in_secure"
done
echo "PASS: poses $(poses "$WORK/echo-plain.out")/$(poses "$WORK/echo-secure.out") (unsecured/secured); marker lines in the unsecured/secured capture:$summary;" \
  "capture sizes $(stat -c %s "$WORK/plain.pcap")/$(stat -c %s "$WORK/secure.pcap") bytes"
