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
from .depth import _batch_K, _check_depth, normals_from_depth, pixel_grid, project, transform_points, unproject

# Empty z-buffer cell: z bits 0x7FFFFFFF sort above every finite positive float
# (inf is 0x7F800000) and the index bits are 0, a valid gather index.
_NO_HIT = 0x7FFFFFFF << 32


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
    hom = _batch_K(K, B).to(points.dtype) @ points.transpose(1, 2)
    return _splat_hom(hom, values.transpose(1, 2), height, width, valid)


def _splat_hom(hom: torch.Tensor, values: torch.Tensor, height: int, width: int,
               valid: torch.Tensor | None = None) -> Splat:
    """``splat`` on homogeneous pixel coordinates.

    Args:
        hom: (B, 3, N) = K @ P, so (u, v) = hom[:2] / hom[2] and z = hom[2]
            (K's last row is [0, 0, 1]).
        values: (B, C, N) (a strided view is fine).
        valid: (B, N) bool or None.
    """
    B, _, N = hom.shape
    if N >= 2**31:
        raise ValueError("too many points for one splat (N must be < 2^31)")
    hom = hom.detach()
    z = hom[:, 2]
    inv_z = 1.0 / z
    ui = torch.round(hom[:, 0] * inv_z)
    vi = torch.round(hom[:, 1] * inv_z)
    ok = (z > 1e-6) & (ui >= 0) & (ui < width) & (vi >= 0) & (vi < height)
    if valid is not None:
        ok &= valid
    notok = ~ok
    HW = height * width
    # Pixel index in float (exact below 2^24 per image), zeroed where invalid: in range for the scatter.
    pix = (vi * width + ui).masked_fill_(notok, 0).long()
    pix += torch.arange(B, device=hom.device, dtype=torch.int64).unsqueeze(1) * HW
    key = z.float().view(torch.int32).long()
    key <<= 32
    key |= torch.arange(N, device=hom.device)
    key.masked_fill_(notok, _NO_HIT)
    buf = torch.full((B * HW,), _NO_HIT, dtype=torch.int64, device=hom.device)
    buf.scatter_reduce_(0, pix.reshape(-1), key.reshape(-1), reduce="amin", include_self=True)
    buf = buf.reshape(B, HW)
    empty = buf == _NO_HIT
    winner = buf & 0xFFFFFFFF  # 0 where empty
    mask = (~empty).to(values.dtype).reshape(B, 1, HW)
    C = values.shape[1]
    image = torch.gather(values, 2, winner.unsqueeze(1).expand(B, C, HW)) * mask
    depth = (buf >> 32).int().view(torch.float32).masked_fill_(empty, 0.0).to(hom.dtype)
    index = winner.masked_fill(empty, -1).reshape(B, height, width)
    return Splat(image=image.reshape(B, C, height, width), mask=mask.reshape(B, 1, height, width),
                 depth=depth.reshape(B, 1, height, width), index=index)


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


def backface_keep(points_t: torch.Tensor, normals_t: torch.Tensor, cos_threshold: float = 0.0,
                  dim: int = -1) -> torch.Tensor:
    """Occlusion removal: keep points whose normal faces the target camera.

    Args:
        points_t, normals_t: (B, ..., 3) in the target camera frame (the
            coordinates along ``dim``; -1 by default, 1 for (B, 3, N)).
        cos_threshold: keep where cos(angle(normal, direction to camera)) > this.
    Returns:
        the input shape without ``dim``, bool.
    """
    view = F.normalize(-points_t, dim=dim, eps=1e-12)
    return (normals_t * view).sum(dim) > cos_threshold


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
    homs, vals, keeps, visible = _coarse_terms(image, depth, K, theta, mask, cull, mirror, cos_threshold, K_target)
    Ht, Wt = out_size or tuple(image.shape[-2:])
    s = _splat_hom(homs, vals, Ht, Wt, keeps)
    return CoarseView(image=s.image, mask=s.mask, depth=s.depth, index=s.index, source_visible=visible)


