"""Augmentations keep the geometry exact: the mirrored pair warps like the mirror image of the pair."""

import torch

from conftest import render_pair
from pc4novis.nvs.data.augment import augment_batch, hue_rotate, mirror_pair
from pc4novis.nvs.geometry import coarse_view, mirror_transform, reflection_matrix, relative_transform


def _batch(r, s, t):
    Ts, Tt = r["T"][s:s + 1], r["T"][t:t + 1]
    return {"src_rgb": r["rgb"][s:s + 1], "tgt_rgb": r["rgb"][t:t + 1], "src_mask": r["mask"][s:s + 1],
            "tgt_mask": r["mask"][t:t + 1], "src_depth": r["depth"][s:s + 1], "tgt_depth": r["depth"][t:t + 1],
            "theta": relative_transform(Ts, Tt), "src_pose": Ts, "tgt_pose": Tt, "K": r["K"]}


def _coarse(b):
    mirror = mirror_transform(b["src_pose"], reflection_matrix())
    return coarse_view(b["src_rgb"], b["src_depth"] * b["src_mask"], b["K"], b["theta"], b["src_mask"], mirror=mirror)


def test_mirrored_pair_is_the_mirror_image_of_the_pair(chair_mesh):
    r = render_pair(chair_mesh, [30.0, 100.0], [10.0, 20.0], size=96)
    b = _batch(r, 0, 1)
    m = mirror_pair(b, torch.tensor([True]))
    # poses stay proper rotations and theta stays their relative transform
    assert torch.allclose(torch.linalg.det(m["src_pose"][:, :3, :3]), torch.ones(1), atol=1e-5)
    assert torch.allclose(m["theta"], relative_transform(m["src_pose"], m["tgt_pose"]), atol=1e-5)
    a, f = _coarse(b), _coarse(m)
    both = a.mask.flip(-1).bool() & f.mask.bool()
    union = a.mask.flip(-1).bool() | f.mask.bool()
    assert both.sum() / union.sum() > 0.97  # ties in the z-buffer may round either way
    diff = (a.image.flip(-1) - f.image).abs().amax(1, keepdim=True)[both]
    assert (diff < 0.02).float().mean() > 0.97
    # the mirrored coarse view reproduces the mirrored target where points land
    err = (f.image - m["tgt_rgb"]).abs().amax(1, keepdim=True)[f.mask.bool() & (m["tgt_mask"] > 0)]
    assert (err < 0.1).float().mean() > 0.8


def test_hue_rotation_keeps_greys_and_is_periodic():
    g = torch.Generator().manual_seed(0)
    x = torch.rand(2, 3, 8, 8, generator=g) * 0.8 + 0.1
    grey = torch.full((2, 3, 4, 4), 0.7)
    assert torch.allclose(hue_rotate(grey, torch.tensor([50.0, -120.0])), grey, atol=1e-5)
    assert torch.allclose(hue_rotate(x, torch.tensor([360.0, 0.0])), x, atol=1e-4)
    y = hue_rotate(x, torch.tensor([90.0, 90.0]))
    assert (y - x).abs().mean() > 0.02
    # luma is kept (before clamping)
    w = torch.tensor([0.299, 0.587, 0.114]).view(1, 3, 1, 1)
    inside = ((y > 0) & (y < 1)).all(1)
    assert torch.allclose((y * w).sum(1)[inside], (x * w).sum(1)[inside], atol=1e-4)


def test_augment_batch_is_seeded():
    b = {"src_rgb": torch.rand(4, 3, 8, 8), "tgt_rgb": torch.rand(4, 3, 8, 8), "src_mask": torch.ones(4, 1, 8, 8),
         "tgt_mask": torch.ones(4, 1, 8, 8), "theta": torch.eye(4).repeat(4, 1, 1),
         "src_pose": torch.eye(4).repeat(4, 1, 1), "tgt_pose": torch.eye(4).repeat(4, 1, 1)}
    a1 = augment_batch(b, 0.5, 30.0, torch.Generator().manual_seed(3))
    a2 = augment_batch(b, 0.5, 30.0, torch.Generator().manual_seed(3))
    assert all(torch.equal(a1[k], a2[k]) for k in a1)
    assert not torch.equal(a1["src_rgb"], b["src_rgb"])


