"""Background removal on photographed real objects pasted on backgrounds (issue 18, a validation set).

    python scripts/fetch_stamps.py data/stamps        # once: 253 photographic Tux Paint stamps, true alpha
    python bench/bench_stamps.py [--stamps data/stamps] [--box] [--refine R] [--json out.json]
    PC4NOVIS_MATTE=other/matte.safetensors python bench/bench_stamps.py ...   (another matting net)

Between the pasted renders (``bench_photos.py``: real backgrounds' families, rendered furniture) and the real
photos (``bench_real_photos.py``: 12 validation photos) this set has real objects -- metal, glass, fur, fruit,
white ceramics -- photographed and cut out by hand by the stamps' authors, so the true mask is their alpha (not
GrabCut's, not ours). Each stamp is padded to a square and pasted once by ``bench_photos.paste`` (0.45-0.9 of a
320 px canvas, seeded offset) on one of the background kinds, cycled: scikit-image's photographs (``photo``, a
family the matting net never trained on) and ``bench_photos``' procedural ones. Reports mean / median IoU and the
share >= 0.9, by background kind and by stamp folder (animals apart from the rest: half the stamps are animals),
and how well the note that asks for ``--box`` (``doubtful_mask`` or ``unsure_reason``, what the CLI prints) tells
the failures: the share of masks under IoU 0.8 it flags, of those at 0.9 or more it flags needlessly, and the share
of images that get a mask of IoU >= 0.8 or the note (issue 18's bar for its hard cases, here on real objects).
The stamps are never trained on (the matting net's cut-outs are Sweet Home 3D renders).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

KINDS = ("photo", "solid", "gradient", "checker", "noise", "blobs")


def square_rgba(path: str) -> np.ndarray:
    """The stamp at ``path`` as (S, S, 4) float32 0..1, centred on a transparent square of its longer side."""
    from PIL import Image

    a = np.asarray(Image.open(path).convert("RGBA"), np.float32) / 255.0
    H, W = a.shape[:2]
    S = max(H, W)
    out = np.zeros((S, S, 4), np.float32)
    out[(S - H) // 2:(S - H) // 2 + H, (S - W) // 2:(S - W) // 2 + W] = a
    return out


def group_of(image: str) -> str:
    return "animals" if image.startswith("animals__") else "objects"


def stats(ious: list) -> dict:
    """``bench_real_photos.summary`` (mean, median, share >= 0.9, n); {"n": 0} for an empty group."""
    from bench.bench_real_photos import summary

    return summary(ious) if ious else {"n": 0}


def note_figures(rows: list[dict]) -> dict:
    """How the --box note (rows' "doubt") splits the masks: flagged share under IoU 0.8 and at >= 0.9, and the
    share with IoU >= 0.8 or a note."""
    bad = [r["doubt"] is not None for r in rows if r["iou"] < 0.8]
    good = [r["doubt"] is not None for r in rows if r["iou"] >= 0.9]
    ok = [r["iou"] >= 0.8 or r["doubt"] is not None for r in rows]
    return {"flagged_of_iou_below_0.8": round(float(np.mean(bad)), 4) if bad else None, "n_below_0.8": len(bad),
            "flagged_of_iou_0.9_or_more": round(float(np.mean(good)), 4) if good else None,
            "share_iou_0.8_or_note": round(float(np.mean(ok)), 4)}


def main() -> None:
    from pc4novis.nvs.photo.refine import DEFAULT_REFINE, REFINE_METHODS

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--stamps", default=os.path.join(ROOT, "data", "stamps"))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--refine", default=DEFAULT_REFINE)
    p.add_argument("--box", action="store_true", help="the box prompt, with the box a user would draw")
    p.add_argument("--kinds", default=",".join(KINDS), help=f"background kinds, cycled (default {','.join(KINDS)})")
    p.add_argument("--json", default=None)
    a = p.parse_args()
    manifest = os.path.join(a.stamps, "manifest.json")
    if not os.path.exists(manifest):
        sys.exit(f"error: {manifest} not found; run: python scripts/fetch_stamps.py {a.stamps}")
    if a.refine not in REFINE_METHODS:
        sys.exit(f"error: --refine takes {', '.join(REFINE_METHODS)}")
    kinds = tuple(a.kinds.split(","))
    if any(k not in KINDS for k in kinds):
        sys.exit(f"error: --kinds takes {','.join(KINDS)}")
    import torch

    torch.set_num_threads(a.threads)
    from bench.bench_photos import background, paste
    from bench.bench_real_photos import box_prompt_mask, iou
    from pc4novis.nvs.photo.matte import doubtful_mask, matte_weights_path, remove_background, unsure_reason

    rng = np.random.default_rng(a.seed)
    rows, t0 = [], time.time()
    for i, s in enumerate(json.load(open(manifest))["stamps"]):
        kind = kinds[i % len(kinds)]
        img, true = paste(square_rgba(os.path.join(a.stamps, "images", s["image"])), background(kind, rng), rng)
        info: dict = {}
        m = (box_prompt_mask(img, true, matte="auto", refine=a.refine) if a.box
             else remove_background(img, "auto", refine=a.refine, info=info))
        v = iou(m, true)
        doubt = None if a.box else doubtful_mask(m, img, info) or unsure_reason(info)  # the CLI's note (load_image)
        rows.append({"image": s["image"], "background": kind, "iou": round(v, 4), "doubt": doubt})
        print(f"[{time.time() - t0:5.0f} s] {s['image'][:40]:40s} {kind:8s} IoU {v:.3f}", flush=True)
    summary = {"all": stats([r["iou"] for r in rows]),
               "by_background": {k: stats([r["iou"] for r in rows if r["background"] == k]) for k in kinds},
               "by_group": {g: stats([r["iou"] for r in rows if group_of(r["image"]) == g])
                            for g in ("objects", "animals")},
               **({} if a.box else {"note": note_figures(rows)}),
               "refine": a.refine, "box": a.box, "seed": a.seed, "matte_weights": matte_weights_path()}
    print(json.dumps(summary, indent=1))
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, {"summary": summary, "rows": rows})


if __name__ == "__main__":
    main()
