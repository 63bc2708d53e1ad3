# RGB-D completion (issue 17): the supervised-depth default model grown into an RGB-D completion net
# (model.rgbd: the coarse view's warped depth in, the target view's depth and silhouette out, supervised by
# the target render's true depth and mask), so reconstruct takes each generated view's depth from the
# completion pass itself. The grown net starts from the RGB net's weights (new channels at zero).
# Prepare the data as in all64.yaml; init_weights is the supervised-depth run's export.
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
  out_dir: runs/all64-rgbd
  init_weights: runs/all64-truedepth/model.safetensors
  steps: 6000
  batch_size: 8
  lr: 0.0002
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 3
