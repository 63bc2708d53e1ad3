"""Depth maps and point clouds: unproject, transform, project, flow, normals.

Layouts: images and depth maps are channel-first (B, C, H, W); point maps are
channel-last (B, H, W, 3) or flat (B, N, 3). Depth is z-depth in the camera
frame (not ray length); depth <= 0 marks "no surface".
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def _check_depth(depth: torch.Tensor) -> None:
    if depth.ndim != 4 or depth.shape[1] != 1:
        raise ValueError(f"depth must be (B, 1, H, W), got {tuple(depth.shape)}")


def _batch_K(K: torch.Tensor, B: int) -> torch.Tensor:
    if K.shape[-2:] != (3, 3):
        raise ValueError(f"K must be (3, 3) or (B, 3, 3), got {tuple(K.shape)}")
    return K.expand(B, 3, 3) if K.ndim == 2 else K


def pixel_grid(height: int, width: int, *, dtype=torch.float32, device=None) -> torch.Tensor:
    """Homogeneous pixel coordinates [u, v, 1] of pixel centres: (H, W, 3)."""
    v, u = torch.meshgrid(
        torch.arange(height, dtype=dtype, device=device),
        torch.arange(width, dtype=dtype, device=device),
        indexing="ij",
    )
    return torch.stack([u, v, torch.ones_like(u)], dim=-1)


def unproject(depth: torch.Tensor, K: torch.Tensor) -> torch.Tensor:
    """Back-project a depth map to camera-frame points (paper eq. 1).

    P = D * K^-1 [u, v, 1]^T.

    Args:
        depth: (B, 1, H, W) z-depth.
        K: (3, 3) or (B, 3, 3).
    Returns:
        points: (B, H, W, 3).
    """
    _check_depth(depth)
    B, _, H, W = depth.shape
    Kinv = torch.linalg.inv(_batch_K(K, B).to(depth.dtype))
    rays = pixel_grid(H, W, dtype=depth.dtype, device=depth.device).reshape(1, -1, 3) @ Kinv.transpose(1, 2)
    return (rays * depth.reshape(B, -1, 1)).reshape(B, H, W, 3)


def transform_points(T: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """Apply 4x4 transforms to points.

    Args:
        T: (B, 4, 4) or (4, 4).
        points: (B, ..., 3).
    Returns:
        (B, ..., 3).
    """
    B = points.shape[0]
    T = T.expand(B, 4, 4) if T.ndim == 2 else T
    flat = points.reshape(B, -1, 3)
    out = flat @ T[:, :3, :3].transpose(1, 2) + T[:, None, :3, 3]
    return out.reshape(points.shape)


def rotate_vectors(T: torch.Tensor, vectors: torch.Tensor) -> torch.Tensor:
    """Apply only the 3x3 part of (B, 4, 4) transforms to (B, ..., 3) vectors."""
    B = vectors.shape[0]
    T = T.expand(B, 4, 4) if T.ndim == 2 else T
    flat = vectors.reshape(B, -1, 3)
    return (flat @ T[:, :3, :3].transpose(1, 2)).reshape(vectors.shape)


def project(points: torch.Tensor, K: torch.Tensor, eps: float = 1e-6) -> tuple[torch.Tensor, torch.Tensor]:
    """Perspective projection of camera-frame points.

    Args:
        points: (B, ..., 3).
        K: (3, 3) or (B, 3, 3).
    Returns:
        uv: (B, ..., 2) pixel coordinates; z: (B, ...) depth. Points with
        z <= eps get uv computed with z clamped to eps (mask them with z).
    """
    B = points.shape[0]
    K = _batch_K(K, B).to(points.dtype)
    flat = points.reshape(B, -1, 3)
    hom = flat @ K.transpose(1, 2)
    z = hom[..., 2]
    uv = hom[..., :2] / z.clamp(min=eps).unsqueeze(-1)
    return uv.reshape(*points.shape[:-1], 2), flat[..., 2].reshape(points.shape[:-1])


def flow_field(depth: torch.Tensor, K: torch.Tensor, theta: torch.Tensor, K_target: torch.Tensor | None = None):
    """Where each source pixel lands in the target view (paper eq. 3).

    phi(p_s) = K theta K^-1 D_s p_s = D_t p_t.

    Args:
        depth: (B, 1, H, W) source depth.
        K: (3, 3) or (B, 3, 3) source intrinsics (and target's unless K_target).
        theta: (B, 4, 4) theta_{s->t}.
    Returns:
        uv_t: (B, H, W, 2) target pixel coordinates, z_t: (B, H, W) target depth.
    """
    pts_t = transform_points(theta, unproject(depth, K))
    return project(pts_t, K if K_target is None else K_target)


def normals_from_depth(depth: torch.Tensor, K: torch.Tensor, mask: torch.Tensor | None = None) -> torch.Tensor:
    """Camera-frame surface normals from a depth map, facing the camera.

    The normal at a pixel is the cross product of the differences to its
    horizontal and vertical neighbours in 3D: central differences where the
    surface is smooth, else the one-sided difference with the smaller depth
    jump, so a normal next to a depth discontinuity comes from the surface it
    lies on and not from the jump. Differences into pixels outside ``mask`` (or with
    depth <= 0) are not used; a pixel with no usable neighbour on an axis
    gets the normal pointing straight at the camera.

    Args:
        depth: (B, 1, H, W).
        K: (3, 3) or (B, 3, 3).
        mask: (B, 1, H, W) bool/float, optional; defaults to depth > 0.
    Returns:
        normals: (B, H, W, 3), unit length, n . P <= 0 (facing the camera).
    """
    _check_depth(depth)
    P = unproject(depth, K)  # B,H,W,3
    valid = depth[:, 0] > 0
    if mask is not None:
        valid = valid & (mask[:, 0] > 0.5)
    big = torch.finfo(depth.dtype).max

    def pick(axis: int) -> torch.Tensor:
        # one-sided differences along axis (1 = rows/v, 2 = cols/u)
        fwd = torch.zeros_like(P)
        bwd = torch.zeros_like(P)
        vf = torch.zeros_like(valid)
        vb = torch.zeros_like(valid)
        if axis == 2:
            fwd[:, :, :-1] = P[:, :, 1:] - P[:, :, :-1]
            vf[:, :, :-1] = valid[:, :, 1:] & valid[:, :, :-1]
            bwd[:, :, 1:] = fwd[:, :, :-1]
            vb[:, :, 1:] = vf[:, :, :-1]
        else:
            fwd[:, :-1] = P[:, 1:] - P[:, :-1]
            vf[:, :-1] = valid[:, 1:] & valid[:, :-1]
            bwd[:, 1:] = fwd[:, :-1]
            vb[:, 1:] = vf[:, :-1]
        jf = torch.where(vf, fwd[..., 2].abs(), torch.full_like(fwd[..., 2], big))
        jb = torch.where(vb, bwd[..., 2].abs(), torch.full_like(bwd[..., 2], big))
        d = torch.where((jf <= jb).unsqueeze(-1), fwd, bwd)
        # Smooth surface (both jumps alike): the central difference is second-order accurate.
        smooth = vf & vb & (torch.maximum(jf, jb) <= 2.0 * torch.minimum(jf, jb) + 1e-3 * P[..., 2].abs())
        d = torch.where(smooth.unsqueeze(-1), 0.5 * (fwd + bwd), d)
        ok = vf | vb
        return d, ok

    du, ok_u = pick(2)
    dv, ok_v = pick(1)
    # u right, v down: du x dv points away from the camera, so negate it.
    n = -torch.linalg.cross(du, dv)
    n = F.normalize(n, dim=-1, eps=1e-12)
    towards_cam = F.normalize(-P, dim=-1, eps=1e-12)
    ok = ok_u & ok_v & (n.norm(dim=-1) > 0.5)
    n = torch.where(ok.unsqueeze(-1), n, towards_cam)
    flip = (n * P).sum(-1, keepdim=True) > 0
    return torch.where(flip, -n, n)
