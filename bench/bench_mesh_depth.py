"""The meshers against the truth and the clock (issue 59: the time of ``reconstruct --mesh``): Poisson at each
octree depth, and the fusion volume's own surface (``--mesh tsdf``).

    python bench/bench_mesh_depth.py data/r64-all --meshes data/sh3d-all [--objects val|chairs|IDS] [--every 15]
        [--offset 0] [--depths 6,7,8] [--no-tsdf] [--threads 2] [--json OUT]

Each object's cloud is made once, as ``reconstruct`` makes it from its view at azimuth 40, elevation 10, with the
shipped model; then meshed by ``recon.mesh.poisson`` at each depth and by ``recon.mesh.tsdf`` (the views' volume
integrated again, marching cubes, carved as the cloud). The mesh's surface (30 000 samples) is scored against the
mesh's ground truth like the cloud (``recon.metrics.chamfer_fscore``: F@1 %, F@2 %, Chamfer), beside the cloud
itself; the time is the mesher's own (Poisson plus the trimming; the volume, its surface and the carve), median over
objects. ``--objects val``: every ``--every``-th of the validation objects (data/r64-all's test split, neither chairs
nor cars) from the ``--offset``-th; ``chairs``: the test chairs.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("data_dir")
    ap.add_argument("--meshes", required=True)
    ap.add_argument("--objects", default="val")
    ap.add_argument("--every", type=int, default=15)
    ap.add_argument("--offset", type=int, default=0)
    ap.add_argument("--no-tsdf", action="store_true", help="Poisson only")
    ap.add_argument("--depths", default="6,7,8")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()

    import numpy as np
    import torch
    import trimesh

    from pc4novis.nvs.data.dataset import split_part
    from pc4novis.nvs.data.dataset import load_view
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.evaluate import _view_index, ground_truth_points
    from pc4novis.recon.jobs import ReconOptions
    from pc4novis.recon.mesh import poisson, tsdf
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.reconstruct import reconstruct

    torch.set_num_threads(a.threads)
    ids = (split_part(a.data_dir, other_than=("chairs", "cars"))[a.offset::a.every] if a.objects == "val"
           else split_part(a.data_dir, only=("chairs",)) if a.objects == "chairs" else a.objects.split(","))
    depths = [int(d) for d in a.depths.split(",")]
    model, _ = load_model(default_weights(), "cpu")
    rows: dict = {"cloud": []} | {f"poisson depth {d}": [] for d in depths} | ({} if a.no_tsdf else {"tsdf": []})
    for oid in ids:
        f = RenderFolder(os.path.join(a.data_dir, oid))
        gt = ground_truth_points(f, a.meshes)
        i = _view_index(f, 40.0, 10.0)
        rgb, mask, _ = load_view(f, i)
        opts = ReconOptions(input_azimuth=float(f.azimuths[i]), input_elevation=float(f.elevations[i]))
        rec = reconstruct(model, rgb, mask, opts)
        cloud = rec.cloud
        rows["cloud"].append(chamfer_fscore(np.asarray(cloud.points), gt))
        meshers = [(f"poisson depth {d}", lambda d=d: poisson(cloud, octree_depth=d)) for d in depths]
        if not a.no_tsdf:
            meshers.append(("tsdf", lambda: tsdf(cloud, fusion=rec.fusion, voxel=opts.voxel)))
        for name, mesher in meshers:
            t = time.perf_counter()
            m = mesher()
            dt = time.perf_counter() - t
            pts, _ = trimesh.sample.sample_surface(m, 30000, seed=0)
            rows[name].append({**chamfer_fscore(np.asarray(pts), gt), "seconds": dt, "faces": len(m.faces)})
        print(oid, " ".join(f"{k}: {v[-1]['fscore@1%']:.3f}/{v[-1]['fscore@2%']:.3f}" for k, v in rows.items()),
              flush=True)
    out = {"objects": ids, "rows": {}}
    print(f"{'':18s} {'F@1 %':>6s} {'F@2 %':>6s} {'Chamfer':>8s} {'faces':>7s} {'s (median)':>10s}")
    for k, v in rows.items():
        r = {m: float(np.mean([x[m] for x in v])) for m in ("fscore@1%", "fscore@2%", "chamfer_l1")}
        if "seconds" in v[0]:
            r["seconds_median"] = statistics.median(x["seconds"] for x in v)
            r["faces_median"] = statistics.median(x["faces"] for x in v)
        out["rows"][k] = r
        print(f"{k:18s} {r['fscore@1%']:6.3f} {r['fscore@2%']:6.3f} {r['chamfer_l1']:8.4f} {r.get('faces_median', 0):7.0f} "
              f"{r.get('seconds_median', 0):10.2f}")
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
