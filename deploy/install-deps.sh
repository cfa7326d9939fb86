#!/usr/bin/env bash
# Installs the Debian 12 packages wns-gps builds and runs with, when missing.
# usage: install-deps.sh [demo]   (demo: only what deploy/run-demo.sh needs)
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libgeographiclib-dev nlohmann-json3-dev libboost-dev
  gnuplot-nox
  libfastrtps-dev fastddsgen
  libprotobuf-dev protobuf-compiler libboost-system-dev
  iproute2 util-linux libzstd-dev liblz4-dev libsystemd-dev ccache
)
if [ "${1:-}" != "demo" ]; then
  # The tests, benchmarks and tools: GoogleTest, Google Benchmark, the
  # Discovery Server, headless Chromium for the dashboard, gpsbabel for the
  # exports, openssl for the DDS Security PKI, tcpdump for the wire checks,
  # nftables for the three-host test's lossy links.
  packages+=(googletest libgtest-dev libbenchmark-dev fastdds-tools python3 chromium gpsbabel openssl tcpdump nftables)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
