"""Several real photos of one object -> one cloud (paper 4.3, "Multi-view inputs").

With poses (azimuth / elevation per image, or full world-to-camera matrices)
the views are back-projected and fused directly (their depth as predicted). Without
them, the first image's 360-degree reconstruction is the reference and every
other image's own cloud is placed on it: the turn about the vertical axis from
the symmetry prior's azimuths (``prior_turns``: front or back chosen for all
photos together by free space, ``front_back``), checked by its overlap
(``registration_at``); without the prior's weights a search (``register``:
FPFH + RANSAC and turns every 15 degrees, ICP, coloured ICP; Open3D). A
registration whose fitness is below ``min_fitness`` is refused rather than
fused wrongly.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, replace

import numpy as np
import open3d as o3d
import torch
import torch.nn.functional as F
from scipy.spatial import cKDTree

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.geometry import Camera, invert_pose, pose_from_angles
from pc4novis.nvs.geometry.depth import project, transform_points, unproject

from .carve import carve_by_views
from .checks import check_cloud
from .fusion import FusionInput, ViewPoints, backproject_views, run_fusion
from .reconstruct import ReconOptions, azimuth_order, reconstruct, views_to_points
from .turns import SEARCH_WEIGHT, search_turns

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)  # Open3D's C++ warnings are noise here


def read_poses(path: str, images: list[str]) -> torch.Tensor:
    """Poses (V, 4, 4) world-to-camera, in the order of ``images``, from a JSON file.

    Accepted: ``{"views": [{"image": NAME, "azimuth": DEG, "elevation": DEG} | {"image": NAME,
    "world_to_camera": 4x4}, ...]}`` or the bare list; entries are matched to the
    images by file name, or taken in order when they have no "image".
    """
    try:
        with open(path) as f:
            d = json.load(f)
    except OSError as exc:
        raise UserError(f"cannot read poses {path}: {exc.strerror}")
    except ValueError as exc:
        raise UserError(f"poses file {path} is not valid JSON: {exc}")
    views = d.get("views") if isinstance(d, dict) else d
    if not isinstance(views, list) or not all(isinstance(v, dict) for v in views):
        raise UserError(f"poses file {path}: expected a list of views (or {{'views': [...]}})")
    if len(views) != len(images):
        raise UserError(f"poses file {path} has {len(views)} views for {len(images)} images")
    if all("image" in v for v in views):
        by_name = {os.path.basename(str(v["image"])): v for v in views}
        missing = [os.path.basename(p) for p in images if os.path.basename(p) not in by_name]
        if missing:
            raise UserError(f"poses file {path} has no entry for {', '.join(missing[:3])}")
        views = [by_name[os.path.basename(p)] for p in images]
    out = []
    for i, v in enumerate(views):
        if "world_to_camera" in v:
            T = np.asarray(v["world_to_camera"], dtype=np.float64)
            if T.shape == (3, 4):
                T = np.vstack([T, [0, 0, 0, 1]])
            if T.shape != (4, 4) or not np.isfinite(T).all() or abs(np.linalg.det(T[:3, :3]) - 1) > 1e-3:
                raise UserError(f"poses file {path}, view {i}: world_to_camera must be a 4x4 rigid transform")
            out.append(torch.from_numpy(T).float())
        elif "azimuth" in v:
            try:
                a, e = float(v["azimuth"]), float(v.get("elevation", 10.0))
                dist = float(v.get("distance", 3.0))
            except (TypeError, ValueError):
                raise UserError(f"poses file {path}, view {i}: azimuth / elevation must be numbers")
            if not (np.isfinite([a, e, dist]).all() and -90 < e < 90 and dist > 0):
                raise UserError(f"poses file {path}, view {i}: elevation must be in (-90, 90), distance > 0")
            out.append(pose_from_angles(torch.tensor([a]), torch.tensor([e]), dist)[0])
        else:
            raise UserError(f"poses file {path}, view {i}: needs 'azimuth' (and 'elevation') or 'world_to_camera'")
    return torch.stack(out)


@dataclass
class Registration:
    transform: np.ndarray  # (4, 4) maps the image's assumed-frame cloud onto the reference
    fitness: float
    rmse: float


def _features(pc: o3d.geometry.PointCloud, voxel: float):
    pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2.5 * voxel, max_nn=30))
    return o3d.pipelines.registration.compute_fpfh_feature(
        pc, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * voxel, max_nn=100))


def _yaw(deg: float) -> np.ndarray:
    a = np.deg2rad(deg)
    T = np.eye(4)
    T[:3, :3] = [[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]]
    return T


def _score(s: o3d.geometry.PointCloud, t: o3d.geometry.PointCloud, tree, T: np.ndarray,
           dist: float, colour_tol: float = 0.15) -> float:
    """Share of source points with a target point within ``dist`` whose colour also agrees (a boxy shape
    fits a partial view in several places; its colours rarely do). ``tree``: scipy's cKDTree of the target's
    points (one query for all points)."""
    P = np.asarray(s.points) @ T[:3, :3].T + T[:3, 3]
    if not len(P):
        return 0.0
    cs, ct = np.asarray(s.colors), np.asarray(t.colors)
    d, idx = tree.query(P, distance_upper_bound=dist)
    ok = np.isfinite(d)
    if len(cs):
        ok[ok] = np.abs(ct[idx[ok]] - cs[ok]).max(1) <= colour_tol
    return float(ok.sum()) / len(P)


def register(source: o3d.geometry.PointCloud, target: o3d.geometry.PointCloud, voxel: float = 0.05,
             seed: int = 0, yaw_step: float = 15.0) -> Registration:
    """Rigid transform source -> target.

    Candidates: FPFH + RANSAC (global), and turns about the vertical axis
    every ``yaw_step`` degrees (photos are upright, so the unknown is mostly
    the azimuth); each is refined by point-to-plane ICP and scored by
    geometric + colour agreement; the best is refined by coloured ICP.
    Fitness is the share of source points within 2 voxels of the target.
    """
    reg = o3d.pipelines.registration
    o3d.utility.random.seed(seed)
    s, t = source.voxel_down_sample(voxel), target.voxel_down_sample(voxel)
    if len(s.points) < 10 or len(t.points) < 10:
        return Registration(np.eye(4), 0.0, float("inf"))
    fs, ft = _features(s, voxel), _features(t, voxel)
    glob = reg.registration_ransac_based_on_feature_matching(
        s, t, fs, ft, True, 1.5 * voxel, reg.TransformationEstimationPointToPoint(False), 3,
        [reg.CorrespondenceCheckerBasedOnEdgeLength(0.9), reg.CorrespondenceCheckerBasedOnDistance(1.5 * voxel)],
        reg.RANSACConvergenceCriteria(100000, 0.999))
    inits = [glob.transformation] + [_yaw(a) for a in np.arange(0, 360, yaw_step)]
    tree = cKDTree(np.asarray(t.points))
    best, best_score = np.eye(4), -1.0
    for T0 in inits:
        icp = reg.registration_icp(s, t, 2 * voxel, T0, reg.TransformationEstimationPointToPlane(),
                                   reg.ICPConvergenceCriteria(max_iteration=20))
        sc = _score(s, t, tree, icp.transformation, 1.5 * voxel)
        if sc > best_score:
            best, best_score = icp.transformation, sc
    fine = voxel / 2
    s2, t2 = source.voxel_down_sample(fine), target.voxel_down_sample(fine)
    for pc in (s2, t2):
        pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2.5 * fine, max_nn=30))
    try:
        icp = reg.registration_colored_icp(s2, t2, 2 * fine, best, reg.TransformationEstimationForColoredICP(),
                                           reg.ICPConvergenceCriteria(max_iteration=50))
    except RuntimeError:  # no colour or too few correspondences: plain point-to-plane
        icp = reg.registration_icp(s2, t2, 2 * fine, best, reg.TransformationEstimationPointToPlane())
    ev = reg.evaluate_registration(s2, t2, 2 * fine, icp.transformation)
    return Registration(np.asarray(icp.transformation), float(ev.fitness), float(ev.inlier_rmse))


def registration_at(source: o3d.geometry.PointCloud, target: o3d.geometry.PointCloud, turn: float,
                    voxel: float = 0.05, iters: int = 20) -> Registration:
    """``register``'s answer for a known turn about the vertical axis (degrees): the turn is the whole transform
    -- framing puts every photo's camera at the same distance looking at the object's centre (docs/camera.md),
    so cameras differ by a turn -- and the fitness (as ``register``'s) is measured after the best translation
    (point-to-plane, nearest target points within 2 voxels, ``iters`` rounds), so a photo whose predicted depth
    sits a little off is not refused for it. On the 15 test chairs and cars, moving the cameras by that
    translation cost F@2 % (the seat Leon .678 -> .459 at the same turns); not fitting it at all for the
    fitness refused 3 more of 15 sets. Free ICP from the right turn drifted 30-70 degrees on 2 of 5 sets (the
    reference's generated back fits worse than its front)."""
    fine = voxel / 2
    s, t = source.voxel_down_sample(fine), target.voxel_down_sample(fine)
    t.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2.5 * fine, max_nn=30))
    T = _yaw(turn)
    P, tp, tn = np.asarray(s.points) @ T[:3, :3].T, np.asarray(t.points), np.asarray(t.normals)
    tree, shift = cKDTree(tp), np.zeros(3)
    for _ in range(iters):
        dist, idx = tree.query(P + shift, distance_upper_bound=2 * voxel)
        ok = np.isfinite(dist)
        if ok.sum() < 3:
            break
        n = tn[idx[ok]]
        r = ((tp[idx[ok]] - P[ok] - shift) * n).sum(1)  # point-to-plane residuals
        step = np.linalg.solve(n.T @ n + 1e-6 * np.eye(3), n.T @ r)
        shift += step
        if np.linalg.norm(step) < 1e-4:
            break
    slid = T.copy()
    slid[:3, 3] = shift
    ev = o3d.pipelines.registration.evaluate_registration(s, t, 2 * fine, slid)
    return Registration(T, float(ev.fitness), float(ev.inlier_rmse))


