#!/bin/sh
# Side-by-side single point: wns-gnss and RTKLIB's rnx2rtkp (Debian rtklib)
# on the same RINEX files and options (GPS L1 or GPS+Galileo, broadcast
# ionosphere, Saastamoinen, 10 deg mask), horizontal and vertical RMS
# against the same truth. Usage: compare_rtklib.sh BUILD_DIR [DATA_DIR]
set -eu
build=${1:?build directory}
data=${2:-$(dirname "$0")/../../tests/data}
command -v rnx2rtkp >/dev/null || { echo "rnx2rtkp not installed (apt-get install rtklib)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
conf() {  # $1 navsys bitmask (1 GPS, 9 GPS+Galileo)
  printf 'pos1-posmode=single\npos1-frequency=l1\npos1-elmask=10\npos1-ionoopt=brdc\npos1-tropopt=saas\npos1-sateph=brdc\npos1-navsys=%s\nout-solformat=llh\n' "$1" > "$tmp/c$1.conf"
}
conf 1; conf 9
stats() {  # $1 pos file, $2 $3 $4 truth lat lon h
  awk -v la0="$2" -v lo0="$3" -v h0="$4" '
    function rad(d) { return d * 3.14159265358979323846 / 180 }
    function ecef(la, lo, h, out,   a, f, e2, n) { a = 6378137; f = 1 / 298.257223563; e2 = f * (2 - f)
      n = a / sqrt(1 - e2 * sin(rad(la))^2); out[1] = (n + h) * cos(rad(la)) * cos(rad(lo))
      out[2] = (n + h) * cos(rad(la)) * sin(rad(lo)); out[3] = (n * (1 - e2) + h) * sin(rad(la)) }
    BEGIN { ecef(la0, lo0, h0, t) }
    /^%/ { next }
    { ecef($3, $4, $5, p); dx = p[1] - t[1]; dy = p[2] - t[2]; dz = p[3] - t[3]
      la = rad(la0); lo = rad(lo0)
      dn = -sin(la) * cos(lo) * dx - sin(la) * sin(lo) * dy + cos(la) * dz
      de = -sin(lo) * dx + cos(lo) * dy
      du = cos(la) * cos(lo) * dx + cos(la) * sin(lo) * dy + sin(la) * dz
      h2 += dn * dn + de * de; v2 += du * du; n++ }
    END { printf "%4d epochs  horizontal RMS %.3f m  vertical RMS %.3f m\n", n, sqrt(h2 / n), sqrt(v2 / n) }' "$1"
}
run() {  # $1 label, $2 obs, $3 nav, $4 systems, $5 navsys, $6.. truth lat lon h
  label=$1; obs=$2; nav=$3; sys=$4; mask=$5; shift 5
  "$build/bin/wns-gnss" --rinex "$obs" "$nav" --mode spp --systems "$sys" --frequencies 1 --out "$tmp/w.pos" >/dev/null
  rnx2rtkp -k "$tmp/c$mask.conf" -o "$tmp/r.pos" "$obs" "$nav" 2>/dev/null
  printf '%-22s wns-gnss: ' "$label"; stats "$tmp/w.pos" "$@"
  printf '%-22s rnx2rtkp: ' "$label"; stats "$tmp/r.pos" "$@"
}
geo="$data/rinex-geonet-0759-2005"
nag="$data/rinex-nagoya-static-2024"
# GEONET truth: the header's APPROX POSITION (-3976219.5082 3382372.5671 3652512.9849) as geodetic.
run "GEONET 0759 GPS" "$geo/07590920.05o" "$geo/07590920.05n" G 1 35.160875039 139.613837253 70.1535
run "Nagoya GPS" "$nag/rover.obs" "$nag/base.nav" G 1 35.13469901 136.97757549 104.8626
run "Nagoya GPS+Galileo" "$nag/rover.obs" "$nag/base.nav" G,E 9 35.13469901 136.97757549 104.8626
