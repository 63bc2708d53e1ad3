"""Input images -> (rgb, mask) tensors at the model's resolution, framed like the training renders.

Reading: PNG, JPEG (EXIF orientation applied), WebP, TIFF, BMP, GIF (first
frame); 8/16-bit, float, grayscale, palette, CMYK, RGBA; decompression
bombs and absurd sizes are refused from the header, before decoding.

Foreground: the alpha channel when it has one; else ``--mask``; else
``remove_background``: the learnt matting net (``nvs.matte``) or, without
its weights or with ``--matte colour``, colours from the border (scikit-image).

Framing: the object's box is centred and scaled so that its longer side
fills ``fill`` of the image (0.73 = the median over the Sweet Home 3D
training renders), on white, then resized to the model's resolution. The
crop transform is kept (``InputImage.frame``) so outputs map back to the photo.

The camera of an input is the training camera (docs/camera.md): vertical fov
40 deg, distance 3, azimuth 0 and elevation 10 unless told otherwise.
"""

from __future__ import annotations

import os
import struct
import warnings
from dataclasses import dataclass, field

import numpy as np
import torch
from PIL import Image, ImageOps, ImageSequence, UnidentifiedImageError

from pc4novis import shipped

from ..errors import UserError

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".bmp", ".gif")
MAX_PIXELS = 64_000_000  # 8k x 8k
MAX_SIDE = 20_000
MIN_SIDE = 8
FILL = 0.73


@dataclass
class InputImage:
    """rgb (3, S, S) 0..1 on white; mask (1, S, S) {0, 1}; the path; the original (W, H);
    frame: {"scale", "offset"} mapping original pixel (x, y) -> model pixel (scale * x + ox, scale * y + oy);
    mask_source: "alpha" | "file" | "auto-net" | "auto-colour"; notes: anything the user should know (e.g. "first of 12 frames")."""

    rgb: torch.Tensor
    mask: torch.Tensor
    path: str
    original_size: tuple[int, int]
    frame: dict = field(default_factory=dict)
    mask_source: str = "alpha"
    notes: list = field(default_factory=list)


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


MATTE_METHODS = ("auto", "net", "colour")
DEFAULT_MATTE = shipped("weights", "matte.safetensors")
_MATTE_NETS: dict = {}


def matte_weights_path(weights: str | None = None) -> str:
    """The matting net's weights: ``weights``, else $PC4NOVIS_MATTE, else ``DEFAULT_MATTE``."""
    return weights or os.environ.get("PC4NOVIS_MATTE") or DEFAULT_MATTE


def _matte_net(path: str | None):
    """The learnt matting net (``nvs.matte``), loaded once; None when the weights are not there."""
    path = matte_weights_path(path)
    if path not in _MATTE_NETS:
        from ..matte import load_matte_net

        _MATTE_NETS[path] = load_matte_net(path) if os.path.isfile(path) else None
    return _MATTE_NETS[path]


def resolve_matte(method: str, weights: str | None = None) -> str:
    """The method ``remove_background`` will use: "net" or "colour" (auto: net when its weights exist)."""
    if method not in MATTE_METHODS:
        raise UserError(f"background removal must be one of {', '.join(MATTE_METHODS)}; got {method!r}")
    if method == "colour":
        return "colour"
    if _matte_net(weights) is None:
        if method == "net":
            raise UserError(f"matte weights not found: {matte_weights_path(weights)} "
                            "(train them with pc4novis train-matte)")
        return "colour"
    return "net"


def remove_background(rgb: np.ndarray, method: str = "auto", weights: str | None = None) -> np.ndarray:
    """Foreground mask (H, W) bool of an object photographed on a background.

    method "net": the learnt matting network (``nvs.matte``, shipped as
    ``weights/matte.safetensors``; ``weights`` or $PC4NOVIS_MATTE for
    another); "colour": ``remove_background_colour`` (scikit-image, no
    weights); "auto": the net when its weights exist, else colour.
    Both are cleaned up by ``clean_mask`` (the colour mask's small holes filled too).
    """
    used = resolve_matte(method, weights)
    if float(np.ptp(rgb)) < 2.0 / 255:  # one flat colour: there is no object to find
        return np.zeros(rgb.shape[:2], bool)
    if used == "colour":
        return remove_background_colour(rgb)
    from ..matte import predict_mask_probability

    net = _matte_net(weights)
    # no hole filling: the net leaves no pinholes, and the holes it leaves are real gaps (grilles, railings,
    # the space between legs); filling the small ones cost 0.02 of the validation share >= 0.9
    return clean_mask(predict_mask_probability(net[0], rgb, net[1].get("work_size", 160)) > 0.5, hole_fraction=0)


