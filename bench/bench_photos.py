"""Real-photo robustness (issue: real photos): automatic masks and reconstruction on pasted renders.

    python bench/bench_photos.py [--weights W] [--objects test|val] [--mask-only [--box]] [--json docs/results/photos.json]
    PC4NOVIS_MATTE=other/matte.safetensors python bench/bench_photos.py ...   (another matting net)

For every held-out chair and car (the test split of data/r64-all, which holds
out the per-class roots' chairs and cars; meshes from data/sh3d-all), renders RGBA views at 256 px
(azimuths 40, 160, 280; elevation 10) and pastes each on a random
background (solid colour, linear gradient, two-colour checker, smooth
colour noise, or a photo-like blur of colour blobs; ``--kinds photo``:
crops of scikit-image's bundled photographs) at a random scale (0.45-0.9
of a 320 px canvas; ``--close-up``: 1.0-1.5, past the borders) and offset, seeded. Reports:
  * the automatic mask's IoU with the true mask (share of images >= 0.9),
    for the default method (the matting net when weights/matte.safetensors
    exists) and for the colour method on the same images. The net trains on
    other objects (the test objects are excluded) and on backgrounds from its
    own generator (nvs.data.backgrounds.random_background: the same families plus
    stripes, shapes, grain, mixtures; never photographs), so ``photo`` is a
    family it has never seen;
  * F-score@2 % of ``reconstruct`` from the pasted image (automatic mask,
    framing) vs from the clean RGBA render (alpha mask, framing), both
    against the visible ground-truth surface scaled by the framing factor
    (the object fills 0.73 of the model's image in both; at distance 3 the
    cloud is that much larger than the native-framing object);
  * the symmetry-plane estimate on the clean renders (share within 10 deg).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np
import torch

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)


PHOTOS = ("brick", "grass", "gravel", "coffee", "chelsea", "rocket", "astronaut", "stereo_motorcycle",
          "immunohistochemistry", "camera", "coins")


def photo_background(rng, H=320, W=320) -> np.ndarray:
    """A random crop of one of scikit-image's bundled photographs (a family the matting net never saw:
    it trains on procedural backgrounds only)."""
    from skimage import data
    from skimage.color import gray2rgb
    from skimage.transform import rescale

    img = getattr(data, PHOTOS[rng.integers(len(PHOTOS))])()
    img = img[0] if isinstance(img, tuple) else img  # stereo_motorcycle: (left, right, disparity)
    img = (gray2rgb(img) if img.ndim == 2 else img[..., :3]).astype(np.float32) / 255.0
    s = max(H / img.shape[0], W / img.shape[1]) * rng.uniform(1.0, 1.6)
    img = rescale(img, s, channel_axis=-1, anti_aliasing=True)
    y, x = rng.integers(0, img.shape[0] - H + 1), rng.integers(0, img.shape[1] - W + 1)
    return img[y:y + H, x:x + W].astype(np.float32)


def background(kind: str, rng, H=320, W=320) -> np.ndarray:
    if kind == "photo":
        return photo_background(rng, H, W)
    yy, xx = np.mgrid[:H, :W] / max(H, W)
    c1, c2 = rng.uniform(0, 1, 3), rng.uniform(0, 1, 3)
    if kind == "solid":
        return np.broadcast_to(c1, (H, W, 3)).copy()
    if kind == "gradient":
        a = rng.uniform(0, 2 * np.pi)
        t = (np.cos(a) * xx + np.sin(a) * yy)
        t = (t - t.min()) / (t.max() - t.min())
        return c1 * (1 - t[..., None]) + c2 * t[..., None]
    if kind == "checker":
        n = rng.integers(6, 16)
        ch = ((np.floor(yy * n) + np.floor(xx * n)) % 2)[..., None]
        return c1 * ch + c2 * (1 - ch)
    from scipy.ndimage import gaussian_filter

    noise = rng.uniform(0, 1, (H, W, 3))
    sigma = 6 if kind == "noise" else 25
    img = np.stack([gaussian_filter(noise[..., k], sigma) for k in range(3)], -1)
    img = (img - img.min((0, 1))) / (img.max((0, 1)) - img.min((0, 1)) + 1e-9)
    return 0.15 + 0.7 * img


KINDS = ("solid", "gradient", "checker", "noise", "blobs")


def paste(rgba: np.ndarray, bg: np.ndarray, rng, close_up: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The render ``rgba`` pasted on ``bg`` at a random scale (0.45-0.9 of the canvas) and offset; ``close_up``:
    1.0-1.5 of the canvas at an offset that may put it past the borders (an object filling the frame, cut by it)."""
    from skimage.transform import resize

    H = bg.shape[0]
    side = int(rng.uniform(1.0, 1.5) * H) if close_up else int(rng.uniform(0.45, 0.9) * H)
    small = resize(rgba, (side, side), order=1, anti_aliasing=True)
    oy, ox = rng.integers(H - side, 1, 2) if close_up else rng.integers(0, H - side + 1, 2)
    # the part of the pasted square inside the canvas: canvas rows y0:y1 take the square's rows y0-oy:y1-oy
    y0, x0, y1, x1 = max(0, oy), max(0, ox), min(H, oy + side), min(H, ox + side)
    small = small[y0 - oy:y1 - oy, x0 - ox:x1 - ox]
    out = bg.copy()
    a = small[..., 3:]
    out[y0:y1, x0:x1] = small[..., :3] * a + out[y0:y1, x0:x1] * (1 - a)
    gt = np.zeros(bg.shape[:2], bool)
    gt[y0:y1, x0:x1] = a[..., 0] > 0.5
    return out.astype(np.float32), gt


