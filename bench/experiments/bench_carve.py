"""The input-silhouette carve of the 360° cloud, its variants on validation objects (R30, docs/experiment-log.md).

    python bench/experiments/bench_carve.py data/r64-all --meshes data/sh3d-all [--every 5] [--azimuths 40] [--weights W]
        [--thresholds 0.5,0.3,0.15,0.05] [--votes 2,3,5] [--mirror-thresholds 0.3,0.1] [--mirror-grow 0,1]
        [--estimate-azimuth] [--json OUT]

Each object of the split's held-out part that is neither a chair nor a car (the validation objects; every
``--every``-th) is reconstructed once per input azimuth with the carve off (``ReconOptions(carve=False)``), and
that one cloud is scored (``chamfer_fscore`` against the mesh, as ``evaluate-recon``) as it is and carved each
way: by the input's mask read at the nearest pixel (> 0.5), read bilinearly above each threshold
(``recon.carve.inside_silhouette``), and by a vote of the generated views' own silhouettes (a point dropped when
it lands outside k of them, each dilated by one pixel; no input carve). Means of F@1 % / F@2 %, precision and
recall at 1 %; Chamfer median. Where no generated view adds a point (a flat sign seen edge-on), nothing is
carved, as in ``reconstruct``.

``--mirror-thresholds`` / ``--mirror-grow`` add the input carve (bilinear > 0.3) and the mirrored input's (R33,
docs/experiment-log.md): a point is also dropped where its mirror across the symmetry plane x = 0 projects onto the input's
background (the input camera mirrored, ``pose @ reflection_matrix()``; the mask grown by k pixels first).
``--estimate-azimuth`` reconstructs as the CLI does (the symmetry plane and azimuth estimated,
``ReconOptions(input_azimuth=None)``), carves in that frame and scores the cloud turned back into the mesh's frame.
"""

from __future__ import annotations

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _outside_votes(points, masks, K, poses):
    import numpy as np
    import torch.nn.functional as F

    from pc4novis.recon.carve import inside_silhouette

    count = np.zeros(len(points), dtype=int)
    for m, T in zip(masks[1:], poses[1:]):
        grown = F.max_pool2d(m[None].float(), 3, 1, 1)[0]
        count += ~inside_silhouette(points, grown, K, T, 0.5, mode="nearest")
    return count


def summarise(rows: dict[str, list[dict]], width: int = 38) -> dict[str, dict]:
    """Per row: means of F@1 % / F@2 %, precision and recall at 1 %, the median Chamfer (printed, returned)."""
    import numpy as np

    out = {}
    for name, ms in rows.items():
        m = {k: float(np.mean([x[k] for x in ms])) for k in ("fscore@1%", "fscore@2%", "precision@1%", "recall@1%")}
        m["chamfer_l1"] = float(np.median([x["chamfer_l1"] for x in ms]))
        out[name] = m
        print(f"  {name:{width}s} F@1 {m['fscore@1%']:.4f}  F@2 {m['fscore@2%']:.4f}  P@1 {m['precision@1%']:.4f}  "
              f"R@1 {m['recall@1%']:.4f}  Chamfer {m['chamfer_l1']:.4f}")
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data")
    p.add_argument("--meshes", required=True)
    p.add_argument("--weights", default=os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
    p.add_argument("--every", type=int, default=5)
    p.add_argument("--azimuths", default="40")
    p.add_argument("--thresholds", default="0.5,0.3,0.15,0.05")
    p.add_argument("--votes", default="2,3,5")
    p.add_argument("--mirror-thresholds", default="")
    p.add_argument("--mirror-grow", default="0")
    p.add_argument("--estimate-azimuth", action="store_true")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--json")
    a = p.parse_args()
    sys.path.insert(0, ROOT)
    from dataclasses import replace

    import numpy as np
    import torch
    import torch.nn.functional as F
    from tqdm import tqdm

    from pc4novis.nvs.data.dataset import load_view, split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import load_model
    from pc4novis.nvs.geometry.camera import invert_pose, pose_from_angles, reflection_matrix
    from pc4novis.recon.carve import THRESHOLD, inside_silhouette
    from pc4novis.recon.evaluate import _view_index, ground_truth_points
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct

    torch.set_num_threads(a.threads)
    ids = split_part(a.data, other_than=("chairs", "cars"))[::a.every]
    model, _ = load_model(a.weights)
    thresholds = [float(t) for t in a.thresholds.split(",") if t]
    votes = [int(k) for k in a.votes.split(",") if k]
    mirror_ts = [float(t) for t in a.mirror_thresholds.split(",") if t]
    grows = [int(k) for k in a.mirror_grow.split(",") if k]
    rows: dict[str, list[dict]] = {}
    for oid in tqdm(ids, desc="bench_carve"):
        f = RenderFolder(os.path.join(a.data, oid))
        gt = ground_truth_points(f, a.meshes)
        for az in (float(x) for x in a.azimuths.split(",")):
            i = _view_index(f, az, 10.0)
            rgb, mask, _ = load_view(f, i)
            az_true, el = float(f.azimuths[i]), float(f.elevations[i])
            r = reconstruct(model, rgb, mask, ReconOptions(input_azimuth=None if a.estimate_azimuth else az_true,
                                                           input_elevation=el, carve=False))
            pts, ob = np.asarray(r.cloud.points), r.orbit
            # the mesh's frame: the same camera coordinates under the true pose
            to_true = (invert_pose(pose_from_angles(az_true, el).double())[0] @ ob.poses[0].double()).numpy()
            pts_true = pts @ to_true[:3, :3].T + to_true[:3, 3]
            if not (r.points.view != 0).any():  # no generated view added a point: reconstruct carves nothing
                ob = replace(ob, masks=torch.ones_like(ob.masks))
            keeps = {"no carve": np.ones(len(pts), bool),
                     "input mask, nearest pixel": inside_silhouette(pts, ob.masks[0], ob.K, ob.poses[0], 0.5,
                                                                    mode="nearest")}
            for t in thresholds:
                keeps[f"input mask, bilinear > {t:g}"] = inside_silhouette(pts, ob.masks[0], ob.K, ob.poses[0], t)
            if votes:
                out = _outside_votes(pts, ob.masks, ob.K, ob.poses)
                for k in votes:
                    keeps[f"generated silhouettes, outside >= {k}"] = out < k
            if mirror_ts:  # the shipped carve and the mirrored input's
                base = inside_silhouette(pts, ob.masks[0], ob.K, ob.poses[0])
                mirrored_pose = ob.poses[0].double() @ reflection_matrix(dtype=torch.float64)
                for g in grows:
                    m = F.max_pool2d(ob.masks[0][None].float(), 2 * g + 1, 1, g)[0] if g else ob.masks[0]
                    for t in mirror_ts:
                        keeps[f"input > {THRESHOLD:g} + mirrored > {t:g}, grown {g}"] = base & inside_silhouette(
                            pts, m, ob.K, mirrored_pose, t)
            for name, keep in keeps.items():
                rows.setdefault(name, []).append(chamfer_fscore(pts_true[keep], gt))
    print(f"{len(ids)} objects x {len(a.azimuths.split(','))} azimuths; means (Chamfer: median)")
    res = {"weights": a.weights, "objects": ids, "azimuths": a.azimuths, "rows": summarise(rows)}
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, res)


if __name__ == "__main__":
    main()
