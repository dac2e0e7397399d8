#!/usr/bin/env python3
"""Writes bench/strokes/: a set of strokes nobody tuned the solver for.

Issue 13: on the shipped example strokes the solver looked faster than it is
on strokes drawn fresh. This generator draws, for each robot point, strokes of
every kind a new user draws -- slow, fast, slow-then-fast, loops and multi-loop
circles, sharp corners, noisy mouse-like sampling (jittered timestamps at
60-250 Hz), partly out of reach, too fast for the robot, long (20 s) and short
(0.3 s) -- and writes them as sketch CSVs plus strokes.json, the manifest
`sketchmimic_stroke_bench` reads (robot, points, kind, and whether the stroke
is meant to be reachable).

Seeded: running it again writes the same files. Nothing here looks at how the
solver does on a stroke; the sizes come from each point's reach (sampled once
and written below as constants), the kinds from the list above.

    python3 bench/strokes/make_strokes.py      # from the repository root
"""
import json
import math
import os
import random

OUT = os.path.dirname(os.path.abspath(__file__))
SEED = 13
PER_ROBOT = 32

# Each robot point: where it is at the neutral pose, the centre of its
# workspace, how far it reaches from there, and the drawing planes a user
# would pick (unit vectors u, v spanning the plane). Measured by sampling
# 20 000 configurations within the joint limits (2026-12-17).
ROBOTS = {
    "planar4": {
        "urdf": "robots/planar4.urdf",
        "points": [{"link": "tip", "offset": [0, 0, 0]}],
        "centre": (0.0, 0.0, 0.0), "reach": 6.0,
        "planes": [((1, 0, 0), (0, 0, 1))],  # the arm's XZ plane
        "size": (0.6, 2.2),                  # stroke radius range (m)
        "region": (1.2, 4.6), "min_z": 0.1,  # centres this far from the base, above the floor (z = -0.3)
    },
    "staubli_tx90l": {
        "urdf": "robots/staubli_tx90l.urdf",
        "points": [{"link": "tool0", "offset": [0, 0, 0]}],
        "centre": (0.0, 0.0, 0.478), "reach": 1.15,
        "planes": [((0, 1, 0), (0, 0, 1)), ((1, 0, 0), (0, 1, 0)), ((0.7071, 0.7071, 0), (0, 0, 1))],
        "size": (0.08, 0.3),
        "region": (0.45, 0.85), "min_z": 0.15,
    },
    "unitree_g1_29dof": {
        "urdf": "robots/unitree_g1_29dof.urdf",
        # One point per stroke, cycling through both hands and the head.
        "points": [{"link": "left_rubber_hand", "offset": [0, 0, 0]},
                   {"link": "right_rubber_hand", "offset": [0, 0, 0]},
                   {"link": "head_link", "offset": [0.03, 0, 0.4]}],
        "neutral": {"left_rubber_hand": (0.241, 0.152, 0.095), "right_rubber_hand": (0.241, -0.152, 0.095),
                    "head_link": (0.03, 0.0, 0.4)},
        "reach": {"left_rubber_hand": 0.55, "right_rubber_hand": 0.55, "head_link": 0.12},
        "planes": [((0, 1, 0), (0, 0, 1)), ((1, 0, 0), (0, 0, 1)), ((1, 0, 0), (0, 1, 0))],
        "size": (0.04, 0.18),
    },
}

KINDS = ["slow", "fast", "slow_then_fast", "loops", "corners", "mouse", "out_of_reach", "too_fast",
         "long", "short", "multi_loop", "wave", "pause", "scribble", "spiral", "figure_eight"]


