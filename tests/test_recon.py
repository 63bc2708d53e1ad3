"""Reconstruction: depth alignment, meshing, registration, the single-image pipeline and its CLIs."""

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import ROOT, render_pair
from pc4novis.recon.fusion import align_depth, backproject_views, cloud_depth, fuse, input_colours
from pc4novis.recon.metrics import chamfer_fscore
from pc4novis.recon.reconstruct import ReconOptions, azimuth_order, reconstruct, views_to_points

PROGRESS = re.compile(r"^\[ *\d+\.\d s\] ")  # a single image's stage lines on stderr (not errors)


@pytest.fixture(scope="module")
def chair_views(chair_mesh):
    az = [float(a) for a in range(0, 360, 30)]
    return render_pair(chair_mesh, az, [10.0] * len(az), size=64), az


def test_align_depth_recovers_scale_and_shift(chair_views):
    v, _ = chair_views
    d = v["depth"][1, 0]
    m = v["mask"][1, 0]
    ref = d.clone()
    ref[:20] = 0  # partial overlap, as with the cloud built so far
    s, b, n = align_depth((d - 0.1) / 1.1 * m, m, ref)
    assert n > 200 and s == pytest.approx(1.1, abs=1e-3) and b == pytest.approx(0.1, abs=2e-3)
    assert align_depth(d, m, torch.zeros_like(d)) == (1.0, 0.0, 0)


def test_views_to_points_undoes_a_depth_error(chair_views):
    """With one view's depth scaled by 8 %, alignment to the others puts its points back on the surface."""
    v, az = chair_views
    bad = v["depth"].clone()
    bad[3] = bad[3] * 1.08
    order = azimuth_order(torch.tensor(az), torch.full((len(az),), 10.0))
    assert order[:3] == [0, 1, 11]
    good, _, _ = views_to_points(v["rgb"], v["depth"], v["mask"], v["K"], v["T"], order, align=False)
    raw, _, _ = views_to_points(v["rgb"], bad, v["mask"], v["K"], v["T"], order, align=False)
    fixed, depth, log = views_to_points(v["rgb"], bad, v["mask"], v["K"], v["T"], order, align=True)
    from scipy.spatial import cKDTree

    tree = cKDTree(good.points)

    def err(vp):
        return float(tree.query(vp.points[vp.view == 3])[0].mean())

    entry = next(e for e in log if e["view"] == 3)
    print(f"view 3 mean error: unaligned {err(raw):.4f}, aligned {err(fixed):.4f}, fit {entry}")
    assert err(fixed) < 0.3 * err(raw)


def test_cloud_depth_and_input_colours(chair_views):
    v, _ = chair_views
    vp = backproject_views(v["rgb"][:1], v["depth"][:1], v["mask"][:1], v["K"], v["T"][:1], erode=0)
    d = cloud_depth(torch.from_numpy(vp.points).float(), v["T"][0], v["K"], 64, 64)
    hit = (d > 0) & (v["depth"][0, 0] > 0)
    assert hit.sum() > 0.9 * (vp.points.shape[0]) and (d[hit] - v["depth"][0, 0][hit]).abs().max() < 1e-3
    cols, seen = input_colours(vp.points, np.zeros_like(vp.colors), v["rgb"][0], v["depth"][0], v["mask"][0],
                               v["K"], v["T"][0])
    assert seen.mean() > 0.99 and np.abs(cols[seen] - vp.colors[seen]).max() < 1e-5


def test_poisson_mesh_of_the_fused_chair_has_no_balloon(chair_mesh):
    from pc4novis.recon.mesh import mesh_cloud, mesh_report

    az = [a for a in range(0, 360, 30) for _ in range(2)]
    v = render_pair(chair_mesh, az, [10.0, 30.0] * 12, size=64)
    pc = fuse(backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], v["T"]), voxel=0.02)
    for method in ("poisson", "screened-poisson", "ball-pivoting"):
        m = mesh_cloud(pc, method)
        r = mesh_report(m, pc)
        print(method, {k: (round(x, 4) if isinstance(x, float) else x) for k, x in r.items()})
        assert r["surface_to_cloud_mean_rel"] < 0.02
        if method != "ball-pivoting":
            assert r["components"] == 1
        assert m.visual.vertex_colors.shape == (len(m.vertices), 4)
    coarse = mesh_cloud(pc, "poisson", octree_depth=5)  # --octree-depth: a coarser, lighter mesh of the same object
    r5, r8 = mesh_report(coarse, pc), mesh_report(mesh_cloud(pc, "poisson"), pc)
    assert r5["faces"] < 0.5 * r8["faces"] and r5["surface_to_cloud_mean_rel"] < 0.03, (r5, r8)
    assert len(mesh_cloud(pc, "ball-pivoting", octree_depth=6).faces) > 0  # no octree: the depth does not apply


