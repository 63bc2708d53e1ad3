"""One image -> orbit of generated views -> per-view depth -> aligned, fused point cloud (paper 4.3).

Output frame: the object frame of docs/camera.md (y up, front +z when the
input azimuth is 0, units such that the object's bounding sphere has radius
~1, cameras at distance 3). The input camera is ``pose_from_angles(azimuth,
elevation)``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import open3d as o3d
import torch

from pc4novis.nvs.geometry import Camera, invert_pose, transform_points, unproject

from pc4novis.nvs.errors import UserError

from .carve import carve_cloud
from .fusion import FusionInput, ViewPoints, align_depth, cloud_depth, input_colours, reliable_mask, run_fusion
from .jobs import VIEW_DEPTH, ReconOptions  # noqa: F401  (ReconOptions: the API's name here too)
from .orbit import Orbit, generate_orbit

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)  # Open3D's C++ warnings are noise here


@dataclass
class Reconstruction:
    cloud: o3d.geometry.PointCloud
    orbit: Orbit
    depths: torch.Tensor  # (N, 1, H, W) aligned depth per orbit view
    points: ViewPoints  # the merged cloud before down-sampling (view 0 = the input)
    alignment: list = field(default_factory=list)  # per view: {"view", "scale", "shift", "overlap"}
    timings: dict = field(default_factory=dict)
    azimuth: float = 0.0  # the input azimuth used (given or estimated)
    carved: int = 0  # fused points dropped outside the input's silhouette (recon.carve)
    symmetry_estimate: dict | None = None  # resolve_azimuth's answer when estimated
    elevation: float = 10.0  # the input elevation used (given or estimated)
    elevation_estimate: dict | None = None  # resolve_elevation's answer when estimated
    fusion: FusionInput | None = None  # what the fusion got (the views): ``recon.mesh.tsdf`` meshes their volume


def views_to_points(rgb: torch.Tensor, depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, poses: torch.Tensor,
                    order: list[int] | None = None, align: bool = True, max_jump: float = 0.06,
                    ) -> tuple[ViewPoints, torch.Tensor, list[dict]]:
    """Back-project V views into one object-frame cloud, aligning each view's depth to the cloud so far.

    Views are taken in ``order`` (default 0..V-1); the first one anchors the
    frame and is never moved. Returns (points, aligned depth (V, 1, H, W), alignment log).
    """
    V, _, H, W = rgb.shape
    order = list(range(V)) if order is None else list(order)
    ok = reliable_mask(depth, mask, max_jump)[:, 0]
    world = invert_pose(poses)
    pts, cols, ids, log = [], [], [], []
    aligned = depth.clone()
    current = torch.zeros(0, 3)
    for k, v in enumerate(order):
        s, b, n = 1.0, 0.0, 0
        if align and k > 0:
            ref = cloud_depth(current, poses[v], K, H, W)
            s, b, n = align_depth(depth[v, 0], ok[v].float(), ref)
        d = depth[v] * s + b * (depth[v] > 0)
        aligned[v] = d
        P = transform_points(world[v][None], unproject(d[None], K))[0]
        sel = ok[v]
        p = P[sel]
        pts.append(p)
        cols.append(rgb[v].permute(1, 2, 0)[sel])
        ids.append(torch.full((len(p),), v, dtype=torch.long))
        current = torch.cat([current, p.float()])
        log.append({"view": int(v), "scale": round(s, 4), "shift": round(b, 4), "overlap": int(n)})
    vp = ViewPoints(torch.cat(pts).double().numpy(), torch.cat(cols).double().numpy().clip(0, 1),
                    torch.cat(ids).numpy(), world[:, :3, 3].double().numpy())
    return vp, aligned, log


def azimuth_order(azimuths: torch.Tensor, elevations: torch.Tensor) -> list[int]:
    """View 0 first, then by angular distance from it (so each view overlaps the cloud built so far)."""
    da = ((azimuths - azimuths[0] + 180) % 360 - 180).abs()
    de = (elevations - elevations[0]).abs()
    return [0] + [int(i) for i in torch.argsort(da + 0.5 * de + 1e-3 * torch.arange(len(da)))[1:]] \
        if len(da) > 1 else [0]


@torch.no_grad()
def reconstruct(model, rgb: torch.Tensor, mask: torch.Tensor, opts: ReconOptions | None = None) -> Reconstruction:
    """The full single-image pipeline.

    Args:
        model: trained NVSModel (eval); rgb (3, S, S) on white; mask (1, S, S), S = model resolution.
    """
    from dataclasses import replace

    opts = opts or ReconOptions()
    t = {}
    t0 = time.perf_counter()
    estimate = el_estimate = None
    if opts.input_elevation is None:
        from .symmetry import resolve_elevation

        el_estimate = resolve_elevation(rgb, mask)
        opts = replace(opts, input_elevation=el_estimate["elevation"])
    if opts.input_azimuth is None:
        from .symmetry import resolve_azimuth

        estimate = resolve_azimuth(model, rgb, mask, opts.input_elevation, opts.fov, opts.symmetry)
        opts = replace(opts, input_azimuth=estimate["azimuth"])
        t["symmetry"] = time.perf_counter() - t0
    if opts.input_only:
        S = rgb.shape[-1]
        cam = Camera.from_fov(opts.fov, S, [opts.input_azimuth], [opts.input_elevation])
        K, pose = cam.K[0], cam.pose
        img = (rgb * mask + (1 - mask))[None]
        orbit = Orbit(img, mask[None], img, mask[None], pose, torch.tensor([opts.input_azimuth]),
                      torch.tensor([opts.input_elevation]), K, torch.zeros(1, dtype=torch.bool))
    else:
        orbit = generate_orbit(model, rgb, mask, views=opts.views, orbit_elevations=opts.orbit_elevations or None,
                               input_azimuth=opts.input_azimuth, input_elevation=opts.input_elevation, fov=opts.fov,
                               symmetry=opts.symmetry)
    t["orbit"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    dev = next(model.parameters()).device
    if opts.view_depth not in VIEW_DEPTH:
        raise ValueError(f"unknown view_depth {opts.view_depth!r} ({' | '.join(VIEW_DEPTH)})")
    if opts.view_depth in ("completion", "mean") and orbit.depths is None and not opts.input_only:
        raise UserError(f"view depth '{opts.view_depth}' needs an RGB-D completion network (model.rgbd); these "
                        "weights have none: use depth-net or auto")
    if orbit.depths is not None and opts.view_depth in ("auto", "completion"):
        depth = orbit.depths * orbit.masks
    else:
        depth = torch.cat([model.depth(orbit.images[i:i + 36].to(dev))["depth"].cpu()
                           for i in range(0, len(orbit.images), 36)]) * orbit.masks
        if opts.view_depth == "mean" and orbit.depths is not None:  # two estimates of one view (view 0: the same)
            depth = (depth + orbit.depths * orbit.masks) / 2
    t["depth"] = time.perf_counter() - t1
    t2 = time.perf_counter()
    order = azimuth_order(orbit.azimuths, orbit.elevations)
    vp, aligned, log = views_to_points(orbit.images, depth, orbit.masks, orbit.K, orbit.poses, order,
                                       align=opts.align, max_jump=opts.max_jump)
    # the input's real pixels colour every point it sees
    gen = vp.view != 0
    if gen.any():
        cols, _ = input_colours(vp.points[gen], vp.colors[gen], orbit.images[0], aligned[0], orbit.masks[0],
                                orbit.K, orbit.poses[0])
        vp.colors[gen] = cols
    t["backproject"] = time.perf_counter() - t2
    t3 = time.perf_counter()
    fusion = FusionInput(vp, orbit.images, aligned, orbit.masks, orbit.K, orbit.poses)
    cloud = run_fusion(opts.fusion, fusion, opts.voxel)
    if opts.fusion != "points" and len(cloud.points) and gen.any():  # a volume's points: colour them too
        cols, _ = input_colours(np.asarray(cloud.points), np.asarray(cloud.colors), orbit.images[0], aligned[0],
                                orbit.masks[0], orbit.K, orbit.poses[0])
        cloud.colors = o3d.utility.Vector3dVector(cols)
    carved = 0
    if opts.carve and gen.any():  # the input camera proves its background empty (R30)
        cloud, carved = carve_cloud(cloud, orbit.masks[0], orbit.K, orbit.poses[0])
    t["fusion"] = time.perf_counter() - t3
    t["total"] = time.perf_counter() - t0
    return Reconstruction(cloud=cloud, orbit=orbit, depths=aligned, points=vp, alignment=log, timings=t,
                          azimuth=float(opts.input_azimuth), symmetry_estimate=estimate, carved=carved,
                          elevation=float(opts.input_elevation), elevation_estimate=el_estimate, fusion=fusion)
