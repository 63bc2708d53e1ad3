"""The warping code reproduces renders of known meshes with known cameras.

Bars (issue: foundation): on pixels where the warped point's depth agrees with
the ground-truth depth (1 % of the camera distance), >= 90 % of colours match
within 0.05; unproject -> project is the identity to 1e-4 px; occlusion
removal drops >= 90 % of truly back-facing points and keeps >= 90 % of the
points the target sees; symmetry adds points that match with the same bar.
"""

import numpy as np
import pytest
import torch

from conftest import render_pair
from pc4novis.nvs.data.mesh import MeshData
from pc4novis.nvs.geometry import (
    DEFAULT_DISTANCE,
    backward_warp,
    camera_center,
    coarse_view,
    flow_field,
    mirror_transform,
    project,
    reflection_matrix,
    relative_transform,
    transform_points,
    unproject,
)

TOL_DEPTH = 0.01 * DEFAULT_DISTANCE
TOL_COLOUR = 0.05
AZ, EL = 30.0, 10.0


def forward_match(v, cull=False, mirror=None):
    theta = relative_transform(v["T"][:1], v["T"][1:])
    s = coarse_view(v["rgb"][:1], v["depth"][:1], v["K"], theta, v["mask"][:1], cull=cull, mirror=mirror)
    agree = (s.mask[0, 0] > 0) & (v["mask"][1, 0] > 0) & ((s.depth[0, 0] - v["depth"][1, 0]).abs() < TOL_DEPTH)
    ok = (s.image[0] - v["rgb"][1]).abs().amax(0) <= TOL_COLOUR
    return s, agree, ok


@pytest.mark.parametrize("which", ["chair", "car"])
def test_forward_warp_reproduces_target_render(which, chair_mesh, car_mesh):
    v = render_pair(chair_mesh if which == "chair" else car_mesh, [AZ, AZ + 40], [EL, EL])
    _, agree, ok = forward_match(v)
    assert agree.sum() > 3000, "too few agreeing pixels to judge"
    frac = ok[agree].float().mean().item()
    print(f"{which}: forward-warp colour match {frac:.3f} on {int(agree.sum())} px")
    assert frac >= 0.90


def test_forward_warp_reproduces_renders_of_a_mesh_with_flipped_faces(chair_mesh):
    """The same bar on the chair with 30 % of its faces' winding reversed (normals from mixed-winding faces)."""
    from conftest import flip_winding

    _, flipped = flip_winding(chair_mesh)
    v = render_pair(flipped, [AZ, AZ + 40], [EL, EL])
    _, agree, ok = forward_match(v)
    assert agree.sum() > 3000
    frac = ok[agree].float().mean().item()
    print(f"flipped chair: forward-warp colour match {frac:.3f} on {int(agree.sum())} px")
    assert frac >= 0.90


@pytest.mark.parametrize("which", ["chair", "car"])
def test_backward_warp_reproduces_source_render(which, chair_mesh, car_mesh):
    v = render_pair(chair_mesh if which == "chair" else car_mesh, [AZ, AZ + 40], [EL, EL])
    theta = relative_transform(v["T"][:1], v["T"][1:])
    warped, valid = backward_warp(v["rgb"][1:], v["depth"][:1], v["K"], theta, v["mask"][1:], min_footprint=0.5)
    sampled_depth, _ = backward_warp(v["depth"][1:], v["depth"][:1], v["K"], theta, v["mask"][1:])
    _, z = flow_field(v["depth"][:1], v["K"], theta)
    agree = (valid[0, 0] > 0) & ((z[0] - sampled_depth[0, 0]).abs() < TOL_DEPTH)
    assert agree.sum() > 3000
    frac = ((warped[0] - v["rgb"][0]).abs().amax(0)[agree] <= TOL_COLOUR).float().mean().item()
    print(f"{which}: backward-warp colour match {frac:.3f} on {int(agree.sum())} px")
    assert frac >= 0.90


@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_unproject_project_identity(dtype, car_mesh):
    v = render_pair(car_mesh, [AZ], [EL], size=128)
    d = v["depth"].to(dtype)
    P = unproject(d, v["K"].to(dtype))
    uv, z = project(P, v["K"].to(dtype))
    vv, uu = torch.meshgrid(torch.arange(128, dtype=dtype), torch.arange(128, dtype=dtype), indexing="ij")
    m = d[0, 0] > 0
    err = torch.maximum((uv[0, ..., 0] - uu).abs(), (uv[0, ..., 1] - vv).abs())[m].max().item()
    assert err < 1e-4
    assert torch.allclose(z[0][m], d[0, 0][m])


