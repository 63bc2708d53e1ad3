"""Does the registration fitness tell a right turntable fuse from a wrong one? (issue 59)

    python bench/experiments/turntable_fitness.py data/r64-elev [--every 3] [--offset 0] [--elevation 15] [--json OUT]

For each validation object (``--ids-from``'s test split, neither chairs nor cars: every ``--every``-th from
``--offset``) 4 renders 90 degrees apart from azimuth 0 at ``--elevation`` go through
``recon.multiview.fuse_images`` as ``fuse --turntable`` runs them (step and elevation estimated) with no fitness
limit. Records each set's lowest fitness and whether the step is right (every turn within 20 degrees, either
direction), then prints, for limits .15-.35, the right and wrong sets each would pass.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("root")
    ap.add_argument("--ids-from", default="data/r64-all")
    ap.add_argument("--every", type=int, default=3)
    ap.add_argument("--offset", type=int, default=0)
    ap.add_argument("--elevation", type=float, default=15.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()

    import torch

    from pc4novis.nvs.data.dataset import load_view, split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.jobs import ReconOptions
    from pc4novis.recon.multiview import fuse_images

    torch.set_num_threads(a.threads)
    ids = split_part(a.ids_from, other_than=("chairs", "cars"))[a.offset::a.every]
    model, _ = load_model(default_weights(), "cpu")
    rows = []
    for oid in ids:
        path = os.path.join(a.root, oid)
        if not os.path.isdir(path):
            continue
        f = RenderFolder(path)
        views = [load_view(f, f.find(90.0 * i, a.elevation)) for i in range(4)]
        rgbs, masks = torch.stack([v[0] for v in views]), torch.stack([v[1] for v in views])
        try:
            _, info = fuse_images(model, rgbs, masks, None, ReconOptions(), min_fitness=0.0, turntable=0.0)
        except UserError as e:  # a degenerate cloud: neither right nor wrong, counted apart
            print(oid, "error", e, flush=True)
            continue
        st = info["turntable"]["step"]
        ok = max(abs((i * abs(st) - i * 90.0 + 180) % 360 - 180) for i in range(4)) <= 20
        fit = min(v["fitness"] for v in info["views"])
        rows.append({"object": oid, "step": st, "right": bool(ok), "min_fitness": fit})
        print(oid, st, int(ok), round(fit, 3), flush=True)
    ok = np.array([r["right"] for r in rows])
    fit = np.array([r["min_fitness"] for r in rows])
    out = {"objects": ids, "rows": rows, "limits": {}}
    print(f"sets {len(rows)}, step right {ok.mean():.3f}")
    for lim in (0.15, 0.2, 0.25, 0.3, 0.35):
        passed = fit >= lim
        out["limits"][str(lim)] = {"right_passed": int((passed & ok).sum()), "wrong_passed": int((passed & ~ok).sum())}
        print(f"limit {lim}: right passed {int((passed & ok).sum())} of {int(ok.sum())}, "
              f"wrong passed {int((passed & ~ok).sum())} of {int((~ok).sum())}")
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
