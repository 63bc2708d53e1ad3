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


# ------------------------------------------------------------------------------ photo-like backgrounds
class BackgroundBank:
    """Photographs and tileable textures for training backgrounds (``scripts/fetch_backgrounds.py`` writes the
    folder: photos/*.jpg, textures/*.png), held in memory at most ``max_side`` pixels long."""

    def __init__(self, folder: str, max_side: int = 512):
        import glob
        import os

        from PIL import Image

        def load(pattern):
            out = []
            for p in sorted(glob.glob(os.path.join(folder, pattern))):
                im = Image.open(p).convert("RGB")
                im.thumbnail((max_side, max_side))
                out.append(np.asarray(im, np.float32) / 255.0)
            return out

        self.photos, self.textures = load("photos/*"), load("textures/*")
        if not self.photos and not self.textures:
            from pc4novis.nvs.errors import UserError

            raise UserError(f"no background photos or textures in {folder} (scripts/fetch_backgrounds.py makes them)")


def _crop(rng, img: np.ndarray, H: int, W: int, zoom: tuple = (1.0, 2.5)) -> np.ndarray:
    """A random crop of ``img`` resized to (H, W), zoomed in by a random factor, maybe mirrored."""
    from skimage.transform import resize

    h, w = img.shape[:2]
    s = rng.uniform(*zoom)
    ch, cw = max(8, int(min(h, w * H / W) / s)), max(8, int(min(w, h * W / H) / s))
    y, x = rng.integers(0, h - ch + 1), rng.integers(0, w - cw + 1)
    out = resize(img[y:y + ch, x:x + cw], (H, W), order=1, anti_aliasing=True)
    return out[:, ::-1] if rng.random() < 0.5 else out


def _tiled(rng, tex: np.ndarray, H: int, W: int) -> np.ndarray:
    """A texture tiled over (H, W) at a random scale (a table top, a cloth)."""
    from skimage.transform import rescale

    t = rescale(tex, rng.uniform(0.5, 2.0), channel_axis=-1, anti_aliasing=True)
    if rng.random() < 0.5:
        t = t.transpose(1, 0, 2)
    reps = (H // t.shape[0] + 2, W // t.shape[1] + 2, 1)
    big = np.tile(t, reps)
    y, x = rng.integers(0, t.shape[0]), rng.integers(0, t.shape[1])
    return big[y:y + H, x:x + W]


def studio_background(rng, H: int, W: int) -> np.ndarray:
    """What objects are photographed on: a dark cloth, a white or grey sweep -- soft light falling off, a faint
    weave or paper grain, the floor lighter or darker than the back."""
    yy, xx = np.mgrid[:H, :W].astype(np.float32) / max(H, W)
    kind = rng.choice(["dark", "white", "grey"], p=[0.45, 0.35, 0.2])
    level = {"dark": rng.uniform(0.0, 0.15), "white": rng.uniform(0.8, 1.0), "grey": rng.uniform(0.3, 0.7)}[kind]
    tint = np.clip(level * rng.uniform(0.85, 1.15, 3), 0, 1)
    horizon = rng.uniform(0.3, 0.9)  # the sweep's bend: a soft step in brightness
    step = rng.uniform(-0.12, 0.12) / (1 + np.exp(-(yy - horizon) / rng.uniform(0.02, 0.15)))
    cy, cx = rng.uniform(0.2, 0.8, 2)
    falloff = 1 - rng.uniform(0, 0.5) * ((yy - cy) ** 2 + (xx - cx) ** 2)
    img = tint * falloff[..., None] + step[..., None] * (0.3 if kind == "dark" else 1.0)
    img = img + rng.uniform(0.005, 0.03) * (_smooth_noise(rng, H, W, rng.uniform(0.6, 2.0)) - 0.5)
    return np.clip(img, 0, 1).astype(np.float32)


def photo_like_background(rng, H: int, W: int, bank: BackgroundBank | None,
                          near: np.ndarray | None = None) -> np.ndarray:
    """A background a photo could have: a crop of a photograph, a tiled texture, a studio sweep or cloth, or
    one close to the object's colour ``near`` (3,) (white on white, red on wood)."""
    kinds, p = ["studio", "close"], [0.35, 0.15]
    if bank is not None and bank.photos:
        kinds.append("photo"), p.append(0.3)
    if bank is not None and bank.textures:
        kinds.append("texture"), p.append(0.2)
    kind = rng.choice(kinds, p=np.asarray(p) / sum(p))
    if kind == "photo":
        return _crop(rng, bank.photos[rng.integers(len(bank.photos))], H, W).astype(np.float32)
    if kind == "texture":
        img = _tiled(rng, bank.textures[rng.integers(len(bank.textures))], H, W)
        return np.clip(img * rng.uniform(0.6, 1.2) + rng.uniform(-0.1, 0.1), 0, 1).astype(np.float32)
    if kind == "studio" or near is None:
        return studio_background(rng, H, W)
    base = np.clip(near + rng.normal(0, 0.06, 3), 0, 1)
    img = base + rng.uniform(0.02, 0.12) * (_smooth_noise(rng, H, W, rng.uniform(1, 20)) - 0.5)
    return np.clip(img, 0, 1).astype(np.float32)
