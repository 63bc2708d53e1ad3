#!/usr/bin/env bash
# Issue 17's held-out figures of one model, all on the 13 test chairs and 2 test cars of data/r64-all:
#   bash bench/eval_geometry.sh WEIGHTS TAG
# depth (bench/bench_depth.py: within 5 % / 10 %, AbsRel), 360° reconstruction from one image with the
# generated views' depth from the completion net and from the depth net (evaluate-recon: F@1 % / F@2 %),
# novel views at the input's elevation (evaluate: final, coarse and input-image L1 / SSIM on the same pairs).
# Writes docs/results/geometry_TAG_*.json. Needs data/r64-all and data/sh3d-all (README: Benchmark report).
set -euo pipefail
cd "$(dirname "$0")/.."
W=${1:?weights}; TAG=${2:?tag}
CHAIRS=BlendSwap-CC-0__armchair2,BlendSwap-CC-0__chair2,BlendSwap-CC-0__foldingChair,BlendSwap-CC-0__oakChair,BlendSwap-CC-0__stool,BlendSwap-CC-BY__cafe_set_tonon_chair,BlendSwap-CC-BY__chair_deck,KatorLegaz__bar-stool,Scopia__armchair,Scopia__armchair2,Scopia__chair3,Scopia__ext_chair,Scopia__plastic_chair
CARS=KatorLegaz__concept-sedan-01v1,Scopia__seat_leon
OUT=docs/results/geometry_${TAG}
python bench/bench_depth.py data/r64-all --classes chairs,cars --weights "$W" --json ${OUT}_depth.json
for c in chairs cars; do
  ids=$CHAIRS; pairs=30; [ $c = cars ] && ids=$CARS && pairs=150
  for vd in completion depth-net; do
    pc4novis evaluate-recon data/r64-all --meshes data/sh3d-all --objects $ids --inputs 1 --weights "$W" \
      --view-depth $vd --json ${OUT}_recon_${c}_${vd}.json --quiet | grep "360"
  done
  pc4novis evaluate data/r64-all --weights "$W" --objects $ids --max-pairs $pairs --json ${OUT}_views_${c}.json --quiet \
    | head -4
done
