"""Does the registration fitness tell a right turntable fuse from a wrong one? (issue 59)

    python bench/experiments/turntable_fitness.py data/r64-elev [--every 3] [--offset 0] [--elevation 15] [--json OUT]

For each validation object (``--ids-from``'s test split, neither chairs nor cars: every ``--every``-th from
``--offset``) 4 renders 90 degrees apart from azimuth 0 at ``--elevation`` go through
``recon.multiview.fuse_images`` as ``fuse --turntable`` runs them (step and elevation estimated) with no fitness
limit. Records each set's lowest fitness and whether the step is right (every turn within 20 degrees, either
direction), then prints, for limits .15-.35, the right and wrong sets each would pass.
"""

from __future__ import annotations

import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from turntable_step import renders, validation_args, validation_folders  # noqa: E402


def main() -> None:
    ap = validation_args()
    ap.add_argument("--elevation", type=float, default=15.0)
    a = ap.parse_args()

    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.jobs import ReconOptions
    from pc4novis.recon.multiview import fuse_images

    model, folders = validation_folders(a)
    rows = []
    for oid, f in folders:
        rgbs, masks = renders(f, [90.0 * i for i in range(4)], a.elevation)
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
    out = {"objects": [oid for oid, _ in folders], "rows": rows, "limits": {}}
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
