#!/usr/bin/env bash
# Installs the Debian 12 packages wns-gps builds and runs with, when missing.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libgeographiclib-dev nlohmann-json3-dev libboost-dev
  googletest libgtest-dev libbenchmark-dev
  gnuplot-nox
  libfastrtps-dev fastddsgen fastdds-tools
  libprotobuf-dev protobuf-compiler libboost-system-dev
  iproute2 util-linux python3 libzstd-dev liblz4-dev
  chromium gpsbabel openssl tcpdump
)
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
