"""Masks of unseen objects lit like photos on a dark cloth, a turntable-like validation set (issue 18).

    python bench/bench_dark_cloth.py [--mode texture|white|red] [--refine none|grabcut|...] [--threshold T] [--box]
                                     [--draw 1|2] [--json OUT]

50 of the validation objects (every third of data/r64-all's test split that is neither a chair nor a car; the
matting net never saw them, and the real-photo test set is not used) rendered once at 256 px from a seeded
azimuth and elevation 15, cut out, scaled to 0.5-0.85 of a 128-px frame (near the centre), lit like a photo
(``nvs.data.cutouts.light_object``) on a near-black cloth with a faint weave, then the camera's effects on the
whole frame (``camera_effects``: exposure, white balance, vignetting, noise, blur). ``--mode white`` / ``red``
paint every object plain white / red first (its shading kept). Reports mean / median IoU with the true alpha
and the share >= 0.9 for the default mask (``remove_background``, the net when its weights exist); this set
chose the net's foreground threshold (``nvs.photo.matte.NET_THRESHOLD``; ``--threshold`` tries another) beside
the pasted validation renders. ``--box``: the box prompt (``foreground(box=...)``) with the box a user would draw
(``bench_real_photos.user_box``: the true mask's box grown by 4 %).
``--draw 2``: a second set for confirming what the first chose: the next 50 validation objects (every third from
the second; none of the first draw's), other render and image seeds.
The renders are cached in out/bench_dark_cloth_renders.npz (draw 2: ..._renders2.npz).
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
CACHE = os.path.join(ROOT, "out", "bench_dark_cloth_renders.npz")
DRAWS = {1: (0, 0, 1), 2: (1, 1, 2)}  # draw -> (first object of every third, render seed, image seed)


def renders(n: int = 50, draw: int = 1) -> dict:
    """{object id: RGBA (256, 256, 4) float16} of the validation objects, rendered once and cached."""
    cache = CACHE if draw == 1 else CACHE.replace(".npz", f"{draw}.npz")
    first, seed, _ = DRAWS[draw]
    if os.path.isfile(cache):
        return dict(np.load(cache))
    import torch

    from pc4novis.nvs.data.dataset import split_part
    from pc4novis.nvs.export import atomic_path
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh
    from pc4novis.nvs.data.render import Renderer
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles

    # the mixed root holds out exactly the chairs and cars that the per-class roots hold out: one root is enough
    oids = split_part(os.path.join(ROOT, "data/r64-all"), other_than=("chairs", "cars"))
    sh = os.path.join(ROOT, "data/sh3d-all")
    manifest = {o["id"]: o for o in json.load(open(os.path.join(sh, "manifest.json")))["objects"]}
    K = intrinsics_from_fov(40.0, 256, 256, dtype=torch.float64).numpy()
    rng, out = np.random.default_rng(seed), {}
    for oid in oids[first::3][:n]:
        e = manifest[oid]
        rot = np.asarray(e["model_rotation"]) if e.get("model_rotation") else None
        mesh = canonicalize(load_mesh(os.path.join(sh, e["mesh"])), rotation=rot)
        T = pose_from_angles(torch.tensor([float(rng.uniform(0, 360))], dtype=torch.float64),
                             torch.tensor([15.0], dtype=torch.float64)).numpy()
        r = Renderer(mesh).render(T, K, 256, 256, samples=1)
        out[oid] = np.concatenate([r["rgb"][0], r["alpha"][0][..., None]], -1).astype(np.float16)
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    with atomic_path(cache) as tmp:
        np.savez_compressed(tmp, **out)
    return out


def dark_cloth_image(rgba: np.ndarray, rng, mode: str = "texture", S: int = 128) -> tuple[np.ndarray, np.ndarray]:
    """(image (S, S, 3) float32, true mask (S, S) bool): the cut-out on a dark cloth, lit and shot like a photo."""
    from skimage.transform import resize

    from pc4novis.nvs.data.backgrounds import _smooth_noise
    from pc4novis.nvs.data.cutouts import camera_effects, light_object

    ys, xs = np.nonzero(rgba[..., 3] > 0.02)
    c = rgba[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
    s = int(rng.uniform(0.5, 0.85) * S) / max(c.shape[:2])
    h, w = max(2, int(c.shape[0] * s)), max(2, int(c.shape[1] * s))
    c = resize(c, (h, w), order=1, anti_aliasing=True)
    rgb, a = c[..., :3], c[..., 3:]
    if mode == "white":
        rgb = np.clip(0.85 + 0.15 * rgb.mean(-1, keepdims=True), 0, 1) * np.ones(3)
    elif mode == "red":
        rgb = np.clip((0.4 + 0.6 * rgb.mean(-1, keepdims=True)) * np.array([0.8, 0.1, 0.08]), 0, 1)
    rgb = light_object(rgb, a, rng)
    bg = rng.uniform(0.0, 0.12) * (0.8 + 0.4 * _smooth_noise(rng, S, S, rng.uniform(4, 20))) * rng.uniform(0.8, 1.2, 3)
    img = np.broadcast_to(bg, (S, S, 3)).astype(np.float32).copy()
    oy = int(np.clip((S - h) // 2 + rng.integers(-6, 7), 0, S - h))
    ox = int(np.clip((S - w) // 2 + rng.integers(-6, 7), 0, S - w))
    img[oy:oy + h, ox:ox + w] = rgb * a + img[oy:oy + h, ox:ox + w] * (1 - a)
    true = np.zeros((S, S), bool)
    true[oy:oy + h, ox:ox + w] = a[..., 0] > 0.5
    return camera_effects(img, rng), true


def main() -> None:
    import torch

    from bench.bench_real_photos import box_prompt_mask, iou, summary
    from pc4novis.nvs.export import atomic_write_json
    from pc4novis.nvs.photo import matte
    from pc4novis.nvs.photo.refine import DEFAULT_REFINE

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mode", default="texture", choices=("texture", "white", "red"))
    ap.add_argument("--refine", default=DEFAULT_REFINE, help="mask refinement (default: the shipped one)")
    ap.add_argument("--threshold", type=float, default=None, help="the net's foreground threshold (default: shipped)")
    ap.add_argument("--box", action="store_true", help="with the box a user would draw (the true box grown 4 %%)")
    ap.add_argument("--draw", type=int, default=1, choices=sorted(DRAWS), help="1: the set that chose; 2: a second")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    if a.threshold is not None:
        matte.NET_THRESHOLD = a.threshold
    torch.set_num_threads(2)
    rng, ious = np.random.default_rng(DRAWS[a.draw][2]), []
    for oid, rgba in renders(draw=a.draw).items():
        img, true = dark_cloth_image(rgba.astype(np.float32), rng, a.mode)
        if a.box:
            ious.append(iou(box_prompt_mask(img, true, refine=a.refine), true))
        else:
            ious.append(iou(matte.remove_background(img, refine=a.refine), true))
    res = {"mode": a.mode, "draw": a.draw, "refine": a.refine, "threshold": matte.NET_THRESHOLD, "box": a.box,
           **summary(ious)}
    print("  ".join(f"{k} {x}" for k, x in res.items()))
    if a.json:
        atomic_write_json(a.json, res)


if __name__ == "__main__":
    main()
