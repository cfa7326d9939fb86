#!/usr/bin/env python3
"""The live fusion's poses of a real walk against wns-fuse's on the same files.

usage: real_walk_compare.py LIVE.json FUSE.json REFERENCE.pos MAX_DIFF_M MAX_RMS_RATIO [FUSE_RMS_M]

LIVE.json: wns-echo --format json lines; FUSE.json: wns-fuse --poses lines;
REFERENCE.pos: RTKLIB .pos whose Q = 1 epochs are the truth. Checks: the
same steps; the mode tightly_coupled wherever wns-fuse's is; every pose
within MAX_DIFF_M horizontally of wns-fuse's; the horizontal RMS of each
track against the reference (linear interpolation between Q = 1 epochs at
most 0.5 s apart, as common/gnss pos_reader) and their ratio within
1 +- MAX_RMS_RATIO; with FUSE_RMS_M (wns-fuse's own figure, over its track
point per receiver epoch) the live RMS within 1 +- MAX_RMS_RATIO of it too.
Prints the figures; exit status 1 on a failed check.
"""
import datetime
import json
import math
import sys

A_M = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)
GPS_EPOCH = datetime.datetime(1980, 1, 6)


def poses(path):
    out = {}
    for line in open(path):
        if '"step"' not in line:
            continue
        p = json.loads(line)
        out[p["step"]] = p
    return out


def reference(path):
    """(GPS seconds since the GPS epoch, lat_rad, lon_rad, h_m) of the Q = 1 epochs."""
    out = []
    for line in open(path):
        if line.startswith("%") or not line.strip():
            continue
        f = line.split()
        if int(float(f[5])) != 1:
            continue
        t = datetime.datetime.strptime(f[0] + " " + f[1], "%Y/%m/%d %H:%M:%S.%f")
        out.append(((t - GPS_EPOCH).total_seconds(), math.radians(float(f[2])), math.radians(float(f[3])),
                    float(f[4])))
    return sorted(out)


def horizontal_m(lat_a, lon_a, lat_b, lon_b, h_b):
    """Horizontal distance of a from b, in b's meridian and prime vertical radii (pos_reader.cpp)."""
    s2 = math.sin(lat_b) ** 2
    m = A_M * (1 - E2) / (1 - E2 * s2) ** 1.5
    n = A_M / math.sqrt(1 - E2 * s2)
    return math.hypot((lat_a - lat_b) * (m + h_b), (lon_a - lon_b) * (n + h_b) * math.cos(lat_b))


def error_at(ref, pose, max_gap_s=0.5):
    t = pose["gps_week"] * 604800.0 + pose["t_s"]
    lo, hi = 0, len(ref)
    while lo < hi:
        mid = (lo + hi) // 2
        if ref[mid][0] < t:
            lo = mid + 1
        else:
            hi = mid
    if lo == len(ref) or lo == 0:
        return None
    a, b = ref[lo - 1], ref[lo]
    span = b[0] - a[0]
    if span > max_gap_s or span <= 0:
        return None
    w = (t - a[0]) / span
    lat, lon, h = (a[i] + w * (b[i] - a[i]) for i in (1, 2, 3))
    return horizontal_m(math.radians(pose["lat_deg"]), math.radians(pose["lon_deg"]), lat, lon, h)


def rms(ref, track):
    errs = [e for e in (error_at(ref, p) for p in track.values()) if e is not None]
    return math.sqrt(sum(e * e for e in errs) / len(errs)), len(errs)


def main():
    live, fuse = poses(sys.argv[1]), poses(sys.argv[2])
    ref = reference(sys.argv[3])
    max_diff_m, max_ratio = float(sys.argv[4]), float(sys.argv[5])
    ok = True
    if sorted(live) != sorted(fuse):
        print(f"FAIL: steps differ: live {len(live)} poses, wns-fuse {len(fuse)}; only live "
              f"{sorted(set(live) - set(fuse))[:10]}, only wns-fuse {sorted(set(fuse) - set(live))[:10]}")
        ok = False
    common = sorted(set(live) & set(fuse))
    worst, worst_step, mode_misses = -1.0, None, []
    for k in common:
        a, b = live[k], fuse[k]
        d = horizontal_m(math.radians(a["lat_deg"]), math.radians(a["lon_deg"]), math.radians(b["lat_deg"]),
                         math.radians(b["lon_deg"]), b["height_m"])
        if d > worst:  # the first pose at least
            worst, worst_step = d, k
        if b["mode"] == "tightly_coupled" and a["mode"] != "tightly_coupled":
            mode_misses.append(k)
    weeks = sorted({p["gps_week"] for p in live.values()})
    tc_fuse = sum(1 for k in common if fuse[k]["mode"] == "tightly_coupled")
    tc_live = sum(1 for k in common if live[k]["mode"] == "tightly_coupled")
    print(f"poses: live {len(live)}, wns-fuse {len(fuse)}, common {len(common)}; GPS weeks {weeks}")
    print(f"tightly coupled: live {tc_live}, wns-fuse {tc_fuse}; live not tightly coupled where wns-fuse is: "
          f"{len(mode_misses)} {mode_misses[:10]}")
    print(f"largest horizontal difference live - wns-fuse: {worst:.6f} m (step {worst_step})")
    live_rms, n_live = rms(ref, live)
    fuse_rms, n_fuse = rms(ref, fuse)
    ratio = live_rms / fuse_rms
    print(f"horizontal RMS against Q = 1: live {live_rms:.3f} m over {n_live} poses, "
          f"wns-fuse {fuse_rms:.3f} m over {n_fuse} poses; ratio {ratio:.4f}")
    if mode_misses:
        print("FAIL: the live fusion is not tightly coupled where wns-fuse is")
        ok = False
    if worst > max_diff_m:
        print(f"FAIL: a pose {worst:.3f} m from wns-fuse's (limit {max_diff_m} m)")
        ok = False
    if abs(ratio - 1.0) > max_ratio:
        print(f"FAIL: live RMS {ratio:.4f} times wns-fuse's (limit 1 +- {max_ratio})")
        ok = False
    if len(sys.argv) > 6:
        own = float(sys.argv[6])
        print(f"live RMS against wns-fuse's own figure {own:.2f} m (per receiver epoch): ratio {live_rms / own:.4f}")
        if abs(live_rms / own - 1.0) > max_ratio:
            print(f"FAIL: live RMS {live_rms / own:.4f} times wns-fuse's own figure (limit 1 +- {max_ratio})")
            ok = False
    if weeks == [0] or not live:
        print("FAIL: no poses, or poses on GPS week 0")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
