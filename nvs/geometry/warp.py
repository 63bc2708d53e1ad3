"""Forward warping (z-buffer splatting), backward warping, culling, symmetry.

``splat`` is the vectorised core; ``splat_reference`` is the slow loop it is
tested against. ``coarse_view`` composes the paper's coarse target view:
unproject -> (mirror) -> cull back-facing -> transform -> splat.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from .camera import invert_pose
from .depth import _batch_K, _check_depth, normals_from_depth, project, rotate_vectors, transform_points, unproject

_NO_HIT = torch.iinfo(torch.int64).max


@dataclass
class Splat:
    """Result of a forward warp into an H x W target.

    image: (B, C, H, W) splatted values, 0 where nothing landed.
    mask: (B, 1, H, W) float, 1 where a point landed.
    depth: (B, 1, H, W) z-depth of the winning point, 0 elsewhere.
    index: (B, H, W) long, index (into the N source points) of the winner, -1 elsewhere.
    """

    image: torch.Tensor
    mask: torch.Tensor
    depth: torch.Tensor
    index: torch.Tensor


def splat(points: torch.Tensor, values: torch.Tensor, K: torch.Tensor, height: int, width: int,
          valid: torch.Tensor | None = None) -> Splat:
    """Splat camera-frame points into an image with a z-buffer (nearest wins).

    Each point goes to the pixel whose centre is nearest to its projection;
    where several land on one pixel the smallest z wins (ties: smallest
    index). One ``scatter_reduce(amin)`` over a packed int64 key
    (float32 bits of z << 32 | point index) resolves depth and winner at once;
    z > 0 so its float bits sort like the floats. Gradients flow to
    ``values`` (not to the point positions: rounding has none).

    Args:
        points: (B, N, 3) in the target camera frame.
        values: (B, N, C) per-point values (colours, features).
        K: (3, 3) or (B, 3, 3) target intrinsics.
        valid: (B, N) bool, optional; invalid points never land.
    Returns:
        Splat.
    """
    if points.ndim != 3 or points.shape[-1] != 3:
        raise ValueError(f"points must be (B, N, 3), got {tuple(points.shape)}")
    B, N, _ = points.shape
    if values.shape[:2] != (B, N):
        raise ValueError(f"values must be (B, N, C) matching points {B}x{N}, got {tuple(values.shape)}")
    if N >= 2**31:
        raise ValueError("too many points for one splat (N must be < 2^31)")
    uv, z = project(points, K)
    ui = torch.round(uv[..., 0]).long()
    vi = torch.round(uv[..., 1]).long()
    ok = (z > 1e-6) & (ui >= 0) & (ui < width) & (vi >= 0) & (vi < height) & torch.isfinite(z)
    if valid is not None:
        ok = ok & valid
    HW = height * width
    pix = torch.where(ok, vi * width + ui, 0) + torch.arange(B, device=points.device).unsqueeze(1) * HW
    zbits = z.detach().float().contiguous().view(torch.int32).long()
    key = torch.where(ok, (zbits << 32) | torch.arange(N, device=points.device), _NO_HIT)
    buf = torch.full((B * HW,), _NO_HIT, dtype=torch.int64, device=points.device)
    buf.scatter_reduce_(0, pix.reshape(-1), key.reshape(-1), reduce="amin", include_self=True)
    hit = buf != _NO_HIT
    winner = torch.where(hit, buf & 0xFFFFFFFF, 0).reshape(B, HW)
    zwin = torch.where(hit, buf >> 32, 0).int().view(torch.float32).reshape(B, 1, height, width)
    hit = hit.reshape(B, HW)
    C = values.shape[-1]
    gathered = torch.gather(values, 1, winner.unsqueeze(-1).expand(B, HW, C))
    image = (gathered * hit.unsqueeze(-1).to(values.dtype)).permute(0, 2, 1).reshape(B, C, height, width)
    mask = hit.reshape(B, 1, height, width).to(values.dtype)
    depth = zwin.to(points.dtype) * mask.to(points.dtype)
    index = torch.where(hit, winner, -1).reshape(B, height, width)
    return Splat(image=image, mask=mask, depth=depth, index=index)


def splat_reference(points, values, K, height, width, valid=None) -> Splat:
    """Plain-loop z-buffer splat with the same rules as ``splat`` (for tests)."""
    B, N, _ = points.shape
    C = values.shape[-1]
    K = _batch_K(K, B)
    image = torch.zeros(B, C, height, width, dtype=values.dtype)
    depth = torch.zeros(B, 1, height, width, dtype=points.dtype)
    index = torch.full((B, height, width), -1, dtype=torch.long)
    for b in range(B):
        for n in range(N):
            if valid is not None and not bool(valid[b, n]):
                continue
            X, Y, Z = (float(c) for c in points[b, n])
            if not Z > 1e-6:
                continue
            h = K[b].double() @ torch.tensor([X, Y, Z], dtype=torch.float64)
            u = int(torch.round(h[0].float() / max(float(h[2]), 1e-6)))
            v = int(torch.round(h[1].float() / max(float(h[2]), 1e-6)))
            if not (0 <= u < width and 0 <= v < height):
                continue
            zf = float(torch.tensor(Z, dtype=torch.float32))
            if index[b, v, u] < 0 or zf < float(depth[b, 0, v, u]):
                index[b, v, u] = n
                depth[b, 0, v, u] = zf
                image[b, :, v, u] = values[b, n]
    mask = (index >= 0).unsqueeze(1).to(values.dtype)
    return Splat(image=image, mask=mask, depth=depth, index=index)


def backface_keep(points_t: torch.Tensor, normals_t: torch.Tensor, cos_threshold: float = 0.0) -> torch.Tensor:
    """Occlusion removal: keep points whose normal faces the target camera.

    Args:
        points_t, normals_t: (B, ..., 3) in the target camera frame.
        cos_threshold: keep where cos(angle(normal, direction to camera)) > this.
    Returns:
        (B, ...) bool.
    """
    view = F.normalize(-points_t, dim=-1, eps=1e-12)
    return (normals_t * view).sum(-1) > cos_threshold


def mirror_transform(T_source: torch.Tensor, plane: torch.Tensor) -> torch.Tensor:
    """Source-camera-frame transform that mirrors points across the object's symmetry plane.

    S = T_s M T_s^-1, where M (4, 4) reflects in the object frame
    (``camera.reflection_matrix``).

    Args:
        T_source: (B, 4, 4) world-to-source-camera poses.
        plane: (4, 4) or (B, 4, 4) reflection in the object frame.
    Returns:
        (B, 4, 4).
    """
    return T_source @ plane.to(T_source) @ invert_pose(T_source)


@dataclass
class CoarseView(Splat):
    """Splat plus, per source pixel, whether it survived culling and where it came from.

    source_visible: (B, 1, H, W) bool, source pixels kept by occlusion removal.
    """

    source_visible: torch.Tensor | None = None


def coarse_view(
    image: torch.Tensor,
    depth: torch.Tensor,
    K: torch.Tensor,
    theta: torch.Tensor,
    mask: torch.Tensor | None = None,
    *,
    cull: bool = True,
    mirror: torch.Tensor | None = None,
    cos_threshold: float = 0.0,
    out_size: tuple[int, int] | None = None,
    K_target: torch.Tensor | None = None,
) -> CoarseView:
    """The paper's coarse target view: forward warp with occlusion removal and symmetry.

    Args:
        image: (B, C, H, W) source image (values to move).
        depth: (B, 1, H, W) source depth; <= 0 means background.
        K: (3, 3) or (B, 3, 3) source intrinsics.
        theta: (B, 4, 4) theta_{s->t}.
        mask: (B, 1, H, W) source foreground, optional (default depth > 0).
        cull: drop points whose (transformed) normal faces away from the target.
        mirror: (B, 4, 4) source-frame mirror transform (``mirror_transform``) or
            None; when given, the mirrored cloud is added before projecting.
        out_size: (H_t, W_t), default the source size.
        K_target: target intrinsics, default K.
    Returns:
        CoarseView; ``index`` indexes the 2*H*W stacked (original, mirrored)
        points when ``mirror`` is given, else the H*W source pixels.
    """
    _check_depth(depth)
    B, C, H, W = image.shape
    if depth.shape[0] != B or depth.shape[-2:] != (H, W):
        raise ValueError(f"depth {tuple(depth.shape)} does not match image {tuple(image.shape)}")
    Ht, Wt = out_size or (H, W)
    Kt = K if K_target is None else K_target
    valid = depth[:, 0] > 0
    if mask is not None:
        valid = valid & (mask[:, 0] > 0.5)
    P = unproject(depth, K).reshape(B, -1, 3)
    vals = image.permute(0, 2, 3, 1).reshape(B, -1, C)
    valid = valid.reshape(B, -1)
    normals = normals_from_depth(depth, K, mask).reshape(B, -1, 3) if cull else None
    clouds = [(P, normals)]
    if mirror is not None:
        clouds.append((transform_points(mirror, P), None if normals is None else rotate_vectors(mirror, normals)))
    pts_all, keep_all = [], []
    for pts, nrm in clouds:
        pts_t = transform_points(theta, pts)
        keep = valid
        if cull:
            keep = keep & backface_keep(pts_t, rotate_vectors(theta, nrm), cos_threshold)
        pts_all.append(pts_t)
        keep_all.append(keep)
    n_clouds = len(clouds)
    s = splat(torch.cat(pts_all, 1), vals.repeat(1, n_clouds, 1), Kt, Ht, Wt, torch.cat(keep_all, 1))
    return CoarseView(image=s.image, mask=s.mask, depth=s.depth, index=s.index,
                      source_visible=keep_all[0].reshape(B, 1, H, W))


def forward_warp(image, depth, K, theta, mask=None, out_size=None) -> Splat:
    """Plain forward warp (paper eq. 4), no culling or symmetry. Shapes as ``coarse_view``."""
    return coarse_view(image, depth, K, theta, mask, cull=False, mirror=None, out_size=out_size)


def backward_warp(
    target_image: torch.Tensor,
    source_depth: torch.Tensor,
    K: torch.Tensor,
    theta: torch.Tensor,
    target_mask: torch.Tensor | None = None,
    K_target: torch.Tensor | None = None,
    min_footprint: float = 0.0,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Reconstruct the source view by sampling the target image (paper eq. 5).

    I~_s(p_s) = I_t(phi(p_s; theta_{s->t})), bilinear (``grid_sample``),
    differentiable in both the target image and the source depth.

    Args:
        target_image: (B, C, Ht, Wt).
        source_depth: (B, 1, H, W).
        K: source intrinsics (3, 3) or (B, 3, 3); K_target defaults to K.
        theta: (B, 4, 4) theta_{s->t}.
        target_mask: (B, 1, Ht, Wt) target foreground, optional.
        min_footprint: also mark invalid the source pixels whose footprint in
            the target covers less than this many target pixels (|det| of the
            flow's Jacobian): surfaces seen at a grazing angle in the target
            are undersampled there, so their colour cannot be recovered.
    Returns:
        warped: (B, C, H, W); valid: (B, 1, H, W) float, 1 where the sample
        lies inside the target image, in front of its camera, on a source
        pixel with depth > 0 and (if target_mask) on the target's object.
    """
    _check_depth(source_depth)
    B, C, Ht, Wt = target_image.shape
    Kt = K if K_target is None else K_target
    pts_t = transform_points(theta, unproject(source_depth, K))
    uv, z = project(pts_t, Kt)
    gx = uv[..., 0] / max(Wt - 1, 1) * 2 - 1
    gy = uv[..., 1] / max(Ht - 1, 1) * 2 - 1
    grid = torch.stack([gx, gy], -1)
    warped = F.grid_sample(target_image, grid, mode="bilinear", padding_mode="zeros", align_corners=True)
    inside = (uv[..., 0] >= 0) & (uv[..., 0] <= Wt - 1) & (uv[..., 1] >= 0) & (uv[..., 1] <= Ht - 1)
    ok = inside & (z > 1e-6) & (source_depth[:, 0] > 0)
    if min_footprint > 0:
        ok = ok & (flow_footprint(uv.detach()) >= min_footprint)
    if target_mask is not None:
        m = F.grid_sample(target_mask.to(target_image.dtype), grid.detach(), mode="bilinear",
                          padding_mode="zeros", align_corners=True)
        ok = ok & (m[:, 0] > 0.5)
    return warped, ok.unsqueeze(1).to(target_image.dtype)


def flow_footprint(uv: torch.Tensor) -> torch.Tensor:
    """Area in target pixels that one source pixel maps to: |det d(uv)/d(x, y)|.

    Args:
        uv: (B, H, W, 2) target coordinates of each source pixel (``flow_field``).
    Returns:
        (B, H, W), central differences (one-sided at the border).
    """
    def diff(t: torch.Tensor, dim: int) -> torch.Tensor:
        n = t.shape[dim]
        if n < 2:
            return torch.zeros_like(t)
        g = torch.gradient(t, dim=dim)[0]
        return g

    ux, vx = diff(uv[..., 0], 2), diff(uv[..., 1], 2)
    uy, vy = diff(uv[..., 0], 1), diff(uv[..., 1], 1)
    return (ux * vy - uy * vx).abs()
