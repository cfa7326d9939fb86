#!/usr/bin/env bash
# Whole-process speed of single point on a RINEX file: wns-gnss beside
# RTKLIB's rnx2rtkp on the same files and options, runs interleaved so both
# see the same machine load. Prints one JSON line: medians of wall and CPU
# (user + system) time per tool and the ratios rnx2rtkp / wns-gnss.
# usage: run_spp_speed_bench.sh BUILD_BIN_DIR [RUNS] [DATA_DIR]
# WNS_ARGS: the wns-gnss options (e.g. "--mode filter", wns-gnss's default mode;
# default "--mode spp": single point on every system and band). RTKLIB_CONF: l1 (GPS L1,
# broadcast ionosphere; the default) or if (GPS, Galileo, QZSS, BeiDou,
# L1+L2 ionosphere-free).
set -euo pipefail
bin=$(realpath "$1")
runs=${2:-11}
data=${3:-$(dirname "$0")/../data}
obs="$data/rinex-nagoya-static-2024/rover.obs"
nav="$data/rinex-nagoya-static-2024/base.nav"
command -v rnx2rtkp >/dev/null || { echo "rnx2rtkp not installed (apt-get install rtklib)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ "${RTKLIB_CONF:-l1}" = if ]; then
  printf 'pos1-posmode=single\npos1-frequency=l1+l2\npos1-elmask=10\npos1-ionoopt=dual-freq\npos1-tropopt=saas\npos1-sateph=brdc\npos1-navsys=57\nout-solformat=llh\n' > "$tmp/l1.conf"
else
  printf 'pos1-posmode=single\npos1-frequency=l1\npos1-elmask=10\npos1-ionoopt=brdc\npos1-tropopt=saas\npos1-sateph=brdc\npos1-navsys=1\nout-solformat=llh\n' > "$tmp/l1.conf"
fi
read -r -a wns_args <<< "${WNS_ARGS:---mode spp}"
# bash's own time: wall, user and system in ms (/usr/bin/time has 10 ms steps, a seventh of wns-gnss's run).
TIMEFORMAT='%3R %3U %3S'
for ((i = 0; i < runs; ++i)); do
  { time rnx2rtkp -k "$tmp/l1.conf" -o "$tmp/r.pos" "$obs" "$nav" 2>/dev/null; } 2> "$tmp/t"
  echo "rtklib $(cat "$tmp/t")" >> "$tmp/times"
  { time "$bin/wns-gnss" --rinex "$obs" "$nav" --out "$tmp/w.pos" "${wns_args[@]}" >/dev/null; } 2> "$tmp/t"
  echo "wns $(cat "$tmp/t")" >> "$tmp/times"
done
median() {  # $1 tool, $2 "wall" or "cpu"
  awk -v tool="$1" -v what="$2" '$1 == tool { print (what == "wall") ? $2 : $3 + $4 }' "$tmp/times" | sort -g |
    awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
rw=$(median rtklib wall); rc=$(median rtklib cpu); ww=$(median wns wall); wc=$(median wns cpu)
awk -v rw="$rw" -v rc="$rc" -v ww="$ww" -v wc="$wc" -v n="$runs" -v wargs="${WNS_ARGS:---mode spp}" -v rconf="${RTKLIB_CONF:-l1}" 'BEGIN {
  printf "{\"bench\":\"nagoya_whole_process\",\"wns_args\":\"%s\",\"rtklib\":\"%s\",\"runs\":%d,", wargs, rconf, n
  printf "\"rnx2rtkp_wall_s\":%.3f,\"wns_gnss_wall_s\":%.3f,", rw, ww
  printf "\"rnx2rtkp_cpu_s\":%.3f,\"wns_gnss_cpu_s\":%.3f,", rc, wc
  printf "\"wall_ratio\":%.2f,\"cpu_ratio\":%.2f}\n", rw / (ww > 0 ? ww : 0.001), rc / (wc > 0 ? wc : 0.001) }'
