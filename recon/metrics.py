"""Point-cloud accuracy against a ground-truth surface: Chamfer-L1 and F-score."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def chamfer_fscore(pred: np.ndarray, gt: np.ndarray, thresholds=(0.01, 0.02)) -> dict:
    """Compare a predicted cloud with points sampled on the true surface.

    Distances are Euclidean, in the units of the clouds; thresholds are
    fractions of the ground truth's bounding-box diagonal.

    Args:
        pred: (N, 3); gt: (M, 3).
    Returns:
        {"chamfer_l1": (mean pred->gt + mean gt->pred) / 2, "accuracy": mean pred->gt,
         "completeness": mean gt->pred, "diagonal": ..., and per threshold t:
         "precision@t", "recall@t", "fscore@t"} with t written as e.g. "1%".
    """
    pred = np.asarray(pred, np.float64).reshape(-1, 3)
    gt = np.asarray(gt, np.float64).reshape(-1, 3)
    if len(gt) == 0:
        raise ValueError("ground-truth cloud is empty")
    diag = float(np.linalg.norm(gt.max(0) - gt.min(0)))
    if len(pred) == 0:
        out = {"chamfer_l1": float("inf"), "accuracy": float("inf"), "completeness": float("inf"), "diagonal": diag}
        for t in thresholds:
            key = f"{t * 100:g}%"
            out.update({f"precision@{key}": 0.0, f"recall@{key}": 0.0, f"fscore@{key}": 0.0})
        return out
    d_pg, _ = cKDTree(gt).query(pred)
    d_gp, _ = cKDTree(pred).query(gt)
    out = {"accuracy": float(d_pg.mean()), "completeness": float(d_gp.mean()), "diagonal": diag}
    out["chamfer_l1"] = (out["accuracy"] + out["completeness"]) / 2
    for t in thresholds:
        tau = t * diag
        p = float((d_pg <= tau).mean())
        r = float((d_gp <= tau).mean())
        key = f"{t * 100:g}%"
        out.update({f"precision@{key}": p, f"recall@{key}": r, f"fscore@{key}": 2 * p * r / (p + r) if p + r > 0 else 0.0})
    return out


def visible_surface_samples(vertices: np.ndarray, faces: np.ndarray, centres: np.ndarray, n: int = 100000,
                            seed: int = 0) -> np.ndarray:
    """Area-weighted surface samples that at least one camera centre sees (no occluder on the segment).

    Meshes with interiors (a car's seats, a chair's hidden struts) would
    otherwise count surface no view can ever reconstruct against recall.

    Args:
        vertices (V, 3), faces (F, 3), centres (C, 3) camera centres, all in one frame.
    Returns:
        (m, 3), m <= n.
    """
    import open3d as o3d

    from pc4novis.nvs.data.mesh import sample_triangles

    pts = sample_triangles(vertices, faces, n, seed)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)), o3d.core.Tensor(faces.astype(np.uint32)))
    seen = np.zeros(len(pts), bool)
    for c in np.asarray(centres, np.float64):
        d = pts - c
        dist = np.linalg.norm(d, axis=1)
        rays = np.concatenate([np.broadcast_to(c, d.shape), d / dist[:, None]], 1).astype(np.float32)
        t = scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
        seen |= t >= dist - 1e-3 * max(1.0, float(dist.max()))
    return pts[seen]
