"""Refining an automatic mask on the photo's own colours: OpenCV's GrabCut (or scikit-image's random walker), seeded
by the mask.

The mask's core (eroded by ``band`` of the object's size) is sure object, what lies further than ``band`` outside
it sure background, and GrabCut (``cv2.grabCut``: colour models of object and background, a graph cut along the
photo's edges) decides the ring between: the net's blurred or missed edges snap to the photo, a shadow or a
patch of background the net took for object goes when its colours are the background's. It runs on the
object's box at most ``max_side`` pixels long (a 12 MP photo stays cheap) and the result is resized back.
"""

from __future__ import annotations

import warnings

import numpy as np


def _shrunk(rgb: np.ndarray, mask: np.ndarray, max_side: int) -> tuple[np.ndarray, np.ndarray, float]:
    """(rgb, mask, scale): both resized so the longer side is at most ``max_side`` (scale 1: unchanged)."""
    from .resize import resize_linear

    s = min(1.0, max_side / max(mask.shape))
    if s == 1.0:
        return rgb, mask, s
    shape = (max(1, round(mask.shape[0] * s)), max(1, round(mask.shape[1] * s)))
    return (resize_linear(rgb, shape, anti_aliasing=True),
            resize_linear(mask.astype(np.float32), shape, anti_aliasing=True) > 0.5, s)


def _grabcut(rgb: np.ndarray, labels: np.ndarray, iters: int, shape: tuple[int, int]) -> np.ndarray:
    """cv2.grabCut of ``rgb`` (h, w, 3) 0..1 from ``labels`` (GC_* per pixel) -> the object (``shape``) bool,
    resized back (bilinear, > 0.5) when ``rgb`` was shrunk."""
    import cv2
    from .resize import resize_linear

    img = np.ascontiguousarray((np.clip(rgb, 0, 1) * 255).astype(np.uint8)[..., ::-1])
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(0)  # the k-means start of the colour models: the same photo gives the same mask
    cv2.grabCut(img, labels, None, bgd, fgd, iters, cv2.GC_INIT_WITH_MASK)
    out = ((labels == cv2.GC_FGD) | (labels == cv2.GC_PR_FGD)).astype(np.float32)
    return (resize_linear(out, shape) if out.shape != tuple(shape) else out) > 0.5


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


def _ring_crop(mask: np.ndarray, band: float):
    """(y0, y1, x0, x1, side) of the mask's box grown by twice the ring's half-width (``band`` of its longer box
    side ``side``) and 2 pixels, clipped to the image."""
    H, W = mask.shape
    ys, xs = np.nonzero(mask.any(1))[0], np.nonzero(mask.any(0))[0]
    side = max(ys[-1] - ys[0], xs[-1] - xs[0]) + 1
    g = int(np.ceil(2 * band * side)) + 2
    return max(0, ys[0] - g), min(H, ys[-1] + 1 + g), max(0, xs[0] - g), min(W, xs[-1] + 1 + g), side


def _ring_refine(rgb: np.ndarray, mask: np.ndarray, band: float, max_side: int, cut) -> np.ndarray:
    """What the ring refinements share: the checks, the mask's box grown by the ring and shrunk to ``max_side``,
    GrabCut labels of core / ring / beyond (``_labels``), and the result pasted back into the photo.
    ``cut(crop, labels, m, shape)`` -> the object (``shape``: the box at the photo's size) bool, or None to keep
    the mask. An empty or full mask is returned as it is."""
    if rgb.ndim != 3 or rgb.shape[:2] != mask.shape:
        raise ValueError(f"rgb {rgb.shape} and mask {mask.shape} disagree")
    if not mask.any() or mask.all():
        return mask
    y0, y1, x0, x1, side = _ring_crop(mask, band)
    crop, m, s = _shrunk(rgb[y0:y1, x0:x1], mask[y0:y1, x0:x1], max_side)
    out = cut(crop, _labels(m, max(2, int(round(band * side * s)))), m, (y1 - y0, x1 - x0))
    if out is None:
        return mask
    full = np.zeros_like(mask)
    full[y0:y1, x0:x1] = out
    return full


