#!/usr/bin/env bash
# The main job on the shipped default scene: render it with pencil, render it with the real
# POV-Ray 3.7 (cached), and compare the two pixel by pixel. Writes out/default.png,
# out/default-povray.png, out/default-heatmap.png and out/default-report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
SCENE="${1:-scenes/default.pov}"
NAME="$(basename "${SCENE%.pov}")"
mkdir -p out
build/app/pencil parse "$SCENE"
build/app/pencil render "$SCENE" -o "out/$NAME.png" --bits 16 --linear --stats
build/app/pencil reference "$SCENE" -o "out/$NAME-povray.png" --bits 16 --linear
# Exact mode predicts no error of its own: the allowance is the floor for POV-Ray's float
# rounding, 4 quanta of the 16-bit reference.
build/app/pencil compare "out/$NAME.png" "out/$NAME-povray.png" \
  --heatmap "out/$NAME-heatmap.png" --report "out/$NAME-report.json"
