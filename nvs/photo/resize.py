"""Bilinear resizing as scikit-image's ``resize(image, shape, order=1)`` computes it, without importing
``skimage.transform`` (0.15 s of every run's start-up; issue 59).

The same steps: where an axis shrinks by a factor f, a Gaussian of sigma (f - 1) / 2 (truncated at 4 sigma,
mirrored borders; OpenCV), then linear interpolation at the output pixels' centres, in = (out + 0.5) * f - 0.5,
mirrored past the edges (numpy, separable, exact weights). Equal to scikit-image's to float rounding
(``tests/test_photo_resize.py``), so the masks the benches measured do not move.
"""

from __future__ import annotations

import numpy as np


def _blur(img: np.ndarray, sigma: tuple[float, float]) -> np.ndarray:
    import cv2

    ks = [2 * int(4.0 * s + 0.5) + 1 if s > 0 else 1 for s in sigma]  # scipy.ndimage's radius: int(4 sigma + 0.5)
    if ks == [1, 1]:
        return img
    flat = img.reshape(img.shape[0], img.shape[1], -1)
    out = np.empty_like(flat)
    for c in range(0, flat.shape[2], 4):  # OpenCV filters at most 4 channels of float at once
        chunk = np.ascontiguousarray(flat[..., c:c + 4])
        blurred = cv2.GaussianBlur(chunk, (ks[1], ks[0]), sigmaX=sigma[1] if ks[1] > 1 else 0,
                                   sigmaY=sigma[0] if ks[0] > 1 else 0, borderType=cv2.BORDER_REFLECT_101)
        out[..., c:c + 4] = blurred.reshape(chunk.shape)
    return out.reshape(img.shape)


def _mirror(i: np.ndarray, n: int) -> np.ndarray:
    """Indices past [0, n) mirrored about the edge pixels (scipy.ndimage's "mirror", OpenCV's REFLECT_101)."""
    if n == 1:
        return np.zeros_like(i)
    period = 2 * (n - 1)
    i = np.abs(i) % period
    return np.where(i >= n, period - i, i)


def _linear(img: np.ndarray, n_out: int, axis: int) -> np.ndarray:
    n = img.shape[axis]
    if n == n_out:
        return img
    x = (np.arange(n_out) + 0.5) * (n / n_out) - 0.5
    i0 = np.floor(x).astype(np.int64)
    w = (x - i0).astype(img.dtype)
    a, b = np.take(img, _mirror(i0, n), axis), np.take(img, _mirror(i0 + 1, n), axis)
    shape = [1] * img.ndim
    shape[axis] = n_out
    w = w.reshape(shape)
    return a + w * (b - a)


def resize_linear(img: np.ndarray, shape: tuple[int, int], anti_aliasing: bool | None = None) -> np.ndarray:
    """``img`` (H, W) or (H, W, C), float, resized to ``shape`` (h, w) bilinearly: scikit-image's
    ``resize(img, shape, order=1, anti_aliasing=anti_aliasing)`` (None: smoothing where an axis shrinks; its
    default). float32 stays float32, other input becomes float64 (as scikit-image returns)."""
    h, w = int(shape[0]), int(shape[1])
    if img.ndim not in (2, 3) or h < 1 or w < 1:
        raise ValueError(f"resize_linear takes (H, W[, C]) to a positive (h, w); got {img.shape} -> {shape}")
    x = img if img.dtype == np.float32 else img.astype(np.float64)
    if anti_aliasing is None:
        anti_aliasing = h < img.shape[0] or w < img.shape[1]
    lo, hi = (x.min(), x.max()) if x.size else (0, 0)
    if anti_aliasing:
        x = _blur(x, (max(0.0, (img.shape[0] / h - 1) / 2), max(0.0, (img.shape[1] / w - 1) / 2)))
    out = _linear(_linear(x, h, 0), w, 1)
    return np.clip(out, lo, hi, out=out)
