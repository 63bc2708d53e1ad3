"""The TSDF volume's knobs with the carve on, on validation objects (R36, docs/experiment-log.md: "Measured, not shipped").

    python bench/experiments/bench_fusion_weights.py data/r64-all --meshes data/sh3d-all [--every 5] [--input-weights 6,3,12]
        [--truncs 3,5] [--near-weight 2] [--ring 6,12] [--keep-every 2:6,2:3,3:4]

Each object of the split's held-out part that is neither a chair nor a car (every ``--every``-th; input azimuth 40,
the true azimuth, as ``evaluate-recon``) is reconstructed once per variant with the shipped options, but with the
input view integrated ``w`` times in the volume (``--input-weights``; the shipped weight is 6 for an 18-view orbit,
``FusionInput.view_weights``), the truncation at ``t`` voxels (``--truncs``; shipped 4), or the generated views
within 60° of the input at weight ``--near-weight``, or (``--ring``, total weights) the input's mask integrated once
and its interior (the mask eroded by one pixel) the remaining times: its silhouette pixels at weight 1 (R39), or
(``--keep-every k:w``) the input at weight w and only every k-th generated view (R41). Means
of F@1 % / F@2 %, precision and recall at 1 %; Chamfer median (``chamfer_fscore`` against the mesh). The variants
are made by wrapping ``recon.fusion``'s functions in this process only.
"""

from __future__ import annotations

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data")
    p.add_argument("--meshes", required=True)
    p.add_argument("--weights", default=os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
    p.add_argument("--every", type=int, default=5)
    p.add_argument("--input-weights", default="6,3,12", help="the first is the reference row")
    p.add_argument("--truncs", default="3,5")
    p.add_argument("--near-weight", type=int, default=2, help="0: no such row")
    p.add_argument("--ring", default="", help="total input weights with the silhouette ring at 1, e.g. 6,12")
    p.add_argument("--keep-every", default="", help="k:w pairs: every k-th generated view alone, the input at w")
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    sys.path.insert(0, ROOT)
    import numpy as np
    import torch
    import torch.nn.functional as F
    from tqdm import tqdm

    import pc4novis.recon.fusion as FU
    from bench.experiments.bench_carve import summarise
    from pc4novis.nvs.geometry import invert_pose
    from pc4novis.nvs.data.dataset import load_view, split_part
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import load_model
    from pc4novis.recon.evaluate import _view_index, ground_truth_points
    from pc4novis.recon.metrics import chamfer_fscore
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct

    tsdf_fuse, view_weights, cfg = FU.tsdf_fuse, FU.FusionInput.view_weights, {}

    def tsdf(rgb, depth, mask, K, poses, **kw):
        if cfg.get("trunc"):
            kw["trunc"] = cfg["trunc"] * kw.get("voxel", 0.01)
        if cfg.get("every"):  # the input and every k-th generated view (orbit order: view v at v x 360 / 18 degrees)
            keep = [v for v in range(len(poses)) if v % cfg["every"] == 0]
            rgb, depth, mask, poses = rgb[keep], depth[keep], mask[keep], poses[keep]
            kw["weights"] = [cfg["input"]] + [1] * (len(keep) - 1)
        if cfg.get("ring"):  # view 0 twice: its whole mask at weight 1, its interior at the rest
            inner = -F.max_pool2d(-mask[:1].float(), 3, 1, 1)
            rgb, depth, poses = torch.cat([rgb[:1], rgb]), torch.cat([depth[:1], depth]), torch.cat([poses[:1], poses])
            mask = torch.cat([mask[:1], inner, mask[1:]])
            kw["weights"] = [1, cfg["ring"] - 1] + list(kw["weights"][1:])
        return tsdf_fuse(rgb, depth, mask, K, poses, **kw)

    def weights(self):
        w = view_weights(self)
        if cfg.get("input"):
            w[0] = cfg["input"]
        if cfg.get("near"):
            c = F.normalize(invert_pose(self.poses.double())[:, :3, 3], dim=1)  # camera directions
            ang = torch.rad2deg(torch.arccos((c @ c[0]).clamp(-1, 1)))
            w = [cfg["near"] if v >= self.real and ang[v] <= 60 else x for v, x in enumerate(w)]
        return w

    FU.tsdf_fuse, FU.FusionInput.view_weights = tsdf, weights
    variants = {f"input weight {w}": {"input": int(w)} for w in a.input_weights.split(",") if w}
    variants.update({f"truncation {t} voxels": {"trunc": float(t)} for t in a.truncs.split(",") if t})
    variants.update({f"input weight {w}, its silhouette ring at 1": {"ring": int(w)} for w in a.ring.split(",") if w})
    for kw_ in (x for x in a.keep_every.split(",") if x):
        k, w = (int(v) for v in kw_.split(":"))
        variants[f"every {k}. generated view, input weight {w}"] = {"every": k, "input": w}
    if a.near_weight:
        variants[f"generated views within 60° at weight {a.near_weight}"] = {"near": a.near_weight}
    torch.set_num_threads(a.threads)
    ids = split_part(a.data, other_than=("chairs", "cars"))[::a.every]
    model, _ = load_model(a.weights)
    rows: dict[str, list[dict]] = {}
    for oid in tqdm(ids, desc="bench_fusion_weights"):
        f = RenderFolder(os.path.join(a.data, oid))
        gt = ground_truth_points(f, a.meshes)
        i = _view_index(f, 40.0, 10.0)
        rgb, mask, _ = load_view(f, i)
        for name, c in variants.items():
            cfg.clear()
            cfg.update(c)
            r = reconstruct(model, rgb, mask, ReconOptions(input_azimuth=float(f.azimuths[i]),
                                                           input_elevation=float(f.elevations[i])))
            rows.setdefault(name, []).append(chamfer_fscore(np.asarray(r.cloud.points), gt))
    print(f"{len(ids)} objects, input azimuth 40; means (Chamfer: median)")
    summarise(rows, 40)


if __name__ == "__main__":
    main()
