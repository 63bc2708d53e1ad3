# Issue 17: after `pc4novis train-depth` (the depth network alone, 12000 steps on single views), the whole RGB-D
# model end to end again so the completion network learns from the sharper coarse views. Start:
#   pc4novis train-depth data/r64-all -o runs/depth64/pc4novis64.safetensors --steps 12000 --batch-size 32 --lr 2e-4
#   (from the default of 2026-12-16, configs/all64-rgbd-long.yaml's result)
# The run stops after max_minutes with a checkpoint (run the command again to go on).
data:
  root: data/r64-all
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
  out_dir: runs/all64-rgbd-depth
  init_weights: runs/depth64/pc4novis64.safetensors
  steps: 3000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 5
  max_minutes: 40
