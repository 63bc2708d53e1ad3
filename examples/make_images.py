"""Render the bundled example inputs: held-out Sweet Home 3D objects (in no model's training split).

    python examples/make_images.py   (needs data/sh3d-chairs and data/sh3d-cars; see docs/data.md)

Writes examples/images/{chair,car}.png (RGBA, 256 px, azimuth 40, elevation 10)
and examples/images/sources.json (object, licence, creator, camera).
"""

import json
import os
import sys

import numpy as np
import torch
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from pc4novis.nvs.data.mesh import canonicalize, load_mesh  # noqa: E402
from pc4novis.nvs.data.render import Renderer  # noqa: E402
from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles  # noqa: E402

PICKS = {"chair": ("data/sh3d-chairs", "BlendSwap-CC-0__oakChair"), "car": ("data/sh3d-cars", "Scopia__seat_leon"),
         "armchair": ("data/sh3d-chairs", "Scopia__armchair")}
AZIMUTH, ELEVATION, SIZE = 40.0, 10.0, 256


def main() -> None:
    out_dir = os.path.join(ROOT, "examples", "images")
    os.makedirs(out_dir, exist_ok=True)
    sources = {}
    for name, (root, oid) in PICKS.items():
        manifest = json.load(open(os.path.join(ROOT, root, "manifest.json")))
        e = next(o for o in manifest["objects"] if o["id"] == oid)
        rot = np.asarray(e["model_rotation"]) if e.get("model_rotation") else None
        mesh = canonicalize(load_mesh(os.path.join(ROOT, root, e["mesh"])), rotation=rot)
        K = intrinsics_from_fov(40.0, SIZE, SIZE, dtype=torch.float64).numpy()
        T = pose_from_angles(torch.tensor([AZIMUTH], dtype=torch.float64), torch.tensor([ELEVATION], dtype=torch.float64))
        r = Renderer(mesh).render(T.numpy(), K, SIZE, SIZE, samples=2)
        rgba = np.concatenate([r["rgb"][0], r["alpha"][0][..., None]], -1)
        Image.fromarray(np.round(rgba * 255).astype(np.uint8)).save(os.path.join(out_dir, f"{name}.png"))
        sources[f"{name}.png"] = {"object": oid, "name": e["name"], "licence": e["licence"], "creator": e["creator"],
                                  "source": "Debian sweethome3d-furniture 1.8-1", "azimuth": AZIMUTH,
                                  "elevation": ELEVATION, "fov": 40.0, "distance": 3.0, "held_out": True}
    # the same renders on non-white backgrounds, as a photo would have them (masks found automatically)
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    from bench_photos import background, paste

    rng = np.random.default_rng(7)
    for name, kind, fmt in (("car", "blobs", "jpg"), ("armchair", "checker", "png")):
        rgba = np.asarray(Image.open(os.path.join(out_dir, f"{name}.png")).convert("RGBA"), np.float32) / 255
        img, _ = paste(rgba, background(kind, rng), rng)
        out = f"{name}_on_{kind}.{fmt}"
        Image.fromarray(np.round(img * 255).astype(np.uint8)).save(os.path.join(out_dir, out), quality=92)
        sources[out] = {**sources[f"{name}.png"], "background": kind, "note": "pasted at a random scale and offset"}
    with open(os.path.join(out_dir, "sources.json"), "w") as f:
        json.dump(sources, f, indent=1)


if __name__ == "__main__":
    main()
