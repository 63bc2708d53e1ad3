"""The automatic mask on training cut-outs pasted as bench_photos pastes held-out renders.

    python bench/bench_matte_seen.py [--cutouts data/matte/cutouts256_s3.npz] [--count 300] [--json J]

Why: bench_photos' validation objects are unseen by the matting net. The
same pipeline (``remove_background``, the net named by $PC4NOVIS_MATTE or
the shipped one) on cut-outs of its *training* objects, pasted on the same
five background families at the same random scale and offset, shows how
much of the validation shortfall comes from unseen objects (share close to
validation: the net misses on its own training objects too). Which views
are seen depends on the net: the shipped one trained on
data/matte/cutouts256.npz, so --cutouts data/matte/cutouts256_s3.npz gives
its training objects from new views.
"""

import argparse
import os
import sys

import numpy as np
import torch

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cutouts", default=os.path.join(ROOT, "data", "matte", "cutouts256_s3.npz"))
    p.add_argument("--count", type=int, default=300)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--json", default=None)
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    from bench_photos import KINDS, background, mask_summary, paste
    from pc4novis.nvs.photo.matte import matte_weights_path, remove_background
    from pc4novis.nvs.export import atomic_write_json

    if not os.path.isfile(a.cutouts):
        sys.exit(f"error: cut-outs not found: {a.cutouts} (pc4novis train-matte ... --render-only)")
    with np.load(a.cutouts) as z:
        rgba, ids = z["rgba"], z["ids"]
    rng = np.random.default_rng(a.seed)
    rows = []
    for n, i in enumerate(rng.choice(len(rgba), min(a.count, len(rgba)), replace=False)):
        c = rgba[i].astype(np.float32) / (255.0 if rgba.dtype == np.uint8 else 1.0)
        kind = KINDS[n % len(KINDS)]
        img, gt = paste(c, background(kind, rng), rng)
        m = remove_background(img)
        rows.append({"object": str(ids[i]), "cutout": int(i), "background": kind,
                     "mask_iou": float((m & gt).sum() / max((m | gt).sum(), 1))})
    summary = {"images": len(rows), "cutouts": os.path.relpath(a.cutouts, ROOT), "matte_weights": matte_weights_path(),
               **mask_summary(rows, KINDS)}
    print(summary)
    if a.json:
        atomic_write_json(a.json, {"summary": summary, "rows": rows})


if __name__ == "__main__":
    main()
