# The completion network's depth and silhouette trained apart from the GAN (docs/experiment-log.md, "The completion network on the
# copies": the next thing to try). From the default (its completion network the average of three), the depth network
# frozen, no adversarial term, the target-depth weight tripled (100 -> 300), 2000 steps on the renders and the copies.
# Not shipped: validation 360 F@1 % / F@2 % .352 / .571 alone, .348 / .568 averaged with the default (docs/experiment-log.md).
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
  w_target_depth: 300.0
  w_alpha: 10.0
train:
  out_dir: runs/all64-rgbd-depthhead
  init_weights: weights/pc4novis64.safetensors  # the default of 2026-12-17, evening (sha256 88a7d503…)
  freeze_depth: true
  steps: 2000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 9
