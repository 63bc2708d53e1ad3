"""``fuse`` without poses or ``--turntable`` (the free turn search): the turns searched at the prior's elevation
against at every elevation (issue 59).

    python bench/experiments/free_search_elevation.py data/r64-elev [--every 6] [--offset 0] [--json OUT]

For each validation object (``--ids-from``'s test split, neither chairs nor cars: every ``--every``-th from
``--offset``) and each true elevation of ``data/r64-elev`` (0-60), two sets of 4 renders (azimuths 0 / 90 / 180 /
270 and 0 / 45 / 135 / 270). The turns come from ``recon.turns.search_turns`` with the symmetry prior's pull, as
``fuse`` runs it, at the elevation the photos' priors give (the median) and with ``search_elevations`` (the
lowest-cost elevation of ``STEP_ELEVATIONS``). A set is right when every photo's turn is within 20 degrees of the
truth, or of its mirror (the turns negated: a mirror-symmetric object's other solution).
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))

SETS = {"0/90/180/270": (0.0, 90.0, 180.0, 270.0), "0/45/135/270": (0.0, 45.0, 135.0, 270.0)}


def right(turns, true, tol: float = 20.0) -> bool:
    rel = [(t - true[0]) % 360 for t in true]

    def err(sign):
        return max(abs((sign * a - b + 180) % 360 - 180) for a, b in zip(turns, rel))
    return min(err(1), err(-1)) <= tol


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("root")
    ap.add_argument("--ids-from", default="data/r64-all")
    ap.add_argument("--every", type=int, default=6)
    ap.add_argument("--offset", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()

    import torch

    from pc4novis.nvs.data.dataset import load_view, split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.symmetry import prior_azimuth, resolve_elevation
    from pc4novis.recon.turns import SEARCH_WEIGHT, STEP_ELEVATIONS, search_turns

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
        for el in sorted(set(np.round(f.elevations, 3).tolist())):
            for name, azs in SETS.items():
                views = [load_view(f, f.find(az, el)) for az in azs]
                rgbs, masks = torch.stack([v[0] for v in views]), torch.stack([v[1] for v in views])
                with torch.no_grad():
                    depth = model.depth(rgbs)["depth"] * masks
                    prior_el = float(np.median([resolve_elevation(rgbs[i], masks[i])["elevation"] for i in range(4)]))
                    az = [prior_azimuth(rgbs[i] * masks[i] + (1 - masks[i]), mask=masks[i]) for i in range(4)]
                d = [(x - az[0]) % 180.0 for x in az]
                at_prior = search_turns(depth, masks, K, prior_el, d, SEARCH_WEIGHT)
                searched = search_turns(depth, masks, K, prior_el, d, SEARCH_WEIGHT, search_elevations=STEP_ELEVATIONS)
                row = {"object": oid, "true": el, "set": name, "prior_elevation": prior_el,
                       "at_prior": bool(right(at_prior, azs)), "searched": bool(right(searched, azs))}
                rows.append(row)
                print(oid, el, name, int(row["at_prior"]), int(row["searched"]), flush=True)
    out = {"objects": ids, "rows": rows, "summary": {}}
    for key in ("at_prior", "searched"):
        by = {str(t): float(np.mean([r[key] for r in rows if r["true"] == t])) for t in sorted({r["true"] for r in rows})}
        out["summary"][key] = {"right": float(np.mean([r[key] for r in rows])), "by_true_elevation": by}
        print(f"{key:10s} right {out['summary'][key]['right']:.3f} by true elevation {by}")
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
