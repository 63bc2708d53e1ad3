"""Fusion of ground-truth renders reproduces the mesh; the metrics have the right reference values."""

import numpy as np
import pytest
import torch

from conftest import render_pair
from pc4novis.recon.fusion import backproject_views, fuse, reliable_mask
from pc4novis.recon.metrics import chamfer_fscore, visible_surface_samples


def test_metrics_reference_values():
    gt = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    m = chamfer_fscore(gt, gt)
    assert m["chamfer_l1"] == 0 and m["fscore@1%"] == 1.0
    shifted = gt + [0.1, 0, 0]
    m = chamfer_fscore(shifted, gt, thresholds=(0.01, 0.1))
    assert m["accuracy"] == pytest.approx(0.1) and m["fscore@1%"] == 0.0
    assert m["diagonal"] == pytest.approx(np.sqrt(3))
    assert chamfer_fscore(np.zeros((0, 3)), gt)["fscore@2%"] == 0.0


def test_reliable_mask_drops_jumps_and_edges():
    d = torch.full((1, 1, 10, 10), 3.0)
    d[..., 5:] = 3.5
    m = torch.ones_like(d)
    m[..., 0, :] = 0
    ok = reliable_mask(d, m, max_jump=0.1)
    assert not ok[0, 0, :, 4:6].any() and not ok[0, 0, 0:2].any() and ok[0, 0, 5, 1]


def test_fused_ground_truth_views_reproduce_the_car(car_mesh):
    az = [a for a in range(0, 360, 30) for _ in range(3)]
    v = render_pair(car_mesh, az, [0.0, 15.0, 30.0] * 12, size=96)
    # ground truth: the surface some camera of the paper's elevation band sees (not the car's interior)
    from pc4novis.nvs.geometry import camera_center_from_angles

    cams = camera_center_from_angles(torch.tensor([a for a in range(0, 360, 15) for _ in range(3)], dtype=torch.float64),
                                     torch.tensor([0.0, 15.0, 30.0] * 24, dtype=torch.float64)).numpy()
    gt = visible_surface_samples(car_mesh.vertices, car_mesh.faces, cams, 100000, seed=1)
    one = backproject_views(v["rgb"][:1], v["depth"][:1], v["mask"][:1], v["K"], v["T"][:1])
    allv = backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], v["T"])
    pc = fuse(allv, voxel=0.01)
    pts = np.asarray(pc.points)
    m1 = chamfer_fscore(one.points, gt)
    mf = chamfer_fscore(pts, gt)
    print(f"one view: F@1% {m1['fscore@1%']:.3f}, fused {len(az)} views: F@1% {mf['fscore@1%']:.3f}, "
          f"chamfer {mf['chamfer_l1']:.4f}, {len(pts)} points")
    assert mf["precision@1%"] > 0.95  # fused points lie on the surface
    assert mf["fscore@2%"] > 0.9 and mf["fscore@1%"] > m1["fscore@1%"] + 0.3
    # colours came along; normals point away from the object's inside (towards the cameras)
    assert np.asarray(pc.colors).shape == pts.shape
    n = np.asarray(pc.normals)
    assert np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-6)
    outward = ((pts - pts.mean(0)) * n).sum(1) > 0
    assert outward.mean() > 0.8


def _car_views(car_mesh):
    from pc4novis.nvs.geometry import camera_center_from_angles

    az = [a for a in range(0, 360, 30) for _ in range(2)]
    v = render_pair(car_mesh, az, [0.0, 30.0] * 12, size=64)
    cams = camera_center_from_angles(torch.tensor([a for a in range(0, 360, 15) for _ in range(2)], dtype=torch.float64),
                                     torch.tensor([0.0, 30.0] * 24, dtype=torch.float64)).numpy()
    return v, visible_surface_samples(car_mesh.vertices, car_mesh.faces, cams, 60000, seed=1)


