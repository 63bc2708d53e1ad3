"""Training augmentations that keep the geometry exact.

mirror: flip both views left-right. Flipping the image negates camera x
(F = diag(-1, 1, 1)), which is the render of the object mirrored across its
x = 0 plane (M) from the pose F T M; so depth flips with the image, the
relative transform becomes F theta F and the poses F T M. K is unchanged
because the principal point is the image centre (cx = (W-1)/2).

hue: rotate both views' colours by one angle about the grey axis (YIQ),
so white background and grey shading stay as they are and the pair's
colours stay consistent.
"""

from __future__ import annotations

import math

import torch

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
