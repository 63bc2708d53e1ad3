# The default model fine-tuned with supervised depth (issue 17): the renders' true depth teaches the depth
# network (loss.depth_supervision: true-depth), the paper's self-supervised photometric term stays on
# (w_depth), the completion GAN goes on training end to end. Same data and split as all64.yaml. Prepare:
#   pc4novis data sweethome3d data/sh3d-all --category all
#   pc4novis render data/sh3d-all data/r64-all --size 64 --workers 2
data:
  root: data/r64-all
  pair_mode: same-elevation
  mirror: 0.5
  hue: 30.0
model:
  image_size: 64
loss:
  w_depth: 10.0
  perceptual: false
  depth_supervision: true-depth
  w_true_depth: 100.0  # of the order of w_gen (100): the depth error is ~0.05, the image error ~0.1
  w_depth_grad: 0.5
train:
  out_dir: runs/all64-truedepth
  init_weights: weights/pc4novis64-paper.safetensors
  steps: 6000
  batch_size: 8
  lr: 0.0002
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 2
