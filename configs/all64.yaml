# Category-agnostic default model: all 820 Sweet Home 3D objects (chairs, cars, sofas,
# other furniture and vehicles) at 64x64, fine-tuned from the chairs run.
# The split is stratified by class, so its held-out chairs and cars are exactly those
# of data/r64-chairs and data/r64-cars. Prepare:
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
  w_depth: 10.0  # the completion loss (w2 = 100) reaches the depth encoder through IC; keep depth in the game
  # The perceptual term (discriminator features; the VGG half needs weights we cannot download) did not help
  # in the Table 1b ablation (README), so it is off from now on. The shipped weights were trained with it on
  # (perceptual: true) before that measurement; set it to reproduce them exactly.
  perceptual: false
train:
  out_dir: runs/all64
  init_weights: weights/chairs64-cpu.safetensors
  steps: 4000
  batch_size: 8
  checkpoint_every: 250
  log_every: 25
  threads: 1
  seed: 1
