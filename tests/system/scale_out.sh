# Two fusion instances on two hosts share 8 wearers; the gateways, a Fast DDS
# Discovery Server and a pose subscriber run on a third host. The hosts are
# network namespaces joined by veth pairs to a bridge, on 10.213.0.0/24, which
# exists only inside this test's own namespace; every participant is a
# discovery client of the server (deploy/dds/discovery-client.xml.in) and
# talks UDP over its host's address only.
#
# The two fusion hosts drop 3% of the UDP datagrams they receive from the
# gateways' host (nftables, at random): a lost step, epoch, history sample or
# discovery message is repaired by DDS within the takeover bound (the
# reliable writers' heartbeat period in deploy/dds/wns-qos.xml, 0.25 s; with
# Fast DDS's default of 3 s a loss held a wearer's input back for up to 3 s).
# The traffic between the fusion hosts is not dropped: a checkpoint lost in
# the last moments before a cut or a kill leaves the successor an older one,
# and it poses those steps again (docs/scale-out.md, "No pose twice").
#
# What is checked, at --rate 5 (500 steps per wearer in 50 s):
#   - both instances run wearers (rendezvous hashing splits them);
#   - fusion-2's link is cut for 6 s: fusion-1 stops hearing it and takes its
#     wearers over from their checkpoints (fusion.member_timeout_s = 1 s);
#     fusion-2, cut off and without input, takes nothing (it may be the one
#     cut off); when the link is back, the wearers go back to fusion-2;
#   - fusion-1 is killed (SIGKILL): fusion-2 takes its wearers over;
#   - every step of every wearer gets exactly one pose (after the heal,
#     fusion-2's wearers wait on standby and go on from fusion-1's newest
#     checkpoint), and no wearer's pose stream is
#     silent for longer than the stated takeover bound, 2.5 s (member timeout
#     1 s, plus a heartbeat period, a step interval and the delivery).
source "$(dirname "$0")/lib.sh"
S=$SCENARIOS/paper_b.json
# The files the package installs for a site of several hosts: the client and
# server profile templates, and multi-host.json, which the multi-host drop-in
# makes every service read (its two paths pointed at this test's copies).
DEPLOY=$(cd "$(dirname "$0")/../../deploy" && pwd)
TEMPLATE=$DEPLOY/dds/discovery-client.xml.in
QOS=$DEPLOY/dds/wns-qos.xml
BOUND_S=2.5
SERVER=10.213.0.1

# Hosts: a namespace each, held by a sleeping process; host i has 10.213.0.(i+1).
ip link add br0 type bridge
ip link set br0 up
HOLD=()
for i in 0 1 2; do
  unshare -n sleep 600 &
  HOLD[$i]=$!
  PIDS+=($!)
  sleep 0.2
  ip link add "h$i" type veth peer name eth0 netns "${HOLD[$i]}"
  ip link set "h$i" master br0
  ip link set "h$i" up
  nsenter -t "${HOLD[$i]}" -n sh -c "ip link set lo up && ip addr add 10.213.0.$((i + 1))/24 dev eth0 && ip link set eth0 up"
  sed -e "s/@HOST_ADDRESS@/10.213.0.$((i + 1))/" -e "s/@SERVER_ADDRESS@/$SERVER/" "$TEMPLATE" > "$WORK/host$i.xml"
  sed -e "s|/usr/share/wns-gps/dds/wns-qos.xml|$QOS|" -e "s|/etc/wns-gps/dds/host.xml|$WORK/host$i.xml|" \
    "$DEPLOY/config/multi-host.json" > "$WORK/multi-host$i.json"
done
on() {  # on HOST NAME COMMAND...: starts NAME on host HOST with that host's multi-host configuration
  local host=$1 name=$2; shift 2
  start "$name" nsenter -t "${HOLD[$host]}" -n "$@" --config "$WORK/multi-host$host.json"
}

LOSS_PERMILLE=30
for i in 1 2; do
  nsenter -t "${HOLD[$i]}" -n sh -c "nft add table inet loss && \
    nft add chain inet loss input '{ type filter hook input priority 0; }' && \
    nft add rule inet loss input ip saddr $SERVER meta l4proto udp numgen random mod 1000 '<' $LOSS_PERMILLE counter drop" ||
    fail "host $i: no nftables rule to drop datagrams (nft from the nftables package)"