def _turntable(depth: torch.Tensor, masks: torch.Tensor, K: torch.Tensor, elevation: float, step: float,
               elevation_given: bool) -> tuple[list[float], dict]:
    """``turntable_turns`` as ``fuse_images`` calls it: the step searched at every elevation only where neither is
    known (validated so; a given step's direction is chosen at the estimate: at free space's elevation the skull's
    flipped)."""
    from .turns import STEP_ELEVATIONS, turntable_turns

    searched = None if elevation_given or step else STEP_ELEVATIONS
    return turntable_turns(depth, masks, K, elevation, step or None, search_elevations=searched)


def _refused(name: str, first: str, fitness: float, limit: float, turn: float | None, tt: dict | None
             ) -> UserError:
    """The one-line error of a registration under the fitness limit, naming the turn a turntable (``tt``:
    ``turntable_turns``' info) tried."""
    hint = ("give the turn between photos with --azimuth-step DEG, or their poses with --poses"
            if tt and tt["estimated"] else "give their poses with --poses")
    at = f" at its turn {turn:g} deg (turntable step {tt['step']:g})" if tt else ""
    return UserError(f"could not register {name} to {first}{at} (fitness {fitness:.2f} < {limit}); {hint}")


MIN_FITNESS = 0.3  # a registration's fitness under this is refused (the free search, RANSAC)
# With a turntable's step the fitness hardly tells a wrong step from a right one: on 99 validation sets (4 renders
# 90 degrees apart, step and elevation estimated) the wrong steps' lowest fitness passed .3 in 14 of 15 sets, while
# .3 refused 17 of 84 right ones; .15 refuses 6 (bench/experiments/turntable_fitness.py, two halves). The limit
# stays for clouds that do not overlap at all.
TURNTABLE_MIN_FITNESS = 0.15