def shape(kind, rng):
    """A closed-form curve c(u) in the unit disc for u in [0, 1], and its name."""
    if kind in ("loops",):
        n = rng.choice([2, 3, 4])
        r = rng.uniform(0.25, 0.45)
        return (lambda u: (-0.6 + 1.2 * u + r * math.cos(2 * math.pi * n * u),
                           r * math.sin(2 * math.pi * n * u))), f"{n} loops"
    if kind == "multi_loop":
        n = rng.choice([4, 6, 8])
        return (lambda u: (math.cos(2 * math.pi * n * u), math.sin(2 * math.pi * n * u))), f"circle {n} times round"
    if kind == "corners":
        m = rng.choice([3, 4, 5, 6])
        pts = [(math.cos(2 * math.pi * k / m + 0.3), math.sin(2 * math.pi * k / m + 0.3)) for k in range(m + 1)]
        def poly(u, pts=pts, m=m):
            x = min(u * m, m - 1e-9)
            k = int(x)
            w = x - k
            return (pts[k][0] + w * (pts[k + 1][0] - pts[k][0]), pts[k][1] + w * (pts[k + 1][1] - pts[k][1]))
        return poly, f"{m}-gon with sharp corners"
    if kind == "wave":
        n = rng.choice([2, 3, 5])
        return (lambda u: (-1 + 2 * u, 0.5 * math.sin(2 * math.pi * n * u))), f"wave, {n} periods"
    if kind == "spiral":
        n = rng.choice([2, 3])
        return (lambda u: ((0.2 + 0.8 * u) * math.cos(2 * math.pi * n * u),
                           (0.2 + 0.8 * u) * math.sin(2 * math.pi * n * u))), f"spiral, {n} turns"
    if kind == "figure_eight":
        return (lambda u: (math.sin(2 * math.pi * u), 0.5 * math.sin(4 * math.pi * u))), "figure eight"
    if kind == "scribble":
        # A smooth random curve: a few random harmonics.
        h = [(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 6.3), rng.uniform(0, 6.3)) for _ in range(4)]
        def scribble(u, h=h):
            x = sum(a * math.sin(2 * math.pi * (k + 1) * u + p) / (k + 1) for k, (a, b, p, q) in enumerate(h))
            y = sum(b * math.sin(2 * math.pi * (k + 1) * u + q) / (k + 1) for k, (a, b, p, q) in enumerate(h))
            return (0.6 * x, 0.6 * y)
        return scribble, "scribble"
    # A single arc or open curve for the timing-led kinds.
    a0 = rng.uniform(0, 2 * math.pi)
    sweep = rng.uniform(1.5, 5.0) * rng.choice([-1, 1])
    return (lambda u: (math.cos(a0 + sweep * u), math.sin(a0 + sweep * u))), "arc"


WORDS = ["robot", "sketch", "motion", "mimic", "draw", "wave", "timing", "limit"]


def word_curve(text, rng):
    """A cursive word (Hershey script simplex, assets/fonts/hershey) as c(u) in about [-1, 1]^2."""
    root = os.path.dirname(os.path.dirname(OUT))
    glyphs = [l for l in open(os.path.join(root, "assets/fonts/hershey/scripts.jhf")).read().split("\n") if l.strip()]
    pts, pen = [], 0.0
    for ch in text:
        line = glyphs[ord(ch) - 32]
        left, right = ord(line[8]) - ord("R"), ord(line[9]) - ord("R")
        body = line[10:]
        for k in range(0, len(body) - 1, 2):
            if body[k:k + 2] != " R":
                pts.append((pen + ord(body[k]) - ord("R") - left, -(ord(body[k + 1]) - ord("R"))))
        pen += right - left
    # Densify the sparse font vertices (Catmull-Rom), then parameterize by arc length.
    dense = []
    for i in range(len(pts) - 1):
        p0, p1, p2, p3 = pts[max(i - 1, 0)], pts[i], pts[i + 1], pts[min(i + 2, len(pts) - 1)]
        for j in range(10):
            t = j / 10
            dense.append(tuple(0.5 * (2 * b + (-a + c) * t + (2 * a - 5 * b + 4 * c - d) * t * t
                                      + (-a + 3 * b - 3 * c + d) * t ** 3) for a, b, c, d in zip(p0, p1, p2, p3)))
    dense.append(pts[-1])
    xs, ys = [p[0] for p in dense], [p[1] for p in dense]
    half = 0.5 * max(max(xs) - min(xs), max(ys) - min(ys))
    cx, cy = 0.5 * (min(xs) + max(xs)), 0.5 * (min(ys) + max(ys))
    dense = [((p[0] - cx) / half, (p[1] - cy) / half) for p in dense]
    cum = [0.0]
    for i in range(1, len(dense)):
        cum.append(cum[-1] + math.dist(dense[i], dense[i - 1]))
    def at(u, dense=dense, cum=cum):
        import bisect
        s = u * cum[-1]
        k = min(max(bisect.bisect_right(cum, s) - 1, 0), len(dense) - 2)
        w = min(max((s - cum[k]) / max(cum[k + 1] - cum[k], 1e-12), 0.0), 1.0)
        return (dense[k][0] * (1 - w) + dense[k + 1][0] * w, dense[k][1] * (1 - w) + dense[k + 1][1] * w)
    return at, f"cursive '{text}'"


