# Issue 58, item 2 (completion on the union): the default's completion network trained on on Sweet Home 3D
# (data/r64-all, its training split) and the Quaternius packs (data/r64-quat, its own seeded split's training
# part; CC0), with the union depth network (train-depth --sources data/r64-quat, 40 000 steps) frozen in it.
# Prepare the data as in checkpoints/README.md (data sweethome3d / quaternius, render --size 64).
data:
  root: data/r64-all
  sources: [data/r64-quat]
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
  out_dir: runs/union64-completion
  init_weights: weights/pc4novis64.safetensors  # the default with the union depth network
  freeze_depth: true
  steps: 4000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 1
  seed: 9
