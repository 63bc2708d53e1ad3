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
