# The diagnostic run after configs/all64-rgbd-stretch.yaml (docs/experiment-log.md, "The completion network on the copies"): the
# same without the adversarial term, 2000 steps, seed 7. Scored on the first 50 validation objects; its completion
# network is one of the three averaged into the default since 2026-12-17, evening (docs/experiment-log.md, "Averaged completion networks").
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
  w_adv: 0.0
  w_depth: 10.0
  perceptual: false
  depth_supervision: true-depth
  w_true_depth: 100.0
  w_depth_grad: 0.5
  w_target_depth: 100.0
  w_alpha: 10.0
train:
  out_dir: runs/all64-rgbd-stretch-noadv
  init_weights: weights/pc4novis64.safetensors  # the default of 2026-12-17, late (commit 774a6e4, sha256 2de414a8…;
  # `git show 774a6e4:weights/pc4novis64.safetensors`: the file here is now the average)
  freeze_depth: true
  steps: 2000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 7
