# Issue 17, item 4 (resolution at equal training wall-clock), the 64² arm: the shipped default
# (weights/pc4novis64.safetensors, RGB-D) trained on at 64² for the same idle-CPU wall-clock as the 128² arm
# (configs/all128-rgbd.yaml). The steps come from the measured seconds per step of each resolution
# (bench/bench_train_res.py). Prepare the data as in all64.yaml.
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
  out_dir: runs/all64-rgbd-long
  init_weights: weights/pc4novis64.safetensors
  steps: 4000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 4
