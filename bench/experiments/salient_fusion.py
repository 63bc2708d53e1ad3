"""Issue 57's choices for the default mask, on the validation sets only (an experiment, kept to reproduce them).

    python bench/experiments/salient_fusion.py cache            # the two nets' probabilities of every image, once
    python bench/experiments/salient_fusion.py fusions          # mean IoU / share >= 0.9 of each way to join them
    python bench/experiments/salient_fusion.py doubt            # how the doubt signals split right and wrong masks
    python bench/experiments/salient_fusion.py sizes            # the salient net's input side: 320, 256, 224
    python bench/experiments/salient_fusion.py support          # the salient net alone when the matting net misses

Validation sets: the 12 real photos of ``bench/real_photos_val`` and the 253 stamps of ``scripts/fetch_stamps.py``
pasted as ``bench/bench_stamps.py`` pastes them (its seed 0); ``support`` also the rooms set's validation subjects
(``bench_real_photos.py --set rooms-val``). The test photos are never read here.
"""

from __future__ import annotations

import glob
import json
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
CACHE = os.path.join(ROOT, "data", "salient_cache")


def images(st: str):
    """(name, rgb, true mask) of validation set ``st`` ("val" or "stamps")."""
    from bench.bench_real_photos import SETS, load_set

    if st == "val":
        yield from load_set(SETS["val"])
        return
    from bench.bench_photos import background, paste
    from bench.bench_stamps import KINDS, square_rgba

    root = os.path.join(ROOT, "data", "stamps")
    rng = np.random.default_rng(0)
    for i, s in enumerate(json.load(open(os.path.join(root, "manifest.json")))["stamps"]):
        img, true = paste(square_rgba(os.path.join(root, "images", s["image"])), background(KINDS[i % len(KINDS)], rng), rng)
        yield f"{s['image']}:{KINDS[i % len(KINDS)]}", img, true


def cache() -> None:
    from pc4novis.nvs.photo.matte import _required_matte_net, predict_mask_probability
    from pc4novis.nvs.photo.salient import salient_probability

    os.makedirs(CACHE, exist_ok=True)
    net, card = _required_matte_net(None)
    for st in ("val", "stamps"):
        for i, (name, rgb, true) in enumerate(images(st)):
            np.savez_compressed(os.path.join(CACHE, f"{st}_{i:03d}.npz"), rgb=(rgb * 255).astype(np.uint8), true=true,
                                name=name, ps=salient_probability(rgb, size=320).astype(np.float16),
                                pn=predict_mask_probability(net, rgb, card.get("work_size", 160)).astype(np.float16))


def load(st: str) -> list[dict]:
    return [dict(np.load(f)) for f in sorted(glob.glob(os.path.join(CACHE, f"{st}_*.npz")))]


def iou(a, b) -> float:
    u = (a | b).sum()
    return float((a & b).sum() / u) if u else 1.0


def _logit(p):
    p = np.clip(p, 1e-4, 1 - 1e-4)
    return np.log(p / (1 - p))


FUSIONS = {
    "net > .3": lambda s, n: n > 0.3,
    "salient > .5": lambda s, n: s > 0.5,
    "mean > .5": lambda s, n: (s + n) / 2 > 0.5,
    "mean > .4": lambda s, n: (s + n) / 2 > 0.4,
    "logit sum > 0": lambda s, n: _logit(s) + _logit(n) > 0,
    ".4 salient + .6 net > .45": lambda s, n: 0.4 * s + 0.6 * n > 0.45,
    ".6 salient + .4 net > .45": lambda s, n: 0.6 * s + 0.4 * n > 0.45,
}


def fusions() -> None:
    from pc4novis.nvs.photo.colour import clean_mask

    for st in ("val", "stamps"):
        data = load(st)
        for k, f in FUSIONS.items():
            v = np.array([iou(clean_mask(f(d["ps"].astype(np.float32), d["pn"].astype(np.float32)), hole_fraction=0),
                              d["true"]) for d in data])
            print(f"{st:6s} {k:28s} mean {v.mean():.4f}  share >= .9 {(v >= .9).mean():.3f}  (n {len(v)})")