def grabcut_refine(rgb: np.ndarray, mask: np.ndarray, band: float = 0.04, max_side: int = 320,
                   iters: int = 3) -> np.ndarray:
    """rgb (H, W, 3) float 0..1, mask (H, W) bool -> refined mask (H, W) bool.

    ``band``: half-width of the undecided ring, a share of the mask's longer box side (at least 2 pixels at the
    working size). An empty mask, or one with no sure core, is returned as it is.
    """
    import cv2

    def cut(crop, labels, m, shape):
        if not (labels == cv2.GC_FGD).any() or not np.isin(labels, (cv2.GC_BGD, cv2.GC_PR_BGD)).any():
            return None
        return _grabcut(crop, labels, iters, shape)

    return _ring_refine(rgb, mask, band, max_side, cut)


def random_walker_refine(rgb: np.ndarray, mask: np.ndarray, band: float = 0.04, max_side: int = 320,
                         beta: float = 130.0, skeleton: bool = True) -> np.ndarray:
    """scikit-image's random walker in the same ring as ``grabcut_refine``: the mask's core (eroded by ``band`` of
    its size) seeds the object, beyond the ring the background, and each ring pixel goes to the seed a random walk
    on the photo's colour edges (``beta``: how much an edge stops it) reaches first, most likely. No colour model:
    only the edges between the seeds decide. ``skeleton``: the mask's skeleton seeds the object too, so a part
    thinner than the ring keeps a seed. rgb (H, W, 3) float 0..1, mask (H, W) bool -> mask (H, W) bool."""
    import cv2
    from skimage.segmentation import random_walker
    from .resize import resize_linear

    def cut(crop, labels, m, shape):
        seeds = np.where(labels == cv2.GC_FGD, 1, np.where(labels == cv2.GC_BGD, 2, 0)).astype(np.int32)
        if skeleton:
            from skimage.morphology import skeletonize

            seeds[skeletonize(m)] = 1
        if not (seeds == 1).any() or not (seeds == 2).any():
            return None
        with warnings.catch_warnings():  # "probability range outside [0, 1]": the labels are what is used
            warnings.simplefilter("ignore", UserWarning)
            out = (random_walker(np.clip(crop, 0, 1).astype(np.float64), seeds, beta=beta, mode="cg_j", tol=1e-3,
                                 channel_axis=-1) == 1).astype(np.float32)
        return (resize_linear(out, shape) if out.shape != tuple(shape) else out) > 0.5

    return _ring_refine(rgb, mask, band, max_side, cut)


def _box_labels(shape: tuple[int, int], box: tuple[int, int, int, int], s: float, inside: int) -> np.ndarray:
    """GrabCut labels (h, w) at scale ``s`` of the photo: ``inside`` in the box (x0, y0, x1, y1), sure background
    outside; a box that is the whole photo leaves its frame as the background."""
    import cv2

    x0, y0, x1, y1 = box
    labels = np.full(shape, cv2.GC_BGD, np.uint8)
    labels[int(y0 * s):max(int(y0 * s) + 1, int(np.ceil(y1 * s))),
           int(x0 * s):max(int(x0 * s) + 1, int(np.ceil(x1 * s)))] = inside
    if not (labels == cv2.GC_BGD).any():
        labels[[0, -1], :] = cv2.GC_BGD
        labels[:, [0, -1]] = cv2.GC_BGD
    return labels