@torch.no_grad()
def fuse_images(model, rgbs: torch.Tensor, masks: torch.Tensor, poses: torch.Tensor | None = None,
                opts: ReconOptions | None = None, min_fitness: float | None = None, names: list[str] | None = None,
                reference=None, search_weight: float | None = SEARCH_WEIGHT, turntable: float | None = None,
                views_out: dict | None = None) -> tuple[o3d.geometry.PointCloud, dict]:
    """Fuse V real views (V, 3, S, S) / (V, 1, S, S). Returns (cloud, info with per-view poses and fitness).

    ``turntable``: without poses, the photos were taken in order with equal turns between them, this many degrees
    (0: estimated; ``recon.turns.turntable_turns``), instead of each turn searched on its own; None: not.
    ``min_fitness``: a registration below it is refused (None: ``MIN_FITNESS``, ``TURNTABLE_MIN_FITNESS`` with
    ``turntable``).

    The first photo's 360-degree reconstruction (``reference``: reuse one made with the same ``opts``)
    registers the others when ``poses`` is None, and its generated views fill what no photo sees
    (``with_generated_views``). ``search_weight``: ``prior_turns``'.
    With ``opts.carve`` the fused cloud is carved by every photo's silhouette at its pose, given or estimated
    (``recon.carve.carve_by_views``; R31, docs/experiment-log.md); ``info["carved"]``: the points dropped.
    ``views_out`` (a dict): gets "fusion", the ``FusionInput`` fused (``recon.mesh.tsdf`` meshes its volume).
    """
    opts = opts or ReconOptions()
    if min_fitness is None:
        min_fitness = MIN_FITNESS if turntable is None else TURNTABLE_MIN_FITNESS
    V, _, S, _ = rgbs.shape
    elevation_given = opts.input_elevation is not None
    if not elevation_given:  # one camera height for all photos: the median of their estimates
        from .symmetry import resolve_elevation

        opts = replace(opts, input_elevation=float(np.median([resolve_elevation(rgbs[i], masks[i])["elevation"]
                                                        for i in range(V)])))
    names = names or [f"view {i}" for i in range(V)]
    K = Camera.from_fov(opts.fov, S).K[0]
    depth = model.depth(rgbs)["depth"] * masks
    info = {"views": []}
    if poses is None:
        ref = reference or reconstruct(model, rgbs[0], masks[0], opts)  # estimates the azimuth if not given
        assumed = pose_from_angles(torch.tensor([ref.azimuth]), torch.tensor([opts.input_elevation]))[0]
        est = [assumed]
        if turntable is not None:
            turns, info["turntable"] = _turntable(depth, masks, K, opts.input_elevation, turntable, elevation_given)
        else:
            turns = prior_turns(rgbs, masks, depth, K, opts.input_elevation, search_weight)
        info["views"].append({"image": names[0], "fitness": 1.0, "reference": True})
        for i in range(1, V):
            # the search wants clean points; a known turn only measures the overlap: every object pixel
            jump, erode = (opts.max_jump, 1) if turns is None else (float("inf"), 0)
            single = backproject_views(rgbs[i:i + 1], depth[i:i + 1], masks[i:i + 1], K, assumed[None], jump, erode)
            check_cloud(single.points, f"the cloud of {names[i]}")  # degenerate clouds crash the registration
            pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(single.points))
            pc.colors = o3d.utility.Vector3dVector(single.colors)
            voxel = max(4 * opts.voxel, 0.05)
            r = register(pc, ref.cloud, voxel) if turns is None else registration_at(pc, ref.cloud, turns[i], voxel)
            info["views"].append({"image": names[i], "fitness": round(r.fitness, 4), "rmse": round(r.rmse, 4)})
            if r.fitness < min_fitness:
                raise _refused(names[i], names[0], r.fitness, min_fitness, None if turns is None else turns[i],
                               info.get("turntable"))
            # points x_obj' = M x_obj, so the camera that sees x' where it saw x is T M^-1
            est.append(assumed @ torch.from_numpy(np.linalg.inv(r.transform)).float())
        poses = torch.stack(est)
    else:
        ref = reference or reconstruct(model, rgbs[0], masks[0],
                                       replace(opts, input_elevation=float(_angles(poses[:1])[1][0])))
    order = azimuth_order(*_angles(poses))
    # the photos' depth is not aligned (scaled and shifted to the cloud so far, as an orbit's views are): photos lie
    # far apart, their overlap is thin, and the fit moved good depth (4 posed views of held-out objects, docs/experiment-log.md)
    vp, aligned, _ = views_to_points(rgbs, depth, masks, K, poses, order, align=False, max_jump=opts.max_jump)
    info["poses"] = poses.tolist()
    f = FusionInput(vp, rgbs, aligned, masks, K, poses, real=V)
    f, info["generated_views"] = with_generated_views(f, ref, poses[0])
    check_cloud(f.points.points, "the merged cloud of the views")
    cloud = run_fusion(opts.fusion, f, opts.voxel)
    if views_out is not None:
        views_out["fusion"] = f
    info["carved"] = 0
    if opts.carve:  # the photos' visual hull (R31)
        cloud, info["carved"] = carve_by_views(cloud, masks, K, poses)
    return cloud, info


