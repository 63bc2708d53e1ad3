# Issue 17, item 3: the far view's error is mostly its silhouette (bench/bench_far_side.py: IoU ~.72 at 100-180
# degrees against ~.80 at 20). all64-rgbd-r21.yaml's recipe (the default's completion network, its depth frozen,
# the renders and the procedural shapes) with the silhouette loss 4x (w_alpha 10 -> 40), 2500 steps, seed 16.
# Candidate: the default with its completion network averaged with this one (docs/experiment-log.md, R26).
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
  w_alpha: 40.0
train:
  out_dir: runs/all64-rgbd-r26
  init_weights: weights/pc4novis64.safetensors
  freeze_depth: true
  steps: 2500
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 16