def _box_prompt(rgb: np.ndarray, mask: np.ndarray, box: tuple[int, int, int, int], iters: int, max_side: int,
                inside: int, seed) -> np.ndarray:
    """What the two box prompts share: GrabCut at most ``max_side`` long from labels ``inside`` in the box (clipped
    to the photo) and sure background outside, which ``seed(labels, m)`` (m: the mask at that size) then edits in
    place; the result cut to the box. A box under 4 px returns the mask as it is; no object label left, nothing."""
    import cv2

    H, W = mask.shape
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(W, box[2]), min(H, box[3])
    if x1 - x0 < 4 or y1 - y0 < 4:
        return mask
    img, m, s = _shrunk(rgb, mask, max_side)
    labels = _box_labels(m.shape, (x0, y0, x1, y1), s, inside)
    seed(labels, m)
    if not np.isin(labels, (cv2.GC_FGD, cv2.GC_PR_FGD)).any():
        return np.zeros_like(mask)
    out = _grabcut(img, labels, iters, (H, W))
    full = np.zeros_like(mask)
    full[y0:y1, x0:x1] = out[y0:y1, x0:x1]
    return full


def grabcut_in_box(rgb: np.ndarray, mask: np.ndarray, box: tuple[int, int, int, int], iters: int = 5,
                   max_side: int = 400) -> np.ndarray:
    """The box prompt where the automatic mask looks right: GrabCut from the automatic ``mask`` inside the box as
    probably object, the rest of the box probably background, outside it background, nothing sure -- the mask's
    edges snap to the photo and what the box leaves out goes, without a box-wide "probably object" colour model
    that spreads over the background (measured and dropped: docs/experiment-log.md). rgb (H, W, 3) float 0..1, mask (H, W) bool -> mask (H, W) bool, nothing outside
    the box; empty when the mask has nothing in the box."""
    import cv2

    def mask_is_probable(labels: np.ndarray, m: np.ndarray) -> None:
        labels[m & (labels == cv2.GC_PR_BGD)] = cv2.GC_PR_FGD

    return _box_prompt(rgb, mask, box, iters, max_side, cv2.GC_PR_BGD, mask_is_probable)


def no_refine(rgb: np.ndarray, mask: np.ndarray) -> np.ndarray:
    return mask


# Below this median luminance of the photo's border the background counts as dark (``auto_refine``). The dark
# cloth validation photos lie at 0.00-0.17; 0.15-0.25 gave the same validation figures (docs/experiment-log.md, Real photos).
DARK_BORDER = 0.2


def dark_background(rgb: np.ndarray) -> bool:
    """Whether the median luminance (Rec. 601) of the photo's outermost pixels, rgb (H, W, 3) 0..1, is below
    ``DARK_BORDER``: a dark cloth, a black studio sweep, a dark room."""
    b = np.concatenate([rgb[0], rgb[-1], rgb[:, 0], rgb[:, -1]])
    return float(np.median(b @ np.array([0.299, 0.587, 0.114], b.dtype))) < DARK_BORDER


# The random walker's settings on dark backgrounds (``auto_refine``), chosen on the first dark-cloth draw and the
# real validation photos, confirmed on a second draw (docs/experiment-log.md, Real photos).
AUTO_BAND, AUTO_BETA = 0.02, 400.0


