"""Back-project per-view depth into the object frame and fuse the partial clouds with Open3D.

Conventions: docs/camera.md (object frame, world-to-camera poses, z-depth).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import open3d as o3d
import torch
import torch.nn.functional as F

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.geometry import invert_pose, transform_points, unproject

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)  # Open3D's C++ warnings are noise here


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


def cloud_depth(points: torch.Tensor, pose: torch.Tensor, K: torch.Tensor, height: int, width: int) -> torch.Tensor:
    """Z-buffer depth (H, W) of object-frame points (N, 3) seen from ``pose`` (4, 4); 0 where none lands."""
    from pc4novis.nvs.geometry import splat

    if len(points) == 0:
        return torch.zeros(height, width)
    pc = transform_points(pose[None], points[None].to(pose.dtype))
    s = splat(pc, torch.zeros(1, pc.shape[1], 1, dtype=pc.dtype), K.to(pc.dtype), height, width)
    return s.depth[0, 0]


def front_surface(ref: torch.Tensor, tol: float = 0.05) -> torch.Tensor:
    """Drop splatted pixels that see through gaps to a farther surface: (H, W) -> (H, W), 0 where dropped.

    A sparse cloud lets back-surface points land between front-surface ones;
    such a pixel is much deeper than the nearest depth in its 3x3 neighbourhood.
    """
    big = torch.where(ref > 0, ref, torch.full_like(ref, float("inf")))
    near = -F.max_pool2d(-big[None, None], 3, 1, 1)[0, 0]
    return torch.where((ref > 0) & (ref <= near + tol), ref, torch.zeros_like(ref))


def align_depth(depth: torch.Tensor, mask: torch.Tensor, ref: torch.Tensor, min_overlap: int = 20,
                scale_range: tuple[float, float] = (0.8, 1.25), trim: float = 3.0) -> tuple[float, float, int]:
    """Scale and shift (s, b) with s * depth + b ~ ref on overlapping pixels.

    Robust in two steps: the scale from the median depth ratio, then least
    squares for (s, b) on the pixels within ``trim`` MADs of that fit
    (surfaces the cloud hides behind its own front stay out). Over an object's
    small depth range s and b are nearly confounded, so the shift is only
    kept when the inliers span enough depth (> 0.1) to tell them apart.

    Args:
        depth, mask, ref: (H, W); ref = 0 where the cloud so far has nothing.
    Returns:
        (s, b, overlap pixels); (1, 0, n) when the overlap is under ``min_overlap``
        or the fit leaves ``scale_range`` (too little evidence to move a view).
    """
    ref = front_surface(ref)
    ok = (mask > 0.5) & (depth > 0) & (ref > 0)
    n = int(ok.sum())
    if n < min_overlap:
        return 1.0, 0.0, n
    x, y = depth[ok].double(), ref[ok].double()
    s, b = float((y / x).median()), 0.0
    r = (s * x - y).abs()
    keep = r <= trim * max(1.4826 * float(r.median()), 1e-4)
    if int(keep.sum()) >= min_overlap and float(x[keep].std()) > 0.1:
        A = torch.stack([x[keep], torch.ones_like(x[keep])], 1)
        sol = torch.linalg.lstsq(A, y[keep, None]).solution[:, 0]
        s, b = float(sol[0]), float(sol[1])
    elif int(keep.sum()) >= min_overlap:
        s = float((y[keep] / x[keep]).median())
    if not (scale_range[0] <= s <= scale_range[1]):
        return 1.0, 0.0, n
    return s, b, n


def input_colours(points: np.ndarray, colors: np.ndarray, rgb: torch.Tensor, depth: torch.Tensor, mask: torch.Tensor,
                  K: torch.Tensor, pose: torch.Tensor, tol: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """Give points that the input view sees the input's colour (the real pixels win over generated ones).

    A point is seen when it projects inside the input's mask and its depth
    there agrees with the input depth within ``tol`` (object units).

    Args:
        points (M, 3), colors (M, 3); rgb (3, H, W); depth, mask (1, H, W); K (3, 3); pose (4, 4).
    Returns:
        (new colours (M, 3), seen (M,) bool).
    """
    from pc4novis.nvs.geometry import project

    H, W = depth.shape[-2:]
    P = torch.from_numpy(points).double()
    pc = transform_points(pose.double()[None], P[None])[0]
    uv, z = project(pc[None], K.double())
    u = uv[0, :, 0].round().long()
    v = uv[0, :, 1].round().long()
    inside = (u >= 0) & (u < W) & (v >= 0) & (v < H) & (z[0] > 0)
    uc, vc = u.clamp(0, W - 1), v.clamp(0, H - 1)
    d = depth[0, vc, uc].double()
    seen = inside & (mask[0, vc, uc] > 0.5) & (d > 0) & ((z[0] - d).abs() < tol)
    out = colors.copy()
    s = seen.numpy()
    out[s] = rgb[:, vc[seen], uc[seen]].T.double().numpy()
    return out, s


def tsdf_fuse(rgb: torch.Tensor, depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, poses: torch.Tensor,
              voxel: float = 0.01, trunc: float | None = None, bounds: np.ndarray | None = None,
              max_resolution: int = 512, weights: list[int] | None = None) -> o3d.geometry.PointCloud:
    """TSDF fusion of V RGB-D views (``tsdf_volume``); returns the extracted surface points (empty when no view
    has a valid pixel)."""
    vol = tsdf_volume(rgb, depth, mask, K, poses, voxel, trunc, bounds, max_resolution, weights)
    return o3d.geometry.PointCloud() if vol is None else vol.extract_point_cloud()


def tsdf_volume(rgb: torch.Tensor, depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, poses: torch.Tensor,
                voxel: float = 0.01, trunc: float | None = None, bounds: np.ndarray | None = None,
                max_resolution: int = 512, weights: list[int] | None = None):
    """The TSDF volume of V RGB-D views (Open3D ``UniformTSDFVolume``), or None when no view has a valid pixel.

    Each view's masked depth is integrated into a cube of ``voxel``-sized cells over ``bounds`` (default: the
    back-projected pixels' box), so noisy depths of the same surface are averaged, not stacked. Open3D's
    ``ScalableTSDFVolume`` integrates nothing with this version (0.20; a one-plane test gives no voxel), so the
    uniform volume is used; it is sized to the object, not to the scene.

    Args:
        rgb (V, 3, H, W); depth, mask (V, 1, H, W); K (3, 3); poses (V, 4, 4) world-to-camera;
        trunc: truncation distance (default 4 voxels); bounds: (2, 3) min / max corner in the object frame;
        weights: V integer weights (default 1 each): a view of weight w is integrated w times (Open3D's volume
        takes no weight).
    Returns:
        the integrated volume (its ``extract_point_cloud``: the zero-crossing points with colours;
        ``extract_triangle_mesh``: the same surface as triangles), or None.
    """
    V, _, H, W = rgb.shape
    d = (depth * (mask > 0.5)).float()
    if bounds is None:
        ok = d[:, 0] > 0
        if not ok.any():
            return None
        P = transform_points(invert_pose(poses.float()), unproject(d, K.float()))[ok]
        bounds = np.stack([P.min(0).values.numpy(), P.max(0).values.numpy()])
    lo, hi = np.asarray(bounds, np.float64)
    trunc = trunc or 4 * voxel
    margin = trunc + 2 * voxel  # the truncation band round the outermost surface stays inside the volume
    res = int(np.ceil((float((hi - lo).max()) + 2 * margin) / voxel))
    if res > max_resolution:
        raise UserError(f"a TSDF of voxel {voxel:g} over this object needs {res}^3 cells (at most "
                        f"{max_resolution}^3); use a larger --voxel")
    vol = o3d.pipelines.integration.UniformTSDFVolume(
        length=res * voxel, resolution=res, sdf_trunc=trunc,
        color_type=o3d.pipelines.integration.TSDFVolumeColorType.RGB8, origin=lo - margin)
    Kn = K.double().numpy()
    intr = o3d.camera.PinholeCameraIntrinsic(W, H, Kn[0, 0], Kn[1, 1], Kn[0, 2], Kn[1, 2])
    for i in range(V):
        col = np.ascontiguousarray((rgb[i].permute(1, 2, 0).clamp(0, 1).numpy() * 255).astype(np.uint8))
        rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
            o3d.geometry.Image(col), o3d.geometry.Image(np.ascontiguousarray(d[i, 0].numpy())), depth_scale=1.0,
            depth_trunc=1e6, convert_rgb_to_intensity=False)
        for _ in range(weights[i] if weights is not None else 1):
            vol.integrate(rgbd, intr, poses[i].double().numpy())
    return vol


# ---------------------------------------------------------------------------------------------- registry
@dataclass
class FusionInput:
    """What a fusion method gets: every view's back-projected points (``points``, view 0 = the input; views
    without pixels here, e.g. another object's, are absent) and the views themselves -- images (V, 3, H, W),
    aligned depths and masks (V, 1, H, W), K (3, 3), poses (V, 4, 4) world-to-camera (docs/camera.md).
    The first ``real`` views are photos, the rest generated."""

    points: ViewPoints
    images: torch.Tensor
    depths: torch.Tensor
    masks: torch.Tensor
    K: torch.Tensor
    poses: torch.Tensor
    real: int = 1

    def view_weights(self) -> list[int]:
        """Integer weights in a volume: the photos together weigh a third of the generated views (each photo at
        least 1), a generated view 1.

        Measured on the held-out chairs / cars (docs/experiment-log.md, TSDF fusion): an 18-view orbit with its input at 6
        beats the input at 1 or 3, a 9-view orbit with its input at 3 beats 1; 4 photos at weight 2 with ~5
        generated views lost to weight 1."""
        V = len(self.poses)
        w = max(1, round((V - self.real) / (3 * max(self.real, 1))))
        return [w] * min(self.real, V) + [1] * max(V - self.real, 0)


def fuse_points(f: FusionInput, voxel: float) -> o3d.geometry.PointCloud:
    """Merge the views' points, voxel down-sample, remove outliers, normals towards the cameras (``fuse``)."""
    return fuse(f.points, voxel=voxel)


