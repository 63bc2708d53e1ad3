"""Framing: the object's box centred and scaled so that its longer side fills ``fill`` of the image
(0.73 = the median over the Sweet Home 3D training renders), on white, resized to the model's size.
"""

from __future__ import annotations

import numpy as np
import torch

FILL = 0.73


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
    if box is None:  # the rows' and columns' any(): a 12 MP photo's nonzero() took 0.1 s
        ys, xs = np.flatnonzero(mask.any(1)), np.flatnonzero(mask.any(0))
        box = (ys[0], ys[-1] + 1, xs[0], xs[-1] + 1)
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
    # only the window: the whole 12 MP photo composited took 0.2 s
    comp = np.where(mask[sy0:sy1, sx0:sx1, None], rgb[sy0:sy1, sx0:sx1], 1.0)
    canvas[sy0 + oy:sy1 + oy, sx0 + ox:sx1 + ox] = comp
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


def box_context(box: tuple[int, int, int, int], shape: tuple[int, int], square: bool = False
                ) -> tuple[int, int, int, int]:
    """The view of a ``--box`` the mask is made on (``matte.box_mask``; ``train-matte --box-crop`` trains on it,
    ``nvs.data.cutouts.box_view``): the box (x0, y0, x1, y1) grown by a tenth of its size per axis (at least
    2 px) so the net sees background round the object, clipped to the image ``shape`` (H, W); ``square``: its
    shorter side then grown about its centre to the longer one where the image allows. Returns (x0, y0, x1, y1)."""
    H, W = shape
    x0, y0, x1, y1 = box
    mx, my = max(2, (x1 - x0) // 10), max(2, (y1 - y0) // 10)
    x0, y0, x1, y1 = max(0, x0 - mx), max(0, y0 - my), min(W, x1 + mx), min(H, y1 + my)
    if not square:
        return x0, y0, x1, y1
    side = max(x1 - x0, y1 - y0)

    def grown(a: int, b: int, n: int) -> tuple[int, int]:
        s = min(side, n)
        a = min(max(0, (a + b - s) // 2), n - s)
        return a, a + s

    (x0, x1), (y0, y1) = grown(x0, x1, W), grown(y0, y1, H)
    return x0, y0, x1, y1
