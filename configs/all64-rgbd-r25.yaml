# Issue 17, item 3: all64-rgbd-r23.yaml's recipe (the default's completion network, its depth frozen, the renders,
# the procedural shapes and 3 repainted copies of every training mesh) with the input's colours fed to the
# completion network (model.colour_code: mean and std RGB over the input's mask, at the bottleneck; the default
# grows into it with zero weights on the new channels). Not shipped: docs/experiment-log.md, "The far side, measured apart" (R25).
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
  colour_code: true
loss:
  w_depth: 10.0
  perceptual: false
  depth_supervision: true-depth
  w_true_depth: 100.0
  w_depth_grad: 0.5
  w_target_depth: 100.0
  w_alpha: 10.0
train:
  out_dir: runs/all64-rgbd-r25
  init_weights: weights/pc4novis64.safetensors
  freeze_depth: true
  steps: 4000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 14