def doubt() -> None:
    from pc4novis.nvs.photo.colour import clean_mask
    from pc4novis.nvs.photo.matte import doubtful_mask, unsure_share

    rows = []
    for st in ("val", "stamps"):
        for d in load(st):
            s, n = d["ps"].astype(np.float32), d["pn"].astype(np.float32)
            m = clean_mask((s + n) / 2 > 0.5, hole_fraction=0)
            a, b = s > 0.5, n > 0.3
            agree = (a & b).sum() / max((a | b).sum(), 1)
            reason = doubtful_mask(m, d["rgb"].astype(np.float32) / 255)
            rows.append((iou(m, d["true"]), agree, unsure_share((s + n) / 2, 0.5), reason))
    v, ag, un = (np.array([r[i] for r in rows]) for i in range(3))
    close = np.array([r[3] is not None and "colours" in r[3] for r in rows])
    other = np.array([r[3] is not None for r in rows]) & ~close
    bad, good = v < 0.8, v >= 0.9
    for name, flag in (("doubtful_mask", other | close), ("unsure > .2", un > 0.2),
                       ("doubtful_mask | unsure > .2", other | close | (un > 0.2)),
                       ("colours only if agree < .8, | unsure > .2", other | (close & (ag < 0.8)) | (un > 0.2))):
        print(f"{name:44s} flags {flag[bad].mean():.3f} of {bad.sum()} under .8, {flag[good].mean():.3f} of "
              f"{good.sum()} at >= .9")


def sizes() -> None:
    from pc4novis.nvs.photo.colour import clean_mask
    from pc4novis.nvs.photo.salient import salient_probability

    for st in ("val", "stamps"):
        for size in (320, 256, 224):
            v = [iou(clean_mask((salient_probability(d["rgb"].astype(np.float32) / 255, size=size)
                                 + d["pn"].astype(np.float32)) / 2 > 0.5, hole_fraction=0), d["true"]) for d in load(st)]
            print(f"{st:6s} input {size}: the default's mean IoU {np.mean(v):.4f}")


def support() -> None:
    """Mean IoU of ``auto`` with the salient net alone where the matting net backs less than c of its mask."""
    from bench.bench_real_photos import set_photos
    from pc4novis.nvs.photo.colour import clean_mask
    from pc4novis.nvs.photo.matte import _required_matte_net, predict_mask_probability
    from pc4novis.nvs.photo.salient import salient_probability

    net, card = _required_matte_net(None)
    sets = {st: [(salient_probability(d["rgb"].astype(np.float32) / 255), d["pn"].astype(np.float32), d["true"])
                 for d in load(st)] for st in ("val", "stamps")}
    sets["rooms-val"] = [(salient_probability(rgb), predict_mask_probability(net, rgb, card.get("work_size", 160)),
                          true) for _, rgb, true in set_photos("rooms-val")]
    for st, rows in sets.items():
        for c in ("mean", "salient", 0.1, 0.2, 0.3, 0.5):
            v = []
            for ps, pn, true in rows:
                a, b = ps > 0.5, pn > 0.3
                alone = c == "salient" or (c != "mean" and (a & b).sum() < c * max(a.sum(), 1))
                v.append(iou(clean_mask((ps if alone else (ps + pn) / 2) > 0.5, hole_fraction=0), true))
            v = np.array(v)
            print(f"{st:9s} {c!s:8s} mean {v.mean():.4f}  share >= .9 {(v >= .9).mean():.3f}  (n {len(v)})")


if __name__ == "__main__":
    import torch

    torch.set_num_threads(2)
    steps = {"cache": cache, "fusions": fusions, "doubt": doubt, "sizes": sizes, "support": support}
    if len(sys.argv) != 2 or sys.argv[1] not in steps:
        sys.exit(__doc__)
    steps[sys.argv[1]]()
