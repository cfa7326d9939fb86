#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test.
# With WNS_SANITIZE=1 it also builds with ASan and UBSan into build-asan/ and runs the tests there.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
bash deploy/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900
if [ "${WNS_SANITIZE:-0}" = "1" ]; then
  # Everything is built; the multi-process tests (system.*, security.*) and
  # the clean-clone test run in the build above only.
  WNS_BUILD_DIR=build-asan bash deploy/build.sh -DWNS_SANITIZE=ON -DWNS_BUILD_BENCHMARKS=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo
  export LSAN_OPTIONS="suppressions=$PWD/deploy/lsan.supp:print_suppressions=0"
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 1800 -E '^(system|security|repo)\.|^SmoothingThousandRuns\.'
fi