def coarse_view_multi(images: torch.Tensor, depths: torch.Tensor, K: torch.Tensor, thetas: torch.Tensor,
                      masks: torch.Tensor | None = None, *, cull: bool = True, mirrors: torch.Tensor | None = None,
                      cos_threshold: float = 0.0, out_size: tuple[int, int] | None = None) -> Splat:
    """One coarse target view from S source views (paper Table 3): their clouds are merged before splatting.

    Args:
        images: (B, S, C, H, W); depths, masks: (B, S, 1, H, W); thetas: (B, S, 4, 4)
        (each source's theta_{s->t}); mirrors: (B, S, 4, 4) or None; K: (3, 3).
    Returns:
        Splat into (B, C, H_t, W_t); ``index`` runs over the S stacked sources.
    """
    B, S, C, H, W = images.shape
    flat = lambda t: None if t is None else t.reshape(B * S, *t.shape[2:])  # noqa: E731
    homs, vals, keeps, _ = _coarse_terms(flat(images), flat(depths), K, flat(thetas), flat(masks), cull,
                                         flat(mirrors), cos_threshold, None)
    M = homs.shape[-1]
    homs = homs.reshape(B, S, 3, M).permute(0, 2, 1, 3).reshape(B, 3, S * M)
    vals = vals.reshape(B, S, C, M).permute(0, 2, 1, 3).reshape(B, C, S * M)
    keeps = keeps.reshape(B, S * M)
    Ht, Wt = out_size or (H, W)
    return _splat_hom(homs, vals, Ht, Wt, keeps)


def _coarse_terms(image, depth, K, theta, mask, cull, mirror, cos_threshold, K_target):
    """Homogeneous target coordinates (B, 3, M), values (B, C, M), keep (B, M), source_visible (B, 1, H, W)."""
    _check_depth(depth)
    B, C, H, W = image.shape
    if depth.shape[0] != B or depth.shape[-2:] != (H, W):
        raise ValueError(f"depth {tuple(depth.shape)} does not match image {tuple(image.shape)}")
    Ks = _batch_K(K, B).to(depth.dtype)
    Kt = Ks if K_target is None else _batch_K(K_target, B).to(depth.dtype)
    HW = H * W
    valid = depth.reshape(B, HW) > 0
    if mask is not None:
        valid = valid & (mask.reshape(B, HW) > 0.5)
    # Every cloud below is an affine map of the source points P_s = D K^-1 p,
    # written as (A @ p) * D + c with the pixel grid p shared by the batch: one
    # plain matmul instead of batched 3x3 products over all points.
    grid = pixel_grid(H, W, dtype=depth.dtype, device=depth.device).reshape(HW, 3).T.contiguous()
    D = depth.reshape(B, 1, HW)
    vals = image.reshape(B, C, HW)

    def affine(A: torch.Tensor, c: torch.Tensor) -> torch.Tensor:  # (B,3,3), (B,3,1) -> (B,3,HW)
        return (A.reshape(B * 3, 3) @ grid).reshape(B, 3, HW) * D + c

    Kinv = torch.linalg.inv(Ks)
    R, t = theta[:, :3, :3].to(D), theta[:, :3, 3:].to(D)
    maps = [(R, t)]  # source camera -> target camera
    if mirror is not None:
        Mr, Mt = mirror[:, :3, :3].to(D), mirror[:, :3, 3:].to(D)
        maps.append((R @ Mr, R @ Mt + t))
    normals = normals_from_depth(depth, K, mask).reshape(B, HW, 3).transpose(1, 2) if cull else None
    homs, keeps = [], []
    for Rm, tm in maps:
        if cull:
            pts_t = affine(Rm @ Kinv, tm)
            keeps.append(valid & backface_keep(pts_t, Rm @ normals, cos_threshold, dim=1))
            homs.append(Kt @ pts_t)
        else:
            keeps.append(valid)
            homs.append(affine(Kt @ Rm @ Kinv, Kt @ tm))  # eq. 3: K theta K^-1 D p
    n = len(maps)
    return (homs[0] if n == 1 else torch.cat(homs, 2), vals if n == 1 else torch.cat([vals] * n, 2),
            keeps[0] if n == 1 else torch.cat(keeps, 1), keeps[0].reshape(B, 1, H, W))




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
    e = 1e-3  # rounding slack, so the identity warp keeps its border pixels
    inside = (uv[..., 0] >= -e) & (uv[..., 0] <= Wt - 1 + e) & (uv[..., 1] >= -e) & (uv[..., 1] <= Ht - 1 + e)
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
