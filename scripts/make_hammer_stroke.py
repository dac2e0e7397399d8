#!/usr/bin/env python3
"""Writes assets/sketches/planar4_hammer.csv: the paper's hammer strike (Fig. 2 right).

planar4's tip swings down fast along an arc, rebounds instantly on "impact",
and rises slowly; three strikes. Each strike: 0.25 s down, 0.9 s up. In the
arm's XZ plane (y = 0), sampled at 60 Hz with 2 mm noise. Seeded.
"""
import math
import random

random.seed(7)
DOWN, UP, STRIKES = 0.25, 0.9, 3
# Arc around a point above the shoulder: from high (angle_top) to the anvil (angle_hit).
cx, cz, radius = 1.5, 0.8, 3.0
angle_top, angle_hit = math.radians(35), math.radians(-25)

def tip(angle):
    return cx + radius * math.cos(angle), cz + radius * math.sin(angle)

def angle_at(t):
    period = DOWN + UP
    k = min(int(t / period), STRIKES - 1)
    u = t - k * period
    if u <= DOWN:  # accelerating fall, full speed at impact
        w = (u / DOWN) ** 2
        return angle_top + (angle_hit - angle_top) * w
    w = (u - DOWN) / UP  # fast start of the rebound, slowing to the top
    w = 1 - (1 - w) ** 2
    return angle_hit + (angle_top - angle_hit) * w

T = STRIKES * (DOWN + UP)
lines = ["# planar4 hammer: 3 strikes, fast fall (0.25 s), instant rebound, slow rise (0.9 s); scripts/make_hammer_stroke.py",
         "t,x,y,z"]
k = 0
while True:
    t = min(T, k / 60.0)
    x, z = tip(angle_at(t))
    lines.append(f"{t:.4f},{x + random.gauss(0, 0.002):.4f},0,{z + random.gauss(0, 0.002):.4f}")
    if t >= T:
        break
    k += 1
open("assets/sketches/planar4_hammer.csv", "w").write("\n".join(lines) + "\n")
