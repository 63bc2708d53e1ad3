"""Pictures of the geometry: the paper's coarse views (Fig. 4 rows 3-5) from ground-truth depth."""

from __future__ import annotations


import numpy as np
import torch
from PIL import Image

from .jobs import WarpOptions
from .data.dataset import load_view
from .data.layout import RenderFolder
from .geometry import coarse_view, mirror_transform, reflection_matrix, relative_transform


def _tensor_view(f: RenderFolder, i: int):
    rgb, mask, depth = load_view(f, i)
    return rgb[None], depth[None], mask[None]


def coarse_strip(folder: str, source: int, target: int) -> tuple[Image.Image, dict]:
    """[source | naive coarse | + occlusion removal | + symmetry | target] and per-variant stats.

    Coarse views are drawn on white where nothing landed. Stats per variant:
    coverage (share of target foreground pixels that received a point) and
    L1 against the target over the whole image (both on white).
    """
    f = RenderFolder(folder)
    src, d_s, m_s = _tensor_view(f, source)
    tgt, _, m_t = _tensor_view(f, target)
    K = torch.from_numpy(f.K).float()
    Ts = torch.from_numpy(f.poses[source]).float()[None]
    Tt = torch.from_numpy(f.poses[target]).float()[None]
    theta = relative_transform(Ts, Tt)
    mirror = mirror_transform(Ts, reflection_matrix())
    variants = {
        "naive": coarse_view(src, d_s, K, theta, m_s, cull=False),
        "culled": coarse_view(src, d_s, K, theta, m_s, cull=True),
        "culled+symmetry": coarse_view(src, d_s, K, theta, m_s, cull=True, mirror=mirror),
    }
    tiles = [src[0]]
    stats = {}
    for name, cv in variants.items():
        img = cv.image[0] * cv.mask[0] + (1 - cv.mask[0])
        tiles.append(img)
        stats[name] = {
            "coverage": float((cv.mask[0, 0] * m_t[0, 0]).sum() / m_t[0, 0].sum().clamp_min(1)),
            "l1": float((img - tgt[0]).abs().mean()),
        }
    tiles.append(tgt[0])
    sheet = torch.cat(tiles, 2).clamp(0, 1).permute(1, 2, 0).numpy()
    return Image.fromarray(np.round(sheet * 255).astype(np.uint8)), stats


def write_coarse_strip(o: WarpOptions) -> dict:
    """``coarse_strip`` of the views nearest the options' angles, written atomically to ``o.output``."""
    from .export import atomic_save_image

    f = RenderFolder(o.render_folder)
    s = f.find(o.source_azimuth, o.elevation)
    t = f.find(o.target_azimuth, o.elevation if o.target_elevation is None else o.target_elevation)
    img, stats = coarse_strip(o.render_folder, s, t)
    atomic_save_image(img, o.output)
    return stats