def test_tsdf_mesh_is_the_fused_volumes_surface_carved_as_the_cloud(chair_mesh):
    """``--mesh tsdf``: the views' TSDF volume as triangles lies on the true chair (ground-truth renders, 24 views),
    coloured; a vertex stays only where the cloud kept a point (what the silhouettes carve from the cloud leaves the
    mesh too); without the views (a cloud file) one clean error that names what does work."""
    import trimesh

    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.fusion import FusionInput, run_fusion
    from pc4novis.recon.mesh import mesh_cloud, mesh_report, uses_octree

    az = [a for a in range(0, 360, 30) for _ in range(2)]
    v = render_pair(chair_mesh, az, [10.0, 30.0] * 12, size=64)
    f = FusionInput(backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], v["T"]), v["rgb"], v["depth"],
                    v["mask"], v["K"], v["T"])
    pc = run_fusion("tsdf", f, 0.01)
    m = mesh_cloud(pc, "tsdf", fusion=f, voxel=0.01)
    truth, _ = trimesh.sample.sample_surface(trimesh.Trimesh(chair_mesh.vertices, chair_mesh.faces), 60000, seed=0)
    samples, _ = trimesh.sample.sample_surface(m, 30000, seed=0)
    score, r = chamfer_fscore(samples, truth), mesh_report(m, pc)
    print({k: round(score[k], 3) for k in ("precision@1%", "fscore@2%")}, r["faces"], "faces")
    # Poisson on the same cloud: precision@1% .965, F@2% .907 (the surface is as exact; the chair's unseen
    # underside caps the recall of both)
    assert score["precision@1%"] > 0.95 and score["fscore@2%"] > 0.88 and r["surface_to_cloud_mean_rel"] < 0.005
    colours = m.visual.vertex_colors
    assert colours.shape == (len(m.vertices), 4) and colours[:, :3].std(0).max() > 5  # the renders' colours
    x = np.asarray(pc.points)[:, 0]
    half = pc.select_by_index(np.flatnonzero(x > 0).tolist())  # a cloud carved to one side of the chair
    mh = mesh_cloud(half, "tsdf", fusion=f, voxel=0.01)
    assert len(mh.faces) < 0.7 * len(m.faces) and mh.vertices[:, 0].min() > -0.01
    assert not uses_octree("tsdf") and uses_octree("poisson")
    with pytest.raises(UserError, match="reconstruct or fuse"):
        mesh_cloud(pc, "tsdf")


@pytest.mark.parametrize("point_px", [3, 5])
def test_cloud_pictures_one_splat_match_every_point_splatted_at_each_offset(point_px):
    """``render_cloud`` (one 1-px splat, each pixel the nearest point of its window) against
    ``render_cloud_reference`` (every point copied to each pixel of its footprint): the same pictures but for
    ties and rounding at half pixels; a point just outside the picture still covers its edge in both."""
    from pc4novis.recon.preview import render_cloud, render_cloud_reference

    g = np.random.default_rng(0)
    pts = g.normal(size=(4000, 3))
    pts = pts / np.linalg.norm(pts, axis=1, keepdims=True) * np.array([0.9, 0.6, 0.9])  # an ellipsoid's shell
    cols = g.random((4000, 3))
    az, el = [0.0, 70.0, 200.0], [20.0, -10.0, 45.0]
    fast, ref = render_cloud(pts, cols, az, el, 48, point_px=point_px), \
        render_cloud_reference(pts, cols, az, el, 48, point_px=point_px)
    same = ((fast - ref).abs().amax(1) < 1e-6).float().mean()
    assert fast.shape == ref.shape == (3, 3, 48, 48) and same > 0.995, float(same)
    from pc4novis.nvs.geometry import Camera, invert_pose, transform_points

    cam = Camera.from_fov(40.0, 24, torch.tensor([90.0]), torch.tensor([0.0]), 3.0)
    K = cam.K[0]
    z = 3.0  # a point whose pixel is one left of the 24 px picture's first column
    X = torch.tensor([[[(-1.0 - K[0, 2]) * z / K[0, 0], (11.0 - K[1, 2]) * z / K[1, 1], z]]])
    edge = transform_points(invert_pose(cam.pose), X)[0].numpy()
    a, b = (f(edge, np.zeros((1, 3)), [90.0], [0.0], 24, point_px=point_px)
            for f in (render_cloud, render_cloud_reference))
    assert torch.equal(a, b) and (a[0, :, :, 0] < 1).any() and not (a[0, :, :, point_px // 2:] < 1).any()


def test_register_recovers_a_known_rotation(car_mesh):
    import open3d as o3d

    from pc4novis.recon.multiview import register

    az = [float(a) for a in range(0, 360, 30)]
    v = render_pair(car_mesh, az, [15.0] * len(az), size=64)
    full = fuse(backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], v["T"]), voxel=0.02)
    one = backproject_views(v["rgb"][1:2], v["depth"][1:2], v["mask"][1:2], v["K"], v["T"][1:2])
    a = np.deg2rad(25.0)
    R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, [0.1, 0.0, -0.05]
    src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(one.points @ R.T + M[:3, 3]))
    src.colors = o3d.utility.Vector3dVector(one.colors)
    r = register(src, full)
    E = r.transform @ M  # should be identity
    angle = np.rad2deg(np.arccos(np.clip((np.trace(E[:3, :3]) - 1) / 2, -1, 1)))
    print(f"fitness {r.fitness:.3f}, residual rotation {angle:.2f} deg, translation {np.linalg.norm(E[:3, 3]):.4f}")
    assert r.fitness > 0.5 and angle < 5 and np.linalg.norm(E[:3, 3]) < 0.05


