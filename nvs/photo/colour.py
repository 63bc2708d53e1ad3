"""Colour evidence: the colours on the image border are background (scikit-image k-means, distances).

Used alone (``remove_background_colour``, ``--matte colour``) and as evidence beside the matting net.
"""

from __future__ import annotations

import numpy as np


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
                         chunk: int = 8192) -> np.ndarray:
    """Lab distance (N,) from each colour to the nearest border colour or (``segments``) to a mix of two
    of them (the segment between two centres: anti-aliased edges of a two-colour texture, gradients).
    x (N, 3), centres (k, 3) -> (N,) float32.

    One (chunk, 3) x (3, k + 2 * pairs) product per chunk for the centres and the segments together, in torch
    (its element-wise ops use every thread; numpy's use one): a 12 MP photo's distances ~60 -> ~30 ms on 2
    threads. Chunks of 8192 rows keep the (chunk, pairs) matrices in cache."""
    import torch

    # float32 on colours centred on the centres' mean: the expansions |x|^2 - 2 x.c + |c|^2 below then cancel
    # to within ~1e-3 Lab from 5 Lab on (the thresholds lie at ~10), a few hundredths right at 0
    m = centres.mean(0)
    c = torch.from_numpy((centres - m).astype(np.float32))
    i, j = np.triu_indices(len(c), 1) if segments else (np.zeros(0, int),) * 2  # the pairs of centres
    a, ab = c[i], c[j] - c[i]
    L = (ab * ab).sum(1)
    keep = L > 1e-9  # a repeated centre has no segment
    a, ab, L = a[keep], ab[keep], L[keep]
    a_ab, aa, cc = (a * ab).sum(1), (a * a).sum(1), (c * c).sum(1)
    weights = torch.cat([c, a, ab]).T.contiguous()
    nc, na = len(c), len(a)
    xs_all = torch.from_numpy(np.ascontiguousarray(x - m, dtype=np.float32))
    out = torch.empty(len(x))
    for s in range(0, len(x), chunk):
        xs = xs_all[s:s + chunk]
        prod = xs @ weights
        d2 = (cc - 2 * prod[:, :nc]).amin(1)  # nearest centre, less |x|^2
        if na:
            xa = prod[:, nc + na:] - a_ab  # (x - a) . ab
            t = (xa / L).clamp_(0, 1)
            # |x - a - t ab|^2 - |x|^2 = |a|^2 - 2 x.a - 2 t (x - a).ab + t^2 |ab|^2
            d2 = torch.minimum(d2, (aa - 2 * prod[:, nc:nc + na] + t * (t * L - 2 * xa)).amin(1))
        out[s:s + chunk] = (d2 + (xs * xs).sum(1)).clamp_(min=0).sqrt_()
    return out.numpy()


def _kmeans(x: np.ndarray, k: int = 6, iters: int = 10, seed: int = 0) -> np.ndarray:
    """The border's colour clusters: SciPy's k-means (k-means++ start, seeded) on at most 4000 of them; the
    distinct colours themselves when there are no more than ``k`` (k-means++ cannot seed a flat background)."""
    import warnings

    from scipy.cluster.vq import kmeans2

    rng = np.random.default_rng(seed)
    if len(x) > 4000:
        x = x[rng.choice(len(x), 4000, replace=False)]
    distinct = np.unique(x, axis=0)
    if len(distinct) <= k:
        return distinct
    with warnings.catch_warnings():  # a cluster left empty keeps its centre, as intended here
        warnings.simplefilter("ignore", UserWarning)
        return kmeans2(x, k, iter=iters, minit="++", seed=rng)[0]


def clean_mask(fg: np.ndarray, hole_fraction: float = 0.002, keep_fraction: float = 0.05) -> np.ndarray:
    """Components smaller than ``keep_fraction`` of the largest dropped, holes smaller than
    ``hole_fraction`` of the image filled (the gaps of a chair's back stay open; 0: none)."""
    H, W = fg.shape
    ys, xs = np.nonzero(fg.any(1))[0], np.nonzero(fg.any(0))[0]
    if len(ys) and (ys[-1] - ys[0] + 3) * (xs[-1] - xs[0] + 3) < 0.5 * H * W:
        # a small object in a big photo: the same answer from its box (+1 px, so the outside stays connected)
        y0, y1, x0, x1 = max(0, ys[0] - 1), min(H, ys[-1] + 2), max(0, xs[0] - 1), min(W, xs[-1] + 2)
        out = np.zeros((H, W), bool)
        n_holes = max(1, int(hole_fraction * H * W))
        out[y0:y1, x0:x1] = _clean(fg[y0:y1, x0:x1], n_holes if hole_fraction > 0 else 0, keep_fraction)
        return out
    return _clean(fg, max(1, int(hole_fraction * H * W)) if hole_fraction > 0 else 0, keep_fraction)


