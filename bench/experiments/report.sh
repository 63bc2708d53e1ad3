#!/usr/bin/env bash
# The benchmark report (README and docs/benchmarks.md; issue: default models), every figure from these commands.
# Needs the renders: pc4novis data sweethome3d data/sh3d-{chairs,cars,all} --category {chairs,cars,all}
#                    pc4novis render data/sh3d-X data/r64-X --size 64 --workers 2
set -euo pipefail
cd "$(dirname "$0")/../.."
P=.venv/bin/pc4novis
R=docs/results
mkdir -p $R
for W in pc4novis64 pc4novis-cars64 chairs64-cpu; do
  $P evaluate data/r64-chairs --weights weights/$W.safetensors --max-pairs 30 --json $R/${W}_chairs_same.json --quiet --record
  $P evaluate data/r64-chairs --weights weights/$W.safetensors --max-pairs 30 --protocol cross-elevation --json $R/${W}_chairs_cross.json --quiet --record
  $P evaluate data/r64-cars --weights weights/$W.safetensors --max-pairs 150 --json $R/${W}_cars_same.json --quiet --record
  $P evaluate data/r64-cars --weights weights/$W.safetensors --max-pairs 150 --protocol cross-elevation --json $R/${W}_cars_cross.json --quiet --record
done
# paper Table 3: 1, 2, 4, 8 input views
$P evaluate data/r64-chairs --weights weights/pc4novis64.safetensors --max-pairs 30 --inputs 1,2,4,8 --json $R/table3_chairs.json --quiet --samples $R/samples_chairs.png
$P evaluate data/r64-cars --weights weights/pc4novis-cars64.safetensors --max-pairs 150 --inputs 1,2,4,8 --json $R/table3_cars.json --quiet --samples $R/samples_cars.png
# reconstruction (issue: reconstruction): input view alone, 360-degree fused, 2/4/8 real views
$P evaluate-recon data/r64-chairs --meshes data/sh3d-chairs --inputs 1,2,4,8 --json $R/recon_chairs.json --quiet
$P evaluate-recon data/r64-cars --meshes data/sh3d-cars --inputs 1,2,4,8 --json $R/recon_cars.json --quiet
$P evaluate-recon data/r64-cars --meshes data/sh3d-cars --inputs 1,2,4,8 --weights weights/pc4novis-cars64.safetensors --json $R/recon_cars_carsmodel.json --quiet
.venv/bin/python bench/experiments/compose_samples.py
# paper Table 1b: six rows from scratch, one budget (configs/ablation64.yaml), then the PL check on more pairs
.venv/bin/python bench/ablation.py --parallel 2 --max-pairs 20
for r in full no-PL; do for p in same-elevation cross-elevation; do
  $P evaluate data/r64-chairs --weights runs/ablation/$r/model.safetensors --max-pairs 60 --protocol $p --seed 1 --json $R/ablation_${r}_${p}_780pairs.json --quiet
done; done
# real photos (issue: real photos): masks + reconstruction on pasted held-out renders; symmetry plane
.venv/bin/python bench/bench_photos.py --json $R/photos.json
.venv/bin/python bench/bench_photos.py --kinds photo --seed 1 --json $R/photos_photobg.json
# background removal (issue 18): masks only on pasted renders (test, validation, photographs) and the real photos
.venv/bin/python bench/bench_photos.py --mask-only --json $R/photos_mask.json
.venv/bin/python bench/bench_photos.py --objects val --mask-only --json $R/photos_val.json
.venv/bin/python bench/bench_photos.py --mask-only --kinds photo --seed 1 --json $R/photos_photobg_mask.json
.venv/bin/python bench/bench_real_photos.py --box-all --json $R/real_photos.json --sheet docs/images/real_photo_failures.png
.venv/bin/python bench/bench_mask_time.py --runs 7
.venv/bin/python bench/experiments/bench_symmetry.py --json $R/symmetry.json
