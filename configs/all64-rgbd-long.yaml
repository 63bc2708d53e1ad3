# Issue 17, item 4 (resolution at equal training wall-clock), the 64² arm: the shipped default
# of 2026-12-15 (configs/all64-rgbd.yaml's result, RGB-D) trained on at 64² for the same idle-CPU wall-clock as the 128² arm
# (configs/all128-rgbd.yaml). The steps are in the ratio of bench/bench_train.py's seconds per step (64² 237 ms,
# 128² 809 ms: 4000 vs 1175). Its result is the default weights/pc4novis64.safetensors since 2026-12-16.
# Prepare the data as in all64.yaml; bench/compare_resolution.sh runs both arms and scores them.
data:
  root: data/r64-all
  pair_mode: same-elevation
  mirror: 0.5
  hue: 30.0
model:
  image_size: 64
  rgbd: true
loss:
  w_depth: 10.0
  perceptual: false
  depth_supervision: true-depth
  w_true_depth: 100.0
  w_depth_grad: 0.5
  w_target_depth: 100.0
  w_alpha: 10.0
train:
  out_dir: runs/all64-rgbd-long
  init_weights: runs/all64-rgbd/model.safetensors  # configs/all64-rgbd.yaml's result: the default before this run (sha256 70f4eede11e81099...)
  steps: 4000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 4