def auto_refine(rgb: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``random_walker_refine`` (ring 2 % of the object's size, beta 400) on a dark background
    (``dark_background``), the mask as it is elsewhere.

    Why: on validation photos lit on a dark cloth the net leaves out the object's dark, shaded parts, which a
    refinement on the photo's own edges takes back: GrabCut there lifted the mean IoU .859 -> .871 (white objects
    .916 -> .953), the random walker, in GrabCut's place since 2026-12-18, to .889 (.962), and on a second draw
    of other objects GrabCut's .841 -> .870 (.928 -> .944); on clean light backgrounds, where the net's edges are already
    right, a refinement moves them (GrabCut on pasted renders on plain colours: share of IoU >= 0.9 .933 ->
    .878), so elsewhere the mask stays as it is."""
    return random_walker_refine(rgb, mask, band=AUTO_BAND, beta=AUTO_BETA) if dark_background(rgb) else mask


# a hole of the mask stays open while its colours are within this of the background around the object (Lab units;
# set before it was measured, not tuned: about CLOSE_COLOUR of nvs.photo.matte)
HOLE_BACKGROUND = 10.0


def fill_object_holes(rgb: np.ndarray, mask: np.ndarray, t: float = HOLE_BACKGROUND, seed: int = 0) -> np.ndarray:
    """The mask with each enclosed hole filled whose colours are the object's rather than the background's.

    A hole (background of the mask not connected to the image border) is filled when the median distance (Lab)
    of its pixels to their nearest colour of the background ring just outside the object (4 % of its size wide)
    exceeds ``t`` and exceeds their median distance to the object's own colours. Why: on photos the net drops
    object parts it is unsure of -- a scale's display, a tape measure's face -- and leaves them as holes; the
    gaps of a chair's back or a scissor's finger holes show the background and stay open (so does a white part
    on white: colour cannot tell it). rgb (H, W, 3) 0..1, mask (H, W) bool; returns (H, W) bool."""
    from scipy import ndimage
    from scipy.spatial import cKDTree
    from skimage import color

    if rgb.ndim != 3 or rgb.shape[:2] != mask.shape:
        raise ValueError(f"rgb {rgb.shape} and mask {mask.shape} disagree")
    if not mask.any():
        return mask
    H, W = mask.shape
    ys, xs = np.nonzero(mask.any(1))[0], np.nonzero(mask.any(0))[0]
    r = max(2, int(0.04 * (max(ys[-1] - ys[0], xs[-1] - xs[0]) + 1)))
    y0, y1, x0, x1 = max(0, ys[0] - r - 1), min(H, ys[-1] + r + 2), max(0, xs[0] - r - 1), min(W, xs[-1] + r + 2)
    m = mask[y0:y1, x0:x1]
    # the crop keeps a 1-px margin of background where the box allows: what touches the image border stays outside
    filled = ndimage.binary_fill_holes(m)
    holes = filled & ~m
    if not holes.any():
        return mask
    ring = ndimage.binary_dilation(filled, iterations=r) & ~filled
    core = ndimage.binary_erosion(m)
    if ring.sum() < 8 or core.sum() < 8:
        return mask
    rng = np.random.default_rng(seed)
    crop = np.clip(rgb[y0:y1, x0:x1], 0, 1).astype(np.float32)

    def lab(x: np.ndarray, n: int) -> np.ndarray:  # Lab of at most n of these (N, 3) pixels
        x = x[rng.choice(len(x), n, replace=False)] if len(x) > n else x
        return color.rgb2lab(x[None])[0]

    bg, fg = cKDTree(lab(crop[ring], 3000)), cKDTree(lab(crop[core], 3000))
    comp, _ = ndimage.label(holes)
    out = mask.copy()
    sub = out[y0:y1, x0:x1]  # a view: filling it fills out
    for j, sl in enumerate(ndimage.find_objects(comp), start=1):  # each hole on its own box only
        sel = comp[sl] == j
        x = lab(crop[sl][sel], 500)
        d_bg, d_fg = float(np.median(bg.query(x)[0])), float(np.median(fg.query(x)[0]))
        if d_bg > t and d_bg > d_fg:
            sub[sl] |= sel
    return out


# name -> (rgb (H, W, 3), mask (H, W) bool) -> mask; the CLI's --refine choices and the API read it
REFINE_METHODS = {"auto": auto_refine, "none": no_refine, "grabcut": grabcut_refine,
                  "random-walker": random_walker_refine}
DEFAULT_REFINE = "auto"


def refine_mask(rgb: np.ndarray, mask: np.ndarray, method: str = DEFAULT_REFINE) -> np.ndarray:
    """``REFINE_METHODS[method](rgb, mask)``, with a one-line error for an unknown name."""
    from pc4novis.nvs.errors import UserError

    if method not in REFINE_METHODS:
        raise UserError(f"mask refinement must be one of {', '.join(REFINE_METHODS)}; got {method!r}")
    return REFINE_METHODS[method](rgb, mask)
