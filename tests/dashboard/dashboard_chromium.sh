# The built-in page in headless Chromium against the running pipeline (three
# wearers at 10 times real time): the dumped DOM must name every wearer with
# poses received and a mode; a screenshot goes to the build tree
# (BIN/../dashboard-screenshot.png).
source "$(dirname "$0")/../system/lib.sh"
command -v chromium > /dev/null || fail "chromium is not installed (deploy/install-deps.sh installs it)"
S=$SCENARIOS/paper_a.json
PORT=8765
SHOT=$(cd "$BIN/.." && pwd)/dashboard-screenshot.png
browse() {  # browse ARGS...: headless Chromium with a throw-away profile
  HOME="$WORK" timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run \
    --user-data-dir="$WORK/chromium-profile" "$@"
}
start dashboard "$BIN/wns-dashboard" --port "$PORT"
for _ in $(seq 100); do grep -q listening "$WORK/dashboard.out" && break; sleep 0.1; done
grep -q listening "$WORK/dashboard.out" || fail "dashboard did not start"
T0=$(start_at 4)
start rec "$BIN/wns-record" --output "$WORK/walk.mcap" --topics wns_step_event,wns_gnss_epoch --exit-after-idle 5
start fusion "$BIN/wns-fusion" --scenario "$S" --exit-after-idle 3
start gnss "$BIN/wns-gnss-gateway" --scenario "$S" --wearers 3 --rate 10 --start-at "$T0"
start sensor "$BIN/wns-sensor-gateway" --scenario "$S" --wearers 3 --rate 10 --start-at "$T0"
sleep 6  # the walks are under way
# The page shows what came over its WebSocket before Chromium's virtual time
# ran out, which on a loaded machine can be the first poses of only some
# wearers: the DOM is dumped again, up to 5 times 1 s apart (the walks, 500
# steps at 10 times real time, last about 28 s), until it has a row for each.
for attempt in 1 2 3 4 5; do
  browse --virtual-time-budget=8000 --dump-dom "http://127.0.0.1:$PORT/" > "$WORK/dom.html" 2> "$WORK/chromium-dom.log" ||
    fail "chromium --dump-dom failed"
  rows=$({ grep -o '<tr id="row-wearer-00[0-2]"' "$WORK/dom.html" || true; } | sort -u | wc -l)
  [ "$rows" -ge 3 ] && break
  echo "dump $attempt: $rows of the 3 wearers in the page"
  sleep 1
done
browse --virtual-time-budget=8000 --window-size=1400,800 --screenshot="$SHOT" "http://127.0.0.1:$PORT/" \
  > /dev/null 2> "$WORK/chromium-shot.log" || fail "chromium --screenshot failed"
# A page opened late (the walks at step 300 or later) gets, within 2 s of virtual time, each wearer's track from
# step 1 (the dashboard's history), and its table fits a 1400-pixel window.
# Chromium's 2 s here are virtual time, which runs ahead while the page only waits on its WebSocket: a dump
# can end before the frames that were sent have arrived (measured: 2 of 3 runs on an idle machine missed one
# wearer's history or more). The page is opened again, up to 4 times 1 s apart (the walk goes on; the check
# is the same), until every wearer's track runs from step 1.
while [ "$(date +%s)" -lt $((T0 + 17)) ]; do sleep 0.2; done  # 500 steps at 10 times real time: step 300 near 17 s
late_check() {
  python3 - "$WORK/late.html" <<'PY'
import re, sys
html = open(sys.argv[1]).read()
width = re.search(r'<body[^>]*data-table-width="(\d+)"', html)
print("late page: table", width.group(1) if width else "?", "px wide")
ok = bool(width) and int(width.group(1)) <= 1400
for d in ("wearer-000", "wearer-001", "wearer-002"):
    panel = html.split('data-device="%s">' % d)
    m = re.search(r'<div class="history"([^>]*)>([^<]*)<', panel[-1]) if len(panel) > 1 else None
    first = re.search(r'data-first-step="(\d+)"', m.group(1)) if m else None
    if not first:
        print(d, ": no track history in the late page"); ok = False; continue
    last = re.search(r"steps \d+ to (\d+)", m.group(2))
    print(d, "late:", m.group(2))
    ok = ok and first.group(1) == "1" and last is not None and int(last.group(1)) >= 250
sys.exit(0 if ok else 1)
PY
}
late_ok=0
for attempt in 1 2 3 4; do
  browse --virtual-time-budget=2000 --window-size=1400,900 --dump-dom "http://127.0.0.1:$PORT/" > "$WORK/late.html" \
    2> "$WORK/chromium-late.log" || fail "chromium --dump-dom (late) failed"
  if late_check; then late_ok=1; break; fi
  echo "late dump $attempt: not every wearer's track from step 1 yet"
  sleep 1
