"""Reading an image file: PNG, JPEG (EXIF orientation applied), WebP, TIFF, BMP, GIF (first frame);
8/16-bit, float, grayscale, palette, CMYK, RGBA; decompression bombs and absurd sizes refused from the
header, before decoding.
"""

from __future__ import annotations

import os
import struct
import warnings

import numpy as np
from PIL import Image, ImageOps, ImageSequence, UnidentifiedImageError

from pc4novis.nvs.errors import UserError

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".bmp", ".gif")


MAX_PIXELS = 64_000_000  # 8k x 8k


MAX_SIDE = 20_000


MIN_SIDE = 8


def _to_float_rgba(im: Image.Image) -> np.ndarray:
    """Any PIL mode -> float32 RGBA (H, W, 4) in 0..1 (16-bit and float kept at full precision)."""
    mode = im.mode
    if mode in ("I;16", "I;16L", "I;16B", "I;16N", "I"):
        a = np.asarray(im, dtype=np.float64)
        hi = 65535.0 if mode.startswith("I;16") or a.max() > 255 else 255.0
        g = (a / hi).astype(np.float32)
        return np.stack([g, g, g, np.ones_like(g)], -1)
    if mode == "F":
        g = np.asarray(im, dtype=np.float32)
        if not np.isfinite(g).all():
            raise UserError("the image has NaN or infinite pixel values")
        lo, hi = float(g.min()), float(g.max())
        g = (g - lo) / (hi - lo) if hi > lo else np.zeros_like(g)
        return np.stack([g, g, g, np.ones_like(g)], -1)
    has_alpha = "A" in im.getbands() or (mode == "P" and "transparency" in im.info) or mode in ("LA", "PA")
    arr = np.asarray(im.convert("RGBA" if has_alpha else "RGB"), dtype=np.float32) / 255.0
    if arr.shape[-1] == 3:
        arr = np.concatenate([arr, np.ones_like(arr[..., :1])], -1)
    return arr


def read_rgba(path: str, notes: list | None = None) -> np.ndarray:
    """An image file as float RGBA (H, W, 4) in 0..1; alpha = 1 where the file has none."""
    if not os.path.exists(path):
        raise UserError(f"image not found: {path}")
    if os.path.isdir(path):
        raise UserError(f"{path} is a folder, not an image")
    if os.path.getsize(path) == 0:
        raise UserError(f"image file is empty: {path}")
    notes = notes if notes is not None else []
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(path) as im:
                w, h = im.size
                if w > MAX_SIDE or h > MAX_SIDE or w * h > MAX_PIXELS:
                    raise UserError(f"image {path} is {w}x{h}; the limit is {MAX_PIXELS // 1_000_000} MP "
                                    f"and {MAX_SIDE} px a side")
                if w < MIN_SIDE or h < MIN_SIDE:
                    raise UserError(f"image {path} is {w}x{h}; need at least {MIN_SIDE}x{MIN_SIDE} pixels")
                frames = getattr(im, "n_frames", 1)
                if frames > 1:
                    im = next(ImageSequence.Iterator(im))
                    notes.append(f"{os.path.basename(path)} has {frames} frames; the first is used")
                im.load()
                im = ImageOps.exif_transpose(im) or im
                arr = _to_float_rgba(im)
    except UserError as exc:
        msg = str(exc)
        raise UserError(msg if path in msg else f"{path}: {msg}")
    except (UnidentifiedImageError, Image.DecompressionBombError, Image.DecompressionBombWarning) as exc:
        raise UserError(f"cannot read image {path}: {type(exc).__name__}: {str(exc)[:120]}")
    except (OSError, ValueError, SyntaxError, EOFError, TypeError, KeyError, IndexError, MemoryError,
            ZeroDivisionError, struct.error) as exc:
        raise UserError(f"cannot read image {path} (truncated or corrupt?): {type(exc).__name__}: {str(exc)[:120]}")
    if not np.isfinite(arr).all():
        raise UserError(f"image {path} has NaN or infinite pixel values")
    return arr
