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
from pc4novis.nvs.photo.read import read_rgba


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


def load_image(path: str, size: int, mask_path: str | None = None, fill: float | None = FILL,
               matte: str = "auto", box: tuple[int, int, int, int] | None = None,
               refine: str = DEFAULT_REFINE) -> InputImage:
    """Read ``path``, find the object, frame it like the training renders, resize to ``size``.

    ``fill=None`` keeps the photo's own framing (padded to a square) -- for
    inputs that already are renders with the training camera. ``box`` (x0, y0, x1, y1) in the photo's pixels:
    the object is inside it (``foreground``); the prompt for when the automatic mask fails.
    """
    notes: list = []
    rgba = read_rgba(path, notes)
    H, W = rgba.shape[:2]
    info: dict = {}
    mask, source = foreground(rgba, mask_path, matte, box, refine, info)
    if source == "auto-colour" and matte == "auto":
        notes.append(f"the matting net's weights are missing ({matte_weights_path()}): the mask comes from the "
                     "image border's colours only (less reliable); reinstall pc4novis or set $PC4NOVIS_MATTE")
    if mask.sum() < 16:
        raise UserError(f"no foreground object found in {path} (the image is empty or all background)")
    doubt = (doubtful_mask(mask, rgba[..., :3]) or unsure_reason(info)) if source.startswith("auto") and box is None \
        else None
    if doubt:  # on busy photographic backgrounds the automatic mask tends to take in background objects
        notes.append(f"{os.path.basename(path)}: the automatic mask {doubt}; check mask.png, or give --box "
                     "x0,y0,x1,y1 (photo pixels) around the object, or --mask / an RGBA cut-out")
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
