"""Issue 59: the fused cloud's normals from the TSDF volume's own gradient instead of a k-d tree fit (an experiment).

    python bench/experiments/tsdf_normals.py data/r64-all --meshes data/sh3d-all [--every 15] [--offset 0]

``fuse_tsdf`` extracts the volume's zero crossing, which Open3D returns with normals (the TSDF's gradient, pointing
from behind the surface to in front of it), then fits new ones (``estimate_normals``, 30 neighbours within 3
voxels) and turns them away from the object's centre (wrong in concave places: a seat's underside, a bowl's
inside). For every ``--every``-th validation object (data/r64-all's test split, neither chairs nor cars), its cloud
made as ``reconstruct`` makes it from its view at azimuth 40, elevation 10, is meshed by Poisson (depth 8, the
default) once with each set of normals; each mesh's surface (30 000 samples) is scored against the truth (F@1 %,
F@2 %, Chamfer); printed with the two sets' mean angle and the fit's time.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("data_dir")
    ap.add_argument("--meshes", required=True)
    ap.add_argument("--every", type=int, default=15)
    ap.add_argument("--offset", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()

    import numpy as np
    import open3d as o3d
    import torch
    import trimesh

    from pc4novis.nvs.data.dataset import load_view, split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.evaluate import _view_index, ground_truth_points
    from pc4novis.recon.fusion import _views_volume
    from pc4novis.recon.jobs import ReconOptions
    from pc4novis.recon.mesh import poisson
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.reconstruct import reconstruct

    torch.set_num_threads(a.threads)
    ids = split_part(a.data_dir, other_than=("chairs", "cars"))[a.offset::a.every]
    model, _ = load_model(default_weights(), "cpu")
    rows: dict = {"fitted (shipped)": [], "tsdf gradient": []}
    angles, fit_s = [], []
    for oid in ids:
        f = RenderFolder(os.path.join(a.data_dir, oid))
        gt = ground_truth_points(f, a.meshes)
        i = _view_index(f, 40.0, 10.0)
        rgb, mask, _ = load_view(f, i)
        opts = ReconOptions(input_azimuth=float(f.azimuths[i]), input_elevation=float(f.elevations[i]))
        rec = reconstruct(model, rgb, mask, opts)
        fitted = rec.cloud
        vol = _views_volume(rec.fusion, opts.voxel).extract_point_cloud()
        t = time.perf_counter()
        refit = o3d.geometry.PointCloud(vol)
        refit.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=3 * opts.voxel, max_nn=30))
        refit.orient_normals_towards_camera_location(np.zeros(3))
        fit_s.append(time.perf_counter() - t)
        # the shipped cloud may be carved: each of its points takes the volume's normal at the nearest volume point
        tree = o3d.geometry.KDTreeFlann(vol)
        nearest = np.array([tree.search_knn_vector_3d(p, 1)[1][0] for p in np.asarray(fitted.points)])
        grad = np.asarray(vol.normals)[nearest]
        grad = grad / np.maximum(np.linalg.norm(grad, axis=1, keepdims=True), 1e-12)
        mine = o3d.geometry.PointCloud(fitted)
        mine.normals = o3d.utility.Vector3dVector(grad)
        cos = np.clip((grad * np.asarray(fitted.normals)).sum(1), -1, 1)
        angles.append(float(np.degrees(np.arccos(cos)).mean()))
        for name, cloud in (("fitted (shipped)", fitted), ("tsdf gradient", mine)):
            m = poisson(cloud, octree_depth=8)
            pts, _ = trimesh.sample.sample_surface(m, 30000, seed=0)
            rows[name].append(chamfer_fscore(np.asarray(pts), gt))
        print(oid, " ".join(f"{k}: {v[-1]['fscore@1%']:.3f}/{v[-1]['fscore@2%']:.3f}" for k, v in rows.items()),
              f"angle {angles[-1]:.1f}", flush=True)
    for k, v in rows.items():
        print(f"{k:18s} F@1 % {np.mean([x['fscore@1%'] for x in v]):.4f}  F@2 % "
              f"{np.mean([x['fscore@2%'] for x in v]):.4f}  Chamfer {np.mean([x['chamfer_l1'] for x in v]):.4f}")
    print(f"mean angle between the two {np.mean(angles):.1f} deg; the fit's median time {np.median(fit_s):.3f} s")


if __name__ == "__main__":
    main()
