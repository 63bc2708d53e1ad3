# Issue 17, item 4 (resolution at equal training wall-clock), the 128² arm: the 64² default of 2026-12-15
# (configs/all64-rgbd.yaml's result, RGB-D; the nets are fully convolutional) fine-tuned at 128² for the same
# idle-CPU wall-clock as the 64² arm (configs/all64-rgbd-long.yaml). Prepare:
#   pc4novis render data/sh3d-all data/r128-all --size 128 --workers 2
data:
  root: data/r128-all
  pair_mode: same-elevation
  mirror: 0.5
  hue: 30.0
model:
  image_size: 128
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
  out_dir: runs/all128-rgbd
  init_weights: runs/all64-rgbd/model.safetensors  # configs/all64-rgbd.yaml's result: the default before this run (sha256 70f4eede11e81099...)
  steps: 1175
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 5
