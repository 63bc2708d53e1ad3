"""How ``fuse --turntable`` finds the step between photos, on sets of held-out renders at exact steps (issue 59).

    python bench/experiments/turntable_step.py data/r64-elev [--ids-from data/r64-all] [--every 3] [--offset 0]
        [--elevation 15] [--margins 0,0.05,0.1,0.2,0.4,inf] [--json OUT]

``data/r64-elev`` has every object at 8 azimuths 45 degrees apart (elevations 0-60). For each validation object
(``--ids-from``'s test split, neither chairs nor cars: every ``--every``-th from ``--offset``) the sets below start
at each of two azimuths (0, 180) and go round in that order:

* full turns: 4 photos 90 degrees apart, 8 photos 45 apart (a turntable gone round once: step 360 / V);
* partial arcs: 4 photos 45 apart (135 degrees in all), 3 photos 45 apart, 3 photos 90 apart.

Only the step search runs (``recon.turns.turntable_turns``' cost on the depth network's depth and the true masks,
at the true elevation): a set is right when every photo's turn is within 20 degrees of the truth (the turns
go either way round: the better direction is taken, as the bench's "registered" takes the first photo's frame).
Each ``--margins`` value m is a rule: take the full turn (360 / V, its better direction) unless another step costs
less than (1 - m) x its cost; ``0``: the lowest cost (as shipped), ``inf``: always the full turn.
"""

from __future__ import annotations

import argparse
import math
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))

SETS = {"full 4 x 90": (4, 90), "full 8 x 45": (8, 45), "arc 4 x 45": (4, 45), "arc 3 x 45": (3, 45),
        "arc 3 x 90": (3, 90)}


def validation_args(every: int = 3) -> argparse.ArgumentParser:
    """The turntable experiments' shared flags: the render root, its validation objects (``--ids-from``'s test
    split, neither chairs nor cars: every ``--every``-th from ``--offset``), threads, a JSON for the results."""
    ap = argparse.ArgumentParser()
    ap.add_argument("root")
    ap.add_argument("--ids-from", default="data/r64-all")
    ap.add_argument("--every", type=int, default=every)
    ap.add_argument("--offset", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", default=None)
    return ap


def validation_folders(a):
    """(the shipped model, [(object id, RenderFolder)] of ``validation_args``' objects that were rendered)."""
    import torch

    from pc4novis.nvs.data.dataset import split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import default_weights, load_model

    torch.set_num_threads(a.threads)
    ids = split_part(a.ids_from, other_than=("chairs", "cars"))[a.offset::a.every]
    model, _ = load_model(default_weights(), "cpu")
    return model, [(oid, RenderFolder(os.path.join(a.root, oid))) for oid in ids
                   if os.path.isdir(os.path.join(a.root, oid))]


def renders(folder, azimuths, elevation: float):
    """rgbs, masks (V, ., S, S) of ``folder``'s renders at ``azimuths`` / ``elevation``."""
    import torch

    from pc4novis.nvs.data.dataset import load_view

    views = [load_view(folder, folder.find(az % 360, elevation)) for az in azimuths]
    return torch.stack([v[0] for v in views]), torch.stack([v[1] for v in views])


def views_with_depth(model, folder, azimuths, elevation: float):
    """``renders`` and the model's depth of them (V, 1, S, S)."""
    import torch

    rgbs, masks = renders(folder, azimuths, elevation)
    with torch.no_grad():
        return rgbs, masks, model.depth(rgbs)["depth"] * masks


def step_costs(table: np.ndarray, V: int, once: bool = False) -> dict[float, float]:
    """``turntable_turns``' cost of every signed step it considers (no prior); ``once``: only steps with which the
    photos go round at most once (V x step <= 360)."""
    from pc4novis.recon.turns import _pair_cost

    out = {}
    top = 360.0 / V if once else 180.0
    for st in sorted(set(np.arange(5.0, top + 1e-9).tolist()) | {360.0 / V}):
        for sign in (1.0, -1.0):
            turns = np.array([sign * st * i for i in range(V)]) % 360.0
            out[sign * st] = float(sum(_pair_cost(table, i, j, np.rint(turns[j] - turns[i]).astype(int))
                                       for i in range(V) for j in range(i + 1, V)))
    return out


def pick(costs: dict[float, float], V: int, margin: float) -> float:
    """The signed step a rule takes: the full turn unless another costs less than (1 - margin) x its cost."""
    best = min(costs, key=costs.get)
    full = min((360.0 / V, -360.0 / V), key=lambda s: costs.get(s, math.inf))
    if math.isinf(margin) or costs[best] >= (1 - margin) * costs[full]:
        return full
    return best


def right(step: float, true_step: float, V: int, tol: float = 20.0) -> bool:
    """Every photo's turn i x step within ``tol`` of i x true_step, in one of the two directions."""
    def err(s):
        return max(abs((i * s - i * true_step + 180) % 360 - 180) for i in range(V))
    return min(err(step), err(-step)) <= tol


def main() -> None:
    ap = validation_args()
    ap.add_argument("--elevation", type=float, default=15.0)
    ap.add_argument("--margins", default="0,0.05,0.1,0.2,0.4,inf")
    a = ap.parse_args()

    import torch

    from pc4novis.recon.turns import violation_table

    margins = [float(m) for m in a.margins.split(",")]
    model, folders = validation_folders(a)
    hits = {name: {m: [] for m in margins} for name in SETS}
    hits_once = {name: {m: [] for m in margins} for name in SETS}
    for oid, f in folders:
        K = torch.as_tensor(f.K, dtype=torch.float32)
        for start in (0.0, 180.0):
            for name, (V, step) in SETS.items():
                rgbs, masks, depth = views_with_depth(model, f, [start + i * step for i in range(V)], a.elevation)
                table = violation_table(depth, masks, K, a.elevation)
                costs = step_costs(table, V)
                once = step_costs(table, V, once=True)
                for m in margins:
                    hits[name][m].append(right(pick(costs, V, m), step, V))
                    hits_once[name][m].append(right(pick(once, V, m), step, V))
        print(oid, " ".join(f"{n}: {int(hits[n][margins[0]][-1])}{int(hits[n][margins[-1]][-1])}" for n in SETS), flush=True)
    out = {"objects": [oid for oid, _ in folders], "elevation": a.elevation,
           "sets_per_kind": len(hits["full 4 x 90"][margins[0]]), "right": {},
           "right_round_once": {}}
    for key, h, title in (("right", hits, "steps 5-180"), ("right_round_once", hits_once, "steps 5-360/V")):
        print(f"{title + ': full turn unless another step costs < (1 - m) x':55s}" + "".join(f"{n:>13s}" for n in SETS))
        for m in margins:
            row = {n: float(np.mean(h[n][m])) for n in SETS}
            out[key][str(m)] = row
            print(f"m = {m:<52g}" + "".join(f"{row[n]:13.3f}" for n in SETS))
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
