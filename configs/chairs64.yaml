# Sweet Home 3D chairs at 64x64 on the CPU (render first:
#   pc4novis data sweethome3d data/sh3d-chairs --category chairs
#   pc4novis render data/sh3d-chairs data/r64-chairs --size 64 --workers 2)
data:
  root: data/r64-chairs
  pair_mode: same-elevation
model:
  image_size: 64
train:
  out_dir: runs/chairs64
  steps: 6000
  batch_size: 8
  checkpoint_every: 250
  log_every: 25
  threads: 2
