#!/usr/bin/env bash
# Regenerates assets/sketches/golf_{left_hand,right_hand,head}.csv from the CMU
# golf swing (assets/mocap/cmu/64_08.bvh) for the Unitree G1 with a fixed pelvis.
# Transform (docs/mocap.md): skip the T-pose frame 0; positions relative to the
# Hips joint (the G1's pelvis stays put, the swing's hip rotation is kept);
# 0.048 m per BVH unit (CMU's ~0.0564 m/unit times 0.85, the G1 being ~85 % of
# the actor's size); robot x = file z (forward), y = file x, z = file y (up).
# Run from the repository root after a build.
set -euo pipefail
cli=${1:-build/bin/sketchmimic}
for pair in LeftHand:golf_left_hand RightHand:golf_right_hand Head:golf_head; do
  joint=${pair%%:*}
  out=assets/sketches/${pair##*:}.csv
  "$cli" mocap --bvh assets/mocap/cmu/64_08.bvh --joint "$joint" --first-frame 1 --scale 0.048 \
    --axes z,x,y --relative-to Hips --out "$out"
  echo "wrote $out"
done
