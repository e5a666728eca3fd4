#!/usr/bin/env bash
# The main job on the shipped default scene: render it with pencil (pencil mode, with its
# predicted error per pixel), render it with the real POV-Ray 3.7 (cached), and compare the two
# pixel by pixel within that predicted error. Writes out/default.png, out/default.exr (with the
# error channels), out/default-error-map.png, out/default-povray.png, out/default-heatmap.png
# and out/default-report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
SCENE="${1:-scenes/default.pov}"
NAME="$(basename "${SCENE%.pov}")"
mkdir -p out
build/app/pencil parse "$SCENE"
build/app/pencil render "$SCENE" -o "out/$NAME.exr" --stats --error-map "out/$NAME-error-map.png"
build/app/pencil render "$SCENE" -o "out/$NAME.png" --bits 16 --linear --quiet
build/app/pencil reference "$SCENE" -o "out/$NAME-povray.png" --bits 16 --linear
# The allowance of each pixel is the error pencil predicted for it (the EXR's error channels)
# plus the floor for POV-Ray's float rounding, 4 quanta of the 16-bit reference.
build/app/pencil compare "out/$NAME.exr" "out/$NAME-povray.png" \
  --heatmap "out/$NAME-heatmap.png" --report "out/$NAME-report.json"
