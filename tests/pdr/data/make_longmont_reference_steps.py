#!/usr/bin/env python3
"""Offline reference step times of the Longmont walk (imu_1730_sf.csv).

Not run by the tests: it wrote longmont_reference_steps.txt once (numpy and
scipy, Debian python3-numpy python3-scipy). The method is deliberately unlike
the front end's: non-causal, zero-phase.
  1. vertical acceleration: accel (g -> m/s^2) along the 0.25 Hz first-order
     low-passed accel direction, minus its norm (as tilt.hpp);
  2. zero-phase Butterworth band-pass 1.2-4 Hz, order 2 (removes the hand's
     swing at the stride rate, about 1 Hz);
  3. peaks at least 0.33 s apart with a prominence of at least 0.15 m/s^2,
     between 10.2 s and 114 s after the log's first sample (the walk; the RTK
     track is still before and after).
Checked by eye against the signal: 19 of the 195 intervals exceed 0.7 s, some
of them probably one missed step each, so the true count is likely 196 to
about 205.
"""
import sys
import numpy as np
from scipy import signal

path = sys.argv[1] if len(sys.argv) > 1 else "tests/data/walk-longmont-2025/imu_1730_sf.csv"
a = np.loadtxt(path, delimiter=",")
t = (a[:, 0] - 315964800.0 + 18.0) % 604800.0
acc = a[:, 1:4] * 9.80665
tau = 1.0 / (2.0 * np.pi * 0.25)
g = np.empty_like(acc)
g[0] = acc[0]
for i in range(1, len(t)):
    dt = t[i] - t[i - 1]
    g[i] = g[i - 1] + dt / (tau + dt) * (acc[i] - g[i - 1])
norm = np.linalg.norm(g, axis=1)
a_up = (acc * (g / norm[:, None])).sum(1) - norm
fs = 1.0 / np.median(np.diff(t))
b, c = signal.butter(2, [1.2, 4.0], btype="band", fs=fs)
x = signal.filtfilt(b, c, a_up)
rel = t - t[0]
x = np.where((rel > 10.2) & (rel < 114.0), x, 0.0)
peaks, _ = signal.find_peaks(x, distance=int(0.33 * fs), prominence=0.15)
print("# Longmont reference step times, GPS seconds of week (IMU clock); see make_longmont_reference_steps.py")
for k in peaks:
    print("%.3f" % t[k])
