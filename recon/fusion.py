"""Back-project per-view depth into the object frame and fuse the partial clouds with Open3D.

Conventions: docs/camera.md (object frame, world-to-camera poses, z-depth).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d
import torch
import torch.nn.functional as F

from nvs.geometry import invert_pose, transform_points, unproject


@dataclass
class ViewPoints:
    """Points of one or more views in the object frame.

    points, colors: (M, 3); view: (M,) index of the view each point came from;
    centres: (V, 3) camera centres (for orienting normals).
    """

    points: np.ndarray
    colors: np.ndarray
    view: np.ndarray
    centres: np.ndarray


def reliable_mask(depth: torch.Tensor, mask: torch.Tensor, max_jump: float = 0.04, erode: int = 1) -> torch.Tensor:
    """Foreground pixels away from depth discontinuities and the silhouette.

    A pixel is dropped when its 3x3 neighbourhood spans more than ``max_jump``
    (object units) of depth, or when it is within ``erode`` pixels of the
    background: such pixels mix surfaces and fly off the object when
    back-projected.

    Args:
        depth, mask: (B, 1, H, W).
    Returns:
        (B, 1, H, W) bool.
    """
    fg = (mask > 0.5) & (depth > 0)
    big = depth.masked_fill(~fg, float("inf"))
    small = depth.masked_fill(~fg, float("-inf"))
    dmax = F.max_pool2d(small, 3, 1, 1)
    dmin = -F.max_pool2d(-big, 3, 1, 1)
    ok = fg & ((dmax - depth) <= max_jump) & ((depth - dmin) <= max_jump)
    if erode > 0:
        k = 2 * erode + 1
        ok = ok & (-F.max_pool2d(-fg.float(), k, 1, erode) > 0.5)
    return ok


def backproject_views(rgb: torch.Tensor, depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor,
                      poses: torch.Tensor, max_jump: float = 0.04, erode: int = 1) -> ViewPoints:
    """Reliable foreground pixels of V views as one object-frame cloud.

    Args:
        rgb: (V, 3, H, W) in 0..1; depth, mask: (V, 1, H, W); K: (3, 3); poses: (V, 4, 4) world-to-camera.
    """
    ok = reliable_mask(depth, mask, max_jump, erode)[:, 0]
    P = transform_points(invert_pose(poses), unproject(depth, K))  # (V, H, W, 3)
    V = rgb.shape[0]
    view = torch.arange(V).view(V, 1, 1).expand_as(ok)
    cols = rgb.permute(0, 2, 3, 1)
    centres = invert_pose(poses)[:, :3, 3]
    return ViewPoints(P[ok].double().numpy(), cols[ok].double().numpy().clip(0, 1), view[ok].numpy(),
                      centres.double().numpy())


def fuse(vp: ViewPoints, voxel: float = 0.01, nb_neighbors: int = 20, std_ratio: float = 2.0,
         normal_radius: float | None = None) -> o3d.geometry.PointCloud:
    """Merge, voxel down-sample, remove statistical outliers, estimate normals facing the cameras.

    Normals are estimated on the full cloud (PCA over neighbours) and each
    flipped towards the camera of the view its point came from, then
    averaged by the voxel down-sampling.

    Args:
        voxel: voxel size in object units (the object spans 2 across its diagonal).
    Returns:
        an Open3D point cloud with colours and unit normals.
    """
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(vp.points))
    pc.colors = o3d.utility.Vector3dVector(vp.colors)
    if len(vp.points) == 0:
        return pc
    radius = normal_radius or 3.0 * voxel
    pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius, max_nn=30))
    n = np.asarray(pc.normals)
    to_cam = vp.centres[vp.view] - vp.points
    flip = (n * to_cam).sum(1) < 0
    n[flip] *= -1
    pc.normals = o3d.utility.Vector3dVector(n)
    pc = pc.voxel_down_sample(voxel)
    if len(pc.points) > nb_neighbors:
        pc, _ = pc.remove_statistical_outlier(nb_neighbors=nb_neighbors, std_ratio=std_ratio)
    pc.normalize_normals()
    return pc
