#!/usr/bin/env python3
"""Writes assets/sketches/planar4_loops.csv: a Fig. 2-like stroke for planar4.

Three loops drawn left to right in the arm's vertical XZ plane (y = 0), 3 s
long, with a slow start, a fast middle and a medium end, sampled like a mouse
(60 Hz with 2 ms timestamp jitter, 3 mm position noise). Seeded: the same file
every run.
"""
import math
import random

random.seed(4)
T = 3.0

def speed(tau):
    return 0.35 + 1.4 * math.exp(-((tau - 0.62) / 0.13) ** 2) + 0.45 * math.exp(-((tau - 0.2) / 0.07) ** 2)

# u(tau): normalized progress along the curve, from the speed profile.
N = 4000
cum = [0.0]
for i in range(1, N + 1):
    cum.append(cum[-1] + speed((i - 0.5) / N))
total = cum[-1]

def progress(tau):
    x = tau * N
    i = min(int(x), N - 1)
    w = x - i
    return ((1 - w) * cum[i] + w * cum[i + 1]) / total

def curve(u):
    x = 1.6 + 2.8 * u - 0.5 * math.sin(6 * math.pi * u)
    z = 1.0 + 0.6 * math.cos(6 * math.pi * u) + 0.3 * u
    return x, z

lines = ["# planar4 Fig. 2-like stroke: three loops in the XZ plane, slow start, fast middle (see scripts/make_planar4_stroke.py)",
         "t,x,y,z"]
t = 0.0
k = 0
while True:
    tt = min(T, k / 60.0 + (random.uniform(-0.002, 0.002) if 0 < k else 0.0))
    if tt >= T or k / 60.0 >= T:
        tt = T
    x, z = curve(progress(tt / T))
    x += random.gauss(0, 0.003)
    z += random.gauss(0, 0.003)
    lines.append(f"{tt:.4f},{x:.4f},0,{z:.4f}")
    if tt >= T:
        break
    k += 1
open("assets/sketches/planar4_loops.csv", "w").write("\n".join(lines) + "\n")
