#!/usr/bin/env bash
# Every offline tool given an input with nothing usable in it exits with the
# input status (5, wns::service::kExitInput) and names the file on stderr.
# usage: bad_input.sh BIN TOOL
set -euo pipefail
BIN=$1
TOOL=$2
REPO=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d /tmp/wns-bad-input.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
# A text file with no valid record of any format, and an empty file.
printf 'this is not a log\n1,2,three\n\n' > "$WORK/garbage.txt"
: > "$WORK/empty.txt"

expect_input_error() {  # expect_input_error FILE_NAMED COMMAND...
  local named=$1; shift
  local status=0
  "$@" > "$WORK/out.txt" 2> "$WORK/err.txt" || status=$?
  if [ "$status" -ne 5 ]; then
    echo "FAIL: $* exited $status, not 5"; cat "$WORK/err.txt"; exit 1
  fi
  if ! grep -qF "$named" "$WORK/err.txt"; then
    echo "FAIL: $* did not name $named on stderr:"; cat "$WORK/err.txt"; exit 1
  fi
  echo "ok: $(basename "$1") exits 5 naming $(basename "$named"): $(head -n 1 "$WORK/err.txt")"
}

D=$REPO/tests/data
case "$TOOL" in
  wns-pdr)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-pdr" --input "$WORK/garbage.txt" --format generic
    expect_input_error "$WORK/empty.txt" "$BIN/wns-pdr" --input "$WORK/empty.txt" --format navigine
    expect_input_error "$WORK/missing.csv" "$BIN/wns-pdr" --input "$WORK/missing.csv" --format generic ;;
  wns-pdr-train)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-pdr-train" --out "$WORK/w.json" \
      --walk "generic:$WORK/garbage.txt:10" --walk "generic:$WORK/empty.txt:10" ;;
  wns-gnss)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-gnss" --rinex "$WORK/garbage.txt" \
      "$D/rinex-geonet-0759-2005/07590920.05n" --out "$WORK/x.pos"
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-gnss" --rinex "$D/rinex-geonet-0759-2005/07590920.05o" \
      "$WORK/garbage.txt" --out "$WORK/x.pos"
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-gnss" --ubx "$WORK/garbage.txt" --out "$WORK/x.pos" ;;
  wns-fuse)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-fuse" --ubx "$WORK/garbage.txt" \
      --imu "$D/walk-longmont-2025/imu_1730_sf.csv" --imu-format longmont-imu --out "$WORK/x.pos"
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-fuse" --ubx "$D/walk-longmont-2025/gnss_1730.ubx" \
      --imu "$WORK/garbage.txt" --imu-format longmont-imu --out "$WORK/x.pos"
    expect_input_error "$WORK/empty.txt" "$BIN/wns-fuse" --ubx "$D/walk-longmont-2025/gnss_1730.ubx" \
      --imu "$D/walk-longmont-2025/imu_1730_sf.csv" --imu-format longmont-imu --out "$WORK/x.pos" \
      --reference "$WORK/empty.txt" ;;
  wns-sim)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-sim" --scenario "$REPO/deploy/scenarios/paper_b.json" \
      --compare "$WORK/garbage.txt"
    expect_input_error "$WORK/missing.jsonl" "$BIN/wns-sim" --scenario "$REPO/deploy/scenarios/paper_b.json" \
      --compare "$WORK/missing.jsonl" ;;
  wns-export)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-export" --input "$WORK/garbage.txt" --format gpx --out "$WORK/x.gpx" ;;
  wns-replay)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-replay" --input "$WORK/garbage.txt" --offline \
      --out "$WORK/x.jsonl" ;;
  wns-info)
    expect_input_error "$WORK/garbage.txt" "$BIN/wns-info" "$WORK/garbage.txt"
    expect_input_error "$WORK/empty.txt" "$BIN/wns-info" "$WORK/empty.txt" ;;
  *) echo "bad_input.sh: unknown tool $TOOL"; exit 2 ;;
esac
echo "PASS: $TOOL rejects inputs with nothing usable with exit status 5, naming the file"
