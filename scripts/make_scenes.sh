#!/usr/bin/env bash
# Regenerates the example scenes in assets/scenes/ (with their solved results)
# by driving the editor headless. Run from the repository root after a build.
set -euo pipefail
editor=${1:-build/bin/sketchmimic-editor}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/planar4.txt" <<SCRIPT
wait_solve 120
expect_result
save_scene assets/scenes/planar4_loops.scene.json
quit
SCRIPT
"$editor" --headless --script "$tmp/planar4.txt"

cat > "$tmp/hello.txt" <<SCRIPT
set alpha 1e-9
set control_points 48
point tool0
import_sketch assets/sketches/hello_tx90l.csv
wait_solve 300
expect_result
save_scene assets/scenes/tx90l_hello.scene.json
quit
SCRIPT
"$editor" --headless --robot robots/staubli_tx90l.urdf --script "$tmp/hello.txt"
echo "wrote assets/scenes/planar4_loops.scene.json assets/scenes/tx90l_hello.scene.json"