def test_front_back_tells_back_views_by_free_space(chair_mesh):
    """Cameras known up to 180 degrees (what the symmetry prior gives): true depth of a chair from 30, 210, 120
    and 300 degrees, relative azimuths given modulo 180 (0, 0, 90, 90) -> flips (0, 1, 0, 1); the right pair of
    cameras leaves almost no free-space violation, the flipped one a lot."""
    from pc4novis.nvs.geometry import pose_from_angles
    from pc4novis.recon.multiview import free_space_violation, front_back

    v = render_pair(chair_mesh, [30.0, 210.0, 120.0, 300.0], [10.0] * 4, size=64)
    assert front_back(v["depth"], v["mask"], v["K"], [0.0, 0.0, 90.0, 90.0], 10.0) == [0, 1, 0, 1]
    # many photos: each flipped against the first alone
    assert front_back(v["depth"], v["mask"], v["K"], [0.0, 0.0, 90.0, 90.0], 10.0, max_exhaustive=2) == [0, 1, 0, 1]
    right, flipped = pose_from_angles(torch.tensor([30.0, 210.0]), torch.tensor([10.0, 10.0])), \
        pose_from_angles(torch.tensor([30.0, 30.0]), torch.tensor([10.0, 10.0]))
    ok = free_space_violation(v["depth"][1], v["mask"][1], right[1], v["depth"][0], v["mask"][0], right[0], v["K"])
    bad = free_space_violation(v["depth"][1], v["mask"][1], flipped[1], v["depth"][0], v["mask"][0], flipped[0],
                               v["K"])
    print(f"violation: right cameras {ok:.3f}, flipped {bad:.3f}")
    assert ok < 0.05 and bad > 0.2


def test_turn_search_matches_the_pairwise_test_and_mends_a_wrong_prior(chair_mesh):
    """``recon.turns``: the batched violation equals ``free_space_violation`` for the same cameras (fast path vs
    the obviously-correct one), and from true depth of a chair at 30, 210, 120, 300 degrees the grid search finds
    the relative turns (0, 180, 90, 270) within a grid step -- also when the prior says 60 degrees for the third
    photo (a misread side view, which no flip can mend), and with 3 photos by coordinate descent."""
    from pc4novis.nvs.geometry import pose_from_angles
    from pc4novis.recon.multiview import free_space_violation
    from pc4novis.recon.turns import search_turns, violation_by_turn

    v = render_pair(chair_mesh, [30.0, 210.0, 120.0, 300.0], [10.0] * 4, size=64)
    turns = torch.tensor([0.0, 37.0, 90.0, 180.0, 301.0])
    fast = violation_by_turn(v["depth"][1], v["mask"][1], v["depth"][0], v["mask"][0], v["K"], 10.0, turns)
    for t, f in zip(turns.tolist(), fast.tolist()):
        P = pose_from_angles(torch.tensor([100.0, 100.0 + t]), torch.tensor([10.0, 10.0]))
        ref = free_space_violation(v["depth"][1], v["mask"][1], P[0], v["depth"][0], v["mask"][0], P[1], v["K"])
        assert abs(f - ref) < 1e-6, (t, f, ref)
    want = np.array([0.0, 180.0, 90.0, 270.0])

    def err(got):
        d = np.abs(np.array(got) - want[:len(got)]) % 360
        return np.minimum(d, 360 - d).max()

    for prior, w in ((None, 0.0), ([0.0, 0.0, 60.0, 90.0], 0.2), ([0.0, 0.0, 90.0, 90.0], 0.2)):
        got = search_turns(v["depth"], v["mask"], v["K"], 10.0, prior, w)
        print(f"prior {prior} weight {w}: turns {got}")
        assert err(got) <= 5.0, got
    got = search_turns(v["depth"][:3], v["mask"][:3], v["K"], 10.0, [0.0, 0.0, 90.0], 0.2, max_combinations=1)
    assert err(got) <= 5.0, got