def rotate_in_plane(rgba: np.ndarray, degrees: float) -> np.ndarray:
    """The render ``rgba`` (S, S, 4) turned in the image plane by ``degrees`` (an object lying at any angle, as a
    tool on a table), re-framed so that its longer side fills the same share of the square as before."""
    from skimage.transform import rotate

    S = rgba.shape[0]
    ys, xs = np.nonzero(rgba[..., 3] > 0.02)
    fill = max(ys.max() - ys.min() + 1, xs.max() - xs.min() + 1) / S
    P = int(np.ceil(S * 1.5))  # room for the diagonal: nothing is cut
    pad = np.zeros((P, P, 4), np.float32)
    o = (P - S) // 2
    pad[o:o + S, o:o + S] = np.concatenate([rgba[..., :3] * rgba[..., 3:], rgba[..., 3:]], -1)  # premultiplied:
    r = rotate(pad, degrees, order=1, mode="constant", cval=0.0)  # no dark fringe from the empty corners
    r[..., :3] /= np.maximum(r[..., 3:], 1e-6)
    ys, xs = np.nonzero(r[..., 3] > 0.02)
    side = int(round(max(ys.max() - ys.min() + 1, xs.max() - xs.min() + 1) / fill))
    cy, cx = (ys.min() + ys.max() + 1) // 2, (xs.min() + xs.max() + 1) // 2
    out = np.zeros((side, side, 4), np.float32)
    y0, x0 = cy - side // 2, cx - side // 2  # the square round the object's centre, zero outside the padded canvas
    sy0, sx0, sy1, sx1 = max(y0, 0), max(x0, 0), min(y0 + side, P), min(x0 + side, P)
    out[sy0 - y0:sy1 - y0, sx0 - x0:sx1 - x0] = r[sy0:sy1, sx0:sx1]
    return out


def mask_summary(rows: list[dict], kinds) -> dict:
    """The mask figures of ``rows`` (each with mask_iou, background): share >= 0.9, median, mean, by kind."""
    v = np.array([r["mask_iou"] for r in rows])
    return {"mask_iou_median": float(np.median(v)), "mask_iou_mean": float(v.mean()),
            "share_iou_ge_0.9": float((v >= 0.9).mean()),
            "share_iou_ge_0.9_by_background": {k: float(np.mean([r["mask_iou"] >= 0.9 for r in rows
                                                                 if r["background"] == k])) for k in kinds}}


