# Cars-only model (the 10 training cars of 12), with exact mirror and free hue
# augmentation, fine-tuned from the chairs run; compared with all64 on the held-out cars.
#   pc4novis data sweethome3d data/sh3d-cars --category cars
#   pc4novis render data/sh3d-cars data/r64-cars --size 64
data:
  root: data/r64-cars
  pair_mode: same-elevation
  mirror: 0.5
  hue: 180.0
model:
  image_size: 64
loss:
  w_depth: 10.0  # the completion loss (w2 = 100) reaches the depth encoder through IC; keep depth in the game
  # The perceptual term (discriminator features; the VGG half needs weights we cannot download) did not help
  # in the Table 1b ablation (README), so it is off from now on. The shipped weights were trained with it on
  # (perceptual: true) before that measurement; set it to reproduce them exactly.
  perceptual: false
train:
  out_dir: runs/cars64
  init_weights: weights/chairs64-cpu.safetensors
  steps: 4000
  batch_size: 8
  checkpoint_every: 250
  log_every: 25
  threads: 1
  seed: 1
