"""Procedural backgrounds for the matting net's training examples (never photographs).
"""

from __future__ import annotations

import numpy as np


def _smooth_noise(rng, H: int, W: int, sigma: float) -> np.ndarray:
    from scipy.ndimage import gaussian_filter

    n = rng.uniform(0, 1, (H, W, 3))
    img = np.stack([gaussian_filter(n[..., k], sigma, mode="wrap") for k in range(3)], -1)
    lo, hi = img.min((0, 1)), img.max((0, 1))
    return (img - lo) / (hi - lo + 1e-9)


def _palette(rng, n: int) -> np.ndarray:
    """n colours, sometimes all of one hue family (harder: background close to the object)."""
    if rng.random() < 0.5:
        return rng.uniform(0, 1, (n, 3))
    base = rng.uniform(0, 1, 3)
    return np.clip(base + rng.normal(0, 0.12, (n, 3)), 0, 1)


def random_background(rng, H: int, W: int) -> np.ndarray:
    """A procedural background (H, W, 3) float32 0..1; sometimes a blend of two kinds."""
    yy, xx = np.mgrid[:H, :W].astype(np.float32)
    yy, xx = yy / max(H, W), xx / max(H, W)
    kind = rng.choice(["solid", "gradient", "radial", "stripes", "checker", "noise", "blobs", "shapes",
                       "grain", "mix"], p=[.08, .1, .06, .1, .08, .14, .12, .14, .08, .10])
    if kind == "mix":
        a, b = random_background(rng, H, W), random_background(rng, H, W)
        t = _smooth_noise(rng, H, W, rng.uniform(10, 40))[..., :1]
        return (a * t + b * (1 - t)).astype(np.float32)
    c = _palette(rng, 4)
    if kind == "solid":
        img = np.broadcast_to(c[0], (H, W, 3)).copy()
    elif kind in ("gradient", "radial"):
        if kind == "gradient":
            ang = rng.uniform(0, 2 * np.pi)
            t = np.cos(ang) * xx + np.sin(ang) * yy
        else:
            cy, cx = rng.uniform(-0.2, 1.2, 2)
            t = np.sqrt((yy - cy) ** 2 + (xx - cx) ** 2)
        t = ((t - t.min()) / (t.max() - t.min() + 1e-9))[..., None]
        img = c[0] * (1 - t) + c[1] * t
    elif kind in ("stripes", "checker"):
        ang = rng.uniform(0, np.pi)
        u, v = np.cos(ang) * xx + np.sin(ang) * yy, -np.sin(ang) * xx + np.cos(ang) * yy
        n = rng.uniform(2, 30)  # down to 2: a photo's crop around the object can zoom a checker up a lot
        m = (np.floor(u * n) % 2) if kind == "stripes" else ((np.floor(u * n) + np.floor(v * n)) % 2)
        img = np.where(m[..., None] > 0, c[0], c[1])
    elif kind == "noise":
        img = c[0] + (c[1] - c[0]) * _smooth_noise(rng, H, W, rng.uniform(1.5, 12))
        if rng.random() < 0.5:
            img = _smooth_noise(rng, H, W, rng.uniform(2, 12))
    elif kind == "blobs":
        img = 0.1 + 0.8 * _smooth_noise(rng, H, W, rng.uniform(12, 40))
    elif kind == "grain":  # wood / fabric-like: anisotropic noise
        from scipy.ndimage import gaussian_filter

        n = rng.uniform(0, 1, (H, W))
        s = (rng.uniform(0.5, 2), rng.uniform(6, 30))
        g = gaussian_filter(n, s if rng.random() < 0.5 else s[::-1], mode="wrap")
        g = (g - g.min()) / (g.max() - g.min() + 1e-9)
        img = c[0] * (1 - g[..., None]) + c[1] * g[..., None]
    else:  # shapes: clutter of rectangles and ellipses
        img = np.broadcast_to(c[0], (H, W, 3)).copy()
        for _ in range(rng.integers(3, 25)):
            col = rng.uniform(0, 1, 3)
            cy, cx, ry, rx = rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(.02, .3), rng.uniform(.02, .3)
            if rng.random() < 0.5:
                m = (np.abs(yy - cy) < ry) & (np.abs(xx - cx) < rx)
            else:
                m = ((yy - cy) / ry) ** 2 + ((xx - cx) / rx) ** 2 < 1
            img[m] = col
    if rng.random() < 0.3:  # vignette / uneven light
        t = 1 - rng.uniform(0, 0.5) * ((yy - rng.uniform(0, 1)) ** 2 + (xx - rng.uniform(0, 1)) ** 2)
        img = img * t[..., None]
    return np.clip(img, 0, 1).astype(np.float32)
