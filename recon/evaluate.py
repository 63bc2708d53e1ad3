"""``evaluate-recon``: reconstructed clouds of held-out rendered objects against their true surface.

For each held-out object and each input view (elevation 10 by default, three
azimuths), rows:
  input view    the input's own predicted-depth cloud;
  360 fused     the orbit of generated views, fused (``reconstruct``);
  K views       K real rendered views (K = 2, 4, 8: the grid views nearest to
                input + j * 360 / K), predicted depth, known poses, fused (``fuse_images``).
The ground truth is the object's mesh, put in the object frame by the
normalisation the renderer recorded in cameras.json, sampled where at least
one render camera sees it. Nothing is fitted per object beyond what the
method does itself (the depth alignment between an orbit's views).
"""

from __future__ import annotations

import os
from dataclasses import replace

import numpy as np
import torch
from scipy.spatial import cKDTree

from pc4novis.nvs.data.dataset import load_split, load_view
from pc4novis.nvs.data.layout import RenderFolder, list_render_folders
from pc4novis.nvs.errors import UserError

from .jobs import ReconEvalJob
from .metrics import chamfer_fscore, visible_surface_samples
from .multiview import fuse_images
from .reconstruct import ReconOptions, reconstruct


def find_mesh(folder: RenderFolder, mesh_dir: str | None) -> str:
    """The object's source mesh: under ``mesh_dir`` (same relative place or file name), else the recorded path."""
    src = folder.cameras.get("source_mesh", "")
    if mesh_dir:
        base = os.path.basename(src)
        for cand in (os.path.join(mesh_dir, folder.object_id, base), os.path.join(mesh_dir, base)):
            if base and os.path.isfile(cand):
                return cand
        for dirpath, _, files in os.walk(mesh_dir):
            if base in files and os.path.basename(dirpath) == folder.object_id:
                return os.path.join(dirpath, base)
        raise UserError(f"mesh of {folder.object_id} ({base or '?'}) not found under {mesh_dir}")
    if src and os.path.isfile(src):
        return src
    raise UserError(f"mesh of {folder.object_id} not found (give --meshes)")


def ground_truth_points(folder: RenderFolder, mesh_dir: str | None, n: int = 30000) -> np.ndarray:
    """Visible-surface samples of the object's mesh in the object frame (M, 3)."""
    from pc4novis.nvs.data.mesh import load_mesh

    mesh = load_mesh(find_mesh(folder, mesh_dir))
    norm = folder.cameras["normalization"]
    R, c, s = np.asarray(norm["rotation"]), np.asarray(norm["center"]), float(norm["scale"])
    v = s * (mesh.vertices @ R.T - c)
    centres = np.linalg.inv(folder.poses)[:, :3, 3]
    return visible_surface_samples(v, mesh.faces, centres, n)


def _view_index(f: RenderFolder, az: float, el: float) -> int:
    d = np.abs((f.azimuths - az + 180) % 360 - 180) + 10 * np.abs(f.elevations - el)
    return int(np.argmin(d))


def _generated_share(points: np.ndarray, raw_points: np.ndarray, raw_view: np.ndarray, gt: np.ndarray,
                     tau: float) -> float:
    """Share of GT points within tau of the cloud whose nearest cloud point came from a generated view."""
    if len(points) == 0 or len(raw_points) == 0:  # a volume's cloud can exist where no pixel was reliable
        return 0.0
    d, j = cKDTree(points).query(gt)
    near = d <= tau
    if not near.any():
        return 0.0
    _, k = cKDTree(raw_points).query(points[j[near]])
    return float((raw_view[k] != 0).mean())


