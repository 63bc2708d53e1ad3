"""Reading an image file: PNG, JPEG (EXIF orientation applied), HEIC / HEIF (phones; ``pillow-heif``), AVIF,
WebP, TIFF, BMP, GIF (first frame); 8/16-bit, float, grayscale, palette, CMYK, RGBA.

A photo larger than ``WORK_PIXELS`` is scaled down while it is read (a JPEG decoded at 1/2, 1/4 or 1/8 scale
where that is enough) and its scale kept (``Photo.scale``), so masks and boxes in the original's pixels still
fit; only what cannot be decoded within memory (``MAX_PIXELS``, read from the header before decoding) is refused.
"""

from __future__ import annotations

import math
import os
import struct
import warnings

from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageOps, ImageSequence, UnidentifiedImageError

from pc4novis.nvs.errors import UserError

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".bmp", ".gif", ".heic", ".heif", ".avif")

# the largest photo decoded at all: its 8-bit RGBA pixels take 1.2 GB (a JPEG is decoded at a fraction of that)
MAX_PIXELS = 300_000_000
MAX_SIDE = 65_535  # JPEG's own limit
MIN_SIDE = 8
# photos above this are scaled down while read (a 12 MP phone JPEG decoded at half size): the mask works at <= 1024
# px (nvs.photo.matte.MASK_MAX_SIDE) and the model at 64-128 px, so a 12 MP photo's float copy, its mask resized back
# and its overlay's PNG cost over a second for nothing (issue 59; mask.png is still written at the photo's own size)
WORK_PIXELS = 3_000_000

_HEIF = []


def _register_heif() -> None:
    """HEIC / HEIF through pillow-heif, registered once (Pillow reads AVIF itself)."""
    if not _HEIF:
        try:
            from pillow_heif import register_heif_opener

            register_heif_opener()
            _HEIF.append(True)
        except ImportError:  # pragma: no cover - a dependency; without it HEIC is "cannot read"
            _HEIF.append(False)


@dataclass
class Photo:
    """An image file as read: rgba (H, W, 4) float32 0..1 at working size; the file's own (width, height) after
    EXIF orientation; ``scale`` = working / original size (1: not scaled); ``focal_35mm``: the EXIF 35 mm-equivalent
    focal length in mm, or None."""

    rgba: np.ndarray
    original_size: tuple[int, int]
    scale: float = 1.0
    focal_35mm: float | None = None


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
    target = "RGBA" if has_alpha else "RGB"
    u8 = np.asarray(im if im.mode == target else im.convert(target))  # a JPEG is RGB already: no 12 MP copy
    arr = np.empty(u8.shape[:2] + (4,), np.float32)  # filled in place: a 12 MP photo's copy is 190 MB
    np.multiply(u8, np.float32(1 / 255), out=arr[..., :u8.shape[-1]], casting="unsafe")
    if u8.shape[-1] == 3:
        arr[..., 3] = 1.0
    return arr


def contiguous_source(rgb: np.ndarray) -> tuple[np.ndarray, int]:
    """(a C-contiguous float32 array whose first channels are ``rgb`` (H, W, k), k): ``rgb`` itself, or the RGBA
    photo it is the first three channels of (a view), which OpenCV takes as it is -- a copy of a 12 MP photo's
    three channels cost 0.3 s each time; OpenCV's per-channel operations give the same values either way."""
    b = rgb.base
    if (not rgb.flags.c_contiguous and isinstance(b, np.ndarray) and b.dtype == np.float32 == rgb.dtype
            and b.flags.c_contiguous and b.ndim == 3 and b.shape[:2] == rgb.shape[:2] and b.shape[2] > rgb.shape[2]
            and rgb.strides == b.strides and rgb.ctypes.data == b.ctypes.data):
        return b, rgb.shape[2]
    return np.ascontiguousarray(rgb, np.float32), rgb.shape[2]


# EXIF FocalPlaneResolutionUnit -> millimetres (2: inch, 3: cm, 4: mm, 5: um; 1 "none" is read as inches, as
# exiftool does for the cameras that write it)
_PLANE_UNIT_MM = {1: 25.4, 2: 25.4, 3: 10.0, 4: 1.0, 5: 0.001}


def _focal_35mm(im: Image.Image) -> float | None:
    """The 35 mm-equivalent focal length, or None: EXIF FocalLengthIn35mmFilm (0xA405 in the Exif IFD), else
    FocalLength (0x920A) scaled by the sensor's diagonal, which FocalPlaneX/YResolution (0xA20E / 0xA20F, unit
    0xA210) give with the image's size at capture (PixelX/YDimension 0xA002 / 0xA003, else the file's size).
    Why the second: many cameras (Canon's among them) write no 35 mm value, and without one a photo taken at 55 mm
    on a small sensor gets the 40-degree default instead of its 17 degrees."""
    try:
        ifd = im.getexif().get_ifd(0x8769)
        v = ifd.get(0xA405)
        if v and float(v) > 0:
            return float(v)
        f, rx, ry = (float(ifd[k]) for k in (0x920A, 0xA20E, 0xA20F))
        unit = _PLANE_UNIT_MM[int(ifd.get(0xA210, 2))]
        w, h = int(ifd.get(0xA002, im.width)), int(ifd.get(0xA003, im.height))
        diagonal = math.hypot(w / rx * unit, h / ry * unit)
        return f * math.hypot(36.0, 24.0) / diagonal if f > 0 and 1.0 < diagonal < 100.0 else None
    except (AttributeError, KeyError, TypeError, ValueError, ZeroDivisionError):
        return None