def prior_turns(rgbs: torch.Tensor, masks: torch.Tensor, depth: torch.Tensor, K: torch.Tensor, elevation: float,
                search_weight: float | None = SEARCH_WEIGHT) -> list[float] | None:
    """Per photo, the turn about the vertical axis (degrees) that brings its cloud onto the first photo's, from
    the symmetry-plane prior (``recon.symmetry.prior_azimuth``: each photo's azimuth modulo 180, within 10
    degrees on ~95 % of held-out renders); None without the prior's weights (or at a resolution it was not
    trained for): ``register``'s search then.

    The prior gives the photos' relative azimuths up to 180 degrees each (it cannot tell front from back); the
    choice is made for all photos together (``front_back``) by free space: no photo's surface may lie in front
    of what another photo sees, or where it sees background. A partial cloud's nearest-point fit cannot make
    it: a back view fits the well-reconstructed front of the reference better than its generated back.
    ``search_weight``
    (the default): not only the flips but every turn on a 5-degree grid by free space, the prior's two pulled
    for with that weight (``recon.turns.search_turns``: mends a prior that misreads a photo, which no flip can);
    None: the flips alone (the default until 2026-12-18, fourth stop).
    """
    from .symmetry import prior_azimuth

    az = []
    for rgb, m in zip(rgbs, masks):
        a = prior_azimuth(rgb * m + (1 - m), mask=m)
        if a is None:
            return None
        az.append(a)
    d = [(a - az[0]) % 180.0 for a in az]
    if search_weight is not None:
        return search_turns(depth, masks, K, elevation, d, search_weight)
    flips = front_back(depth, masks, K, d, elevation)
    return [d[i] + 180.0 * flips[i] for i in range(len(d))]


