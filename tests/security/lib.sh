# Shared set-up of the security tests: tests/system/lib.sh (work directory,
# start, fail, cleanup), a fresh PKI in $WORK/pki from make-pki.sh, and the
# secured pipeline of tests/system/one_wearer_paper_b.sh (three services plus
# wns-echo as the dashboard). Domain 42 keeps these runs apart from the other
# tests' domain-0 shared-memory segments.
source "$(dirname "${BASH_SOURCE[0]}")/../system/lib.sh"
DOMAIN=42
QOS=$REPO/deploy/dds/wns-qos.xml
PKI=$WORK/pki
SCENARIO=$SCENARIOS/paper_b.json
SECURE_FILES=$QOS,$PKI/secure-profiles.xml
PLAIN_FILES=$QOS,$REPO/deploy/dds/loopback.xml
bash "$REPO/deploy/security/make-pki.sh" "$PKI" > "$WORK/make-pki.log" 2>&1 || fail "make-pki.sh failed"

# dds_args FILES PROFILE: the service options selecting a participant profile.
dds_args() { echo "--set dds.profiles=$1 --set dds.participant_profile=$2 --set dds.domain_id=$DOMAIN"; }

# start_pipeline FILES SUFFIX [START_DELAY_S]: the three services and the
# dashboard (wns-echo --status), each on profile PREFIX_<service> where the
# profile names are "secure_fusion" style (SUFFIX=secure) or one plain profile
# for all (SUFFIX=plain:NAME). The secured start is later: every pair of
# participants runs a PKI-DH handshake before discovery goes on.
start_pipeline() {
  local files=$1 kind=$2 delay=${3:-10} t0 sensor gnss fusion dash
  if [ "$kind" = secure ]; then
    sensor=secure_sensor_gateway gnss=secure_gnss_gateway fusion=secure_fusion dash=secure_dashboard
  else
    sensor=${kind#plain:} gnss=$sensor fusion=$sensor dash=$sensor
  fi
  t0=$(start_at "$delay")
  # One second apart, so that a new participant's handshakes do not all
  # coincide with the next one's on the two cores.
  sleep 1
  # shellcheck disable=SC2046
  start fusion "$BIN/wns-fusion" --scenario "$SCENARIO" --exit-after-idle 3 $(dds_args "$files" $fusion)
  sleep 1
  # shellcheck disable=SC2046
  start echo "$BIN/wns-echo" --format json --status true --timeout 20 $(dds_args "$files" $dash)
  sleep 1
  # shellcheck disable=SC2046
  start gnss "$BIN/wns-gnss-gateway" --scenario "$SCENARIO" --rate 20 --start-at "$t0" $(dds_args "$files" $gnss)
  # The gateways a second apart too (both start sending at t0).
  sleep 1
  # shellcheck disable=SC2046
  start sensor "$BIN/wns-sensor-gateway" --scenario "$SCENARIO" --rate 20 --start-at "$t0" $(dds_args "$files" $sensor)
}

# wait_pipeline: waits for the services; the dashboard's poses are in $WORK/echo.out.
# A pipeline that never got going would leave the fusion waiting for input:
# after 90 s the test fails instead.
wait_pipeline() {
  local deadline=$(( $(date +%s) + 90 )) p
  for p in "$PID_sensor" "$PID_gnss" "$PID_fusion" "$PID_echo"; do
    while kill -0 "$p" 2> /dev/null; do
      [ "$(date +%s)" -lt "$deadline" ] || fail "the pipeline did not finish within 90 s"
      sleep 0.5
    done
  done
  wait "$PID_sensor" "$PID_gnss" "$PID_fusion" || fail "a service failed"
  wait "$PID_echo" || fail "wns-echo failed"
}

# poses FILE: the number of pose lines (not status lines) wns-echo printed.
poses() { grep -c '"step":' "$1" || true; }
# check_poses FILE WHAT: the pipeline delivered. The dashboard must have the
# walk's last pose (step 500) and at least 400 of the 500: a secured
# participant matches only after its handshakes, which took up to several
# seconds on the two shared cores, and the pose topic keeps only each wearer's
# last pose for a late reader, so a late dashboard misses the first few.
check_poses() {
  local n
  n=$(poses "$1")
  grep -q '"step": 500,' "$1" || fail "$2: the dashboard did not get the last pose (step 500); $n poses"
  [ "$n" -ge 400 ] || fail "$2: the dashboard got $n poses, expected at least 400 of 500"
}

# probe NAME ARGS...: sec_probe in the background, output in $WORK/NAME.out.
probe() { local name=$1; shift; start "$name" "$BIN/sec_probe" "$@"; }

# fact NAME REGEX: the number of lines of probe NAME's output matching REGEX.
fact() { grep -c -E "$2" "$WORK/$1.out" || true; }
# value NAME KEY: the number after "KEY " in probe NAME's output.
value() { sed -n "s/^$2 \([0-9]*\)$/\1/p" "$WORK/$1.out"; }
