"""Metric depth of the depth network on held-out renders (issue 17's first bar).

    python bench/bench_depth.py data/r64-chairs data/r64-cars [--weights W ...] [--split train] [--json OUT]

Every view (elevations 0, 10, 20; 18 azimuths) of the test split's objects of
each render root; the shares of object pixels within 5 % and 10 % of the true
depth and the AbsRel, with no rescaling. Several --weights are compared on the
same views. "shifted" is the within 5 % of each view's depth shifted by its
median error (an oracle distance: what is left is the shape's error).
--split train scores the training objects' own views instead: how well the
network fits what it trained on, against what it does on objects it never saw.
"""

from __future__ import annotations

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("roots", nargs="+", help="render roots (their test split is used, or --split)")
    ap.add_argument("--weights", action="append", default=None)
    ap.add_argument("--classes", default=None, help="only objects of these classes, e.g. chairs,cars (one row each; sofas+other: one row)")
    ap.add_argument("--split", choices=("test", "train"), default="test", help="whose objects (default: test)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    import torch

    from pc4novis.nvs.data.dataset import load_split, object_classes
    from pc4novis.nvs.evaluate import evaluate_depth
    from pc4novis.nvs.weights import load_model

    torch.set_num_threads(a.threads)
    weights = a.weights or [os.path.join(ROOT, "weights", "pc4novis64.safetensors")]
    res = {}
    print(f"{'weights':32s} {'root':16s} {'views':>5s} {'within5':>8s} {'within10':>8s} {'AbsRel':>7s} {'shifted':>8s}")
    for w in weights:
        model, _ = load_model(w)
        for root in a.roots:
            objs = load_split(root)[a.split]
            groups = {a.split: objs}
            if a.classes:
                cls = object_classes(root, objs)
                groups = {c: [o for o in objs if cls[o] in c.split("+")] for c in a.classes.split(",")}
            for name, ids in groups.items():
                r = evaluate_depth(model, root, ids)
                label = f"{os.path.basename(root.rstrip('/'))}:{name}"
                res.setdefault(os.path.basename(w), {})[label] = r
                m = r["all"]
                print(f"{os.path.basename(w)[:32]:32s} {label[:16]:16s} {r['views']:5d} "
                      f"{m['within5']:8.3f} {m['within10']:8.3f} {m['abs_rel']:7.3f} {m['within5_shifted']:8.3f}", flush=True)
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
