"""``fuse`` without poses on held-out renders (issue 17's bar: registers >= 4 of 5 objects' 4-view sets).

    python bench/bench_fuse.py data/r64-all [--objects ID,ID,...] [--azimuths 0,90,180,270] [--weights W] [--json OUT]
        [--search-weight L | --flips-only] [--refine-turns D] [--min-fitness F]
        [--no-carve] [--turntable [--azimuth-step DEG]]

For each object (default: the 2 test cars and the first 3 test chairs, sorted), its views at the given
azimuths and elevation 10 go through ``recon.multiview.fuse_images`` with no poses, as ``pc4novis fuse`` runs
them. A set counts as registered when every view is accepted (fitness >= ``--min-fitness``, default as the
CLI's: 0.3, 0.15 with ``--turntable``) and each estimated camera is within 20 degrees of the true one relative to the first view (the first view's
own azimuth is given, as ``fuse --input-azimuth``, so the fused cloud lies in the mesh's frame; the others' are
estimated).
F@2 % against the mesh of that cloud (a refused set counts 0), of the same sets fused with their true poses, and
of the single-image 360° cloud of the first view. ``--flips-only``: the prior's turns, front or back by free
space (the default until 2026-12-18); else the turn search of ``recon.turns`` (the default since).
The first photo's 360° cloud (the reference the others register to, and the single-image row) is carved by its
silhouette as ``reconstruct`` carves it (``--no-carve``: not). Each fused cloud is scored as fused and carved by
every photo's silhouette at its pose (the ``_carved`` keys; ``recon.carve.carve_by_views``).
"""

from __future__ import annotations

