# Issue 17: the completion network trained further on the coarse views of a newer depth network. R18's weights
# (runs/depth-repaint9/model.safetensors: the default's completion network, its depth network trained 6000 + 6000
# more steps on 9 repainted copies of every training mesh and data/r64-proc4, with a moving average; validation
# depth .7880 against the default's .7805, but its 360° F did not follow: the generated views' depth is the
# completion network's) trained further with that depth network frozen, the recipe of all64-rgbd-proc4.yaml.
# Candidate: R18's weights with the completion network averaged with this one (docs/experiment-log.md, "The completion network
# on the newer depth").
data:
  root: data/r64-all
  extra_shapes: [data/r64-proc4]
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
  out_dir: runs/all64-rgbd-r18
  init_weights: runs/depth-repaint9/model.safetensors
  freeze_depth: true
  steps: 2500
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 12
