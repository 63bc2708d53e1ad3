"""Issue 57: is the renders-only matting net worth its vote on busy photographed grounds? (validation sets only)

    python bench/experiments/busy_background.py cache     # both nets' probabilities of every validation image, once
    python bench/experiments/busy_background.py table     # per set: the default, the salient net alone, the border's busyness
    python bench/experiments/busy_background.py rule      # mean IoU and the honest stop's rates under each busyness limit
    python bench/experiments/busy_background.py doubt     # the stop's "uncertain" test without the mask's edge ring

Validation sets: the 12 photos of ``bench/real_photos_val``, the rooms set's validation subjects (``--set
rooms-val``, 14 photos on grass, stone and sills) and the 253 stamps pasted as ``bench/bench_stamps.py`` pastes them
(seed 0; kinds photo / solid / gradient / checker / noise / blobs). The test photos are never read here.

Busyness: the median gradient magnitude (Sobel, CIE L, per pixel) of the photo's outer strip (4 % of its shorter
side) at 256 px: a plain cloth or studio sweep gives ~0-1, grass, gravel and brick several.
"""

from __future__ import annotations

import glob
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
CACHE = os.path.join(ROOT, "data", "busy_cache")
SETS = ("val", "rooms-val", "stamps")


def images(st: str):
    from bench.bench_real_photos import set_photos
    from bench.experiments.salient_fusion import images as fusion_images

    if st == "rooms-val":
        yield from set_photos("rooms-val")
    else:
        yield from fusion_images(st)


def cache() -> None:
    from pc4novis.nvs.photo.matte import _required_matte_net, predict_mask_probability
    from pc4novis.nvs.photo.salient import salient_probability

    os.makedirs(CACHE, exist_ok=True)
    net, card = _required_matte_net(None)
    for st in SETS:
        for i, (name, rgb, true) in enumerate(images(st)):
            np.savez_compressed(os.path.join(CACHE, f"{st}_{i:03d}.npz"), rgb=(rgb * 255).astype(np.uint8), true=true,
                                name=name, ps=salient_probability(rgb).astype(np.float16),
                                pn=predict_mask_probability(net, rgb, card.get("work_size", 160)).astype(np.float16))


def load(st: str) -> list[dict]:
    from pc4novis.nvs.photo.colour import border_busyness

    out = []
    for f in sorted(glob.glob(os.path.join(CACHE, f"{st}_*.npz"))):
        d = dict(np.load(f))
        d["rgb"] = d["rgb"].astype(np.float32) / 255
        d["ps"], d["pn"] = d["ps"].astype(np.float32), d["pn"].astype(np.float32)
        d["busy"] = border_busyness(d["rgb"])
        d["group"] = st if st != "stamps" else f"stamps:{str(d['name']).split(':')[-1]}"
        out.append(d)
    return out


def iou(a, b) -> float:
    u = (a | b).sum()
    return float((a & b).sum() / u) if u else 1.0


def masks(d: dict, salient_alone: bool, ring: float = 0.0, limit: float | None = None) -> tuple[np.ndarray, str | None]:
    """The default's mask of one cached image (as ``auto_mask`` + ``remove_background`` make it, refinement aside)
    and its honest-stop reason (``load_image``'s), with the salient net alone or not; ``ring`` > 0: the unsure
    pixels within ``ring`` salient-net pixels (1/256 of the longer side) of the mask's edge left out of the count,
    against ``limit`` (default the shipped one)."""
    from pc4novis.nvs.photo.colour import clean_mask
    from pc4novis.nvs.photo.matte import (AUTO_UNSURE_SHARE, doubtful_mask, joined_probability, unsure_reason,
                                          unsure_share)

    info: dict = {}
    prob = d["ps"] if salient_alone else joined_probability(d["ps"], d["pn"], info)
    info["unsure"], info["unsure_max"] = unsure_share(prob, 0.5), limit or AUTO_UNSURE_SHARE
    m = clean_mask(prob > 0.5, hole_fraction=0)
    if ring > 0:
        info["unsure"] = unsure_off_edge(prob, prob > 0.5, ring)
    reason = (doubtful_mask(m, d["rgb"], info) or unsure_reason(info)) if m.sum() >= 16 else "empty"
    return m, reason


