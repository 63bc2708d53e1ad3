"""Camera convention, projections, splatting against a loop reference, gradients."""

import math

import pytest
import torch

from pc4novis.nvs.geometry import (
    backward_warp,
    camera_center,
    camera_center_from_angles,
    coarse_view,
    flow_field,
    intrinsics_from_fov,
    invert_pose,
    look_at,
    normals_from_depth,
    pose_from_angles,
    project,
    reflection_matrix,
    relative_transform,
    scale_intrinsics,
    splat,
    splat_reference,
    transform_points,
    unproject,
)

pytestmark = pytest.mark.isa  # float thresholds: run again with the narrowest CPU kernels (scripts/test.sh)


def test_intrinsics_reference_value():
    K = intrinsics_from_fov(90.0, 64, 128)
    assert torch.allclose(K, torch.tensor([[32.0, 0, 63.5], [0, 32.0, 31.5], [0, 0, 1]]), atol=1e-5)
    with pytest.raises(ValueError, match="fov"):
        intrinsics_from_fov(0.0, 64)


def test_scale_intrinsics_keeps_pixel_centres():
    K = intrinsics_from_fov(40.0, 64)
    K2 = scale_intrinsics(K, 2.0)
    assert torch.allclose(K2, intrinsics_from_fov(40.0, 128), atol=1e-4)


def test_pose_convention():
    T = pose_from_angles(torch.tensor([0.0, 90.0, 0.0]), torch.tensor([0.0, 0.0, 30.0]), 3.0)
    R = T[:, :3, :3]
    assert torch.allclose(R @ R.transpose(1, 2), torch.eye(3).expand(3, 3, 3), atol=1e-6)
    assert torch.allclose(torch.linalg.det(R), torch.ones(3), atol=1e-6)
    # azimuth 0: camera on +z looking at the origin, image right = world +x, image down = world -y
    assert torch.allclose(camera_center(T[0]), torch.tensor([0.0, 0.0, 3.0]), atol=1e-6)
    assert torch.allclose(R[0], torch.tensor([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]]), atol=1e-6)
    # azimuth 90 puts the camera on +x
    assert torch.allclose(camera_center(T[1]), torch.tensor([3.0, 0.0, 0.0]), atol=1e-5)
    # elevation raises the camera; the origin stays on the optical axis at the distance
    c = camera_center(T[2])
    assert c[1] > 0 and math.isclose(float(c.norm()), 3.0, rel_tol=1e-6)
    origin_cam = transform_points(T, torch.zeros(3, 1, 3))
    assert torch.allclose(origin_cam[:, 0], torch.tensor([0.0, 0.0, 3.0]).expand(3, 3), atol=1e-5)
    assert torch.allclose(camera_center_from_angles(90.0, 0.0, 2.0), torch.tensor([[2.0, 0.0, 0.0]]), atol=1e-6)


def test_relative_transform_and_inverse():
    Ts = pose_from_angles(torch.tensor([10.0, 50.0]), torch.tensor([0.0, 20.0]))
    Tt = pose_from_angles(torch.tensor([70.0, 300.0]), torch.tensor([10.0, 0.0]))
    th = relative_transform(Ts, Tt)
    P = torch.randn(2, 5, 3)
    Pw = transform_points(invert_pose(Ts), P)
    assert torch.allclose(transform_points(th, P), transform_points(Tt, Pw), atol=1e-5)
    assert torch.allclose(invert_pose(Ts) @ Ts, torch.eye(4).expand(2, 4, 4), atol=1e-6)
    assert torch.allclose(relative_transform(Ts, Ts), torch.eye(4).expand(2, 4, 4), atol=1e-6)


def test_look_at_straight_down_is_finite():
    T = look_at(torch.tensor([[0.0, 3.0, 0.0]]))
    assert torch.isfinite(T).all()


def test_flow_field_matches_explicit_formula():
    """phi = K theta K^-1 D p (eq. 3), written out with homogeneous coordinates."""
    torch.manual_seed(0)
    K = intrinsics_from_fov(40.0, 6, 7)
    depth = 2.0 + torch.rand(1, 1, 6, 7)
    th = relative_transform(pose_from_angles([0.0], [0.0]), pose_from_angles([25.0], [10.0]))
    uv, z = flow_field(depth, K, th)
    for v in range(6):
        for u in range(7):
            p = torch.tensor([u, v, 1.0])
            Ps = torch.linalg.inv(K) @ (depth[0, 0, v, u] * p)
            Pt = th[0, :3, :3] @ Ps + th[0, :3, 3]
            q = K @ Pt
            assert torch.allclose(uv[0, v, u], q[:2] / q[2], atol=1e-4)
            assert torch.allclose(z[0, v, u], q[2], atol=1e-5)


def test_normals_of_a_plane():
    K = intrinsics_from_fov(40.0, 32)
    # plane through (0, 0, 3) with normal n: depth of each pixel ray
    n = torch.nn.functional.normalize(torch.tensor([0.3, -0.2, -1.0]), dim=0)
    from pc4novis.nvs.geometry import pixel_grid

    rays = pixel_grid(32, 32) @ torch.linalg.inv(K).T
    depth = (3.0 * n[2]) / (rays @ n)
    N = normals_from_depth(depth[None, None], K)
    assert torch.allclose(N[0], n.expand(32, 32, 3), atol=1e-4)


