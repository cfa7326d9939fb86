#!/usr/bin/env bash
# Installs @foxglove/ws-protocol and ws into NODE_DIR (once; never into the
# source tree), then runs foxglove_reference_client.sh in its own network
# namespace. usage: foxglove_reference_client_outer.sh NODE_DIR BIN_DIR
set -euo pipefail
node_dir=$1
bin=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$node_dir"
cp "$here/foxglove_reference/package.json" "$here/foxglove_reference/check_history.mjs" "$node_dir/"
if [ ! -d "$node_dir/node_modules/@foxglove/ws-protocol" ] || [ ! -d "$node_dir/node_modules/ws" ]; then
  (cd "$node_dir" && npm install --no-audit --no-fund --loglevel=error)
fi
NODE_DIR=$node_dir exec "$here/../system/run_in_netns.sh" "$here/foxglove_reference_client.sh" "$bin"