def test_tsdf_of_ground_truth_views_reproduces_the_car(car_mesh):
    from pc4novis.recon.fusion import FusionInput, run_fusion, tsdf_fuse

    v, gt = _car_views(car_mesh)
    pc = tsdf_fuse(v["rgb"], v["depth"], v["mask"], v["K"], v["T"], voxel=0.01)
    m = chamfer_fscore(np.asarray(pc.points), gt)
    print(f"tsdf of 24 true views: {len(pc.points)} points, P@1% {m['precision@1%']:.3f} R@1% {m['recall@1%']:.3f}")
    assert m["precision@1%"] > 0.95 and m["fscore@1%"] > 0.9
    # colours are the renders': the car is not grey everywhere
    assert np.asarray(pc.colors).shape == (len(pc.points), 3) and np.asarray(pc.colors).std(0).max() > 0.05
    # the registered method: outward unit normals; no valid pixel -> an empty cloud, not an error
    f = FusionInput(backproject_views(v["rgb"], v["depth"], v["mask"], v["K"], v["T"]), v["rgb"], v["depth"],
                    v["mask"], v["K"], v["T"])
    pc = run_fusion("tsdf", f, 0.02)
    pts, n = np.asarray(pc.points), np.asarray(pc.normals)
    assert np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-6) and (((pts - pts.mean(0)) * n).sum(1) > 0).mean() > 0.8
    empty = FusionInput(backproject_views(v["rgb"], v["depth"], v["mask"] * 0, v["K"], v["T"]), v["rgb"], v["depth"],
                        v["mask"] * 0, v["K"], v["T"])
    assert len(run_fusion("tsdf", empty, 0.02).points) == 0


def test_tsdf_averages_noisy_depths_where_stacked_points_do_not(car_mesh):
    """Each view's depth off by its own random scale (as generated views are): the volume averages them."""
    from pc4novis.recon.fusion import tsdf_fuse

    v, gt = _car_views(car_mesh)
    g = torch.Generator().manual_seed(0)
    noisy = v["depth"] * (1 + 0.015 * torch.randn(len(v["depth"]), 1, 1, 1, generator=g))
    points = fuse(backproject_views(v["rgb"], noisy, v["mask"], v["K"], v["T"]), voxel=0.01)
    volume = tsdf_fuse(v["rgb"], noisy, v["mask"], v["K"], v["T"], voxel=0.01)
    mp, mv = chamfer_fscore(np.asarray(points.points), gt), chamfer_fscore(np.asarray(volume.points), gt)
    print(f"F@1% with 1.5 % depth noise per view: points {mp['fscore@1%']:.3f}, tsdf {mv['fscore@1%']:.3f}")
    assert mv["fscore@1%"] > mp["fscore@1%"] + 0.05


def test_tsdf_refuses_a_volume_too_fine_for_memory(car_mesh):
    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.fusion import tsdf_fuse

    v, _ = _car_views(car_mesh)
    with pytest.raises(UserError, match="larger --voxel"):
        tsdf_fuse(v["rgb"][:1], v["depth"][:1], v["mask"][:1], v["K"], v["T"][:1], voxel=0.001)


def test_tsdf_weights_pull_the_surface_towards_the_heavier_view():
    """Two views from one camera see a wall at depth 3.0 and 3.06: weights 3 : 1 put it at ~3.015."""
    from pc4novis.nvs.geometry import intrinsics_from_fov
    from pc4novis.recon.fusion import FusionInput, ViewPoints, tsdf_fuse

    K = intrinsics_from_fov(40.0, 32, 32)
    d = torch.stack([torch.full((1, 32, 32), 3.0), torch.full((1, 32, 32), 3.06)])
    rgb, mask, T = torch.ones(2, 3, 32, 32), torch.ones(2, 1, 32, 32), torch.eye(4).expand(2, 4, 4)
    for w, want in (([1, 1], 3.03), ([3, 1], 3.015), ([1, 3], 3.045)):
        pc = tsdf_fuse(rgb, d, mask, K, T, voxel=0.01, trunc=0.08, weights=w)  # both inside each truncation
        z = np.median(np.asarray(pc.points)[:, 2])
        assert abs(z - want) < 0.004, (w, z)
    f = FusionInput(ViewPoints(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0, int), np.zeros((0, 3))), rgb, d,
                    mask, K, torch.eye(4).expand(19, 4, 4))
    assert f.view_weights() == [6] + [1] * 18  # an 18-view orbit's input counts as 6 generated views
    f.real = 2  # several photos share the weight: 17 / (3 x 2) -> 3 each
    assert f.view_weights() == [3] * 2 + [1] * 17