def free_space_violation(depth_i: torch.Tensor, mask_i: torch.Tensor, pose_i: torch.Tensor, depth_j: torch.Tensor,
                         mask_j: torch.Tensor, pose_j: torch.Tensor, K: torch.Tensor, tol: float = 0.05,
                         slack: int = 1) -> float:
    """Share of photo i's object pixels that photo j contradicts: seen by camera j (inside its image, in front
    of it) on its background (farther than ``slack`` pixels from its mask: silhouettes are a pixel unsure at
    64 px), or more than ``tol`` (scene units) in front of j's own surface.
    depth (1, H, W), mask (1, H, W), pose (4, 4) world-to-camera, K (3, 3); 1.0 when none of i is seen by j."""
    H, W = depth_j.shape[-2:]
    near = F.max_pool2d(mask_j[None], 2 * slack + 1, 1, slack)[0] if slack > 0 else mask_j
    P = unproject(depth_i[None], K)[0][mask_i[0] > 0.5]
    Q = transform_points((pose_j @ invert_pose(pose_i[None])[0])[None], P[None])
    uv, z = project(Q, K)
    u, v, z = uv[0, :, 0].round().long(), uv[0, :, 1].round().long(), z[0]
    seen = (u >= 0) & (u < W) & (v >= 0) & (v < H) & (z > 0)
    u, v, z = u[seen], v[seen], z[seen]
    if not len(z):
        return 1.0
    bad = (near[0, v, u] < 0.5) | ((mask_j[0, v, u] >= 0.5) & (z < depth_j[0, v, u] - tol))
    return float(bad.float().mean())


