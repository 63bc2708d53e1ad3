#!/usr/bin/env bash
# Issue 17, item 4: 64² vs 128² at equal training wall-clock, both from the 64² default of 2026-12-15
# (runs/all64-rgbd/model.safetensors, configs/all64-rgbd.yaml).
# The steps of the two configs are in the ratio of bench/experiments/bench_train.py's seconds per step (64² 237 ms,
# 128² 809 ms on this 2-core machine: 4000 vs 1175 steps). Then the held-out reconstruction F-score and depth
# of both. Needs data/r64-all and data/r128-all (see the configs' headers) and data/sh3d-all.
# Runs resume after a kill (run the script again). Results: docs/results/res_{64,128}_{chairs,cars}.json.
set -euo pipefail
cd "$(dirname "$0")/../.."
CHAIRS=BlendSwap-CC-0__armchair2,BlendSwap-CC-0__chair2,BlendSwap-CC-0__foldingChair,BlendSwap-CC-0__oakChair,BlendSwap-CC-0__stool,BlendSwap-CC-BY__cafe_set_tonon_chair,BlendSwap-CC-BY__chair_deck,KatorLegaz__bar-stool,Scopia__armchair,Scopia__armchair2,Scopia__chair3,Scopia__ext_chair,Scopia__plastic_chair
CARS=KatorLegaz__concept-sedan-01v1,Scopia__seat_leon
pc4novis train --config configs/all64-rgbd-long.yaml
pc4novis train --config configs/all128-rgbd.yaml
for r in 64 128; do
  run=runs/all64-rgbd-long; [ $r = 128 ] && run=runs/all128-rgbd
  for c in chairs cars; do
    ids=$CHAIRS; [ $c = cars ] && ids=$CARS
    [ -f docs/results/res_${r}_${c}.json ] || pc4novis evaluate-recon data/r${r}-all --meshes data/sh3d-all \
      --objects $ids --inputs 1 --weights $run/model.safetensors --json docs/results/res_${r}_${c}.json --quiet
  done
  python bench/bench_depth.py data/r${r}-all --classes chairs,cars --weights $run/model.safetensors
done
