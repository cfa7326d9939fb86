#!/usr/bin/env bash
# A short, bounded fuzz run of the MCAP reader, seeded with valid files.
# usage: run_fuzz.sh FUZZER SEED_WRITER CORPUS_DIR [RUNS]
set -euo pipefail
fuzzer=$1
seed_writer=$2
corpus=$3
runs=${4:-60000}
mkdir -p "$corpus"
seed=$(mktemp -d /tmp/wns-mcap-seed.XXXXXX)
trap 'rm -rf "$seed"' EXIT
"$seed_writer" "$seed"
"$fuzzer" -runs="$runs" -max_len=8192 -rss_limit_mb=1024 -timeout=10 "$corpus" "$seed"