def _scaled(im: Image.Image, size: tuple[int, int]) -> Image.Image:
    """``im`` (loaded) at ``size`` (area filter), 8-bit palette / other modes converted first."""
    if im.size == size:
        return im
    if im.mode not in ("RGB", "RGBA", "L", "LA", "CMYK", "I;16", "I", "F"):
        im = im.convert("RGBA" if "A" in im.getbands() or "transparency" in im.info else "RGB")
    return im.resize(size, Image.Resampling.BOX, reducing_gap=2.0)


def working_size(w: int, h: int) -> tuple[int, int]:
    """(w, h) scaled down to at most ``WORK_PIXELS``, or as it is."""
    if w * h <= WORK_PIXELS:
        return w, h
    s = (WORK_PIXELS / (w * h)) ** 0.5
    return max(1, int(w * s)), max(1, int(h * s))


def read_photo(path: str, notes: list | None = None) -> Photo:
    """An image file as a ``Photo``: float RGBA at working size (alpha = 1 where the file has none), its original
    size, scale and EXIF focal length. Anything wrong with the file is one UserError in the project's words."""
    if not os.path.exists(path):
        raise UserError(f"image not found: {path}")
    if os.path.isdir(path):
        raise UserError(f"{path} is a folder, not an image")
    if os.path.getsize(path) == 0:
        raise UserError(f"image file is empty: {path}")
    notes = notes if notes is not None else []
    _register_heif()
    name = os.path.basename(path)
    limit = Image.MAX_IMAGE_PIXELS
    try:
        # the size is checked here from the header, so Pillow's own bomb check (its message) never fires
        Image.MAX_IMAGE_PIXELS = None
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(path) as im:
                w, h = im.size
                if w > MAX_SIDE or h > MAX_SIDE or w * h > MAX_PIXELS:
                    raise UserError(f"image {path} is {w}x{h} pixels ({w * h / 1e6:.0f} MP): too large to decode here "
                                    f"(at most {MAX_PIXELS // 1_000_000} MP, {MAX_SIDE} a side); scale it down")
                if w < MIN_SIDE or h < MIN_SIDE:
                    raise UserError(f"image {path} is {w}x{h}; need at least {MIN_SIDE}x{MIN_SIDE} pixels")
                frames = getattr(im, "n_frames", 1)
                if frames > 1:
                    im = next(ImageSequence.Iterator(im))
                    notes.append(f"{name} has {frames} frames; the first is used")
                focal = _focal_35mm(im)
                turned = im.getexif().get(0x0112) in (5, 6, 7, 8)  # EXIF orientation: a quarter turn
                W0, H0 = (h, w) if turned else (w, h)
                target = working_size(W0, H0)
                if im.format == "JPEG" and target != (W0, H0):  # decoded at 1/2, 1/4, 1/8 where that is enough
                    im.draft(im.mode, target[::-1] if turned else target)
                im.load()
                im = _scaled(ImageOps.exif_transpose(im) or im, target)
                arr = _to_float_rgba(im)
    except UserError as exc:
        msg = str(exc)
        raise UserError(msg if path in msg else f"{path}: {msg}")
    except UnidentifiedImageError:
        raise UserError(f"cannot read image {path}: not an image format pc4novis reads (PNG, JPEG, HEIC, AVIF, "
                        "WebP, TIFF, BMP, GIF)")
    except MemoryError:
        raise UserError(f"cannot read image {path}: not enough memory to decode it; scale it down")
    except (OSError, ValueError, SyntaxError, EOFError, TypeError, KeyError, IndexError, ZeroDivisionError,
            struct.error, RuntimeError) as exc:
        raise UserError(f"cannot read image {path} (truncated or corrupt?): {type(exc).__name__}: {str(exc)[:120]}")
    finally:
        Image.MAX_IMAGE_PIXELS = limit
    if not np.isfinite(arr).all():
        raise UserError(f"image {path} has NaN or infinite pixel values")
    return Photo(arr, (W0, H0), target[0] / W0, focal)


def read_rgba(path: str, notes: list | None = None) -> np.ndarray:
    """An image file as float RGBA (H, W, 4) in 0..1 at working size (``read_photo``); alpha = 1 where the file
    has none."""
    return read_photo(path, notes).rgba
