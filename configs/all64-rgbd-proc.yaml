# Issue 17: the completion network on procedural furniture. The default of 2026-12-18 (commit ff2c0c4, sha256
# 74a35e53…; its depth network trained on the procedural shapes, its completion network an average of three runs
# that saw only Sweet Home 3D meshes and an older depth network's coarse views) trained further with the depth
# network frozen (it runs as at inference, so the coarse views are those `reconstruct` makes) on the renders, the 9
# stretched copies of every training mesh and the 8000 procedural shapes of data/r64-proc and data/r64-proc2
# (scripts/make_shapes.py; docs/data.md), so the completion network sees many more backs, seats and legs.
# Validation 360° F@1 % .359 -> .358 alone, .364 averaged with the default's completion network; the average,
# confirmed from other input azimuths, is the default since 2026-12-18 (third stop) (docs/experiment-log.md, "The completion network on
# procedural furniture").
data:
  root: data/r64-all
  extra_roots: [data/r64-stretch]
  extra_shapes: [data/r64-proc, data/r64-proc2]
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
  out_dir: runs/all64-rgbd-proc
  init_weights: weights/pc4novis64.safetensors  # the default of 2026-12-18 (commit ff2c0c4, sha256 74a35e53…)
  freeze_depth: true
  steps: 6000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 7
