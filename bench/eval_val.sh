#!/usr/bin/env bash
# Validation figures for choosing between models without the reported test chairs and cars:
#   bash bench/eval_val.sh WEIGHTS TAG
# The held-out objects of data/r64-all's test split that are neither chairs nor cars (149: sofas and other
# furniture; no model trained on them, and issue 17's bars are not measured on them): depth within 5 % / 10 %,
# AbsRel (bench/bench_depth.py, classes sofas and other) and the 360° reconstruction from one image
# (evaluate-recon, input azimuths 40 and 220). Writes docs/results/val_TAG_{depth,recon}.json.
set -euo pipefail
cd "$(dirname "$0")/.."
W=${1:?weights}; TAG=${2:?tag}
OUT=docs/results/val_${TAG}
IDS=$(python - <<'PY'
from pc4novis.nvs.data.dataset import split_part
print(",".join(split_part("data/r64-all", other_than=("chairs", "cars"))))
PY
)
python bench/bench_depth.py data/r64-all --classes sofas+other --weights "$W" --json ${OUT}_depth.json ${THREADS:+--threads $THREADS}
pc4novis evaluate-recon data/r64-all --meshes data/sh3d-all --objects "$IDS" --inputs 1 --input-azimuths 40,220 \
  --weights "$W" --json ${OUT}_recon.json --quiet ${THREADS:+--threads $THREADS} | grep "360"
