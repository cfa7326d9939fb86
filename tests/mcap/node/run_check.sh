#!/usr/bin/env bash
# The independent reader check as a test: installs @mcap/core,
# @mcap/support, @foxglove/omgidl-parser and @foxglove/omgidl-serialization
# into NODE_DIR (once; never into the source tree), writes sample files,
# recovers a killed recorder's file, and reads them all with node.
# usage: run_check.sh NODE_DIR BIN_DIR [MORE_MCAP_FILES...]
set -euo pipefail
node_dir=$1
bin=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$node_dir"
cp "$here/package.json" "$here/check_mcap.mjs" "$node_dir/"
if [ ! -d "$node_dir/node_modules/@mcap/core" ] || [ ! -d "$node_dir/node_modules/@foxglove/omgidl-serialization" ]; then
  (cd "$node_dir" && npm install --no-audit --no-fund --loglevel=error)
fi
work=$(mktemp -d /tmp/wns-mcap-node.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$bin/sample_navpose_files" "$work"
"$bin/wns-info" --recover "$work/pose_killed.mcap.killed.part" "$work/pose_recovered.mcap"
files=("$work"/pose_none.mcap "$work"/pose_zstd.mcap "$work"/pose_lz4.mcap "$work"/pose_rotated_*.mcap "$work"/pose_recovered.mcap)
[ "${#files[@]}" -ge 6 ] || { echo "FAIL: expected a rotated set of several files"; exit 1; }
(cd "$node_dir" && node check_mcap.mjs --expect-poses 50 "$work"/pose_none.mcap "$work"/pose_zstd.mcap "$work"/pose_lz4.mcap)
(cd "$node_dir" && node check_mcap.mjs "$work"/pose_rotated_*.mcap "$work"/pose_recovered.mcap "$@")
echo "PASS: the independent reader opened ${#files[@]} files and decoded their NavPose messages"
