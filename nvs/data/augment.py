"""Training augmentations that keep the geometry exact.

mirror: flip both views left-right. Flipping the image negates camera x
(F = diag(-1, 1, 1)), which is the render of the object mirrored across its
x = 0 plane (M) from the pose F T M; so depth flips with the image, the
relative transform becomes F theta F and the poses F T M. K is unchanged
because the principal point is the image centre (cx = (W-1)/2).

roll: turn a single view about the optical axis (the camera's roll). z-depth is
the same for every point under a roll, so the turned depth map is exact; with
the principal point at the image centre K is unchanged.

union: two views from cameras of one elevation (same K, same distance to the object's centre) composited by
their depth, nearer surface wins: that is the render of the two objects' union, the second turned about the
vertical axis by the azimuth difference, so its depth is exact (its shading keeps its own lights, which are in
its object frame: the colours are not a render of that scene, the geometry is).

hue: rotate both views' colours by one angle about the grey axis (YIQ),
so white background and grey shading stay as they are and the pair's
colours stay consistent.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F

_F = torch.diag(torch.tensor([-1.0, 1.0, 1.0, 1.0]))

_RGB2YIQ = torch.tensor([[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]])
_YIQ2RGB = torch.linalg.inv(_RGB2YIQ)


def hue_rotate(rgb: torch.Tensor, degrees: torch.Tensor) -> torch.Tensor:
    """Rotate hue. rgb (B, 3, H, W) in 0..1, degrees (B,) -> (B, 3, H, W) clamped to 0..1."""
    a = degrees.to(rgb) * (math.pi / 180)
    c, s = torch.cos(a), torch.sin(a)
    B = rgb.shape[0]
    rot = torch.zeros(B, 3, 3, dtype=rgb.dtype, device=rgb.device)
    rot[:, 0, 0] = 1
    rot[:, 1, 1], rot[:, 1, 2], rot[:, 2, 1], rot[:, 2, 2] = c, -s, s, c
    m = _YIQ2RGB.to(rgb) @ rot @ _RGB2YIQ.to(rgb)  # (B, 3, 3)
    return torch.einsum("bij,bjhw->bihw", m, rgb).clamp(0, 1)


def roll_views(rgb: torch.Tensor, depth: torch.Tensor, degrees: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Turn square views about the image centre by ``degrees`` (B,): the view of pose T becomes the render from
    R_z(-degrees) T, the camera rolled about its optical axis (R_z the right-handed turn about camera z; axes in
    docs/camera.md; ``tests/test_augment.py`` checks it against the renderer).

    rgb (B, 3, S, S) 0..1 on white, depth (B, 1, S, S) 0 = background -> the same shapes: the image sampled
    bilinearly with white coming in at the corners, the depth nearest (its values are exact, see above)."""
    if rgb.ndim != 4 or rgb.shape[-1] != rgb.shape[-2] or depth.shape[-2:] != rgb.shape[-2:]:
        raise ValueError(f"roll_views needs square (B, C, S, S) views, got {tuple(rgb.shape)}, {tuple(depth.shape)}")
    a = degrees.to(rgb) * (math.pi / 180)
    c, s, z = torch.cos(a), torch.sin(a), torch.zeros_like(a)
    # output pixel p samples the input at R p (normalised coordinates, the centre at 0): R turns by +a
    theta = torch.stack([torch.stack([c, -s, z], -1), torch.stack([s, c, z], -1)], 1)
    grid = F.affine_grid(theta, list(rgb.shape), align_corners=False)
    x = 1 - F.grid_sample(1 - rgb, grid, mode="bilinear", padding_mode="zeros", align_corners=False)
    d = F.grid_sample(depth, grid, mode="nearest", padding_mode="zeros", align_corners=False)
    return x, d


def union_views(rgb_a: torch.Tensor, depth_a: torch.Tensor, rgb_b: torch.Tensor, depth_b: torch.Tensor
                ) -> tuple[torch.Tensor, torch.Tensor]:
    """Composite view b over view a by depth (see the module docstring: the union of the two objects, exact
    when both cameras share the elevation, distance and K).

    rgb (B, 3, H, W) on white, depth (B, 1, H, W), 0 = background -> (rgb, depth) of the same shapes: at each
    pixel the nearer of the two surfaces, b where a is background."""
    if rgb_a.shape != rgb_b.shape or depth_a.shape != depth_b.shape or depth_a.shape[-2:] != rgb_a.shape[-2:]:
        raise ValueError(f"union_views needs views of one shape, got {tuple(rgb_a.shape)}, {tuple(rgb_b.shape)}, "
                         f"{tuple(depth_a.shape)}, {tuple(depth_b.shape)}")
    b_front = (depth_b > 0) & ((depth_a <= 0) | (depth_b < depth_a))
    return torch.where(b_front, rgb_b, rgb_a), torch.where(b_front, depth_b, depth_a)


def mirror_pair(b: dict, flip: torch.Tensor) -> dict:
    """Mirror the batch items where ``flip`` (B,) bool is set (see the module docstring)."""
    if not bool(flip.any()):
        return b
    out = dict(b)
    for k in ("src_rgb", "tgt_rgb", "src_mask", "tgt_mask", "src_depth", "tgt_depth"):
        if k in b:
            out[k] = torch.where(flip.view(-1, 1, 1, 1), b[k].flip(-1), b[k])
    F = _F.to(b["theta"])
    M = F  # the object's mirror plane x = 0 has the same matrix in the object frame
    fl = flip.view(-1, 1, 1)
    out["theta"] = torch.where(fl, F @ b["theta"] @ F, b["theta"])
    for k in ("src_pose", "tgt_pose"):
        out[k] = torch.where(fl, F @ b[k] @ M, b[k])
    for k in ("src_azimuth", "tgt_azimuth"):
        if k in b:
            out[k] = torch.where(flip, -b[k], b[k])
    return out


def augment_batch(b: dict, mirror: float, hue: float, generator: torch.Generator) -> dict:
    """Seeded augmentation of a collated pair batch: mirror with probability ``mirror``,
    hue rotation uniform in [-hue, hue] degrees (both views alike)."""
    B = b["src_rgb"].shape[0]
    flip = torch.rand(B, generator=generator) < mirror
    angle = (torch.rand(B, generator=generator) * 2 - 1) * hue
    dev = b["src_rgb"].device
    if mirror > 0:
        b = mirror_pair(b, flip.to(dev))
    if hue > 0:
        b = dict(b)
        for k in ("src_rgb", "tgt_rgb"):
            b[k] = hue_rotate(b[k], angle.to(dev))
    return b
