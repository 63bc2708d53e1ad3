#!/usr/bin/env bash
# The main job on the bundled example meshes: set up, then render them
# (views, depth, cameras, a preview sheet per object) into out/demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/pc4novis render examples/meshes out/demo --size 128 "$@"
echo "previews: $(ls out/demo/*/preview.png | tr '\n' ' ')"
