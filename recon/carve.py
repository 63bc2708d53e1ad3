"""Carve a reconstruction by the input's silhouette: what the input camera sees as background is empty.

The object lies inside the cone of the input's mask (a visual hull of one view). The generated views' depth puts
some points outside it (a far side drawn too wide, a blurred leg); the input camera proves them wrong, so the
360° cloud drops every point whose projection into the input view lands on background. The mask is read
bilinearly at the projected sub-pixel position, so a point on the silhouette's edge is kept. Chosen on
validation (R30, docs/experiment-log.md: "The 360° cloud carved by the input's silhouette"): the generated views' own
silhouettes, voted, and the input's free space in front of its depth did not help. ``fuse`` carves by every
photo's silhouette at its pose (``carve_by_views``; R31, docs/experiment-log.md: "The photos' visual hull").
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from pc4novis.nvs.geometry import project, transform_points

THRESHOLD = 0.3  # the bilinear mask value below which a projected point is background (R30: .5 drops edge points)


def inside_silhouette(points: np.ndarray, mask: torch.Tensor, K: torch.Tensor, pose: torch.Tensor,
                      threshold: float = THRESHOLD, mode: str = "bilinear") -> np.ndarray:
    """Which points project onto the mask's object (value > ``threshold``, read ``bilinear`` or ``nearest``),
    in front of the camera.

    Args:
        points: (N, 3) object-frame points.
        mask: (1, H, W) in [0, 1]; pixel (u, v) is the centre of column u, row v (``project``'s convention).
        K: (3, 3); pose: (4, 4) world-to-camera (docs/camera.md).
    Returns:
        (N,) bool.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if mask.dim() != 3 or mask.shape[0] != 1:
        raise ValueError(f"mask must be (1, H, W), got {tuple(mask.shape)}")
    if not len(pts):
        return np.zeros(0, dtype=bool)
    H, W = mask.shape[-2:]
    cam = transform_points(pose.double()[None], torch.from_numpy(pts)[None])[0]
    uv, z = project(cam[None], K.double())
    grid = torch.stack([(uv[0, :, 0] + 0.5) / W * 2 - 1, (uv[0, :, 1] + 0.5) / H * 2 - 1], -1).float()
    value = F.grid_sample(mask[None].float(), grid[None, None], mode=mode, padding_mode="zeros",
                          align_corners=False)[0, 0, 0]
    return ((value > threshold) & (z[0] > 0)).numpy()


def carve_cloud(cloud, mask: torch.Tensor, K: torch.Tensor, pose: torch.Tensor, threshold: float = THRESHOLD):
    """``cloud`` (an Open3D point cloud) without its points outside the silhouette; (carved cloud, points dropped)."""
    return carve_by_views(cloud, mask[None], K, pose[None], threshold)


def carve_by_views(cloud, masks: torch.Tensor, K: torch.Tensor, poses: torch.Tensor, threshold: float = THRESHOLD):
    """``cloud`` without the points outside any of V views' silhouettes (their visual hull); masks (V, 1, H, W),
    poses (V, 4, 4). Returns (carved cloud, points dropped)."""
    pts = np.asarray(cloud.points)
    keep = np.ones(len(pts), dtype=bool)
    for m, T in zip(masks, poses):
        keep &= inside_silhouette(pts, m, K, T, threshold)
    if keep.all():
        return cloud, 0
    return cloud.select_by_index(np.flatnonzero(keep).tolist()), int((~keep).sum())