def clean_mask(fg: np.ndarray, hole_fraction: float = 0.002, keep_fraction: float = 0.05) -> np.ndarray:
    """Components smaller than ``keep_fraction`` of the largest dropped, holes smaller than
    ``hole_fraction`` of the image filled (the gaps of a chair's back stay open; 0: none)."""
    from scipy import ndimage
    from skimage import measure, morphology

    H, W = fg.shape
    lbl = measure.label(fg)
    if lbl.max() == 0:
        return np.zeros((H, W), bool)
    sizes = np.bincount(lbl.ravel())
    sizes[0] = 0
    fg = np.isin(lbl, np.nonzero(sizes >= keep_fraction * sizes.max())[0])
    if hole_fraction <= 0:
        return fg
    holes = ndimage.binary_fill_holes(fg) & ~fg
    n = max(1, int(hole_fraction * H * W))
    try:
        big = morphology.remove_small_objects(holes, max_size=n)  # scikit-image >= 0.26
    except TypeError:
        big = morphology.remove_small_objects(holes, min_size=n + 1)
    return fg | (holes & ~big)


def remove_background_colour(rgb: np.ndarray, threshold: float | None = None, clusters: int = 10) -> np.ndarray:
    """Foreground mask (H, W) bool from colours alone (scikit-image; no weights needed).

    The background's colours are learnt from the image border (k-means in CIE
    Lab, ``clusters`` centres, so gradients and two-colour textures are
    covered); a pixel is foreground when its distance to the nearest border
    colour, or to a mix of two of them (anti-aliased texture edges), exceeds
    half Otsu's threshold of that distance map (at least ``threshold``
    Delta-E, default 10). Then a 2x2 opening and ``clean_mask``.
    """
    from scipy import ndimage

    _, t, d = border_colours(rgb, threshold, clusters)
    return clean_mask(ndimage.binary_opening(d > t, structure=np.ones((2, 2), bool)))


