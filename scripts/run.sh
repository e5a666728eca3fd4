#!/usr/bin/env bash
# The main job on the shipped default scene: parse it and summarise what it holds.
# (Rendering and comparison against POV-Ray join this as they land.)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
SCENE="${1:-scenes/default.pov}"
build/app/pencil parse "$SCENE"
