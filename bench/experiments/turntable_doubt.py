"""Can ``fuse --turntable`` tell a step it got right from a wrong one? On held-out renders at exact steps (issue 59).

    python bench/experiments/turntable_doubt.py data/r64-elev [--every 3] [--offset 0] [--json OUT]

The sets of ``turntable_step.py`` (full turns 4 x 90, 8 x 45; arcs 4 x 45, 3 x 45, 3 x 90; two starts each), the
step as shipped (at most once round, the full-turn margin). For each set two signals the step search has: the
picked step's mean violation (its cost over the V (V - 1) ordered pairs) and its margin (the lowest cost of a step
whose turns are more than 20 degrees off the pick's, over the pick's cost). Prints, for thresholds of each, the
share of right sets it would refuse and of wrong sets it would catch (the fuse's fitness test, today's stop, is
not run here: it needs the whole fuse).
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from turntable_step import SETS, pick, right, step_costs  # noqa: E402


def signals(costs: dict[float, float], V: int, step: float) -> tuple[float, float]:
    """(mean violation of the pick, margin: the cheapest far step's cost / the pick's)."""
    far = [c for s, c in costs.items() if not right(s, step, V)]
    return costs[step] / (V * (V - 1)), (min(far) / max(costs[step], 1e-9)) if far else float("inf")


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
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.turns import FULL_TURN_MARGIN, violation_table

    torch.set_num_threads(a.threads)
    ids = split_part(a.ids_from, other_than=("chairs", "cars"))[a.offset::a.every]
    model, _ = load_model(default_weights(), "cpu")
    rows = []
    for oid in ids:
        path = os.path.join(a.root, oid)
        if not os.path.isdir(path):
            continue
        f = RenderFolder(path)
        K = torch.as_tensor(f.K, dtype=torch.float32)
        for start in (0.0, 180.0):
            for name, (V, true_step) in SETS.items():
                views = [load_view(f, f.find((start + i * true_step) % 360, a.elevation)) for i in range(V)]
                rgbs, masks = torch.stack([v[0] for v in views]), torch.stack([v[1] for v in views])
                with torch.no_grad():
                    depth = model.depth(rgbs)["depth"] * masks
                costs = step_costs(violation_table(depth, masks, K, a.elevation), V, once=True)
                st = pick(costs, V, FULL_TURN_MARGIN)
                mean, margin = signals(costs, V, st)
                rows.append({"object": oid, "start": start, "set": name, "step": st,
                             "right": bool(right(st, true_step, V)), "mean_violation": mean, "margin": margin})
        print(oid, flush=True)
    ok = np.array([r["right"] for r in rows])
    out = {"objects": ids, "rows": rows, "right": float(ok.mean()), "thresholds": {}}
    print(f"sets {len(rows)}, right {ok.mean():.3f}")
    for key, ts, refuse in (("mean_violation", [0.05, 0.1, 0.15, 0.2, 0.25, 0.3], lambda x, t: x > t),
                            ("margin", [1.05, 1.1, 1.2, 1.3, 1.5, 2.0], lambda x, t: x < t)):
        x = np.array([r[key] for r in rows])
        for t in ts:
            stop = refuse(x, t)
            row = {"right_refused": float(stop[ok].mean()), "wrong_caught": float(stop[~ok].mean()) if (~ok).any() else None}
            out["thresholds"][f"{key} {t}"] = row
            print(f"refuse when {key} {'>' if key == 'mean_violation' else '<'} {t}: right sets refused "
                  f"{row['right_refused']:.3f}, wrong sets caught {row['wrong_caught']}")
        for name in SETS:
            sel = np.array([r["set"] == name for r in rows])
            print(f"  {name}: right median {key} {np.median(x[sel & ok]) if (sel & ok).any() else float('nan'):.3f}, "
                  f"wrong {np.median(x[sel & ~ok]) if (sel & ~ok).any() else float('nan'):.3f}")
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