def border_colours(rgb: np.ndarray, threshold: float | None = None, clusters: int = 10,
                   segments: bool = True) -> tuple[np.ndarray, float, np.ndarray]:
    """The background as the image border shows it: (centres (k, 3) CIE Lab, k-means of the border
    pixels, ``min(H, W) // 50`` px wide, at least 2; threshold Delta-E, half Otsu's threshold of the
    distance map, at least ``threshold``, default 10; distance map (H, W) float32, see
    ``distance_to_border_colours``)."""
    from skimage import color, filters

    H, W = rgb.shape[:2]
    lab = color.rgb2lab(np.clip(rgb, 0, 1))
    b = max(2, min(H, W) // 50)
    border = np.concatenate([lab[:b].reshape(-1, 3), lab[-b:].reshape(-1, 3), lab[:, :b].reshape(-1, 3),
                             lab[:, -b:].reshape(-1, 3)])
    centres = _kmeans(border, k=clusters)
    d = _distance_to_colours(lab.reshape(-1, 3), centres, segments).reshape(H, W).astype(np.float32)
    try:
        t = float(filters.threshold_otsu(d))
    except ValueError:
        t = 0.0
    return centres, max(0.5 * t, threshold if threshold is not None else 10.0), d


def distance_to_border_colours(rgb: np.ndarray, centres: np.ndarray, segments: bool = True) -> np.ndarray:
    """(H, W) float32 Lab distance of every pixel of ``rgb`` (H, W, 3) 0..1 to the background colours
    ``centres`` of ``border_colours`` (nearest centre or, with ``segments``, mix of two)."""
    from skimage import color

    lab = color.rgb2lab(np.clip(rgb, 0, 1))
    return _distance_to_colours(lab.reshape(-1, 3), centres, segments).reshape(rgb.shape[:2]).astype(np.float32)


def _distance_to_colours(x: np.ndarray, centres: np.ndarray, segments: bool = True,
                         chunk: int = 65536) -> np.ndarray:
    """Lab distance (N,) from each colour to the nearest border colour or (``segments``) to a mix of two
    of them (the segment between two centres: anti-aliased edges of a two-colour texture, gradients).
    All segments at once as (chunk, segments) matrices."""
    i, j = np.triu_indices(len(centres), 1) if segments else (np.zeros(0, int),) * 2  # the pairs of centres
    a, ab = centres[i], centres[j] - centres[i]
    L = (ab * ab).sum(1)
    keep = L > 1e-9  # a repeated centre has no segment
    a, ab, L = a[keep], ab[keep], L[keep]
    a_ab, aa, cc = (a * ab).sum(1), (a * a).sum(1), (centres * centres).sum(1)
    out = np.empty(len(x), np.float64)
    for s in range(0, len(x), chunk):
        xs = x[s:s + chunk].astype(np.float64)
        xx = (xs * xs).sum(1)[:, None]
        d2 = (xx - 2 * xs @ centres.T + cc).min(1)  # nearest centre
        if len(a):
            xa = xs @ ab.T - a_ab  # (x - a) . ab
            t = np.clip(xa / L, 0, 1)
            # |x - a - t ab|^2 = |x - a|^2 - 2 t (x - a).ab + t^2 |ab|^2
            seg = xx - 2 * xs @ a.T + aa - 2 * t * xa + t * t * L
            d2 = np.minimum(d2, seg.min(1))
        out[s:s + chunk] = np.sqrt(np.maximum(d2, 0))
    return out


def _kmeans(x: np.ndarray, k: int = 6, iters: int = 10, seed: int = 0) -> np.ndarray:
    """Tiny seeded k-means (k-means++ start) for border colours."""
    rng = np.random.default_rng(seed)
    if len(x) > 4000:
        x = x[rng.choice(len(x), 4000, replace=False)]
    c = [x[rng.integers(len(x))]]
    for _ in range(1, k):
        d = np.min([((x - ci) ** 2).sum(1) for ci in c], 0)
        if d.sum() <= 0:
            break
        c.append(x[rng.choice(len(x), p=d / d.sum())])
    c = np.array(c)
    for _ in range(iters):
        lab = ((x[:, None] - c[None]) ** 2).sum(-1).argmin(1)
        c = np.array([x[lab == j].mean(0) if (lab == j).any() else c[j] for j in range(len(c))])
    return c


def foreground(rgba: np.ndarray, mask_path: str | None = None, matte: str = "auto") -> tuple[np.ndarray, str]:
    """(mask (H, W) bool, source): the file's alpha ("alpha"), the given mask file ("file"), or automatic
    background removal by ``matte`` (``remove_background``; source "auto-net" or "auto-colour")."""
    H, W = rgba.shape[:2]
    if mask_path:
        m = read_rgba(mask_path)
        if m.shape[:2] != (H, W):
            raise UserError(f"mask {mask_path} is {m.shape[1]}x{m.shape[0]}, the image is {W}x{H}")
        return (m[..., :3].mean(-1) * m[..., 3]) > 0.5, "file"
    a = rgba[..., 3]
    if (a < 0.5).any():  # a cut-out (or, all transparent, nothing at all)
        return a >= 0.5, "alpha"
    used = resolve_matte(matte)
    return remove_background(rgba[..., :3], used), f"auto-{used}"


def borders_touched(mask: np.ndarray) -> int:
    """How many of the image's four borders (a 1 % strip) the mask reaches (0..4)."""
    b = max(1, min(mask.shape) // 100)
    return int(mask[:b].any()) + int(mask[-b:].any()) + int(mask[:, :b].any()) + int(mask[:, -b:].any())


def frame_object(rgb: np.ndarray, mask: np.ndarray, size: int, fill: float = FILL,
                 box: tuple[int, int, int, int] | None = None) -> tuple[torch.Tensor, torch.Tensor, dict]:
    """Centre the mask's box, scale its longer side to ``fill`` x size, paste on white, resize.

    ``box`` (y0, y1, x0, x1) replaces the mask's own box (one frame for a whole sequence).
    Returns rgb (3, size, size), mask (1, size, size) and the frame transform
    {"scale", "offset"}: original pixel (x, y) -> (scale * x + offset[0], scale * y + offset[1]).
    """
    if box is None:
        ys, xs = np.nonzero(mask)
        box = (ys.min(), ys.max() + 1, xs.min(), xs.max() + 1)
    y0, y1, x0, x1 = box
    side = max(y1 - y0, x1 - x0)
    canvas_side = int(np.ceil(side / fill))
    cy, cx = (y0 + y1) / 2, (x0 + x1) / 2
    oy, ox = int(round(canvas_side / 2 - cy)), int(round(canvas_side / 2 - cx))
    canvas = np.ones((canvas_side, canvas_side, 3), np.float32)
    mcanvas = np.zeros((canvas_side, canvas_side), np.float32)
    # paste the intersection of the image and the canvas window
    sy0, sx0 = max(0, -oy), max(0, -ox)
    sy1, sx1 = min(rgb.shape[0], canvas_side - oy), min(rgb.shape[1], canvas_side - ox)
    comp = np.where(mask[..., None], rgb, 1.0)
    canvas[sy0 + oy:sy1 + oy, sx0 + ox:sx1 + ox] = comp[sy0:sy1, sx0:sx1]
    mcanvas[sy0 + oy:sy1 + oy, sx0 + ox:sx1 + ox] = mask[sy0:sy1, sx0:sx1]
    t = torch.from_numpy(canvas).permute(2, 0, 1)[None]
    m = torch.from_numpy(mcanvas)[None, None]
    down = canvas_side > size
    kw = {"mode": "area"} if down else {"mode": "bilinear", "align_corners": False}
    t = torch.nn.functional.interpolate(t, size=(size, size), **kw)
    m = torch.nn.functional.interpolate(m, size=(size, size), **kw)
    m = (m > 0.5).float()
    t = t.clamp(0, 1) * m + (1 - m)
    s = size / canvas_side
    return t[0], m[0], {"scale": s, "offset": [ox * s + 0.5 * s - 0.5, oy * s + 0.5 * s - 0.5], "fill": fill}


def load_image(path: str, size: int, mask_path: str | None = None, fill: float | None = FILL,
               matte: str = "auto") -> InputImage:
    """Read ``path``, find the object, frame it like the training renders, resize to ``size``.

    ``fill=None`` keeps the photo's own framing (padded to a square) -- for
    inputs that already are renders with the training camera.
    """
    notes: list = []
    rgba = read_rgba(path, notes)
    H, W = rgba.shape[:2]
    mask, source = foreground(rgba, mask_path, matte)
    if source == "auto-colour" and matte == "auto":
        notes.append(f"the matting net's weights are missing ({matte_weights_path()}): the mask comes from the "
                     "image border's colours only (less reliable); reinstall pc4novis or set $PC4NOVIS_MATTE")
    if mask.sum() < 16:
        raise UserError(f"no foreground object found in {path} (the image is empty or all background)")
    if source.startswith("auto") and borders_touched(mask) >= 2:
        # on busy photographic backgrounds the automatic mask tends to take in background objects
        notes.append(f"{os.path.basename(path)}: the automatic mask reaches {borders_touched(mask)} image borders "
                     "and may include background; check mask.png, or give --mask / an RGBA cut-out")
    if mask.mean() > 0.97:
        raise UserError(f"{path}: the whole image looks like foreground; give --mask or an image with background")
    rgb = rgba[..., :3] * rgba[..., 3:] + (1 - rgba[..., 3:]) if source == "alpha" else rgba[..., :3]
    if fill is None:  # the whole photo, padded to a square: its box, filling the canvas
        rgb_t, mask_t, frame = frame_object(rgb, mask, size, 1.0, box=(0, H, 0, W))
        frame["fill"] = None
    else:
        if not 0.2 <= fill <= 1.0:
            raise UserError(f"--fill must be in 0.2..1, got {fill}")
        rgb_t, mask_t, frame = frame_object(rgb, mask, size, fill)
    if mask_t.sum() < 4:
        raise UserError(f"the object in {path} is too small to see at {size}x{size} pixels")
    return InputImage(rgb=rgb_t, mask=mask_t, path=path, original_size=(W, H), frame=frame, mask_source=source,
                      notes=notes)


def load_sequence(paths: list[str], size: int, masks: list[str | None] | None = None,
                  fill: float = FILL, matte: str = "auto") -> list[InputImage]:
    """Images of one object taken with one camera (a turntable): one frame for all, from the union of
    their object boxes, so the object keeps its scale from image to image."""
    masks = masks or [None] * len(paths)
    data = []
    for p, mp in zip(paths, masks):
        rgba = read_rgba(p)
        m, src = foreground(rgba, mp, matte)
        if m.sum() < 16:
            raise UserError(f"no foreground object found in {p}")
        data.append((rgba, m, src))
    shapes = {d[0].shape[:2] for d in data}
    if len(shapes) > 1:
        raise UserError(f"the images of one sequence must have one size; got {sorted(shapes)}")
    union = np.any([d[1] for d in data], axis=0)
    ys, xs = np.nonzero(union)
    box = (ys.min(), ys.max() + 1, xs.min(), xs.max() + 1)
    out = []
    for p, (rgba, m, src) in zip(paths, data):
        rgb = rgba[..., :3] * rgba[..., 3:] + (1 - rgba[..., 3:]) if src == "alpha" else rgba[..., :3]
        t, mt, frame = frame_object(rgb, m, size, fill, box)
        out.append(InputImage(rgb=t, mask=mt, path=p, original_size=(rgba.shape[1], rgba.shape[0]), frame=frame,
                              mask_source=src))
    return out
