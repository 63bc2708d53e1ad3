# Issue 17: a third completion network for the default's average. The default since 2026-12-18, third stop (S, sha256
# 1439067e…: its completion network the average of the previous default's and one trained on the procedural shapes)
# trained further with the depth network frozen on the renders and 4000 new procedural shapes of ten kinds
# (python scripts/make_shapes.py data/proc-shapes4 --n 4000 --seed 4 --kinds all; rendered into data/r64-proc4), no
# stretched copies (a different recipe from the other members). Candidate: the uniform average of the three
# completion networks, (2 S + N) / 3 (docs/experiment-log.md, "A third completion network").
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
  out_dir: runs/all64-rgbd-proc4
  init_weights: weights/pc4novis64.safetensors  # S, the default since 2026-12-18, third stop (sha256 1439067e…)
  freeze_depth: true
  steps: 4000
  batch_size: 8
  lr: 0.0001
  checkpoint_every: 250
  log_every: 25
  threads: 2
  seed: 11
