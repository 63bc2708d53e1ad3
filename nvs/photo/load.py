"""A user's image file -> (rgb, mask) tensors at the model's resolution, framed like the training renders.

Foreground: the alpha channel when it has one; else ``--mask``; else ``remove_background``
(``nvs.photo.matte``). The crop transform is kept (``InputImage.frame``) so outputs map back to the
photo. The camera of an input is the training camera (docs/camera.md) unless told otherwise.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np
import torch

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.photo.frame import FILL, frame_object
from pc4novis.nvs.photo.matte import doubtful_mask, foreground, matte_weights_path, unsure_reason
from pc4novis.nvs.photo.refine import DEFAULT_REFINE
from pc4novis.nvs.photo.read import read_photo, read_rgba


@dataclass
class PhotoMask:
    """The object's mask on the photo, before framing: rgb (H, W, 3) and mask (H, W) bool at working size (the
    photo scaled by ``scale``, 1: as it is); the file's own (width, height). What mask.png and mask_overlay.png
    show (``recon.pipeline.write_mask_pictures``)."""

    rgb: np.ndarray
    mask: np.ndarray
    original_size: tuple[int, int]
    scale: float = 1.0


class MaskedError(UserError):
    """A UserError raised once the photo's mask exists: ``photo`` (a ``PhotoMask``) lets the caller leave
    mask.png and mask_overlay.png for the user to look at."""

    def __init__(self, message: str, photo: PhotoMask):
        super().__init__(message)
        self.photo = photo


class DoubtfulMask(MaskedError):
    """The automatic mask looks wrong: the run stops before the model (``force=True`` goes on)."""


@dataclass
class InputImage:
    """rgb (3, S, S) 0..1 on white; mask (1, S, S) {0, 1}; the path; the original (W, H);
    frame: {"scale", "offset"} mapping working pixel (x, y) -> model pixel (scale * x + ox, scale * y + oy);
    mask_source: "alpha" | "file" | "auto-<method>" (+ "+box"); notes: anything the user should know (e.g. "first
    of 12 frames"); photo: the mask on the photo (``PhotoMask``); doubt: why the automatic mask looks wrong, or
    None; focal_35mm: the photo's EXIF 35 mm-equivalent focal length, or None."""

    rgb: torch.Tensor
    mask: torch.Tensor
    path: str
    original_size: tuple[int, int]
    frame: dict = field(default_factory=dict)
    mask_source: str = "alpha"
    notes: list = field(default_factory=list)
    photo: PhotoMask | None = None
    doubt: str | None = None
    focal_35mm: float | None = None


def _scaled_box(box: tuple[int, int, int, int] | None, scale: float) -> tuple[int, int, int, int] | None:
    """A --box in the original's pixels -> the working photo's."""
    if box is None or scale == 1.0:
        return box
    x0, y0, x1, y1 = box
    return (int(x0 * scale), int(y0 * scale), max(int(x0 * scale) + 1, int(round(x1 * scale))),
            max(int(y0 * scale) + 1, int(round(y1 * scale))))


def load_image(path: str, size: int, mask: str | None = None, fill: float | None = FILL,
               matte: str = "auto", box: tuple[int, int, int, int] | None = None,
               refine: str = DEFAULT_REFINE, force: bool = True, suffix: str = "") -> InputImage:
    """Read ``path``, find the object, frame it like the training renders, resize to ``size``.

    ``fill=None`` keeps the photo's own framing (padded to a square) -- for
    inputs that already are renders with the training camera. ``box`` (x0, y0, x1, y1) in the photo's pixels:
    the object is inside it (``foreground``); the prompt for when the automatic mask fails. ``force=False``:
    a doubtful automatic mask (``InputImage.doubt``) raises ``DoubtfulMask`` instead of a note; every error once
    the mask exists is a ``MaskedError`` carrying it. ``suffix``: what the messages call the mask's pictures,
    mask{suffix}.png and mask_overlay{suffix}.png (``fuse`` writes one pair per photo).
    """
    notes: list = []
    photo = read_photo(path, notes)
    rgba = photo.rgba
    H, W = rgba.shape[:2]
    info: dict = {}
    given = None
    if mask:  # read like the photo, so a mask of the original's size is scaled with it
        m = read_photo(mask)
        if m.original_size != photo.original_size:
            raise UserError(f"mask {mask} is {m.original_size[0]}x{m.original_size[1]}, the image is "
                            f"{photo.original_size[0]}x{photo.original_size[1]}")
        given = m.rgba
    mask, source = foreground(rgba, given, matte, _scaled_box(box, photo.scale), refine, info)
    if matte == "auto" and source.startswith("auto-") and not source.startswith("auto-salient+net"):
        notes.append(f"the mask comes from {source[5:].split('+')[0]} alone: weights of the default's two nets are "
                     f"missing ({matte_weights_path()} or the salient net's); reinstall pc4novis")
    pm = PhotoMask(rgba[..., :3], mask, photo.original_size, photo.scale)
    if mask.sum() < 16:
        raise MaskedError(f"no foreground object found in {path} (the image is empty or all background); see "
                          f"mask_overlay{suffix}.png, give --box x0,y0,x1,y1 around the object or --mask", pm)
    doubt = (doubtful_mask(mask, rgba[..., :3], info) or unsure_reason(info)) \
        if source.startswith("auto") and box is None else None
    name = os.path.basename(path)
    if doubt and not force:
        raise DoubtfulMask(f"{name}: the automatic mask {doubt}; nothing was reconstructed. Look at "
                           f"mask_overlay{suffix}.png, then give --box x0,y0,x1,y1 (photo pixels) around the object, "
                           f"--mask FILE (mask{suffix}.png edited will do), or --force to go on with this mask", pm)
    if doubt:  # on busy photographic backgrounds the automatic mask tends to take in background objects
        notes.append(f"{name}: the automatic mask {doubt}; check mask_overlay{suffix}.png, or give --box "
                     "x0,y0,x1,y1 (photo pixels) around the object, or --mask / an RGBA cut-out")
    if mask.mean() > 0.97:
        raise MaskedError(f"{path}: the whole image looks like foreground; give --mask or an image with background",
                          pm)
    rgb = rgba[..., :3] * rgba[..., 3:] + (1 - rgba[..., 3:]) if source == "alpha" else rgba[..., :3]
    if fill is None:  # the whole photo, padded to a square: its box, filling the canvas
        rgb_t, mask_t, frame = frame_object(rgb, mask, size, 1.0, box=(0, H, 0, W))
        frame["fill"] = None
    else:
        if not 0.2 <= fill <= 1.0:
            raise UserError(f"--fill must be in 0.2..1, got {fill}")
        rgb_t, mask_t, frame = frame_object(rgb, mask, size, fill)
    if mask_t.sum() < 4:
        raise MaskedError(f"the object in {path} is too small to see at {size}x{size} pixels", pm)
    return InputImage(rgb=rgb_t, mask=mask_t, path=path, original_size=photo.original_size, frame=frame,
                      mask_source=source, notes=notes, photo=pm, doubt=doubt, focal_35mm=photo.focal_35mm)


def load_sequence(paths: list[str], size: int, masks: list[str | None] | None = None,
                  fill: float = FILL, matte: str = "auto", refine: str = DEFAULT_REFINE) -> list[InputImage]:
    """Images of one object taken with one camera (a turntable): one frame for all, from the union of
    their object boxes, so the object keeps its scale from image to image."""
    masks = masks or [None] * len(paths)
    data = []
    for p, mp in zip(paths, masks):
        rgba = read_rgba(p)
        m, src = foreground(rgba, mp, matte, refine=refine)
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
