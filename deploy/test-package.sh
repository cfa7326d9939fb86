#!/usr/bin/env bash
# The Debian package installed in a clean Debian 12 root: builds the .deb
# (cpack), makes a minbase bookworm root with debootstrap (kept as a tarball
# under BUILD_DIR/package-test/ and unpacked afresh each run), installs the
# package there with apt-get (dependencies from the Debian archive, the only
# network used), then runs each installed unit's ExecStart command line in the
# root: --help, a bad configuration (exit status 3 naming the file and key),
# and a short run of the whole pipeline on the simulated walk in a network
# namespace with only loopback, as the wns-gps user, each process told to
# notify a socket this script listens on (READY=1, WATCHDOG=1, STOPPING=1
# expected from each). Prints the time of each phase and the total.
# usage: deploy/test-package.sh [BUILD_DIR [SCENARIO]]   (root; WNS_JOBS build jobs, default 1)
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
build_dir=$(realpath -m "${1:-build}")
scenario=$(realpath "${2:-deploy/scenarios/paper_b.json}")
work=$build_dir/package-test
mirror=http://deb.debian.org/debian
units=(wns-sensor-gateway wns-gnss-gateway wns-fusion wns-record)
# Checked by systemd-analyze too, not started: the Discovery Server (fastdds-tools).
verified_units=("${units[@]}" wns-discovery)

[ "$(id -u)" -eq 0 ] || { echo "test-package: needs root (debootstrap, chroot, mounts)"; exit 1; }
[ -f "$scenario" ] || { echo "test-package: no scenario at $scenario"; exit 1; }

t_start=$(date +%s)
phase_start=$t_start
phase() {
  local now
  now=$(date +%s)
  echo "== $1 ($((now - phase_start)) s)"
  phase_start=$now
}
fail() {
  echo "test-package: FAILED: $*"
  exit 1
}

# 1. The package.
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$source_dir" -B "$build_dir" -DWNS_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build_dir" -j"${WNS_JOBS:-1}" --target wns-package
rm -rf "$build_dir/packages"
(cd "$build_dir" && cpack -G DEB >/dev/null)
deb=$(ls "$build_dir"/packages/wns-gps_*.deb)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Depends Recommends
phase "package built"

# 2. A clean bookworm root, debootstrapped once and kept as a tarball.
mkdir -p "$work"
base=$work/bookworm-minbase.tar
if [ ! -f "$base" ]; then
  if ! command -v debootstrap >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
  fi
  if [ ! -f "$work/base.tmp/etc/debian_version" ]; then
    rm -rf "$work/base.tmp"
    debootstrap --variant=minbase bookworm "$work/base.tmp" "$mirror" >"$work/debootstrap.log"
  fi
  tar -C "$work/base.tmp" -cf "$base.part" . && mv "$base.part" "$base"
  rm -rf "$work/base.tmp"
fi
root=$work/root
mounted=()
cleanup() {
  local m
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    m=${mounted[$i]}
    umount -l "$m" 2>/dev/null || true
  done
  [ -z "${listener_pid:-}" ] || kill "$listener_pid" 2>/dev/null || true
}
trap cleanup EXIT
rm -rf "$root"
mkdir -p "$root"
tar -C "$root" -xf "$base"
mount -t proc proc "$root/proc" && mounted+=("$root/proc")
mount --bind /dev "$root/dev" && mounted+=("$root/dev")
# A shared-memory filesystem of its own for Fast DDS's SHM transport.
mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm" && mounted+=("$root/dev/shm")
cp /etc/resolv.conf "$root/etc/resolv.conf"
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
phase "clean root ready"

# 3. The package and its dependencies from the archive.
cp "$deb" "$root/"
chroot "$root" apt-get update -qq
chroot "$root" sh -c 'cd / && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ./wns-gps_*.deb' \
  >"$work/apt-install.log" 2>&1 || { tail -30 "$work/apt-install.log"; fail "apt-get install of the package"; }