def test_turn_refinement_finds_the_degree_between_grid_steps(chair_mesh):
    """On a cost whose minimum lies between grid steps (turns 0, 182, 93, 267: a synthetic table, each pair's
    violation the angular error of its relative turn) the 1-degree refinement lands on it exactly, never moves
    further than its reach, and on a chair's true depth at off-grid turns it comes within 2 degrees."""
    from pc4novis.recon.turns import _angle, _refine, search_turns

    want = np.array([0.0, 182.0, 93.0, 267.0])
    table = np.zeros((4, 4, 360))
    for i in range(4):
        for j in range(4):
            table[i, j] = _angle(np.arange(360.0), want[j] - want[i]) / 180.0
    assert _refine([0.0, 180.0, 95.0, 265.0], table.copy(), None, 0.0, 4) == [0.0, 182.0, 93.0, 267.0]
    assert _refine([0.0, 180.0, 95.0, 265.0], table.copy(), None, 0.0, 1) == [0.0, 181.0, 94.0, 266.0]
    assert _refine([0.0, 180.0, 95.0, 265.0], table.copy(), None, 0.0, 0) == [0.0, 180.0, 95.0, 265.0]
    v = render_pair(chair_mesh, [30.0, 212.0, 123.0, 297.0], [10.0] * 4, size=64)
    for refine, tol in ((0, 5.0), (4, 2.0)):
        got = search_turns(v["depth"], v["mask"], v["K"], 10.0, None, 0.0, refine=refine)
        print(f"refine {refine}: turns {got}")
        assert _angle(np.array(got), want).max() <= tol, got


def test_front_back_chooses_the_flips_by_free_space(chair_mesh):
    """Photos known up to 180 degrees: free space flips the two turned by 180, with the exhaustive search and the
    pairwise one."""
    from pc4novis.recon import multiview

    v = render_pair(chair_mesh, [30.0, 210.0, 120.0, 300.0], [10.0] * 4, size=64)
    free = multiview.front_back(v["depth"], v["mask"], v["K"], [0.0, 0.0, 90.0, 90.0], 10.0)
    assert free == [0, 1, 0, 1]
    assert multiview.front_back(v["depth"], v["mask"], v["K"], [0.0, 0.0, 90.0, 90.0], 10.0, max_exhaustive=2) == free


def test_registration_at_a_known_turn_keeps_the_turn_and_tolerates_an_offset(car_mesh):
    """The transform is the turn alone (cameras on the framing sphere differ by a turn); the fitness is measured
    after the best translation, so a view whose depth sits 0.1 off still fits, and a wrong turn does not."""
    import open3d as o3d

    from pc4novis.recon.multiview import _yaw, registration_at

    az = [float(a) for a in range(0, 360, 30)]
    v = render_pair(car_mesh, az, [15.0] * len(az), size=64)
    full = fuse(backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], v["T"]), voxel=0.02)
    one = backproject_views(v["rgb"][1:2], v["depth"][1:2], v["mask"][1:2], v["K"], v["T"][1:2])
    M = _yaw(-40.0)
    M[:3, 3] = [0.08, 0.02, -0.06]
    src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(one.points @ M[:3, :3].T + M[:3, 3]))
    r = registration_at(src, full, 40.0)
    wrong = registration_at(src, full, 130.0)
    print(f"fitness right turn {r.fitness:.3f}, wrong turn {wrong.fitness:.3f}")
    assert np.allclose(r.transform, _yaw(40.0)) and r.fitness > 0.8 and wrong.fitness < 0.6


def test_fuse_without_poses_places_photos_by_the_prior(chair_mesh):
    """The shipped 64-px weights and symmetry prior: two photos of a chair from the front and the back (the
    prior alone cannot tell them apart) come out with their relative camera within 20 degrees of the truth."""
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.multiview import fuse_images

    model = load_model(default_weights(None))[0]
    v = render_pair(chair_mesh, [40.0, 220.0], [10.0, 10.0], size=64)
    rgbs = v["rgb"] * v["mask"] + (1 - v["mask"])
    _, info = fuse_images(model, rgbs, v["mask"], None, ReconOptions(input_elevation=10.0, views=6))
    est, true = np.asarray(info["poses"]), v["T"].numpy()
    R = (est[1][:3, :3] @ est[0][:3, :3].T).T @ (true[1][:3, :3] @ true[0][:3, :3].T)
    err = np.rad2deg(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))
    print(f"relative camera error {err:.1f} deg, fitness {info['views'][1]['fitness']}")
    assert err < 20


