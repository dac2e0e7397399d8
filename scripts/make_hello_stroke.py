#!/usr/bin/env python3
"""Writes assets/sketches/hello_tx90l.csv: a cursive "hello" for the TX90L tip.

The letters are the Hershey "script simplex" glyphs (assets/fonts/hershey/
scripts.jhf, see its notice), joined in one stroke and scaled so the stroke is
3.68 m long, like the paper's mouse-drawn word, and timed like a mouse: slower
in tight turns, faster on straight runs, with a little speed noise, 12.13 s in
all, sampled at 60 Hz with 2 ms timestamp jitter and 0.3 mm position noise.
It is written upright in the plane x = 0.60 m in front of the robot, readable
from +x (text runs towards -y), centred at y = 0, z = 0.90 m. Seeded: the same
file every run.
"""
import math
import random

random.seed(12)
TEXT = "hello"
LENGTH = 3.68
DURATION = 12.13

glyphs = [l for l in open("assets/fonts/hershey/scripts.jhf").read().split("\n") if l.strip()]

def glyph(ch):
    line = glyphs[ord(ch) - 32]
    left, right = ord(line[8]) - ord("R"), ord(line[9]) - ord("R")
    body = line[10:]
    strokes, cur = [], []
    for k in range(0, len(body) - 1, 2):
        pair = body[k:k + 2]
        if pair == " R":
            if cur:
                strokes.append(cur)
            cur = []
            continue
        cur.append((ord(pair[0]) - ord("R"), ord(pair[1]) - ord("R")))
    if cur:
        strokes.append(cur)
    return left, right, strokes

# One continuous polyline in font units (x right, y down), letters by advance width.
pts = []
pen_x = 0.0
for ch in TEXT:
    left, right, strokes = glyph(ch)
    for stroke in strokes:
        for (x, y) in stroke:
            pts.append((pen_x + x - left, -y))
    pen_x += right - left

# Densify (font vertices are sparse) with Catmull-Rom through the vertices.
def catmull(p0, p1, p2, p3, t):
    return tuple(0.5 * ((2 * b) + (-a + c) * t + (2 * a - 5 * b + 4 * c - d) * t * t + (-a + 3 * b - 3 * c + d) * t ** 3)
                 for a, b, c, d in zip(p0, p1, p2, p3))

dense = []
for i in range(len(pts) - 1):
    p0 = pts[max(i - 1, 0)]; p1 = pts[i]; p2 = pts[i + 1]; p3 = pts[min(i + 2, len(pts) - 1)]
    for j in range(10):
        dense.append(catmull(p0, p1, p2, p3, j / 10))
dense.append(pts[-1])

def length(poly):
    return sum(math.dist(poly[i], poly[i + 1]) for i in range(len(poly) - 1))

scale = LENGTH / length(dense)
xs = [p[0] for p in dense]; ys = [p[1] for p in dense]
cx, cy = 0.5 * (min(xs) + max(xs)), 0.5 * (min(ys) + max(ys))
word = [((p[0] - cx) * scale, (p[1] - cy) * scale) for p in dense]

# Mouse-like speed: slower where the stroke turns sharply.
cum = [0.0]
for i in range(1, len(word)):
    cum.append(cum[-1] + math.dist(word[i], word[i - 1]))
def turn(i):
    if i == 0 or i == len(word) - 1:
        return 0.0
    a = (word[i][0] - word[i - 1][0], word[i][1] - word[i - 1][1])
    b = (word[i + 1][0] - word[i][0], word[i + 1][1] - word[i][1])
    na, nb = math.hypot(*a), math.hypot(*b)
    if na < 1e-12 or nb < 1e-12:
        return 0.0
    c = max(-1.0, min(1.0, (a[0] * b[0] + a[1] * b[1]) / (na * nb)))
    return math.acos(c) / max(0.5 * (na + nb), 1e-9)  # curvature (1/m)
speed = []
wobble = 1.0
for i in range(len(word)):
    wobble = 0.95 * wobble + 0.05 * random.uniform(0.6, 1.4)
    speed.append(wobble / (1.0 + 0.12 * turn(i)))
# time per segment ~ ds / speed, normalized to the duration
dt = [(cum[i + 1] - cum[i]) / (0.5 * (speed[i] + speed[i + 1])) for i in range(len(word) - 1)]
total = sum(dt)
t_nodes = [0.0]
for d in dt:
    t_nodes.append(t_nodes[-1] + d * DURATION / total)

def at_time(t):
    import bisect
    k = min(max(bisect.bisect_right(t_nodes, t) - 1, 0), len(word) - 2)
    w = (t - t_nodes[k]) / max(t_nodes[k + 1] - t_nodes[k], 1e-12)
    w = min(max(w, 0.0), 1.0)
    return (word[k][0] * (1 - w) + word[k + 1][0] * w, word[k][1] * (1 - w) + word[k + 1][1] * w)

lines = ["# cursive 'hello' (Hershey script simplex glyphs, see assets/fonts/hershey/hershey.txt) for the TX90L tool0;",
         "# 3.68 m long, 12.13 s, mouse-like timing; plane x = 0.60 m, centre (y, z) = (0, 0.90) m. scripts/make_hello_stroke.py",
         "t,x,y,z"]
k = 0
while True:
    t = k / 60.0
    if t >= DURATION:
        t = DURATION
    tj = t if k == 0 or t == DURATION else t + random.uniform(-0.002, 0.002)
    u, v = at_time(tj)
    lines.append(f"{tj:.4f},{0.60 + random.gauss(0, 0.0003):.5f},{-u + random.gauss(0, 0.0003):.5f},{0.90 + v + random.gauss(0, 0.0003):.5f}")
    if t >= DURATION:
        break
    k += 1
open("assets/sketches/hello_tx90l.csv", "w").write("\n".join(lines) + "\n")
print("width %.3f m, height %.3f m, samples %d" % ((max(xs) - min(xs)) * scale, (max(ys) - min(ys)) * scale, len(lines) - 3))