def unsure_off_edge(prob: np.ndarray, mask: np.ndarray, ring: float) -> float:
    """``unsure_share`` of ``prob`` without the pixels within ``ring`` x (longer side / 256) px of ``mask``'s edge."""
    import cv2

    from pc4novis.nvs.photo.matte import UNSURE_BAND

    r = max(1, int(round(ring * max(mask.shape) / 256)))
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    m8 = mask.astype(np.uint8)
    edge = cv2.dilate(m8, k).astype(bool) & ~cv2.erode(m8, k).astype(bool)
    band = (prob > UNSURE_BAND[0]) & (prob < UNSURE_BAND[1]) & ~edge
    n = int(mask.sum())
    return float(band.sum() / n) if n else 0.0


def doubt() -> None:
    """Right (>= .9) and wrong (< .8) masks the stop refuses, per set, with the edge ring left out of "unsure"."""
    from pc4novis.nvs.photo.matte import BUSY_BORDER

    data = {st: load(st) for st in SETS}
    for ring, limit in ((0, None), (1, None), (2, None), (3, None), (2, 0.15), (2, 0.1), (3, 0.1), (4, 0.1)):
        parts, tot = [], [0, 0, 0, 0]
        for st, ds in data.items():
            c = [0, 0, 0, 0]
            for d in ds:
                m, reason = masks(d, d["busy"] > BUSY_BORDER, ring, limit)
                x = iou(m, d["true"])
                c[0], c[1] = c[0] + (x >= 0.9), c[1] + (x >= 0.9 and reason is not None)
                c[2], c[3] = c[2] + (x < 0.8), c[3] + (x < 0.8 and reason is not None)
            tot = [a + b for a, b in zip(tot, c)]
            parts.append(f"{st} right {c[1]}/{c[0]} wrong {c[3]}/{c[2]}")
        print(f"ring {ring} limit {limit or 'shipped':7}: " + " | ".join(parts)
              + f" || all right {tot[1]}/{tot[0]} wrong {tot[3]}/{tot[2]}")


def table() -> None:
    rows = {}
    for st in SETS:
        for d in load(st):
            m0, _ = masks(d, False)
            m1, _ = masks(d, True)
            rows.setdefault(d["group"], []).append((iou(m0, d["true"]), iou(m1, d["true"]), d["busy"]))
    for g, r in rows.items():
        r = np.array(r)
        print(f"{g:16s} n {len(r):3d}  default {r[:, 0].mean():.4f}  salient alone {r[:, 1].mean():.4f}  "
              f"busyness median {np.median(r[:, 2]):5.2f} (min {r[:, 2].min():5.2f}, max {r[:, 2].max():5.2f})")


LIMITS = (None, 8.0, 6.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.5)


def rule() -> None:
    data = {st: load(st) for st in SETS}
    for limit in LIMITS:
        parts = []
        for st, ds in data.items():
            v, right, right_stopped, wrong, wrong_stopped = [], 0, 0, 0, 0
            for d in ds:
                m, reason = masks(d, limit is not None and d["busy"] > limit)
                x = iou(m, d["true"])
                v.append(x)
                right, right_stopped = right + (x >= 0.9), right_stopped + (x >= 0.9 and reason is not None)
                wrong, wrong_stopped = wrong + (x < 0.8), wrong_stopped + (x < 0.8 and reason is not None)
            parts.append(f"{st} {np.mean(v):.4f} stops {right_stopped}/{right} right, {wrong_stopped}/{wrong} wrong")
        print(f"salient alone above {limit!s:5s}: " + " | ".join(parts))


if __name__ == "__main__":
    import torch

    torch.set_num_threads(2)
    steps = {"cache": cache, "table": table, "rule": rule, "doubt": doubt}
    if len(sys.argv) != 2 or sys.argv[1] not in steps:
        sys.exit(__doc__)
    steps[sys.argv[1]]()
