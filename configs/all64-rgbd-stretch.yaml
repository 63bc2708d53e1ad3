# Issue 17: the completion network on the stretched copies. The default weights of 2026-12-17 (late; their depth
# network trained on 9 stretched copies of every training mesh, their completion network last trained before any
# copy existed and on an older depth network's coarse views) trained further with the depth network frozen
# (train.freeze_depth: it runs as at inference, so the coarse views are those `reconstruct` makes), on the renders
# and the 9 stretched copies of every training mesh (data/r64-stretch: the three render commands of docs/data.md;
# data.extra_roots leaves the copies of held-out meshes out). Alone not shipped: validation 360° F@1 % .340 -> .325
# (docs/experiment-log.md, "The completion network on the copies"); its completion network is one of the three averaged into the
# default since 2026-12-17, evening (bench/average_weights.py; docs/experiment-log.md, "Averaged completion networks").
data:
  root: data/r64-all
  extra_roots: [data/r64-stretch]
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
  out_dir: runs/all64-rgbd-stretch
  init_weights: weights/pc4novis64.safetensors  # the default of 2026-12-17, late (commit 774a6e4, sha256 2de414a8…;
  # `git show 774a6e4:weights/pc4novis64.safetensors`: the file here is now the average)
  freeze_depth: true
  steps: 5000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 6