def test_normals_ignore_depth_jumps():
    K = intrinsics_from_fov(40.0, 16)
    depth = torch.full((1, 1, 16, 16), 3.0)
    depth[..., 8:] = 4.0  # a step: both sides are fronto-parallel planes
    N = normals_from_depth(depth, K)
    # Away from the image border, a fronto-parallel plane's normal is -z-ish (facing the camera).
    assert (N[0, 2:-2, 2:-2, 2] < -0.95).all()


def _random_cloud(B=2, N=300, H=9, W=11, seed=0):
    g = torch.Generator().manual_seed(seed)
    K = intrinsics_from_fov(50.0, H, W)
    uv = torch.rand(B, N, 2, generator=g) * torch.tensor([W + 2.0, H + 2.0]) - 1.0
    # Snap a third of the points to shared pixels and depths, to exercise ties.
    z = 1.0 + torch.rand(B, N, generator=g) * 3
    z[:, ::3] = 2.0
    uv[:, ::3] = uv[:, :1]
    pts = torch.cat([(uv - K[:2, 2]) / K[0, 0] * z.unsqueeze(-1), z.unsqueeze(-1)], -1)
    pts[:, 5, 2] = -1.0  # behind the camera
    vals = torch.rand(B, N, 3, generator=g)
    valid = torch.rand(B, N, generator=g) > 0.1
    return pts, vals, K, H, W, valid


def test_splat_matches_loop_reference():
    pts, vals, K, H, W, valid = _random_cloud()
    fast = splat(pts, vals, K, H, W, valid)
    ref = splat_reference(pts, vals, K, H, W, valid)
    assert torch.equal(fast.index, ref.index)
    assert torch.allclose(fast.image, ref.image)
    assert torch.allclose(fast.depth, ref.depth)
    assert torch.equal(fast.mask, ref.mask)
    assert fast.mask.sum() > 20


def test_splat_nearest_wins_and_shapes():
    K = intrinsics_from_fov(60.0, 4)
    pts = torch.tensor([[[0.0, 0.0, 3.0], [0.0, 0.0, 2.0], [0.0, 0.0, 5.0]]])
    vals = torch.tensor([[[1.0], [2.0], [3.0]]])
    s = splat(pts, vals, K, 4, 4)
    assert s.image.shape == (1, 1, 4, 4) and s.mask.shape == (1, 1, 4, 4) and s.index.shape == (1, 4, 4)
    u = v = int(round(float(K[0, 2])))
    assert s.image[0, 0, v, u] == 2.0 and s.depth[0, 0, v, u] == 2.0 and s.index[0, v, u] == 1
    assert s.mask.sum() == 1


def test_splat_gradient_reaches_values_only_where_they_land():
    pts, vals, K, H, W, valid = _random_cloud(B=1, N=50)
    vals = vals.clone().requires_grad_(True)
    s = splat(pts, vals, K, H, W, valid)
    s.image.sum().backward()
    winners = set(s.index[s.index >= 0].tolist())
    g = vals.grad[0].abs().sum(-1)
    assert all((g[i] > 0) == (i in winners) for i in range(50))


def test_splat_input_checks():
    with pytest.raises(ValueError, match="points"):
        splat(torch.zeros(2, 3), torch.zeros(2, 3), torch.eye(3), 4, 4)
    with pytest.raises(ValueError, match="values"):
        splat(torch.zeros(1, 5, 3), torch.zeros(1, 4, 3), torch.eye(3), 4, 4)


def test_identity_warp_is_exact():
    torch.manual_seed(0)
    K = intrinsics_from_fov(40.0, 16)
    img = torch.rand(2, 3, 16, 16)
    depth = 2.0 + torch.rand(2, 1, 16, 16)
    eye = torch.eye(4).expand(2, 4, 4)
    s = coarse_view(img, depth, K, eye, cull=False)
    assert torch.allclose(s.image, img) and torch.allclose(s.depth, depth)
    w, valid = backward_warp(img, depth, K, eye)
    assert torch.allclose(w, img, atol=1e-5) and valid.all()


def test_backward_warp_gradcheck():
    torch.manual_seed(0)
    K = intrinsics_from_fov(40.0, 6).double()
    img = torch.rand(1, 2, 6, 6, dtype=torch.float64, requires_grad=True)
    depth = (2.5 + 0.1 * torch.rand(1, 1, 6, 6, dtype=torch.float64)).requires_grad_(True)
    th = relative_transform(pose_from_angles(torch.tensor([0.0]).double(), torch.tensor([0.0]).double()),
                            pose_from_angles(torch.tensor([3.0]).double(), torch.tensor([1.0]).double()))
    assert torch.autograd.gradcheck(lambda i, d: backward_warp(i, d, K, th)[0], (img, depth), eps=1e-6, atol=1e-4)


def test_reflection_matrix():
    M = reflection_matrix()
    assert torch.allclose(M, torch.diag(torch.tensor([-1.0, 1.0, 1.0, 1.0])))
    M2 = reflection_matrix([0.0, 0.0, 2.0])
    assert torch.allclose(M2 @ M2, torch.eye(4))


def test_project_shapes():
    P = torch.randn(3, 4, 5, 3).abs() + 1
    uv, z = project(P, intrinsics_from_fov(40.0, 8))
    assert uv.shape == (3, 4, 5, 2) and z.shape == (3, 4, 5)
    with pytest.raises(ValueError, match="depth"):
        unproject(torch.ones(1, 8, 8), torch.eye(3))