done
sed "s/@SERVER_ADDRESS@/$SERVER/" "$DEPLOY/dds/discovery-server.xml.in" > "$WORK/discovery-server.xml"
# fast-discovery-server itself: `fastdds discovery` (the unit's command) runs it as a child that a
# signal to the Python wrapper would leave running after the test.
start server nsenter -t "${HOLD[0]}" -n fast-discovery-server -x "$WORK/discovery-server.xml"
sleep 1
on 0 echo "$BIN/wns-echo" --format json --set echo.receipt=true
on 1 fa "$BIN/wns-fusion" --scenario "$S" --set fusion.instance_id=fusion-1
on 2 fb "$BIN/wns-fusion" --scenario "$S" --set fusion.instance_id=fusion-2 --exit-after-idle 10
# The walk starts once the two instances have heard each other through the
# server, not after a fixed time: on a loaded machine, with 3% of the
# server's datagrams dropped, an instance has once settled alone and found
# the others only 18 s later, after the walk's first 64 steps (the gateways'
# history) had gone by.
STARTED=$(date +%s.%N)
wait_for_line "$WORK/fa.log" "instances alive: fusion-1, fusion-2" 60
wait_for_line "$WORK/fb.log" "instances alive: fusion-1, fusion-2" 60
awk -v a="$STARTED" -v b="$(date +%s.%N)" 'BEGIN { printf "the two instances heard each other %.1f s after they started\n", b - a }'
T0=$(start_at 8)
on 0 gnss "$BIN/wns-gnss-gateway" --scenario "$S" --wearers 8 --rate 5 --start-at "$T0"
on 0 sensor "$BIN/wns-sensor-gateway" --scenario "$S" --wearers 8 --rate 5 --start-at "$T0"

sleep $(( T0 - $(date +%s) + 10 ))
CUT=$(date +%s.%N)
ip link set h2 down
sleep 6
ip link set h2 up
HEAL=$(date +%s.%N)
sleep $(( T0 - $(date +%s) + 32 ))
KILL=$(date +%s.%N)
kill -KILL "$PID_fa"
wait "$PID_sensor" "$PID_gnss" || fail "a gateway failed"
wait "$PID_fb" || fail "fusion-2 failed"
stop echo || fail "wns-echo failed"
for i in 1 2; do
  echo "host $i dropped $(nsenter -t "${HOLD[$i]}" -n nft list chain inet loss input | grep -o 'packets [0-9]*')"
done
grep "instances alive" "$WORK/fa.log" "$WORK/fb.log" | sed 's|^.*/\(f[ab]\)\.log:[0-9.]* wns-fusion info: |  \1: |'
tail -n 1 "$WORK/fb.log"
grep -q "no input since an instance went silent" "$WORK/fb.log" || fail "fusion-2, cut off, did not wait for input"
grep "wait on standby" "$WORK/fb.log" | sed 's/^.*wns-fusion warn: /  /' || true
# Before the kill fusion-2 never runs every wearer: after the heal it takes
# its own back from standby (from fusion-1's newest checkpoints), never
# fusion-1's.
early=$(awk -v k="$KILL" '$1 < k && /instances alive/ && /running 8 wearers/' "$WORK/fb.log")
[ -z "$early" ] || fail "fusion-2 took fusion-1's wearers over before fusion-1 was killed: $early"

python3 - "$WORK/echo.out" "$CUT" "$HEAL" "$KILL" "$BOUND_S" <<'PY' || fail "pose streams"
import collections, json, sys
path, cut, heal, kill, bound = sys.argv[1], *map(float, sys.argv[2:])
poses = collections.defaultdict(list)
for line in open(path):
    if '"step"' in line:
        p = json.loads(line)
        poses[p["device_id"]].append(p)
ok = len(poses) == 8
print(f"{len(poses)} wearers with poses")
writers_before_cut = collections.defaultdict(set)
worst_gap, duplicates = 0.0, 0
for dev, ps in sorted(poses.items()):
    steps = {p["step"] for p in ps}
    duplicates += len(ps) - len(steps)
    t = sorted(p["received_unix_s"] for p in ps)
    gap = max(b - a for a, b in zip(t, t[1:]))
    worst_gap = max(worst_gap, gap)
    before = {p["writer"] for p in ps if p["received_unix_s"] < cut}
    back = {p["writer"] for p in ps if heal + 3 < p["received_unix_s"] < kill}
    after = {p["writer"] for p in ps if p["received_unix_s"] > kill + bound}
    for w in before:
        writers_before_cut[w].add(dev)
    print(f"{dev}: {len(steps)} of 500 steps, longest silence {gap:.2f} s, "
          f"writers before the cut {len(before)}, after the heal {len(back)}, after the kill {len(after)}")
    if len(steps) != 500 or min(steps) != 1 or max(steps) != 500:
        print(f"FAIL {dev}: steps without a pose"); ok = False
    if gap > bound:
        print(f"FAIL {dev}: silent for {gap:.2f} s, more than {bound} s"); ok = False
    if len(before) != 1 or len(after) != 1 or back != before:
        print(f"FAIL {dev}: not one instance at a time, or not back to its owner after the heal"); ok = False
if len(writers_before_cut) != 2:
    print(f"FAIL: {len(writers_before_cut)} instances ran wearers before the cut, not 2"); ok = False
print(f"wearers per instance before the cut: {sorted(len(d) for d in writers_before_cut.values())}; "
      f"longest silence {worst_gap:.2f} s (bound {bound} s); {duplicates} poses published twice")
if duplicates:
    print("FAIL: a (device, step) was posed more than once"); ok = False
sys.exit(0 if ok else 1)
PY
echo "PASS: wearers split, taken over after a link cut and a kill within $BOUND_S s, every step posed once"
