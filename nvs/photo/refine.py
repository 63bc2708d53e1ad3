"""Refining an automatic mask on the photo's own colours: OpenCV's GrabCut, seeded by the mask.

The mask's core (eroded by ``band`` of the object's size) is sure object, what lies further than ``band`` outside
it sure background, and GrabCut (``cv2.grabCut``: colour models of object and background, a graph cut along the
photo's edges) decides the ring between: the net's blurred or missed edges snap to the photo, a shadow or a
patch of background the net took for object goes when its colours are the background's. It runs on the
object's box at most ``max_side`` pixels long (a 12 MP photo stays cheap) and the result is resized back.
"""

from __future__ import annotations

import numpy as np


def _labels(mask: np.ndarray, r: int) -> np.ndarray:
    import cv2

    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    m = mask.astype(np.uint8)
    sure = cv2.erode(m, k).astype(bool)
    near = cv2.dilate(m, k).astype(bool)
    labels = np.full(mask.shape, cv2.GC_BGD, np.uint8)
    labels[near] = cv2.GC_PR_BGD
    labels[mask] = cv2.GC_PR_FGD
    labels[sure] = cv2.GC_FGD
    return labels


def grabcut_refine(rgb: np.ndarray, mask: np.ndarray, band: float = 0.04, max_side: int = 320,
                   iters: int = 3) -> np.ndarray:
    """rgb (H, W, 3) float 0..1, mask (H, W) bool -> refined mask (H, W) bool.

    ``band``: half-width of the undecided ring, a share of the mask's longer box side (at least 2 pixels at the
    working size). An empty mask, or one with no sure core, is returned as it is.
    """
    import cv2
    from skimage.transform import resize

    if rgb.ndim != 3 or rgb.shape[:2] != mask.shape:
        raise ValueError(f"rgb {rgb.shape} and mask {mask.shape} disagree")
    if not mask.any() or mask.all():
        return mask
    H, W = mask.shape
    ys, xs = np.nonzero(mask.any(1))[0], np.nonzero(mask.any(0))[0]
    side = max(ys[-1] - ys[0], xs[-1] - xs[0]) + 1
    g = int(np.ceil(2 * band * side)) + 2
    y0, y1, x0, x1 = max(0, ys[0] - g), min(H, ys[-1] + 1 + g), max(0, xs[0] - g), min(W, xs[-1] + 1 + g)
    crop, m = rgb[y0:y1, x0:x1], mask[y0:y1, x0:x1]
    s = min(1.0, max_side / max(crop.shape[:2]))
    if s < 1:
        shape = (max(1, round(crop.shape[0] * s)), max(1, round(crop.shape[1] * s)))
        crop = resize(crop, shape, order=1, anti_aliasing=True)
        m = resize(m.astype(np.float32), shape, order=1, anti_aliasing=True) > 0.5
    labels = _labels(m, max(2, int(round(band * side * s))))
    if not (labels == cv2.GC_FGD).any() or not np.isin(labels, (cv2.GC_BGD, cv2.GC_PR_BGD)).any():
        return mask
    img = np.ascontiguousarray((np.clip(crop, 0, 1) * 255).astype(np.uint8)[..., ::-1])
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(0)  # the k-means start of the colour models: the same photo gives the same mask
    cv2.grabCut(img, labels, None, bgd, fgd, iters, cv2.GC_INIT_WITH_MASK)
    out = ((labels == cv2.GC_FGD) | (labels == cv2.GC_PR_FGD)).astype(np.float32)
    if s < 1:
        out = resize(out, (y1 - y0, x1 - x0), order=1)
    full = np.zeros_like(mask)
    full[y0:y1, x0:x1] = out > 0.5
    return full


def no_refine(rgb: np.ndarray, mask: np.ndarray) -> np.ndarray:
    return mask


# name -> (rgb (H, W, 3), mask (H, W) bool) -> mask; the CLI's --refine choices and the API read it
REFINE_METHODS = {"none": no_refine, "grabcut": grabcut_refine}
DEFAULT_REFINE = "none"


def refine_mask(rgb: np.ndarray, mask: np.ndarray, method: str = DEFAULT_REFINE) -> np.ndarray:
    """``REFINE_METHODS[method](rgb, mask)``, with a one-line error for an unknown name."""
    from pc4novis.nvs.errors import UserError

    if method not in REFINE_METHODS:
        raise UserError(f"mask refinement must be one of {', '.join(REFINE_METHODS)}; got {method!r}")
    return REFINE_METHODS[method](rgb, mask)
