# Shared helpers of the multi-process tests. Each test runs inside its own
# network namespace (run_in_netns.sh) with the loopback-only DDS profile.
set -euo pipefail
BIN=${BIN:?}
# The repository's own scenarios and real recordings.
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SCENARIOS=$REPO/deploy/scenarios
DATA=$REPO/tests/data
WORK=$(mktemp -d /tmp/wns-system.XXXXXX)
PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ "${KEEP_WORK:-0}" != "1" ]; then rm -rf "$WORK"; fi
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  cat "$WORK/pids.txt" >&2
  for f in "$WORK"/*.log; do echo "--- $f" >&2; tail -n 15 "$f" >&2; done
  # What the tools printed (probes' facts, poses), the ends only.
  for f in "$WORK"/*.out; do
    [ -s "$f" ] || continue
    echo "--- $f (last lines)" >&2
    tail -n 6 "$f" | cut -c1-240 >&2
  done
  exit 1
}
start() {  # start NAME COMMAND...: runs in the background, logs to $WORK/NAME.log
  local name=$1; shift
  "$@" > "$WORK/$name.out" 2> "$WORK/$name.log" &
  PIDS+=($!)
  eval "PID_${name//-/_}=$!"
  echo "$! $name" >> "$WORK/pids.txt"
}
start_at() { echo $(( $(date +%s) + ${1:-3} )); }
wait_for_line() {  # wait_for_line FILE PATTERN SECONDS: until FILE has a line matching PATTERN (grep -E), else fail
  local file=$1 pattern=$2 deadline=$(( $(date +%s) + $3 ))
  until grep -Eq "$pattern" "$file" 2>/dev/null; do
    [ "$(date +%s)" -lt "$deadline" ] || fail "no line matching '$pattern' in $(basename "$file") within $3 s"
    sleep 0.1
  done
}
stop() {  # stop NAME: asks the observer NAME to finish (SIGTERM) and waits; its exit status
  local pid_var="PID_${1//-/_}"
  kill -TERM "${!pid_var}" 2>/dev/null || true
  wait "${!pid_var}"
}
kill_at() {  # kill_at SECONDS NAME: SIGKILLs the service NAME at $T0 + SECONDS and reaps it
  sleep $(( T0 - $(date +%s) + $1 ))
  local pid_var="PID_${2//-/_}"
  kill -KILL "${!pid_var}"
  wait "${!pid_var}" 2>/dev/null || true
}
