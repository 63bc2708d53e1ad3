#!/usr/bin/env bash
# Issue 17's held-out figures of one model, all on the 13 test chairs and 2 test cars of data/r64-all:
#   bash bench/eval_geometry.sh WEIGHTS TAG
# depth (bench/bench_depth.py: within 5 % / 10 %, AbsRel), 360° reconstruction from one image with the
# generated views' depth from the completion net and from the depth net (evaluate-recon: F@1 % / F@2 %),
# novel views at the input's elevation (evaluate: final, coarse and input-image L1 / SSIM on the same pairs).
# Writes docs/results/geometry_TAG_*.json (BROAD=1, RECORD=1: see below). Needs data/r64-all and data/sh3d-all (README: Benchmark report).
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
    | sed -n 1,4p  # not head: it closes the pipe early
done
# BROAD=1: also the 360° reconstruction of every test object of the split (164, all classes; input azimuths 40
# and 220), the less noisy figure for choosing between models
if [ "${BROAD:-0}" = 1 ]; then
  pc4novis evaluate-recon data/r64-all --meshes data/sh3d-all --objects test --inputs 1 --input-azimuths 40,220 \
    --weights "$W" --json docs/results/recon_test164_${TAG}.json --quiet | grep "360"
fi
# RECORD=1: the figures also go into the model card's metrics (nvs.weights.record_metrics)
if [ "${RECORD:-0}" = 1 ]; then
  python - "$W" "$OUT" <<'PY'
import json, sys
from pc4novis.nvs.weights import record_metrics
w, out = sys.argv[1:]
for c in ("chairs", "cars"):
    for vd in ("completion", "depth-net"):
        r = json.load(open(f"{out}_recon_{c}_{vd}.json"))["rows"]["360 fused"]
        record_metrics(w, f"recon_360_{c}" + ("" if vd == "completion" else "_depth-net"), r)
    record_metrics(w, f"novel_views_same_elevation_{c}", json.load(open(f"{out}_views_{c}.json")))
d = json.load(open(f"{out}_depth.json"))
for label, r in next(iter(d.values())).items():
    record_metrics(w, f"depth_{label.split(':')[-1]}", r["all"])
PY
fi
