# Issue 17: the default's (R20's) completion network trained further on the coarse views of its own frozen depth
# network (R18's), the recipe of all64-rgbd-r18.yaml for twice as many steps from the shipped weights, new seed.
# Candidate: the default with its completion network averaged with this one (docs/experiment-log.md, "The completion network,
# a second stage on the newer depth").
data:
  root: data/r64-all
  extra_shapes: [data/r64-proc4]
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
  out_dir: runs/all64-rgbd-r21
  init_weights: weights/pc4novis64.safetensors
  freeze_depth: true
  steps: 5000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 13