def front_back(depth: torch.Tensor, masks: torch.Tensor, K: torch.Tensor, rel: list[float], elevation: float,
               max_exhaustive: int = 10, slack: int = 1) -> list[int]:
    """For photos at relative azimuths ``rel`` (degrees, the first 0) each known up to 180 degrees, the flips
    (0 or 1 each, the first 0: +180 degrees or not) whose cameras make the least free-space violation summed
    over every ordered pair of photos (``free_space_violation`` with ``slack``). All 2^(V-1) choices are tried up to
    ``max_exhaustive`` photos (a pair's violation depends only on its two flips: 4 values per pair, computed
    once); beyond that each photo is flipped against the first alone. depth, masks (V, 1, H, W)."""
    import itertools

    V = len(rel)
    poses = pose_from_angles(torch.tensor([r + 180.0 * f for f in (0, 1) for r in rel]),
                             torch.full((2 * V,), float(elevation))).to(depth.dtype)
    Kd = K.to(depth.dtype)
    cost = np.zeros((V, V, 2, 2))
    pairwise = V > max_exhaustive  # then only the pairs with the first photo are read
    for i, j, fi, fj in itertools.product(range(V), range(V), (0, 1), (0, 1)):
        if i != j and (not pairwise or 0 in (i, j)):
            cost[i, j, fi, fj] = free_space_violation(depth[i], masks[i], poses[fi * V + i], depth[j], masks[j],
                                                      poses[fj * V + j], Kd, slack=slack)
    if pairwise:
        return [0] + [int(cost[0, i, 0, 1] + cost[i, 0, 1, 0] < cost[0, i, 0, 0] + cost[i, 0, 0, 0])
                      for i in range(1, V)]
    idx = np.arange(V)
    choices = [np.array((0,) + bits) for bits in itertools.product((0, 1), repeat=V - 1)]
    totals = [cost[idx[:, None], idx[None, :], f[:, None], f[None, :]].sum() for f in choices]
    return choices[int(np.argmin(totals))].tolist()


def with_generated_views(f: FusionInput, ref, photo_pose: torch.Tensor, min_angle: float = 30.0
                         ) -> tuple[FusionInput, int]:
    """Add the first photo's generated orbit views that no photo sees from nearby (> ``min_angle`` degrees
    between camera directions), so they fill what the photos miss and the photos' own depth wins elsewhere.

    ``ref`` is the first photo's ``reconstruct`` (its own frame: the photo at ``ref.orbit.poses[0]``);
    its views are moved into the photos' frame, where the first photo is at ``photo_pose`` (4, 4).
    Returns the enlarged input and how many views were added.
    """
    o = ref.orbit
    to_ref = invert_pose(o.poses[0][None])[0] @ photo_pose  # photos' frame -> ref's frame (points)
    poses = o.poses @ to_ref
    dirs = F.normalize(invert_pose(poses)[:, :3, 3], dim=1)
    photo_dirs = F.normalize(invert_pose(f.poses)[:, :3, 3], dim=1)
    near = torch.rad2deg(torch.acos((dirs @ photo_dirs.T).clamp(-1, 1))).min(1).values <= min_angle
    add = o.generated & ~near
    keep = np.isin(ref.points.view, torch.nonzero(add)[:, 0].numpy())
    back = invert_pose(to_ref[None])[0].double().numpy()  # ref's frame -> photos' frame
    pts = ref.points.points[keep] @ back[:3, :3].T + back[:3, 3]
    V = len(f.poses)
    remap = torch.full((len(o.poses),), -1, dtype=torch.long)
    remap[add] = torch.arange(V, V + int(add.sum()))
    vp = ViewPoints(np.concatenate([f.points.points, pts]), np.concatenate([f.points.colors, ref.points.colors[keep]]),
                    np.concatenate([f.points.view, remap[torch.from_numpy(ref.points.view[keep])].numpy()]),
                    np.concatenate([f.points.centres, invert_pose(poses[add])[:, :3, 3].double().numpy()]))
    return FusionInput(vp, torch.cat([f.images, o.images[add]]), torch.cat([f.depths, ref.depths[add]]),
                       torch.cat([f.masks, o.masks[add]]), f.K, torch.cat([f.poses, poses[add]]), f.real), int(add.sum())


def _angles(poses: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Azimuth / elevation (degrees) of the camera centres of (V, 4, 4) poses."""
    c = invert_pose(poses)[:, :3, 3]
    az = torch.rad2deg(torch.atan2(c[:, 0], c[:, 2]))
    el = torch.rad2deg(torch.atan2(c[:, 1], c[:, [0, 2]].norm(dim=1)))
    return az, el