def _clean(fg: np.ndarray, n_holes: int, keep_fraction: float) -> np.ndarray:
    """``clean_mask`` with the hole size limit in pixels (0: no holes filled)."""
    from scipy import ndimage
    from skimage import measure, morphology

    H, W = fg.shape
    lbl = measure.label(fg)
    if lbl.max() == 0:
        return np.zeros((H, W), bool)
    sizes = np.bincount(lbl.ravel())
    sizes[0] = 0
    fg = np.isin(lbl, np.nonzero(sizes >= keep_fraction * sizes.max())[0])
    if n_holes <= 0:
        return fg
    holes = ndimage.binary_fill_holes(fg) & ~fg
    n = n_holes
    try:
        big = morphology.remove_small_objects(holes, max_size=n)  # scikit-image >= 0.26
    except TypeError:
        big = morphology.remove_small_objects(holes, min_size=n + 1)
    return fg | (holes & ~big)


def border_busyness(rgb: np.ndarray, side: int = 256, strip: float = 0.04) -> float:
    """How textured the photo's outer strip is: the median Sobel gradient magnitude (CIE L units per pixel) of the
    strip (``strip`` of the shorter side, at least 2 px) of ``rgb`` (H, W, 3) 0..1 seen at ``side`` px on its longer
    side. A plain cloth, a studio sweep or a table top gives 0-1; grass, gravel, brick and asphalt 2-5."""
    import cv2

    H, W = rgb.shape[:2]
    s = side / max(H, W)
    small = cv2.resize(np.ascontiguousarray(rgb[..., :3], np.float32), (max(8, round(W * s)), max(8, round(H * s))),
                       interpolation=cv2.INTER_AREA)
    L = cv2.cvtColor(small, cv2.COLOR_RGB2Lab)[..., 0]
    g = np.hypot(cv2.Sobel(L, cv2.CV_32F, 1, 0, ksize=3), cv2.Sobel(L, cv2.CV_32F, 0, 1, ksize=3)) / 8
    b = max(2, round(strip * min(L.shape)))
    ring = np.concatenate([g[:b].ravel(), g[-b:].ravel(), g[b:-b, :b].ravel(), g[b:-b, -b:].ravel()])
    return float(np.median(ring))


def border_background(rgb: np.ndarray) -> tuple[np.ndarray, float]:
    """(centres (k, 3) Lab, threshold) of the background colours on ``rgb``'s border, for ``border_channel``."""

    return border_colours(rgb, segments=False)[:2]


def _evidence(d: np.ndarray, t: float) -> np.ndarray:
    """Colour evidence -1..1 (float32) from a distance map to the background colours and its threshold:
    -1 on a border colour, 0 at the threshold, 1 from twice the threshold on."""
    return (np.clip(d / (2 * t), 0, 1) * 2 - 1).astype(np.float32)


def border_channel(rgb: np.ndarray, background: tuple | None = None) -> np.ndarray:
    """MatteNet's fourth input (H, W) float32 in -1..1: the Lab distance of each pixel to the nearest
    background colour, over twice its threshold, clipped. ``background`` (centres, threshold) from
    ``border_background``; default: that of ``rgb``'s own border. (Nearest colour only, not the colour
    method's mixes of two: a few times cheaper, and it is computed for every training image.)"""

    if background is None:
        _, t, d = border_colours(rgb, segments=False)
    else:
        t, d = background[1], distance_to_border_colours(rgb, background[0], segments=False)
    return _evidence(d, t)


def colour_weight(rgb_small: np.ndarray, p_small: np.ndarray, weight: float = 12.0,
                  conflict_scale: float = 0.05, foreground_scale: float = 0.4) -> tuple[float, tuple]:
    """(weight of the colour evidence, background (centres, threshold)) for ``predict_mask_probability``.

    The colour test (``nvs.photo.colour.border_colours``: far from every colour on
    the border, and from mixes of two) is trusted as far as it agrees with the net
    where the net is sure: ``conflict`` is the share of the net's confident
    background (p < 0.1) that the colour test calls foreground; the weight falls
    linearly from ``weight`` at no conflict to 0 at ``conflict_scale`` (solid,
    gradient, checker backgrounds: ~0; noise, blobs, photographs: 0.04-0.2).
    The other way round too: the share of the net's confident foreground
    (p > 0.9) that the colour test calls background, over ``foreground_scale``
    (a photo whose border has every colour: the colour test sees no object).
    No confident background (< 1 % of the image): 0. Both at pass 1's size.
    """

    centres, t, d = border_colours(rgb_small)
    bg = p_small < 0.1
    if bg.mean() < 0.01:
        return 0.0, (centres, t)
    fg = p_small > 0.9
    conflict = max(float((bg & (d > t)).sum() / bg.sum()) / conflict_scale,
                   float((fg & (d <= t)).sum() / max(fg.sum(), 1)) / foreground_scale)
    return weight * float(np.clip(1 - conflict, 0, 1)), (centres, t)


def add_colour_evidence(p: np.ndarray, rgb: np.ndarray, background: tuple, weight: float) -> np.ndarray:
    """sigmoid(logit(p) + weight * c): ``c`` in -1..1 is the colour test's evidence (distance to the
    background colours over twice its threshold, clipped, as ``border_channel`` but with the mixes of two
    colours). p (H, W), rgb (H, W, 3) -> (H, W) float32."""
    from scipy.special import expit, logit


    centres, t = background
    c = _evidence(distance_to_border_colours(rgb, centres), t)
    return expit(logit(np.clip(p, 1e-3, 1 - 1e-3)) + weight * c).astype(np.float32)