def test_silhouette_carve_keeps_the_true_surface_and_drops_the_inputs_background(car_mesh):
    import open3d as o3d

    from pc4novis.nvs.geometry import camera_center_from_angles, intrinsics_from_fov
    from pc4novis.recon.carve import carve_cloud, inside_silhouette

    v = render_pair(car_mesh, [30.0], [10.0], size=64)
    mask, K, T = v["mask"][0], v["K"], v["T"][0]
    cams = camera_center_from_angles(torch.arange(0.0, 360.0, 30.0, dtype=torch.float64),
                                     torch.full((12,), 10.0, dtype=torch.float64)).numpy()
    gt = visible_surface_samples(car_mesh.vertices, car_mesh.faces, cams, 20000, seed=2)
    # every surface point, seen or hidden, lies in the cone of the silhouette: all of them reach a mask value
    # above 0 in the right pixel convention, fewer with K's centre half a pixel off
    assert inside_silhouette(gt, mask, K, T, threshold=0.01).mean() > 0.999
    off = K.clone()
    off[1, 2] -= 0.5
    assert inside_silhouette(gt, mask, off, T, threshold=0.01).mean() < 0.99
    # the default threshold (.3) gives up points within a pixel of the edge that the mask's pixels do not cover
    assert 0.95 < inside_silhouette(gt, mask, K, T).mean() < 0.999
    # moved sideways by a third of the object (along the camera's x axis): mostly off the silhouette
    right = torch.linalg.inv(T)[:3, 0].numpy()
    assert inside_silhouette(gt + 0.6 * right, mask, K, T).mean() < 0.5
    # behind the camera: never kept, even where it would project onto the object
    centre = torch.linalg.inv(T)[:3, 3].numpy()
    assert not inside_silhouette(2 * centre - gt[:100], mask, K, T).any()
    # reference values: a one-pixel mask at (u, v) = (10, 20), read bilinearly (pixel centres at integers)
    K8 = intrinsics_from_fov(40.0, 32, 32, dtype=torch.float64)
    one = torch.zeros(1, 32, 32)
    one[0, 20, 10] = 1.0
    eye = torch.eye(4, dtype=torch.float64)
    fx, cx, cy = float(K8[0, 0]), float(K8[0, 2]), float(K8[1, 2])
    pts = np.array([[(u - cx) / fx * 2.0, (20 - cy) / fx * 2.0, 2.0] for u in (10.0, 10.6, 10.8, 9.2)])
    assert inside_silhouette(pts, one, K8, eye).tolist() == [True, True, False, False]
    assert inside_silhouette(pts, one, K8, eye, threshold=0.1).tolist() == [True, True, True, True]
    # read at the nearest pixel: 10.6 and 9.2 round to other pixels, 10.8 too
    assert inside_silhouette(pts, one, K8, eye, 0.5, mode="nearest").tolist() == [True, False, False, False]
    # the Open3D cloud: points and normals of the kept ones, the count of the dropped
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.concatenate([gt[:50], gt[:50] + 0.6 * right])))
    pc.estimate_normals()
    carved, dropped = carve_cloud(pc, mask, K, T)
    assert dropped == 100 - len(carved.points) and carved.has_normals()
    assert inside_silhouette(np.asarray(carved.points), mask, K, T).all()
    with pytest.raises(ValueError, match=r"\(1, H, W\)"):
        inside_silhouette(gt, mask[0], K, T)