def test_fuse_with_poses_keeps_each_photos_depth(tiny_weights, chair_mesh, monkeypatch):
    """Posed photos reach the fusion with the depth the network gave them, not scaled or shifted to the cloud so
    far (the orbit's alignment moved good depth of photos 90 degrees apart); their points lie where that depth
    puts them: true depth, one photo's 5 % too far, comes back 5 % too far."""
    from pc4novis.nvs.geometry.depth import transform_points, unproject
    from pc4novis.nvs.weights import load_model
    from pc4novis.recon import multiview

    model, _ = load_model(tiny_weights)
    v = render_pair(chair_mesh, [0.0, 90.0, 180.0, 270.0], [10.0] * 4, size=32)
    given = v["depth"].clone()
    given[2] *= 1.05
    photos, net = v["rgb"] * v["mask"] + (1 - v["mask"]), model.depth

    class Given(torch.nn.Module):  # the photos' depth as given; any other batch (the orbit's) from the network
        def forward(self, x):
            return {"depth": given} if x.shape == photos.shape and torch.equal(x, photos) else net(x)

    model.depth = Given()
    seen = {}

    def capture(method, f, voxel):
        seen["f"] = f
        return real(method, f, voxel)

    real = multiview.run_fusion
    monkeypatch.setattr(multiview, "run_fusion", capture)
    cloud, info = multiview.fuse_images(model, photos, v["mask"], v["T"], ReconOptions(views=4))
    f = seen["f"]
    # the photos' visual hull: what is left lies inside every photo's silhouette at its pose; without the carve
    # the same fusion keeps the dropped points
    from pc4novis.recon.carve import inside_silhouette

    pts = np.asarray(cloud.points)
    assert all(inside_silhouette(pts, m, v["K"], T).all() for m, T in zip(v["mask"], v["T"]))
    raw, raw_info = multiview.fuse_images(model, photos, v["mask"], v["T"], ReconOptions(views=4, carve=False))
    assert raw_info["carved"] == 0 and len(raw.points) == len(pts) + info["carved"]
    assert torch.equal(f.depths[:4], given * v["mask"])
    P = transform_points(torch.linalg.inv(v["T"][2])[None], unproject(given[2:3], v["K"]))[0][v["mask"][2, 0] > 0.5]
    got = f.points.points[f.points.view == 2]
    assert len(got) and np.abs(got[:, None] - P.double().numpy()[None]).sum(-1).min(1).max() < 1e-4


def test_reconstruct_runs_with_any_weights(tiny_weights, chair_views):
    from pc4novis.nvs.weights import load_model

    model, _ = load_model(tiny_weights)
    v, _ = chair_views
    rgb = torch.nn.functional.interpolate(v["rgb"][:1], size=32, mode="area")[0]
    mask = (torch.nn.functional.interpolate(v["mask"][:1], size=32, mode="area")[0] > 0.5).float()
    r = reconstruct(model, rgb, mask, ReconOptions(views=6, orbit_elevations=(10.0, 30.0)))
    assert r.orbit.images.shape == (12, 3, 32, 32) and r.orbit.masks.shape == (12, 1, 32, 32)
    assert r.orbit.generated.sum() == 11 and torch.equal(r.orbit.images[0], rgb * mask + (1 - mask))
    assert len(r.alignment) == 12 and set(r.timings) >= {"orbit", "depth", "fusion", "total"}
    single = reconstruct(model, rgb, mask, ReconOptions(input_only=True))
    assert len(single.orbit.images) == 1 and not single.orbit.generated.any()
    assert torch.equal(single.orbit.images[0], r.orbit.images[0])
    # the input camera carves the 360 cloud: what it kept projects onto the mask, and without the carve the cloud
    # is the same fusion with those points back
    from pc4novis.recon.carve import inside_silhouette

    pts = np.asarray(r.cloud.points)
    assert inside_silhouette(pts, r.orbit.masks[0], r.orbit.K, r.orbit.poses[0]).all()
    raw = reconstruct(model, rgb, mask, ReconOptions(views=6, orbit_elevations=(10.0, 30.0), carve=False))
    assert raw.carved == 0 and len(raw.cloud.points) == len(pts) + r.carved


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", *args], cwd=cwd or ROOT, capture_output=True, text=True,
                          timeout=300)


