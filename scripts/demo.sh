#!/usr/bin/env bash
# The main job: set up, then reconstruct the bundled example photo (a held-out
# Sweet Home 3D armchair, examples/images/armchair.png) with the shipped default
# weights (weights/pc4novis64.safetensors): 18 generated views around it, a
# fused coloured point cloud, a Poisson mesh (GLB), pictures. Output: out/demo/.
# Extra arguments go to `pc4novis reconstruct` (e.g. --weights W, --views 36).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/pc4novis reconstruct examples/images/armchair.png -o out/demo --mesh poisson --format glb --gif "$@"
echo "look at: out/demo/views.png (generated views), out/demo/preview.png and out/demo/turntable.gif (the cloud);"
echo "         out/demo/cloud.ply, out/demo/mesh.glb (open in any 3D viewer)"