import argparse
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _angle_between(Ra, Rb) -> float:
    import numpy as np

    c = (np.trace(Ra.T @ Rb) - 1) / 2
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def bench_object(model, folder, azimuths, elevation, mesh_dir=None, search_weight=None, min_fitness: float | None = None, carve: bool = True, turntable: bool = False,
                 azimuth_step: float | None = None) -> dict:
    import numpy as np
    import torch

    from pc4novis.nvs.data.dataset import load_view
    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.evaluate import _view_index, ground_truth_points
    from pc4novis.recon.jobs import ReconOptions
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.multiview import fuse_images
    from dataclasses import replace

    from pc4novis.nvs.geometry import Camera
    from pc4novis.recon.carve import carve_by_views
    from pc4novis.recon.reconstruct import reconstruct

    idx = [_view_index(folder, a, elevation) for a in azimuths]
    views = [load_view(folder, i) for i in idx]
    rgbs, masks = torch.stack([v[0] for v in views]), torch.stack([v[1] for v in views])
    true = torch.from_numpy(folder.poses[idx]).float()
    opts = ReconOptions(input_elevation=float(folder.elevations[idx[0]]))
    out = {"object": folder.object_id, "views": [float(folder.azimuths[i]) for i in idx]}
    gt = ground_truth_points(folder, mesh_dir)
    # the first view's azimuth given (as `fuse --input-azimuth`): the cloud is in the mesh's frame, F comparable
    given = ReconOptions(**{**opts.__dict__, "input_azimuth": float(folder.azimuths[idx[0]]), "carve": carve})
    # one reference (the first photo's 360° cloud, carved as `reconstruct` carves it) for every row; the fused
    # clouds come uncarved and are scored as they are and carved by the photos' silhouettes at their poses
    single = reconstruct(model, rgbs[0], masks[0], given)
    plain = replace(given, carve=False)
    K = Camera.from_fov(given.fov, rgbs.shape[-1]).K[0]

    def score(cloud, poses, key):
        out[key] = round(chamfer_fscore(np.asarray(cloud.points), gt)["fscore@2%"], 4)
        carved, _ = carve_by_views(cloud, masks, K, torch.as_tensor(poses, dtype=torch.float32))
        out[key + "_carved"] = round(chamfer_fscore(np.asarray(carved.points), gt)["fscore@2%"], 4)

    try:
        cloud, info = fuse_images(model, rgbs, masks, None, plain, min_fitness, reference=single,
                                  search_weight=search_weight,
                                  turntable=(azimuth_step or 0.0) if turntable else None)
        if turntable:
            out["turntable_step"] = info["turntable"]["step"]
        score(cloud, info["poses"], "fscore@2%_estimated_poses")
        est = np.asarray(info["poses"])
        # relative rotations to the first view, estimated vs true
        T = true.numpy()
        errs = [_angle_between(est[k][:3, :3] @ est[0][:3, :3].T, T[k][:3, :3] @ T[0][:3, :3].T)
                for k in range(1, len(idx))]
        out.update(accepted=True, fitness=[v["fitness"] for v in info["views"]], pose_error_deg=[round(e, 1) for e in errs],
                   registered=all(e < 20 for e in errs))
    except UserError as exc:
        out.update(accepted=False, registered=False, error=str(exc))
    try:
        known, _ = fuse_images(model, rgbs, masks, true, plain, reference=single)
        score(known, true, "fscore@2%_known_poses")
    except UserError as exc:  # what `pc4novis fuse --poses` would refuse (a degenerate merged cloud): F = 0
        out["fscore@2%_known_poses"] = out["fscore@2%_known_poses_carved"] = 0.0
        out["known_poses_error"] = str(exc)
    out["fscore@2%_single_360"] = round(chamfer_fscore(np.asarray(single.cloud.points), gt)["fscore@2%"], 4)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root")
    ap.add_argument("--objects", default=None)
    ap.add_argument("--azimuths", default="0,90,180,270")
    ap.add_argument("--elevation", type=float, default=10.0)
    ap.add_argument("--weights", default=None)
    ap.add_argument("--meshes", default=None)
    ap.add_argument("--json", default=None)
    ap.add_argument("--search-weight", type=float, default=None,
                    help="the prior's pull in the turn search (recon.turns; default: SEARCH_WEIGHT, fuse's default)")
    ap.add_argument("--flips-only", action="store_true",
                    help="the prior's turns with front or back chosen by free space (the default until 2026-12-18)")
    ap.add_argument("--refine-turns", type=int, default=None,
                    help="degrees the search's 5-degree answer is refined by in 1-degree steps (default: recon.turns."
                         "REFINE; 0: off)")
    ap.add_argument("--no-carve", action="store_true",
                    help="the first photo's 360° reference uncarved (recon.carve; as before 2026-12-20, third stop)")
    ap.add_argument("--turntable", action="store_true", help="as fuse --turntable: equal turns in the views' order")
    ap.add_argument("--azimuth-step", type=float, default=None, help="with --turntable: the step given")
    ap.add_argument("--min-fitness", type=float, default=None,
                    help="refuse a registration below this fitness (fuse's --min-fitness; default as the CLI's: "
                         "0.3, with --turntable 0.15)")
    a = ap.parse_args()
    import torch

    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.export import atomic_write_json
    from pc4novis.nvs.weights import default_weights, load_model

    torch.set_num_threads(2)
    model = load_model(default_weights(a.weights))[0]
    if a.objects:
        ids = a.objects.split(",")
    else:
        test = sorted(load_split(a.root)["test"])
        cls = {o: RenderFolder(os.path.join(a.root, o)).cameras.get("catalog", {}).get("class") for o in test}
        ids = ([o for o in test if cls[o] == "cars"][:2] + [o for o in test if cls[o] == "chairs"])[:5]
    azimuths = [float(x) for x in a.azimuths.split(",")]
    from pc4novis.recon.turns import SEARCH_WEIGHT

    search = SEARCH_WEIGHT if a.search_weight is None else a.search_weight
    if a.refine_turns is not None:
        from pc4novis.recon import turns

        turns.REFINE = a.refine_turns
    rows = []
    for oid in ids:
        r = bench_object(model, RenderFolder(os.path.join(a.root, oid)), azimuths, a.elevation, a.meshes,
                         None if a.flips_only else search, a.min_fitness, not a.no_carve,
                         a.turntable, a.azimuth_step)
        rows.append(r)
        print(f"{oid:40s} registered {str(r['registered']):5s} pose errors {r.get('pose_error_deg', '-')} "
              f"F@2% known poses {r['fscore@2%_known_poses']:.3f} | estimated "
              f"{r.get('fscore@2%_estimated_poses', 0):.3f} | single image 360 {r['fscore@2%_single_360']:.3f}",
              flush=True)
    n = sum(r["registered"] for r in rows)
    tail = "" if a.no_carve else "_carved"  # the summary: as `fuse` makes the clouds
    better = sum(r["fscore@2%_known_poses" + tail] > r["fscore@2%_single_360"] for r in rows)
    est = [r.get("fscore@2%_estimated_poses" + tail, 0.0) for r in rows]  # a refused set: F = 0, as the CLI makes none
    better_est = sum(e > r["fscore@2%_single_360"] for e, r in zip(est, rows))
    mean = {k: sum(r.get(k, 0.0) for r in rows) / len(rows) for k in
            ("fscore@2%_known_poses", "fscore@2%_known_poses_carved", "fscore@2%_estimated_poses",
             "fscore@2%_estimated_poses_carved")}
    print("mean F@2 %: known poses {:.4f}, carved by the photos {:.4f}; estimated {:.4f}, carved {:.4f}".format(
        *mean.values()))
    print(f"registered {n} of {len(rows)}; as fuse makes them{' (uncarved)' if a.no_carve else ' (carved)'}: with known poses F@2 % beats the single image on {better} of {len(rows)} "
          f"(means {sum(r['fscore@2%_known_poses' + tail] for r in rows) / len(rows):.3f} vs "
          f"{sum(r['fscore@2%_single_360'] for r in rows) / len(rows):.3f}); with estimated poses on {better_est} "
          f"(mean {sum(est) / len(rows):.3f}, refused sets 0)")
    if a.json:
        atomic_write_json(a.json, {"root": a.root, "azimuths": azimuths, "rows": rows, "registered": n, "means": mean,
                                   "reference_carved": not a.no_carve})
    return 0


if __name__ == "__main__":
    sys.exit(main())