done
[ "$late_ok" -eq 1 ] || fail "the late page: see above"
wait "$PID_sensor" "$PID_gnss" "$PID_fusion" || fail "a pipeline service failed"
for d in wearer-000 wearer-001 wearer-002; do
  row=$(grep -o "<tr id=\"row-$d\"[^>]*>.*</tr>" "$WORK/dom.html" | sed 's#</tr>.*##') || fail "no table row for $d"
  poses=$(sed -n 's/.*<td class="poses">\([0-9]*\)<\/td>.*/\1/p' <<< "$row")
  mode=$(sed -n 's/.*<td class="mode[^"]*">\([a-z_]*\)<\/td>.*/\1/p' <<< "$row")
  lat=$(sed -n 's/.*<td class="lat">\([-0-9.]*\)<\/td>.*/\1/p' <<< "$row")
  echo "$d: poses $poses, mode $mode, lat $lat"
  [ "${poses:-0}" -gt 0 ] || fail "$d: no poses in the page"
  case "$mode" in tightly_coupled|dead_reckoning|initializing) ;; *) fail "$d: mode '$mode'" ;; esac
  [ -n "$lat" ] || fail "$d: no latitude shown"
done
[ -s "$SHOT" ] || fail "no screenshot"

# The recorded walk smoothed offline, served by a dashboard started with it: the page has each wearer's smoothed
# track to draw beside the live one.
wait "$PID_rec" || fail "wns-record failed"
"$BIN/wns-replay" "$WORK/walk.mcap" --offline --smooth --scenario "$S" --out "$WORK/smoothed.mcap" \
  2> "$WORK/smoothed.log" || fail "wns-replay --offline --smooth failed"
kill -TERM "$PID_dashboard"
wait "$PID_dashboard" || fail "the first dashboard exited with $?"
start dashboard2 "$BIN/wns-dashboard" --port "$PORT" --smoothed "$WORK/smoothed.mcap"
for _ in $(seq 100); do grep -q listening "$WORK/dashboard2.out" && break; sleep 0.1; done
grep -q listening "$WORK/dashboard2.out" || fail "the second dashboard did not start"
smoothed_check() {
  local ok=0 d n
  for d in wearer-000 wearer-001 wearer-002; do
    n=$(python3 -c 'import re, sys; html = open(sys.argv[1]).read().split("data-device=\"%s\">" % sys.argv[2])
m = re.search(r"data-smoothed-points=\"(\d+)\"", html[-1]) if len(html) > 1 else None
print(m.group(1) if m else 0)' "$WORK/smoothed.html" "$d")
    echo "$d: $n smoothed points in the page"
    [ "$n" -ge 400 ] || ok=1
  done
  return $ok
}
# The same virtual-time race as the late page: up to 4 openings, the check unchanged.
smoothed_ok=0
for attempt in 1 2 3 4; do
  browse --virtual-time-budget=2000 --window-size=1400,900 --dump-dom "http://127.0.0.1:$PORT/" \
    > "$WORK/smoothed.html" 2> "$WORK/chromium-smoothed.log" || fail "chromium --dump-dom (smoothed) failed"
  if smoothed_check; then smoothed_ok=1; break; fi
  echo "smoothed dump $attempt: not every wearer's smoothed track yet"
  sleep 1
done
[ "$smoothed_ok" -eq 1 ] || fail "a wearer has fewer than 400 smoothed points in the page (the walk has 500 steps)"

echo "PASS: the page shows the 3 wearers, opened late each one's track from step 1, and a smoothed recording's tracks; screenshot $SHOT"