def main() -> None:
    from pc4novis.nvs.photo.refine import DEFAULT_REFINE

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", default=os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
    p.add_argument("--azimuths", default="40,160,280")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--prior", default=None, help="azimuth prior weights (default: weights/azimuth64.safetensors)")
    p.add_argument("--json", default=None)
    p.add_argument("--objects", default="test", choices=("test", "val"),
                   help="test: the held-out chairs and cars (the reported figures); val: the other test objects of "
                        "data/r64-all (also unseen by the matting net; for choosing settings without the test set)")
    p.add_argument("--refine", default=DEFAULT_REFINE,
                   help="mask refinement (nvs.photo.refine.REFINE_METHODS; default: the shipped one)")
    p.add_argument("--mask-only", action="store_true", help="only the masks (no reconstruction, no symmetry plane)")
    p.add_argument("--box", action="store_true",
                   help="with --mask-only: the box prompt, with the box a user would draw (the true box grown 4 %%)")
    p.add_argument("--close-up", action="store_true",
                   help="paste each object at 1.0-1.5 of the canvas, possibly past its borders (filling the frame)")
    p.add_argument("--rotate", action="store_true",
                   help="turn each object in the image plane by a random angle (its own seeded draws: the backgrounds, "
                        "scales and offsets stay those of the upright run)")
    p.add_argument("--kinds", default=",".join(KINDS),
                   help=f"background kinds, cycled over the images (default {','.join(KINDS)}; also: photo)")
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    from PIL import Image

    from pc4novis.nvs.data.dataset import split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh
    from pc4novis.nvs.data.render import Renderer
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles
    from pc4novis.nvs.weights import load_model
    from pc4novis.recon.evaluate import ground_truth_points
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.nvs.photo.matte import remove_background
    from bench.bench_real_photos import box_prompt_mask
    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct
    from pc4novis.recon.symmetry import estimate_input_azimuth, plane_error, prior_azimuth

    if a.box and not a.mask_only:
        sys.exit("error: --box needs --mask-only")

    def masker(img, true_mask, method):
        if not a.box:
            return remove_background(img, method, refine=a.refine)
        return box_prompt_mask(img, true_mask, matte=method, refine=a.refine)

    model, _ = load_model(a.weights)
    S = model.cfg.image_size
    rng = np.random.default_rng(a.seed)
    rot_rng = np.random.default_rng(a.seed + 1000)  # apart from rng: --rotate changes nothing else
    kinds = tuple(a.kinds.split(","))
    bad = [k for k in kinds if k not in KINDS + ("photo",)]
    if bad:
        sys.exit(f"error: unknown background kind(s) {bad}")
    az_list = [float(x) for x in a.azimuths.split(",")]
    rows = []
    tmp = os.path.join(ROOT, "out", "bench_photos")
    os.makedirs(tmp, exist_ok=True)
    t0 = time.time()
    # data/r64-all holds out exactly the chairs and cars of the per-class roots (load_split), in the same order
    all64 = os.path.join(ROOT, "data/r64-all")
    if a.objects == "test":
        groups = [(c, split_part(all64, only=(c,))) for c in ("chairs", "cars")]
    else:
        groups = [("other", split_part(all64, other_than=("chairs", "cars")))]
    sources = [(c, "data/r64-all", "data/sh3d-all", ids) for c, ids in groups]
    for cls, r64, sh, oids in sources:
        r64, sh = os.path.join(ROOT, r64), os.path.join(ROOT, sh)
        manifest = {o["id"]: o for o in json.load(open(os.path.join(sh, "manifest.json")))["objects"]}
        for oid in oids:
            e = manifest[oid]
            rot = np.asarray(e["model_rotation"]) if e.get("model_rotation") else None
            mesh = canonicalize(load_mesh(os.path.join(sh, e["mesh"])), rotation=rot)
            f = RenderFolder(os.path.join(r64, oid))
            gt = None if a.mask_only else ground_truth_points(f, sh)
            K = intrinsics_from_fov(40.0, 256, 256, dtype=torch.float64).numpy()
            T = pose_from_angles(torch.tensor(az_list, dtype=torch.float64),
                                 torch.tensor([10.0] * len(az_list), dtype=torch.float64)).numpy()
            ren = Renderer(mesh).render(T, K, 256, 256, samples=1)
            for k, az in enumerate(az_list):
                rgba = np.concatenate([ren["rgb"][k], ren["alpha"][k][..., None]], -1).astype(np.float32)
                kind = kinds[len(rows) % len(kinds)]
                if a.rotate:
                    rgba = rotate_in_plane(rgba, float(rot_rng.uniform(0, 360)))
                img, true_mask = paste(rgba, background(kind, rng), rng, a.close_up)
                tm = time.perf_counter()
                m = masker(img, true_mask, "auto")  # what load_image does: the net when its weights exist
                t_mask = time.perf_counter() - tm
                iou = float((m & true_mask).sum() / max((m | true_mask).sum(), 1))
                mc = masker(img, true_mask, "colour")
                iou_colour = float((mc & true_mask).sum() / max((mc | true_mask).sum(), 1))
                res = {"object": oid, "class": cls, "azimuth": az, "background": kind, "mask_iou": iou,
                       "mask_iou_colour": iou_colour, "mask_seconds": t_mask}
                if a.mask_only:
                    rows.append(res)
                    print(f"[{time.time() - t0:5.0f} s] {oid[:28]:28s} az {az:5.0f} {kind:8s} IoU {iou:.3f} "
                          f"(colour {iou_colour:.3f})", flush=True)
                    continue
                clean_p = os.path.join(tmp, f"{oid}_{int(az)}_clean.png")
                paste_p = os.path.join(tmp, f"{oid}_{int(az)}_{kind}.png")
                Image.fromarray(np.round(rgba * 255).astype(np.uint8)).save(clean_p)
                Image.fromarray(np.round(img * 255).astype(np.uint8)).save(paste_p)
                # framing factor: the object's box side at 64 px natively vs after framing (0.73 x S)
                ys, xs = np.nonzero(ren["hit"][k])
                native = max(ys.max() - ys.min() + 1, xs.max() - xs.min() + 1) * S / 256
                scale = 0.73 * S / native
                for name, path in (("clean", clean_p), ("pasted", paste_p)):
                    try:
                        inp = load_image(path, S)
                    except UserError as exc:  # e.g. the automatic mask found too little: nothing reconstructed
                        res[f"fscore2_{name}"], res[f"error_{name}"] = 0.0, str(exc)
                        continue
                    rec = reconstruct(model, inp.rgb, inp.mask, ReconOptions(input_azimuth=az, input_elevation=10.0))
                    res[f"fscore2_{name}"] = chamfer_fscore(np.asarray(rec.cloud.points), gt * scale)["fscore@2%"]
                    if name == "clean":
                        with torch.no_grad():
                            d = model.depth(inp.rgb[None])["depth"][0] * inp.mask
                        est = estimate_input_azimuth(d, inp.mask, intrinsics_from_fov(40.0, S, S), 10.0, rgb=inp.rgb,
                                                     prior=prior_azimuth(inp.rgb, a.prior, mask=inp.mask))
                        res["plane_error"] = plane_error(est["azimuth"], az)
                rows.append(res)
                print(f"[{time.time() - t0:5.0f} s] {oid[:28]:28s} az {az:5.0f} {kind:8s} IoU {iou:.3f} "
                      f"(colour {iou_colour:.3f})  "
                      f"F@2% clean {res['fscore2_clean']:.3f} pasted {res['fscore2_pasted']:.3f}  "
                      f"plane err {res['plane_error']:.0f}", flush=True)
    icol = np.array([r["mask_iou_colour"] for r in rows])
    from pc4novis.nvs.photo.matte import resolve_matte

    summary = {"images": len(rows), "objects": a.objects, "kinds": list(kinds),
               "mask_method": resolve_matte("auto"), "refine": a.refine, "box": a.box, "close_up": a.close_up, "rotate": a.rotate,
               **mask_summary(rows, kinds),
               "mask_ms_median_320px": 1000 * float(np.median([r["mask_seconds"] for r in rows[1:]])),
               "colour_method": {"mask_iou_median": float(np.median(icol)),
                                 "share_iou_ge_0.9": float((icol >= 0.9).mean())}}
    if not a.mask_only:
        fc = np.array([r["fscore2_clean"] for r in rows])
        fp = np.array([r["fscore2_pasted"] for r in rows])
        pe = np.array([r["plane_error"] for r in rows])
        summary.update({"fscore2_ratio_median": float(np.median(fp / np.maximum(fc, 1e-9))),
                        "fscore2_clean_mean": float(fc.mean()), "fscore2_pasted_mean": float(fp.mean()),
                        "fscore2_ratio": float(fp.mean() / max(fc.mean(), 1e-9)),
                        "pasted_errors": sum("error_pasted" in r for r in rows),
                        "share_plane_within_10deg": float((pe <= 10).mean()),
                        "plane_error_median": float(np.median(pe))})
    print(json.dumps(summary, indent=1))
    if a.json:
        from pc4novis.nvs.photo.matte import matte_weights_path
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, {"summary": summary, "rows": rows, "weights": a.weights,
                                   "matte_weights": matte_weights_path()})


if __name__ == "__main__":
    main()
