"""The far side of the object (issue 17, item 3): what the completion network makes of the view turned away
from the input, split into its silhouette and its colours.

    python bench/experiments/bench_far_side.py data/r64-all [--weights W ...] [--objects val|chairs|cars] [--turn 180]
        [--json OUT]

For each object (val: the split's held-out objects that are neither chairs nor cars, 149; chairs / cars: the
test chairs or cars of the bars), the inputs at azimuths 40 and 220 (elevation 10) and the target view turned
``--turn`` degrees about the vertical axis, through the model's own forward pass (predicted depth, coarse view,
completion). Reports, as the median over the pairs (mean in brackets):

* silhouette IoU: the completion's alpha > 0.5 against the target render's mask (RGB-D models only);
* colour error where both call object: the mean absolute per-channel difference of the output's and the
  target's mean colour over the pixels in both masks, beside the same for the input's own mean colour
  (the baseline a net that copies the input's colours would reach);
* the same colour error over the target's whole mask (the output's white where its silhouette is short
  counts there, which is why the two differ).
"""

from __future__ import annotations

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _objects(root: str, which: str) -> list[str]:
    from pc4novis.nvs.data.dataset import split_part

    if which == "val":
        return split_part(root, other_than=("chairs", "cars"))
    return split_part(root, only=(which,))


def measure(model, root: str, objects: list[str], turn: float) -> dict:
    """Per-pair silhouette IoU and mean-colour errors (lists) for ``model`` on ``objects``."""
    import torch

    from pc4novis.nvs.data.dataset import load_view
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.geometry import relative_transform

    res = {"iou": [], "colour_both": [], "input_colour_both": [], "colour_target": [], "input_colour_target": []}
    for oid in objects:
        f = RenderFolder(os.path.join(root, oid))
        K = torch.as_tensor(f.K, dtype=torch.float32)
        for az in (40.0, 220.0):
            i, j = f.find(az, 10.0), f.find((az + turn) % 360, 10.0)
            (src, ms, _), (tgt, mt, _) = load_view(f, i, 1.0)[:3], load_view(f, j, 1.0)[:3]
            ps, pt = (torch.as_tensor(f.poses[k], dtype=torch.float32)[None] for k in (i, j))
            with torch.no_grad():
                out = model(src[None], ms[None], K, relative_transform(ps, pt), ps)
            rgb, obj, true = out["output"][0], ms[0] > 0.5, mt[0] > 0.5
            inp = src[:, obj].mean(1)
            if "target_alpha" in out:
                pred = out["target_alpha"][0, 0] > 0.5
                res["iou"].append(float((pred & true).sum() / (pred | true).sum().clamp_min(1)))
                both = pred & true
                if both.any():
                    t = tgt[:, both].mean(1)
                    res["colour_both"].append(float((rgb[:, both].mean(1) - t).abs().mean()))
                    res["input_colour_both"].append(float((inp - t).abs().mean()))
            t = tgt[:, true].mean(1)
            res["colour_target"].append(float((rgb[:, true].mean(1) - t).abs().mean()))
            res["input_colour_target"].append(float((inp - t).abs().mean()))
    return res


def main() -> int:
    import numpy as np
    import torch

    from pc4novis.nvs.export import atomic_write_json
    from pc4novis.nvs.weights import default_weights, load_model

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root")
    ap.add_argument("--weights", action="append", default=None)
    ap.add_argument("--objects", default="val", choices=("val", "chairs", "cars"))
    ap.add_argument("--turn", type=float, default=180.0, help="degrees about the vertical axis (default 180)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    if a.turn % 20:
        ap.error("--turn must be a multiple of 20 degrees (the renders' azimuth grid)")
    torch.set_num_threads(a.threads)
    objects = _objects(a.root, a.objects)
    out = {"objects": a.objects, "turn_deg": a.turn, "pairs": 2 * len(objects), "weights": {}}
    print(f"{len(objects)} objects, turned {a.turn:g} deg: median (mean)")
    for w in a.weights or [default_weights()]:
        model, _ = load_model(w)
        r = measure(model, a.root, objects, a.turn)
        stats = {k: {"median": float(np.median(v)), "mean": float(np.mean(v)), "n": len(v)} for k, v in r.items() if v}
        out["weights"][w] = stats
        print(os.path.basename(w))
        for k, s in stats.items():
            print(f"  {k:22s} {s['median']:.4f} ({s['mean']:.4f}), {s['n']} pairs")
    if a.json:
        atomic_write_json(a.json, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