def evaluate_recon(model, data_dir: str, mesh_dir: str | None = None, inputs=(1, 2, 4, 8), objects: str = "test",
                   input_azimuths=(40.0, 160.0, 280.0), input_elevation: float | None = None,
                   opts: ReconOptions | None = None, progress: bool = True) -> dict:
    """Per-row means of Chamfer-L1, precision / recall / F-score at 1 % and 2 %, over objects x input views
    (the views nearest azimuths x ``elevation``, default 10; each reconstructed at its true camera)."""
    from tqdm import tqdm

    elevation = 10.0 if input_elevation is None else input_elevation
    ids = list_render_folders(data_dir) if objects == "all" else (
        load_split(data_dir)["test"] if objects == "test" else [o for o in objects.split(",") if o])
    if not ids:
        raise UserError(f"no objects to evaluate in {data_dir}")
    opts = opts or ReconOptions()
    S = model.cfg.image_size
    rows: dict[str, list[dict]] = {}
    per_object = []
    for oid in tqdm(ids, desc="evaluate-recon", disable=not progress):
        f = RenderFolder(os.path.join(data_dir, oid))
        if tuple(f.cameras["image_size"]) != (S, S):
            raise UserError(f"renders in {data_dir} are {f.cameras['image_size'][0]} px, the model expects {S}")
        gt = ground_truth_points(f, mesh_dir)
        diag = float(np.linalg.norm(gt.max(0) - gt.min(0)))
        for az in input_azimuths:
            i = _view_index(f, az, elevation)
            rgb, mask, _ = load_view(f, i)
            o = replace(opts, input_azimuth=float(f.azimuths[i]), input_elevation=float(f.elevations[i]))
            res = {}
            single = reconstruct(model, rgb, mask, replace(o, input_only=True))
            res["input view"] = chamfer_fscore(np.asarray(single.cloud.points), gt)
            full = reconstruct(model, rgb, mask, o)
            pts = np.asarray(full.cloud.points)
            res["360 fused"] = chamfer_fscore(pts, gt)
            res["360 fused"]["generated_share@2%"] = _generated_share(pts, full.points.points, full.points.view, gt,
                                                                    0.02 * diag)
            for k in inputs:
                if k < 2:
                    continue
                idx = [i] + [_view_index(f, f.azimuths[i] + j * 360.0 / k, f.elevations[i]) for j in range(1, k)]
                views = [load_view(f, j) for j in idx]
                poses = torch.from_numpy(f.poses[idx]).float()
                # as `pc4novis fuse --poses` does: the photos, and view i's generated views where none is near
                try:
                    cloud, _ = fuse_images(model, torch.stack([v[0] for v in views]),
                                           torch.stack([v[1] for v in views]), poses, o, reference=full)
                    pts = np.asarray(cloud.points)
                except UserError:  # a merged cloud that `fuse` refuses (degenerate) counts as an empty one
                    pts = np.zeros((0, 3))
                res[f"{k} views"] = chamfer_fscore(pts, gt)
            for name, m in res.items():
                rows.setdefault(name, []).append(m)
            per_object.append({"object": oid, "view": i, **{n: {"fscore@1%": round(m["fscore@1%"], 4),
                                                                 "chamfer_l1": round(m["chamfer_l1"], 4)}
                                                             for n, m in res.items()}})
    # distances: median (an empty cloud, e.g. a thin chair whose every pixel is unreliable, has inf);
    # shares and F-scores: mean (an empty cloud counts 0)
    dist_keys = ("chamfer_l1", "accuracy", "completeness")
    summary = {name: {k: float(np.median([m[k] for m in ms]) if k in dist_keys else np.mean([m[k] for m in ms]))
                      for k in ms[0]} for name, ms in rows.items()}
    for name in summary:
        summary[name]["n"] = len(rows[name])
        summary[name]["empty"] = int(sum(not np.isfinite(m["chamfer_l1"]) for m in rows[name]))
    return {"data": os.path.abspath(data_dir), "objects": ids, "azimuths": list(input_azimuths), "elevation": elevation,
            "rows": summary, "per_object": per_object}


def format_recon_table(res: dict) -> str:
    cols = ("chamfer_l1", "precision@1%", "recall@1%", "fscore@1%", "fscore@2%")
    lines = [f"{'cloud':12s} " + " ".join(f"{c:>12s}" for c in cols) + f" {'from gen.@2%':>13s} {'n':>4s} {'empty':>5s}"
             + "   (chamfer: median; the rest: means)"]
    for name, r in res["rows"].items():
        g = r.get("generated_share@2%")
        lines.append(f"{name:12s} " + " ".join(f"{r[c]:12.4f}" for c in cols) +
                     f" {('%.3f' % g) if g is not None else '-':>13s} {r['n']:4d} {r.get('empty', 0):5d}")
    return "\n".join(lines)


def evaluate_recon_job(model, job: ReconEvalJob, opts: ReconOptions, weights: str = "", progress: bool = True) -> dict:
    """``evaluate_recon`` of ``job`` (input views at ``opts.input_elevation``); also written to ``job.json`` when set."""
    from pc4novis.nvs.export import atomic_write_json

    res = evaluate_recon(model, job.data_dir, job.meshes, job.inputs, job.objects, input_azimuths=job.input_azimuths,
                         input_elevation=opts.input_elevation, opts=opts, progress=progress)
    res["weights"] = weights
    if job.json:
        atomic_write_json(job.json, res)
    return res
