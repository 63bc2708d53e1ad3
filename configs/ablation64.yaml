# Paper Table 1b on our data: every row trains from scratch on the 51 training chairs
# at 64x64 with this one budget; `python bench/ablation.py` runs the rows and the evaluation.
data:
  root: data/r64-chairs
  pair_mode: same-elevation
  mirror: 0.5
  hue: 30.0
model:
  image_size: 64
loss:
  w_depth: 10.0
train:
  out_dir: runs/ablation/full
  steps: 1500
  batch_size: 8
  checkpoint_every: 250
  log_every: 25
  threads: 1
  seed: 0
