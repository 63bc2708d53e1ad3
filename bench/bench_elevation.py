"""The input photo's elevation (issue 57, item 5): the elevation prior's error, and what the elevation assumed
does to the one-image 360° reconstruction.

    python bench/bench_elevation.py data/r64-elev --meshes data/sh3d-all [--weights W] [--prior P]
                                    [--elevations 0,30,60] [--objects 20] [--json OUT]

RENDER_ROOT: renders at several elevations (``pc4novis render MESHES data/r64-elev --size 64 --azimuths 8
--elevations 0,15,30,45,60``); its test split's objects (the elevation prior never trained on them), each seen
from azimuth 45 at every ``--elevations`` entry. Per view: the prior's estimate (``recon.symmetry
.resolve_elevation``), and ``reconstruct``'s F-score at 1 % / 2 % against the mesh with the elevation taken as
10° (what pc4novis assumed before), as the prior says, and as it truly is -- each at the true azimuth, so only
the elevation differs. Prints the prior's mean absolute error by true elevation and the F-scores.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data")
    ap.add_argument("--meshes", default=None)
    ap.add_argument("--weights", default=None)
    ap.add_argument("--prior", default=None, help="elevation prior weights (default: the shipped one)")
    ap.add_argument("--elevations", default="0,30,60")
    ap.add_argument("--objects", type=int, default=20, help="the first N test objects (0: all)")
    ap.add_argument("--no-recon", action="store_true", help="the prior's error only")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    import torch

    torch.set_num_threads(2)
    from pc4novis.nvs.data.dataset import load_split, load_view
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.evaluate import _view_index, ground_truth_points
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct
    from pc4novis.recon.symmetry import resolve_elevation

    model = None if a.no_recon else load_model(default_weights(a.weights), "cpu")[0]
    ids = load_split(a.data)["test"]
    ids = ids[:a.objects] if a.objects else ids
    elevations = [float(e) for e in a.elevations.split(",")]
    rows = []
    for n, oid in enumerate(ids):
        f = RenderFolder(os.path.join(a.data, oid))
        gt = None if a.no_recon else ground_truth_points(f, a.meshes)
        for el in elevations:
            i = _view_index(f, 45.0, el)
            rgb, mask, _ = load_view(f, i)
            true_el, az = float(f.elevations[i]), float(f.azimuths[i])
            est = resolve_elevation(rgb, mask, a.prior)
            row = {"object": oid, "elevation": true_el, "estimate": est["elevation"], "source": est["source"]}
            if model is not None:
                for name, e in (("assumed 10", 10.0), ("prior", est["elevation"]), ("true", true_el)):
                    r = reconstruct(model, rgb, mask, ReconOptions(input_azimuth=az, input_elevation=e))
                    m = chamfer_fscore(np.asarray(r.cloud.points), gt)
                    row[name] = {"f1": round(m["fscore@1%"], 4), "f2": round(m["fscore@2%"], 4)}
            rows.append(row)
        print(f"[{n + 1}/{len(ids)}] {oid}", file=sys.stderr, flush=True)
    summary = {}
    for el in elevations:
        rs = [r for r in rows if abs(r["elevation"] - el) < 1e-6]
        s = {"n": len(rs), "prior_mae": round(float(np.mean([abs(r["estimate"] - r["elevation"]) for r in rs])), 2)}
        for name in ("assumed 10", "prior", "true"):
            if rs and name in rs[0]:
                s[name] = {k: round(float(np.mean([r[name][k] for r in rs])), 4) for k in ("f1", "f2")}
        summary[f"{el:g}"] = s
        print(f"elevation {el:4.0f}: " + json.dumps(s))
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, {"data": os.path.abspath(a.data), "summary": summary, "rows": rows})


if __name__ == "__main__":
    main()
