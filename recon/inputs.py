"""Input images -> (rgb, mask) tensors at the model's resolution.

The camera of an input image is the training camera (docs/camera.md):
vertical fov 40 deg, distance 3, looking at the object's centre, azimuth 0
and elevation ``elevation`` unless told otherwise. The object is assumed to
be framed as in the renders (the bounding sphere of radius 1 fills the view).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import torch
from PIL import Image, UnidentifiedImageError

from nvs.errors import UserError

MAX_PIXELS = 64_000_000  # refuse decompression bombs early (PIL's own guard warns only)


@dataclass
class InputImage:
    """rgb (3, S, S) 0..1 composited on white; mask (1, S, S) {0, 1}; path; original size (W, H)."""

    rgb: torch.Tensor
    mask: torch.Tensor
    path: str
    original_size: tuple[int, int]


def read_rgba(path: str) -> np.ndarray:
    """An image file as float RGBA (H, W, 4) in 0..1; alpha = 1 where the file has none."""
    if not os.path.isfile(path):
        raise UserError(f"image not found: {path}")
    if os.path.getsize(path) == 0:
        raise UserError(f"image file is empty: {path}")
    try:
        with Image.open(path) as im:
            if im.width * im.height > MAX_PIXELS:
                raise UserError(f"image {path} is {im.width}x{im.height}, over the {MAX_PIXELS // 1_000_000} MP limit")
            if im.width < 8 or im.height < 8:
                raise UserError(f"image {path} is {im.width}x{im.height}; need at least 8x8 pixels")
            im.load()
            has_alpha = "A" in im.getbands() or (im.mode == "P" and "transparency" in im.info)
            arr = np.asarray(im.convert("RGBA" if has_alpha else "RGB"), dtype=np.float32) / 255.0
    except UserError:
        raise
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError, Image.DecompressionBombError) as exc:
        raise UserError(f"cannot read image {path}: {type(exc).__name__}: {str(exc)[:120]}")
    if arr.shape[-1] == 3:
        arr = np.concatenate([arr, np.ones_like(arr[..., :1])], -1)
    return arr


def foreground_mask(rgba: np.ndarray, threshold: float = 0.06) -> np.ndarray:
    """Alpha if the image has a non-trivial one, else pixels that differ from white (H, W) bool."""
    a = rgba[..., 3]
    if (a < 0.5).any():
        return a >= 0.5
    return (1.0 - rgba[..., :3]).max(-1) > threshold


def load_image(path: str, size: int, mask_path: str | None = None) -> InputImage:
    """Read ``path``, find the object, resize to ``size`` x ``size`` (the image is padded to a square first)."""
    rgba = read_rgba(path)
    H, W = rgba.shape[:2]
    if mask_path:
        m = read_rgba(mask_path)
        if m.shape[:2] != (H, W):
            raise UserError(f"mask {mask_path} is {m.shape[1]}x{m.shape[0]}, the image is {W}x{H}")
        mask = m[..., :3].mean(-1) * m[..., 3] > 0.5
    else:
        mask = foreground_mask(rgba)
    if mask.sum() < 16:
        raise UserError(f"no foreground object found in {path} (the image is empty or all background)")
    rgb = rgba[..., :3] * rgba[..., 3:] + (1 - rgba[..., 3:])
    rgb = np.where(mask[..., None], rgb, 1.0)
    # pad to a square around the centre, keeping the framing
    s = max(H, W)
    canvas = np.ones((s, s, 3), np.float32)
    mcanvas = np.zeros((s, s), np.float32)
    y0, x0 = (s - H) // 2, (s - W) // 2
    canvas[y0:y0 + H, x0:x0 + W] = rgb
    mcanvas[y0:y0 + H, x0:x0 + W] = mask
    t = torch.from_numpy(canvas).permute(2, 0, 1)[None]
    m = torch.from_numpy(mcanvas)[None, None]
    if s != size:
        t = torch.nn.functional.interpolate(t, size=(size, size), mode="area" if s > size else "bilinear",
                                            align_corners=None if s > size else False)
        m = torch.nn.functional.interpolate(m, size=(size, size), mode="area" if s > size else "bilinear",
                                            align_corners=None if s > size else False)
    m = (m > 0.5).float()
    t = t.clamp(0, 1) * m + (1 - m)
    return InputImage(rgb=t[0], mask=m[0], path=path, original_size=(W, H))