chroot "$root" getent passwd wns-gps >/dev/null || fail "postinst made no wns-gps user"
conffiles=$(chroot "$root" dpkg-query -W -f='${Conffiles}' wns-gps)
for unit in "${units[@]}"; do
  grep -q "/etc/wns-gps/$unit.json" <<<"$conffiles" || fail "/etc/wns-gps/$unit.json is not a conffile"
done
phase "installed"

# The installed units checked by the systemd of the release (Recommends: systemd).
chroot "$root" sh -c 'DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends systemd' \
  >>"$work/apt-install.log" 2>&1 || fail "apt-get install systemd"
chroot "$root" sh -c 'DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends fastdds-tools' \
  >>"$work/apt-install.log" 2>&1 || fail "apt-get install fastdds-tools"
for unit in "${verified_units[@]}"; do
  out=$(chroot "$root" systemd-analyze verify "/usr/lib/systemd/system/$unit.service" 2>&1) ||
    fail "systemd-analyze verify $unit.service: $out"
  [ -z "$out" ] || fail "systemd-analyze verify $unit.service: $out"
  echo "$unit.service: systemd-analyze verify clean; $(chroot "$root" systemd-analyze security --offline=true \
    "/usr/lib/systemd/system/$unit.service" 2>&1 | tail -1)"
done
phase "units verified"

# The ExecStart and Environment lines of an installed unit.
unit_file() { echo "$root/usr/lib/systemd/system/$1.service"; }
exec_start() {  # with $WNS_EXTRA_ARGS expanded as systemd does, from the unit's Environment= (empty)
  local line extra
  line=$(sed -n 's/^ExecStart=//p' "$(unit_file "$1")")
  [ -n "$line" ] || fail "$1.service has no ExecStart"
  extra=$(sed -n 's/^Environment="\{0,1\}WNS_EXTRA_ARGS=\([^"]*\)"\{0,1\}$/\1/p' "$(unit_file "$1")")
  echo "${line//\$WNS_EXTRA_ARGS/$extra}"
}
unit_env() { sed -n 's/^Environment=//p' "$(unit_file "$1")"; }

# 4. --help, and a bad configuration after the unit's own.
cat >"$root/tmp/bad.json" <<'EOF'
{"log": {"levle": "info"}}
EOF
for unit in "${units[@]}"; do
  [ -f "$(unit_file "$unit")" ] || fail "$unit.service not installed"
  read -r -a cmd <<<"$(exec_start "$unit")"
  mapfile -t envs < <(unit_env "$unit")
  out=$(chroot --userspec=wns-gps:wns-gps "$root" env "${envs[@]}" "${cmd[@]}" --help) || fail "$unit --help"
  grep -q "^usage: $unit" <<<"$out" || fail "$unit --help printed no usage line"
  status=0
  err=$(chroot --userspec=wns-gps:wns-gps "$root" env "${envs[@]}" "${cmd[@]}" --config /tmp/bad.json 2>&1) || status=$?
  [ "$status" -eq 3 ] || fail "$unit with a bad key gave exit status $status, not 3: $err"
  grep -q "/tmp/bad.json" <<<"$err" && grep -q "log.levle" <<<"$err" || fail "$unit: error does not name file and key: $err"
  echo "$unit: --help ok; bad configuration: exit 3, \"$err\""
done
phase "help and bad configuration"

# 5. The pipeline on the simulated walk (paper B at 50 times real time).
cp "$scenario" "$root/tmp/scenario.json"
# What systemd's StateDirectory= would make for wns-record.
install -d -o "$(chroot "$root" id -u wns-gps)" -g "$(chroot "$root" id -g wns-gps)" -m 0750 \
  "$root/var/lib/wns-gps/recordings"
# One notify socket per service, as systemd would give; the listener writes
# each datagram as a line to notify-<unit>.log.
mkdir -p "$root/run/wns-notify"
python3 - "$root/run/wns-notify" "${units[@]}" <<'EOF' &
import os, selectors, socket, sys
directory, names = sys.argv[1], sys.argv[2:]
sel = selectors.DefaultSelector()
for name in names:
    path = os.path.join(directory, name + ".sock")
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    s.bind(path)
    os.chmod(path, 0o666)
    sel.register(s, selectors.EVENT_READ, open(os.path.join(directory, name + ".log"), "a", buffering=1))
