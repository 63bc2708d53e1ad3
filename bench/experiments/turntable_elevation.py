"""The camera's elevation for ``fuse --turntable``: the photos' elevation prior against free space (issue 59).

    python bench/experiments/turntable_elevation.py data/r64-elev [--every 6] [--offset 0] [--window 15] [--json OUT]

For each validation object (``--ids-from``'s test split, neither chairs nor cars: every ``--every``-th from
``--offset``) and each true elevation of ``data/r64-elev`` (0-60), the 4 renders 90 degrees apart from azimuth 0.
Three estimates of the one elevation the photos share: the prior (the median of the photos' ``resolve_elevation``,
as ``fuse`` takes it), free space (the elevation in 0..60 by 5 whose best step -- ``turntable_turns``' candidates and
rule -- has the lowest cost), and free space within ``--window`` degrees of the prior. Prints each one's mean
absolute error and the share of sets whose step is found right at it (every turn within 20 degrees).
"""

from __future__ import annotations

import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from turntable_step import pick, right, step_costs, validation_args, validation_folders, views_with_depth  # noqa: E402


def main() -> None:
    ap = validation_args(every=6)
    ap.add_argument("--window", type=float, default=15.0)
    a = ap.parse_args()

    import torch

    from pc4novis.recon.symmetry import resolve_elevation
    from pc4novis.recon.turns import FULL_TURN_MARGIN, violation_table

    model, folders = validation_folders(a)
    grid = np.arange(0.0, 61.0, 5.0)
    V, true_step = 4, 90.0
    rows = []
    for oid, f in folders:
        K = torch.as_tensor(f.K, dtype=torch.float32)
        for el in sorted(set(np.round(f.elevations, 3).tolist())):
            rgbs, masks, depth = views_with_depth(model, f, [i * true_step for i in range(V)], el)
            with torch.no_grad():
                prior = float(np.median([resolve_elevation(rgbs[i], masks[i])["elevation"] for i in range(V)]))
            best = {}
            for e in sorted(set(grid.tolist()) | {prior}):
                costs = step_costs(violation_table(depth, masks, K, e), V, once=True)
                st = pick(costs, V, FULL_TURN_MARGIN)
                best[e] = (costs[st], st)
            free = min(grid.tolist(), key=lambda e: best[e][0])
            near = [e for e in grid.tolist() if abs(e - prior) <= a.window] or [prior]
            windowed = min(near + [prior], key=lambda e: best[e][0])
            row = {"object": oid, "true": el}
            for name, e in (("prior", prior), ("free space", free), ("free space near the prior", windowed)):
                row[name] = {"elevation": e, "error": abs(e - el), "step_right": bool(right(best[e][1], true_step, V))}
            rows.append(row)
            print(oid, el, " ".join(f"{n}: {row[n]['elevation']:.0f} {int(row[n]['step_right'])}"
                                    for n in ("prior", "free space", "free space near the prior")), flush=True)
    out = {"objects": [oid for oid, _ in folders], "window": a.window, "rows": rows, "summary": {}}
    for name in ("prior", "free space", "free space near the prior"):
        err = np.array([r[name]["error"] for r in rows])
        ok = np.array([r[name]["step_right"] for r in rows])
        by = {str(t): float(np.mean([r[name]["error"] for r in rows if r["true"] == t]))
              for t in sorted({r["true"] for r in rows})}
        sby = {str(t): float(np.mean([r[name]["step_right"] for r in rows if r["true"] == t]))
               for t in sorted({r["true"] for r in rows})}
        out["summary"][name] = {"mean_error": float(err.mean()), "step_right": float(ok.mean()), "error_by_true": by,
                                "step_right_by_true": sby}
        print(f"{name:28s} mean error {err.mean():5.1f} deg (by true elevation {by}), step right {ok.mean():.3f} "
              f"(by true elevation {sby})")
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