def time_warp(kind, rng):
    """w(tau) in [0, 1] for tau in [0, 1]: how far along the curve the pen is."""
    if kind == "slow_then_fast":
        k = rng.uniform(3, 6)  # speed ratio end / start
        return lambda t: (t + 0.5 * (k - 1) * t * t) / (1 + 0.5 * (k - 1))
    if kind == "pause":
        # Moves, stops for a fifth of the time, moves on.
        def w(t):
            if t < 0.4:
                return 0.5 * t / 0.4
            if t < 0.6:
                return 0.5
            return 0.5 + 0.5 * (t - 0.6) / 0.4
        return w
    if kind in ("mouse", "scribble", "corners", "word"):
        # Hand-like: speed varies smoothly and slows near the ends.
        ph = [rng.uniform(0, 6.3) for _ in range(3)]
        def speed(t, ph=ph):
            return 1 + 0.5 * math.sin(2 * math.pi * t + ph[0]) + 0.3 * math.sin(6 * math.pi * t + ph[1])
        grid = [0.0]
        n = 400
        for i in range(n):
            grid.append(grid[-1] + speed((i + 0.5) / n) * math.sin(math.pi * (i + 0.5) / n) ** 0.5 / n)
        total = grid[-1]
        return lambda t, g=grid, n=n, total=total: g[min(int(t * n), n)] / total
    # Ease in and out, as a hand starts and stops.
    return lambda t: 0.5 - 0.5 * math.cos(math.pi * t)


def duration(kind, rng, length):
    """Seconds for a stroke of this length (m) and kind, from a speed in reach units."""
    if kind == "long":
        return 20.0
    if kind == "short":
        return 0.3
    return None