open(os.path.join(directory, "listening"), "w").close()
while True:
    for key, _ in sel.select():
        key.data.write(key.fileobj.recv(4096).decode().replace("\n", " | ") + "\n")
EOF
listener_pid=$!
for _ in $(seq 50); do [ -f "$root/run/wns-notify/listening" ] && break; sleep 0.1; done
[ -f "$root/run/wns-notify/listening" ] || fail "notify listener did not start"

run_unit() {  # unit, extra arguments...: runs in the background, log in $work/<unit>.log
  local unit=$1
  shift
  local cmd envs
  read -r -a cmd <<<"$(exec_start "$unit")"
  mapfile -t envs < <(unit_env "$unit")
  timeout 90 chroot --userspec=wns-gps:wns-gps "$root" env "${envs[@]}" \
    NOTIFY_SOCKET="/run/wns-notify/$unit.sock" WATCHDOG_USEC=1000000 "${cmd[@]}" "$@" \
    >"$work/$unit.out" 2>"$work/$unit.log"
}
export -f run_unit exec_start unit_env unit_file fail
export root work
start_at=$(($(date +%s) + 4))
unshare -n bash -c '
  set -u
  ip link set lo up
  run_unit wns-fusion --scenario /tmp/scenario.json --set run.exit_after_idle_s=3 & fusion=$!
  run_unit wns-record --set record.exit_after_idle_s=3 & record=$!
  run_unit wns-gnss-gateway --input sim --scenario /tmp/scenario.json --rate 50 --start-at '"$start_at"' & gnss=$!
  run_unit wns-sensor-gateway --input sim --scenario /tmp/scenario.json --rate 50 --start-at '"$start_at"' & sensor=$!
  failed=0
  for p in sensor:$sensor gnss:$gnss fusion:$fusion record:$record; do
    wait "${p#*:}" || { echo "wns-${p%%:*}: exit status $?"; failed=1; }
  done
  exit $failed
' || { tail -n 5 "$work"/wns-*.log; fail "a service did not exit cleanly"; }
kill "$listener_pid" 2>/dev/null || true
listener_pid=

for unit in "${units[@]}"; do
  log=$root/run/wns-notify/$unit.log
  grep -q "^READY=1" "$log" || fail "$unit sent no READY=1"
  grep -q "^STOPPING=1" "$log" || fail "$unit sent no STOPPING=1"
  pings=$(grep -c "^WATCHDOG=1" "$log" || true)
  [ "$pings" -ge 2 ] || fail "$unit sent $pings watchdog pings in its run (WATCHDOG_USEC=1000000)"
  echo "$unit: $(grep -m1 '^READY=1' "$log"); watchdog pings $pings; stopping sent"
done
poses=$(sed -n 's/.*poses \([0-9]*\), wearers.*/\1/p' "$work/wns-fusion.log" | tail -1)
[ "${poses:-0}" -ge 400 ] || fail "fusion published ${poses:-no} poses (500 steps walked)"
recorded=$(sed -n 's/.*recorded \([0-9]*\) samples.*/\1/p' "$work/wns-record.log" | tail -1)
[ "${recorded:-0}" -gt 0 ] || fail "the recorder recorded nothing"
# The configured output, wns-gps-{time}.mcap, split hourly: wns-gps-<UTC start>_000.mcap.
ls "$root"/var/lib/wns-gps/recordings/wns-gps-2*T*Z_000.mcap >/dev/null || fail "no recording file named by its start time"
echo "pipeline: fusion poses $poses, recorder samples $recorded in $(ls "$root"/var/lib/wns-gps/recordings/)"
phase "pipeline"

echo "test-package: passed in $(($(date +%s) - t_start)) s"
