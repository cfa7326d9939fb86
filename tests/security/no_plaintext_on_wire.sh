# What crosses loopback: the pipeline is run twice, each captured with
# tcpdump -i lo: once unsecured as the control, with shared memory off (every
# RTPS message then goes over UDP on lo, where tcpdump sees it; with shared
# memory on, data between local processes would bypass lo and the capture
# would prove nothing), and once secured, on the secured profiles as deployed
# (UDP only). The control capture must carry the plaintext markers (the
# device id in every sample, the pose type name and the topic name in
# discovery); the secured one must carry none (the topic name only inside the
# handshakes' permissions documents, below). Both dashboards must get the
# poses (lib.sh, check_poses). no_plaintext_in_shm.sh covers shared memory.
source "$(dirname "$0")/lib.sh"
command -v tcpdump > /dev/null || fail "tcpdump is missing (deploy/install-deps.sh installs it)"
# The unsecured profile without shared memory: the SHM transport left out of its userTransports list.
sed '/<userTransports>/,/<\/userTransports>/{/<transport_id>shm/d}' "$REPO/deploy/dds/loopback.xml" > "$WORK/loopback-udp.xml"
grep -q '<transport_id>shm' "$WORK/loopback-udp.xml" \
  && ! sed -n '/<userTransports>/,/<\/userTransports>/p' "$WORK/loopback-udp.xml" | grep -q shm \
  || fail "the UDP-only variant of loopback.xml still lists shared memory"
markers=(wearer-000 'wns::msg::NavPose')
count() { { grep -a -o -F -- "$1" "$2" || true; } | wc -l; }  # count TEXT FILE: occurrences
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
capture secure "$SECURE_FILES" secure
for run in plain secure; do
  check_poses "$WORK/echo-$run.out" "$run run"
done
summary=""
for m in "${markers[@]}"; do
  in_plain=$(count "$m" "$WORK/plain.pcap")
  in_secure=$(count "$m" "$WORK/secure.pcap")
  [ "$in_plain" -gt 0 ] || fail "control: '$m' is not in the unsecured capture, so the search finds nothing"
  [ "$in_secure" -eq 0 ] || fail "'$m' is in plaintext in the secured capture ($in_secure times)"
  summary+=" '$m' $in_plain/$in_secure"
done
# The topic names do cross in plaintext, by the DDS Security design: the
# authentication handshake carries each participant's signed permissions
# document (c.perm) unencrypted, and that lists its topics. Everywhere else
# (discovery) they are encrypted: every occurrence must be inside a <topic> element.
topic_all=$(count wns_nav_pose "$WORK/secure.pcap")
topic_perm=$(count '<topic>wns_nav_pose</topic>' "$WORK/secure.pcap")
topic_plain=$(count wns_nav_pose "$WORK/plain.pcap")
topic_plain_perm=$(count '<topic>wns_nav_pose</topic>' "$WORK/plain.pcap")
[ "$topic_plain" -gt 0 ] && [ "$topic_plain_perm" -eq 0 ] \
  || fail "control: the topic name should be in the unsecured discovery, outside any permissions document"
[ "$topic_all" -eq "$topic_perm" ] \
  || fail "the topic name is in plaintext outside the permissions documents ($topic_all times, $topic_perm in <topic>)"
summary+=" 'wns_nav_pose' $topic_plain/$topic_all (all $topic_all in permissions documents)"
echo "PASS: poses $(poses "$WORK/echo-plain.out")/$(poses "$WORK/echo-secure.out") (unsecured/secured);" \
  "occurrences in the unsecured/secured capture:$summary;" \
  "capture sizes $(stat -c %s "$WORK/plain.pcap")/$(stat -c %s "$WORK/secure.pcap") bytes"