def test_cli_reconstruct_mesh_synthesize(tiny_weights, input_png, tmp_path):
    out = tmp_path / "out"
    r = _cli("reconstruct", input_png, "-o", str(out), "--weights", tiny_weights, "--views", "6",
             "--mesh", "poisson", "--format", "glb", "--input-azimuth", "40", "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert {"cloud.ply", "views.png", "preview.png", "mesh.glb", "recon.json", "mask.png", "coarse.png",
            "viewer.html"} <= set(os.listdir(out))
    info = json.load(open(out / "recon.json"))
    assert info["views"] == 6 and info["points"] >= 10 and info["mesh"]["faces"] > 0
    import trimesh

    assert len(trimesh.load(out / "mesh.glb", force="mesh").faces) == info["mesh"]["faces"]
    r = _cli("mesh", str(out / "cloud.ply"), "-o", str(tmp_path / "m.obj"), "--method", "ball-pivoting")
    assert r.returncode == 0, r.stderr
    from viewer_data import embedded

    page = embedded(tmp_path / "viewer.html")  # beside the mesh: the cloud and the new mesh
    assert page["cloud"] == info["points"] and page["faces"] == len(trimesh.load(tmp_path / "m.obj", force="mesh").faces)
    r = _cli("synthesize", input_png, "--azimuth", "90", "-o", str(tmp_path / "n.png"), "--coarse",
             str(tmp_path / "c.png"), "--weights", tiny_weights)
    assert r.returncode == 0, r.stderr
    from PIL import Image

    assert Image.open(tmp_path / "n.png").size == (32, 32)


def test_cli_reconstruct_shards_over_ranks(tiny_weights, input_png, tmp_path):
    import shutil

    d = tmp_path / "imgs"
    d.mkdir()
    for i in range(3):
        shutil.copy(input_png, d / f"img{i}.png")
    env = {**os.environ, "RANK": "1", "WORLD_SIZE": "2"}
    r = subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", "reconstruct", str(d), "-o", str(tmp_path / "o"), "--weights",
                        tiny_weights, "--views", "4", "--quiet"], cwd=ROOT, capture_output=True, text=True, env=env,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path / "o")) == ["img1"] and "1 of 1 reconstructed" in r.stdout


@pytest.mark.parametrize("case", ["missing", "empty", "garbage", "white", "poses", "tiny_cloud", "bad_cloud",
                                  "tsdf_of_a_file"])
def test_cli_bad_input_one_line_no_partial_files(case, tiny_weights, input_png, tmp_path):
    from PIL import Image

    out = tmp_path / "out"
    w = ["--weights", tiny_weights]
    if case == "missing":
        args = ["reconstruct", str(tmp_path / "nope.png"), "-o", str(out), *w]
    elif case == "empty":
        (tmp_path / "e.png").write_bytes(b"")
        args = ["reconstruct", str(tmp_path / "e.png"), "-o", str(out), *w]
    elif case == "garbage":
        (tmp_path / "g.png").write_bytes(b"\x89PNG\r\n\x1a\n" + os.urandom(200))
        args = ["reconstruct", str(tmp_path / "g.png"), "-o", str(out), *w]
    elif case == "white":
        Image.new("RGB", (64, 64), "white").save(tmp_path / "w.png")
        args = ["reconstruct", str(tmp_path / "w.png"), "-o", str(out), *w]
    elif case == "poses":
        (tmp_path / "p.json").write_text(json.dumps({"views": [{"image": "chair.png", "azimuth": 0}]}))
        args = ["fuse", input_png, input_png, "-o", str(out), "--poses", str(tmp_path / "p.json"), *w]
    elif case == "tiny_cloud":
        import open3d as o3d

        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.random.rand(5, 3)))
        o3d.io.write_point_cloud(str(tmp_path / "c.ply"), pc)
        args = ["mesh", str(tmp_path / "c.ply"), "-o", str(out / "m.ply")]
        out.mkdir()
    elif case == "tsdf_of_a_file":  # the volume's surface needs the views: a cloud file has none
        import open3d as o3d

        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.random.default_rng(0).random((500, 3))))
        o3d.io.write_point_cloud(str(tmp_path / "c.ply"), pc)
        args = ["mesh", str(tmp_path / "c.ply"), "-o", str(out / "m.ply"), "--method", "tsdf"]
        out.mkdir()
    else:
        (tmp_path / "c.ply").write_text("not a cloud")
        args = ["mesh", str(tmp_path / "c.ply"), "-o", str(out / "m.ply")]
        out.mkdir()
    r = _cli(*args)
    assert r.returncode == 1, (r.stdout, r.stderr)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip() and not PROGRESS.match(ln)]
    assert len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in r.stderr, r.stderr
    if case == "white":  # a mask was made (empty): it is left to look at, with why the run stopped (issue 57)
        assert sorted(os.listdir(out)) == ["mask.png", "mask_overlay.png", "recon.json"]
        assert json.load(open(out / "recon.json"))["status"] == "stopped"
    else:
        assert not out.exists() or os.listdir(out) == []
    assert not [p for p in os.listdir(tmp_path) if ".tmp-" in p]