def test_rolled_view_is_the_render_of_the_rolled_camera(chair_mesh):
    """roll_views(view of T, a) is the render from R_z(-a) T (a roll about the optical axis): the same silhouette
    and, where both see the object, the same depth (z is unchanged by a roll)."""
    import numpy as np

    from pc4novis.nvs.data.augment import roll_views
    from pc4novis.nvs.data.render import Renderer

    r = render_pair(chair_mesh, [30.0], [10.0], size=128)
    a = 25.0
    c, s = np.cos(np.deg2rad(-a)), np.sin(np.deg2rad(-a))
    Rz = np.eye(4)
    Rz[:2, :2] = [[c, -s], [s, c]]
    T = Rz @ r["T"][0].double().numpy()
    out = Renderer(chair_mesh).render(T[None], r["K"].double().numpy(), 128, 128, 1)
    true_mask = torch.from_numpy(out["hit"][0])
    true_depth = torch.from_numpy(out["depth"][0]).float()
    x, d = roll_views(r["rgb"], r["depth"] * r["mask"], torch.tensor([a]))
    mask = d[0, 0] > 0
    iou = (mask & true_mask).sum() / (mask | true_mask).sum()
    assert iou > 0.93, f"rolled silhouette IoU {iou:.3f}: the turn is not the camera's roll"
    both = mask & true_mask
    err = (d[0, 0] - true_depth)[both].abs()
    assert err.median() < 0.01 and (err < 0.05).float().mean() > 0.95  # nearest sampling: up to half a pixel off
    near = torch.nn.functional.max_pool2d(mask[None, None].float(), 5, 1, 2)[0, 0] > 0
    assert torch.allclose(x[0][:, ~near], torch.ones(1), atol=1e-4)  # white away from the object, corners too
    # the other way round is a different picture: the test can tell the sign
    _, wrong = roll_views(r["rgb"], r["depth"] * r["mask"], torch.tensor([-a]))
    w = wrong[0, 0] > 0
    assert (w & true_mask).sum() / (w | true_mask).sum() < 0.8
    # a turn of 0 changes nothing
    x0, d0 = roll_views(r["rgb"], r["depth"], torch.zeros(1))
    assert torch.allclose(d0, r["depth"]) and torch.allclose(x0, r["rgb"], atol=1e-5)


def _ray_depth(vertices, faces, T, K, size):
    """z-depth (size, size) of a triangle soup from world-to-camera T (4, 4): rays through pixel centres with
    camera-z 1, so open3d's t_hit is the z-depth (0 where nothing is hit)."""
    import numpy as np
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)), o3d.core.Tensor(faces.astype(np.uint32)))
    v, u = np.mgrid[:size, :size].astype(np.float64)
    d_cam = np.stack([u, v, np.ones_like(u)], -1) @ np.linalg.inv(K).T
    R, t = T[:3, :3], T[:3, 3]
    origin = np.broadcast_to(-R.T @ t, d_cam.shape)
    rays = np.concatenate([origin, d_cam @ R], -1).astype(np.float32)  # world direction R^T d per pixel
    hit = scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
    return np.where(np.isfinite(hit), hit, 0.0)


def test_union_of_two_views_is_the_render_of_the_two_objects(chair_mesh, car_mesh):
    """union_views(chair from T_a, car from T_b) is the depth of the chair plus the car turned by T_a^-1 T_b, seen
    from T_a (one elevation: the turn is about the vertical axis), cast here by open3d's own rays."""
    import numpy as np

    from pc4novis.nvs.data.augment import union_views

    a, b = render_pair(chair_mesh, [30.0], [10.0], size=96), render_pair(car_mesh, [100.0], [10.0], size=96)
    Ta, Tb, K = a["T"][0].double().numpy(), b["T"][0].double().numpy(), a["K"].double().numpy()
    M = np.linalg.inv(Ta) @ Tb
    assert np.allclose(M[:3, 3], 0, atol=1e-6) and np.allclose(M[:3, :3] @ [0, 1, 0], [0, 1, 0], atol=1e-6)
    car_turned = car_mesh.vertices @ M[:3, :3].T
    verts = np.concatenate([chair_mesh.vertices, car_turned])
    faces = np.concatenate([chair_mesh.faces, car_mesh.faces + len(chair_mesh.vertices)])
    true = torch.from_numpy(_ray_depth(verts, faces, Ta, K, 96)).float()
    x, d = union_views(a["rgb"], a["depth"] * a["mask"], b["rgb"], b["depth"] * b["mask"])
    got = d[0, 0]
    both = (got > 0) & (true > 0)
    iou = both.sum() / ((got > 0) | (true > 0)).sum()
    assert iou > 0.97, f"union silhouette IoU {iou:.3f}"
    err = (got - true)[both].abs()
    assert err.median() < 1e-3 and (err < 0.02).float().mean() > 0.97
    # each pixel's colour is its nearer object's
    b_front = (b["depth"][0, 0] * b["mask"][0, 0] > 0) & (got == b["depth"][0, 0]) & (got > 0)
    assert b_front.any() and (~b_front & (got > 0)).any()
    assert torch.equal(x[0][:, b_front], b["rgb"][0][:, b_front])
    assert torch.equal(x[0][:, ~b_front], a["rgb"][0][:, ~b_front])
    # a turn the other way is a different object: the test can tell
    wrong_verts = np.concatenate([chair_mesh.vertices, car_mesh.vertices @ M[:3, :3]])
    wrong = torch.from_numpy(_ray_depth(wrong_verts, faces, Ta, K, 96)).float()
    w_both = (got > 0) & (wrong > 0)
    assert ((got - wrong)[w_both].abs() < 0.02).float().mean() < 0.9