def _views_volume(f: FusionInput, voxel: float):
    """``tsdf_volume`` of a fusion's views within their points' box, each view at its ``view_weights`` weight."""
    bounds = np.stack([f.points.points.min(0), f.points.points.max(0)]) if len(f.points.points) else None
    return tsdf_volume(f.images, f.depths, f.masks, f.K, f.poses, voxel=voxel, bounds=bounds, weights=f.view_weights())


def tsdf_mesh(f: FusionInput, voxel: float) -> o3d.geometry.TriangleMesh:
    """The surface of ``fuse_tsdf``'s volume as triangles (marching cubes; the cloud's points are its vertices)."""
    vol = _views_volume(f, voxel)
    return o3d.geometry.TriangleMesh() if vol is None else vol.extract_triangle_mesh()


def fuse_tsdf(f: FusionInput, voxel: float) -> o3d.geometry.PointCloud:
    """Open3D's TSDF volume over the views' depths (``tsdf_volume``) within the points' box, normals outwards."""
    vol = _views_volume(f, voxel)
    cloud = o3d.geometry.PointCloud() if vol is None else vol.extract_point_cloud()
    if len(cloud.points) == 0:
        return cloud
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=3 * voxel, max_nn=30))
    cloud.orient_normals_towards_camera_location(np.zeros(3))
    cloud.normals = o3d.utility.Vector3dVector(-np.asarray(cloud.normals))  # outwards: away from the centre
    return cloud


# name -> method; the CLI's --fusion choices, the API and the web app read this dict (docs/architecture.md)
FUSION_METHODS: dict[str, Callable[[FusionInput, float], o3d.geometry.PointCloud]] = {
    "points": fuse_points,
    "tsdf": fuse_tsdf,
}


def run_fusion(method: str, f: FusionInput, voxel: float) -> o3d.geometry.PointCloud:
    """The registered fusion ``method`` on ``f``."""
    if method not in FUSION_METHODS:
        raise UserError(f"unknown fusion {method!r}; choose one of {', '.join(FUSION_METHODS)}")
    return FUSION_METHODS[method](f, voxel)
