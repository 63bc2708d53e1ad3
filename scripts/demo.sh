#!/usr/bin/env bash
# The main job on the bundled example meshes: set up, then render them
# (views, depth, cameras, a preview sheet per object) into out/demo, and a
# picture of the coarse views the geometry makes from one of them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/pc4novis render examples/meshes out/demo --size 128 "$@"
echo "previews: $(ls out/demo/*/preview.png | tr '\n' ' ')"
.venv/bin/pc4novis warp out/demo/Scopia__smart-car --source-azimuth 40 --target-azimuth 300 -o out/demo/coarse_views.png