def test_read_poses_formats(tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.geometry import pose_from_angles
    from pc4novis.recon.multiview import read_poses

    p = tmp_path / "p.json"
    T = pose_from_angles(torch.tensor([30.0]), torch.tensor([20.0]))[0]
    p.write_text(json.dumps([{"image": "b.png", "world_to_camera": T.tolist()}, {"image": "a.png", "azimuth": 90}]))
    P = read_poses(str(p), ["x/a.png", "y/b.png"])
    assert torch.allclose(P[1], T, atol=1e-6)
    assert torch.allclose(P[0], pose_from_angles(torch.tensor([90.0]), torch.tensor([10.0]))[0], atol=1e-6)
    p.write_text(json.dumps([{"image": "a.png", "world_to_camera": [[2, 0, 0, 0]] * 4}, {"azimuth": 1}]))
    with pytest.raises(UserError):
        read_poses(str(p), ["a.png", "b.png"])


def test_evaluate_recon_rows(tiny_renders, tiny_weights):
    from pc4novis.nvs.weights import load_model
    from pc4novis.recon.evaluate import evaluate_recon, format_recon_table

    model, _ = load_model(tiny_weights)
    res = evaluate_recon(model, tiny_renders, inputs=(1, 2), objects="all", input_azimuths=(60.0,), input_elevation=0.0,
                         opts=ReconOptions(views=6), progress=False)
    assert set(res["rows"]) == {"input view", "360 fused", "2 views"}
    for r in res["rows"].values():
        assert r["n"] == 2 and 0 <= r["fscore@1%"] <= 1 and r["chamfer_l1"] > 0
    assert 0 <= res["rows"]["360 fused"]["generated_share@2%"] <= 1
    assert "360 fused" in format_recon_table(res)


def test_fuse_with_poses_and_refused_registration(tiny_weights, input_png, tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import load_model
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.recon.multiview import fuse_images

    (tmp_path / "p.json").write_text(json.dumps([{"azimuth": 40, "elevation": 10}, {"azimuth": 100, "elevation": 10}]))
    r = _cli("fuse", input_png, input_png, "-o", str(tmp_path / "f"), "--poses", str(tmp_path / "p.json"),
             "--weights", tiny_weights)
    assert r.returncode == 0, r.stderr
    assert {"cloud.ply", "preview.png", "fuse.json", "viewer.html"} <= set(os.listdir(tmp_path / "f"))
    model, _ = load_model(tiny_weights)
    inp = load_image(input_png, 32)
    rgbs, masks = torch.stack([inp.rgb, inp.rgb]), torch.stack([inp.mask, inp.mask])
    with pytest.raises(UserError, match="could not register"):
        fuse_images(model, rgbs, masks, None, ReconOptions(views=4), min_fitness=1.01)
    r = _cli("fuse", input_png, input_png, "-o", str(tmp_path / "g"), "--weights", tiny_weights)
    assert "give --poses when you know them" in r.stderr  # estimated cameras are said to be estimated


def test_symmetry_plane_from_ground_truth_depth(chair_mesh):
    from pc4novis.recon.symmetry import estimate_input_azimuth, plane_error

    az = [30.0, 50.0, 140.0, 220.0, 320.0]
    v = render_pair(chair_mesh, az, [10.0] * len(az), size=64)
    errs = []
    for i, a in enumerate(az):
        e = estimate_input_azimuth(v["depth"][i], v["mask"][i], v["K"], 10.0, rgb=v["rgb"][i])
        errs.append(plane_error(e["azimuth"], a))
    print("plane errors", errs)
    assert sum(err <= 10 for err in errs) >= 4
    assert plane_error(170.0, -5.0) == 5.0 and plane_error(0.0, 90.0) == 90.0


def test_reconstruct_creates_missing_parent_folders(tiny_weights, input_png, tmp_path):
    out = tmp_path / "not" / "yet" / "there"
    r = _cli("reconstruct", input_png, "-o", str(out), "--weights", tiny_weights, "--views", "4")
    assert r.returncode == 0, r.stderr
    assert (out / "cloud.ply").is_file()


def test_azimuth_prior_reference_values_and_round_trip(tiny_renders, tmp_path):
    import math

    from pc4novis.nvs.azimuth import AzimuthNet, load_azimuth_net, logits_to_azimuth, predict_azimuth, train_azimuth
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.jobs import AzimuthTrainOptions

    # one-hot bins decode to their centres; 170 and 10 degrees average to 0 (planes wrap at 180)
    big = torch.full((3, 9), -1e4)
    big[0, 2], big[1, 8] = 1e4, 1e4
    big[2, 0] = big[2, 8] = 0.0
    big[2, 1:8] = -1e4
    az, conf = logits_to_azimuth(big)
    assert az[0] == pytest.approx(40.0, abs=1e-3) and az[1] == pytest.approx(160.0, abs=1e-3)
    assert min(float(az[2]), 180 - float(az[2])) == pytest.approx(10.0, abs=1e-3)
    assert conf[0] == pytest.approx(1.0, abs=1e-4) and conf[2] < 1.0
    out = str(tmp_path / "az.safetensors")
    card = train_azimuth(AzimuthTrainOptions(tiny_renders, out, steps=3, batch_size=4), progress=False)
    assert card["views"] == 12 and card["framed"] is False  # one training object x 12 views
    net, card2 = load_azimuth_net(out)
    assert isinstance(net, AzimuthNet) and card2["bins"] == 9
    a, c = predict_azimuth(net, torch.rand(3, 32, 32))
    assert 0 <= a < 180 and 0 <= c <= 1 + 1e-6 and math.isfinite(a)
    # a period of 360 decodes one-hot bins to their centres over the whole circle
    az, _ = logits_to_azimuth(torch.where(torch.arange(18) == 13, 1e4, -1e4)[None], 360.0)
    assert az[0] == pytest.approx(260.0, abs=1e-3)
    with pytest.raises(UserError, match="cutouts"):
        train_azimuth(AzimuthTrainOptions(tiny_renders, out, steps=1, batch_size=4, target="elevation",
                                          cutouts="c.npz"), progress=False)


def test_azimuth_prior_photo_augmentation_and_cutouts(tiny_renders, tmp_path):
    from pc4novis.nvs.azimuth import photo_augment, train_azimuth
    from pc4novis.nvs.data.cutouts import render_cutouts
    from pc4novis.nvs.jobs import AzimuthTrainOptions

    from conftest import EXAMPLES

    x = torch.rand(4, 3, 32, 32)
    g = torch.Generator().manual_seed(0)
    same = photo_augment(x, g, zoom=(1.0, 1.0), shift=0.0, blur=0.0)
    assert torch.allclose(same, x, atol=1e-5)  # the identity transform leaves the image alone
    y = photo_augment(torch.ones(4, 3, 32, 32), g)
    assert torch.allclose(y, torch.ones_like(y))  # white stays white (zoomed-out borders are white)
    z = photo_augment(x, g)
    assert z.shape == x.shape and 0 <= z.min() and z.max() <= 1 and not torch.allclose(z, x)
    cut = str(tmp_path / "cut.npz")
    render_cutouts(EXAMPLES, cut, size=48, views=3, progress=False)
    card = train_azimuth(AzimuthTrainOptions(tiny_renders, str(tmp_path / "az.safetensors"), steps=2, batch_size=4,
                                             cutouts=cut), progress=False)
    assert card["views"] == 12 and card["cutout_views"] == 6 and card["augment"]


def test_generated_views_move_into_the_photos_frame(chair_mesh):
    """The first photo's orbit views join the photos in the photos' own frame; views near a photo stay out."""
    from types import SimpleNamespace

    from pc4novis.nvs.geometry import invert_pose
    from pc4novis.recon.fusion import FusionInput
    from pc4novis.recon.multiview import with_generated_views

    az = [0.0, 60.0, 120.0, 180.0, 240.0, 300.0]
    v = render_pair(chair_mesh, az, [10.0] * 6, size=48)
    T = v["T"].float()
    ref_vp = backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], T)
    orbit = SimpleNamespace(poses=T, generated=torch.tensor([False] + [True] * 5), images=v["rgb"], masks=v["mask"])
    ref = SimpleNamespace(orbit=orbit, points=ref_vp, depths=v["depth"])
    a = np.deg2rad(25.0)  # the photos' frame: the object turned 25 degrees about y and moved
    M = torch.eye(4)
    M[:3, :3] = torch.tensor([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]], dtype=torch.float32)
    M[:3, 3] = torch.tensor([0.1, 0.0, -0.2])
    for photos, added in (([0, 3], [1, 2, 4, 5]), ([0, 1], [2, 3, 4, 5])):  # 60 deg is a photo's: not added twice
        Tp = T[photos] @ invert_pose(M[None])[0]
        vp = backproject_views(v["rgb"][photos], v["depth"][photos], v["mask"][photos], v["K"], Tp)
        f = FusionInput(vp, v["rgb"][photos], v["depth"][photos], v["mask"][photos], v["K"], Tp)
        g, n = with_generated_views(f, ref, Tp[0])
        assert n == len(added) and torch.allclose(g.poses[2:], T[added] @ invert_pose(M[None])[0], atol=1e-5)
        for k, view in enumerate(added):  # each added view's points: the ref's, moved by M, with the new view id
            want = ref_vp.points[ref_vp.view == view] @ M[:3, :3].double().numpy().T + M[:3, 3].double().numpy()
            assert np.abs(g.points.points[g.points.view == 2 + k] - want).max() < 1e-4
        assert len(g.points.centres) == len(g.poses) == 2 + n and g.depths.shape[0] == 2 + n