def test_depth_is_z_depth_on_the_mesh(car_mesh):
    """Back-projected render depth lands on the mesh surface (so depth is z, not ray length)."""
    import open3d as o3d

    v = render_pair(car_mesh, [AZ], [EL], size=96)
    P = unproject(v["depth"], v["K"])[0][v["mask"][0, 0] > 0]
    from pc4novis.nvs.geometry import invert_pose

    Pw = transform_points(invert_pose(v["T"][:1]), P[None])[0]
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(car_mesh.vertices.astype(np.float32)),
                        o3d.core.Tensor(car_mesh.faces.astype(np.uint32)))
    dist = scene.compute_distance(o3d.core.Tensor(Pw.numpy().astype(np.float32))).numpy()
    assert np.median(dist) < 2e-4 and np.quantile(dist, 0.99) < 2e-3


@pytest.mark.parametrize("which", ["chair", "car"])
def test_occlusion_removal(which, chair_mesh, car_mesh):
    """Counted over six source azimuths (a few hundred back-facing pixels each) at a -> a + 40."""
    from pc4novis.nvs.geometry import invert_pose

    back_n = removed_n = seen_n = kept_n = 0
    for a in range(0, 360, 60):
        v = render_pair(chair_mesh if which == "chair" else car_mesh, [a, a + 40.0], [EL, EL])
        theta = relative_transform(v["T"][:1], v["T"][1:])
        s = coarse_view(v["rgb"][:1], v["depth"][:1], v["K"], theta, v["mask"][:1], cull=True)
        kept = s.source_visible[0, 0]
        fg = v["mask"][0, 0] > 0
        # Truth from the mesh: the pixel's true normal against the direction to the target camera.
        Pw = transform_points(invert_pose(v["T"][:1]), unproject(v["depth"][:1], v["K"]))[0]
        back = ((v["normal"][0] * (camera_center(v["T"][1]) - Pw)).sum(-1) < 0) & fg
        # Points the target render sees: they project onto a target pixel of the same depth.
        uv, z = flow_field(v["depth"][:1], v["K"], theta)
        ui, vi = uv[0, ..., 0].round().long(), uv[0, ..., 1].round().long()
        inside = (ui >= 0) & (ui < 256) & (vi >= 0) & (vi < 256)
        tdepth = v["depth"][1, 0][vi.clamp(0, 255), ui.clamp(0, 255)]
        seen = fg & inside & (tdepth > 0) & ((z[0] - tdepth).abs() < TOL_DEPTH)
        back_n += int(back.sum())
        removed_n += int((back & ~kept).sum())
        seen_n += int(seen.sum())
        kept_n += int((seen & kept).sum())
    removed, keeps = removed_n / back_n, kept_n / seen_n
    print(f"{which}: back-facing {back_n} px, removed {removed:.3f}; target-visible {seen_n} px, kept {keeps:.3f}")
    assert back_n > 2000
    assert removed >= 0.90
    assert keeps >= 0.90


def mirrored_half(mesh: MeshData) -> MeshData:
    """An exactly mirror-symmetric mesh: the x >= 0 half of ``mesh`` plus its mirror image."""
    cx = mesh.vertices[mesh.faces].mean(1)[:, 0]
    keep = cx >= 0
    half = MeshData(mesh.vertices, mesh.faces[keep], mesh.face_material[keep], mesh.materials,
                    None if mesh.corner_uv is None else mesh.corner_uv[keep],
                    None if mesh.corner_color is None else mesh.corner_color[keep],
                    None if mesh.corner_normal is None else mesh.corner_normal[keep], dict(mesh.info))
    mirror = half.transformed(np.diag([-1.0, 1.0, 1.0]))
    n = len(half.vertices)
    return MeshData(np.concatenate([half.vertices, mirror.vertices]),
                    np.concatenate([half.faces, mirror.faces + n]),
                    np.concatenate([half.face_material, mirror.face_material]), mesh.materials,
                    None if half.corner_uv is None else np.concatenate([half.corner_uv, mirror.corner_uv]),
                    None if half.corner_color is None else np.concatenate([half.corner_color, mirror.corner_color]),
                    None if half.corner_normal is None else np.concatenate([half.corner_normal, mirror.corner_normal]),
                    dict(mesh.info))


@pytest.mark.parametrize("which", ["chair", "car"])
def test_symmetry_adds_matching_points(which, chair_mesh, car_mesh):
    sym = mirrored_half(chair_mesh if which == "chair" else car_mesh)
    # Source looks at one side; the target sees the other side, which only the mirror can supply.
    v = render_pair(sym, [60.0, -60.0], [EL, EL])
    mirror = mirror_transform(v["T"][:1], reflection_matrix())
    s, agree, ok = forward_match(v, cull=True, mirror=mirror)
    H = W = 256
    from_mirror = s.index[0] >= H * W
    plain, agree0, _ = forward_match(v, cull=True)
    sel = agree & from_mirror
    frac = ok[sel].float().mean().item()
    print(f"{which}: symmetry adds {int(from_mirror.sum())} px, {int(sel.sum())} agree with the target, "
          f"match {frac:.3f}; coverage {int(agree0.sum())} -> {int(agree.sum())} px")
    assert sel.sum() > 1000
    assert frac >= 0.90
    assert agree.sum() > agree0.sum() + 1000