def main():
    rng = random.Random(SEED)
    manifest = []
    for robot, r in ROBOTS.items():
        folder = os.path.join(OUT, robot)
        os.makedirs(folder, exist_ok=True)
        for old in os.listdir(folder):
            if old.endswith(".csv"):
                os.remove(os.path.join(folder, old))
        for i in range(PER_ROBOT):
            kind = KINDS[i % len(KINDS)]
            if robot == "staubli_tx90l" and i % 4 == 3:
                kind = "word"  # the TX90L's word-length strokes (issue 13's "hello"-like target)
            point = r["points"][i % len(r["points"])]
            u_axis, v_axis = rng.choice(r["planes"])
            lo, hi = r["size"]
            if "neutral" in r:  # the G1: strokes around where the point rests
                base = r["neutral"][point["link"]]
                reach = r["reach"][point["link"]]
                scale = rng.uniform(lo, hi) * (0.5 if point["link"] == "head_link" else 1.0)
                off = [rng.uniform(-0.5, 0.5) * reach * 0.5 for _ in range(3)]
                centre = [base[k] + off[k] for k in range(3)]
                if point["link"] == "head_link":
                    centre[2] = min(centre[2], base[2] - scale)
                if kind == "out_of_reach":
                    centre = [base[k] + (reach * 1.1 if k == 0 else 0) for k in range(3)]
                    scale = reach * 0.6
            else:
                reach = r["reach"]
                scale = rng.uniform(lo, hi)
                dist = rng.uniform(*r["region"])
                ang = rng.uniform(-0.9, 0.9) if robot == "planar4" else rng.uniform(-2.5, 2.5)
                if robot == "planar4":
                    centre = [dist * math.cos(ang), 0.0, max(r["min_z"] + scale, dist * math.sin(ang) + 1.0)]
                else:
                    c0 = r["centre"]
                    elev = rng.uniform(-0.6, 0.7)
                    centre = [c0[0] + dist * math.cos(elev) * math.cos(ang), c0[1] + dist * math.cos(elev) * math.sin(ang),
                              max(r["min_z"] + scale, c0[2] + dist * math.sin(elev))]
                if kind == "out_of_reach":
                    # Starts inside, ends about a fifth of the reach beyond it.
                    direction = [centre[k] - r["centre"][k] for k in range(3)]
                    n = math.sqrt(sum(d * d for d in direction))
                    centre = [r["centre"][k] + direction[k] / n * reach * 1.0 for k in range(3)]
                    scale = reach * 0.35
                    if robot == "planar4":
                        centre[2] = max(centre[2], r["min_z"] + scale)
            if kind == "word":
                # Upright in front of the robot like the "hello": about 1 m wide, 3-4.5 m of pen travel.
                curve, what = word_curve(WORDS[(i // 4) % len(WORDS)], rng)
                u_axis, v_axis = (0, -1, 0), (0, 0, 1)
                scale = rng.uniform(0.38, 0.5)
                centre = [rng.uniform(0.55, 0.7), rng.uniform(-0.15, 0.15), rng.uniform(0.8, 1.0)]
            else:
                curve, what = shape(kind, rng)
            warp = time_warp(kind, rng)
            # Length of the curve in metres, for the timing.
            m = 2000
            pts = [curve(k / m) for k in range(m + 1)]
            length = scale * sum(math.dist(pts[k], pts[k + 1]) for k in range(m))
            speed = {"slow": 0.08, "fast": 0.5, "too_fast": 2.5}.get(kind, rng.uniform(0.12, 0.35))
            t_total = duration(kind, rng, length) or max(0.3, length / (speed * reach))
            if kind == "word":
                t_total = length / rng.uniform(0.25, 0.35)  # the "hello": 3.68 m in 12.13 s
            t_total = min(t_total, 50.0)
            # Sampling: a mouse at 60-250 Hz; "mouse" also jitters its timestamps and positions.
            rate = rng.uniform(60, 250)
            noisy = kind in ("mouse", "scribble")
            noise = scale * (0.01 if noisy else 0.002)
            times = [0.0]
            while times[-1] < t_total:
                dt = 1.0 / rate
                if noisy:
                    dt *= rng.uniform(0.3, 1.9)
                times.append(times[-1] + dt)
            times[-1] = max(times[-1], t_total)
            rows = []
            for t in times:
                a, b = curve(warp(min(t / t_total, 1.0)))
                p = [centre[k] + scale * (a * u_axis[k] + b * v_axis[k]) for k in range(3)]
                if point["link"] == "head_link":
                    # The G1's head only turns about its waist (yaw, roll, pitch):
                    # the point lies on a sphere around the torso's origin.
                    c, radius = (-0.0039635, 0.0, 0.044), 0.3576
                    d = [p[k] - c[k] for k in range(3)]
                    n = math.sqrt(sum(x * x for x in d))
                    p = [c[k] + radius * d[k] / n for k in range(3)]
                p = [p[k] + (rng.gauss(0, noise) if (robot != "planar4" or k != 1) else 0.0) for k in range(3)]
                rows.append((t, p))
            name = f"{i:02d}_{kind}"
            rel = f"{robot}/{name}.csv"
            with open(os.path.join(OUT, rel), "w") as f:
                f.write(f"# bench/strokes/make_strokes.py (seed {SEED}): {robot} {point['link']}, {kind}: {what}, "
                        f"{length:.2f} m in {times[-1]:.2f} s, {len(rows)} samples at ~{rate:.0f} Hz\n")
                f.write("t,x,y,z\n")
                for t, p in rows:
                    f.write(f"{t:.4f},{p[0]:.5f},{p[1]:.5f},{p[2]:.5f}\n")
            manifest.append({"name": f"{robot}/{name}", "robot": r["urdf"], "kind": kind, "shape": what,
                             "points": [{"link": point["link"], "offset": point["offset"], "sketch": rel}],
                             "length_m": round(length, 3), "duration_s": round(times[-1], 3),
                             "reachable": kind != "out_of_reach"})
    with open(os.path.join(OUT, "strokes.json"), "w") as f:
        json.dump({"format": "sketchmimic-stroke-set", "seed": SEED, "strokes": manifest}, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
