# Issue 17: the default's (R20's) completion network trained further on the coarse views of its own frozen depth
# network, as all64-rgbd-r21.yaml, plus 3 repainted copies of every training mesh (data/r64-repaint: `pc4novis render
# data/sh3d-all data/r64-repaint --size 64 --workers 2 --stretch 0.3 --copies 3 --repaint`; data.extra_roots leaves
# the copies of held-out meshes out): appearances the completion network has never seen (docs/experiment-log.md, R23).
data:
  root: data/r64-all
  extra_shapes: [data/r64-proc4]
  extra_roots: [data/r64-repaint]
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
  out_dir: runs/all64-rgbd-r23
  init_weights: weights/pc4novis64.safetensors
  freeze_depth: true
  steps: 4000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 14
