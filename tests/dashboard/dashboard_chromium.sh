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
browse --virtual-time-budget=8000 --window-size=1200,800 --screenshot="$SHOT" "http://127.0.0.1:$PORT/" \
  > /dev/null 2> "$WORK/chromium-shot.log" || fail "chromium --screenshot failed"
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
echo "PASS: the page shows the 3 wearers; screenshot $SHOT"
