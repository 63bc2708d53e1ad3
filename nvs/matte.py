"""A small learnt matting network: photo (3, H, W) -> foreground probability (1, H, W).

Why: the colour-based background removal (``nvs.data.images.remove_background``)
only knows the colours it sees on the image border; it fails on thin objects
(chair legs, stools) and on backgrounds whose colours change across the image.
Training data is free: RGBA cut-outs of the training objects rendered with
Open3D's RaycastingScene (``render_cutouts``), pasted at random scale and
offset on procedurally generated backgrounds (``random_background``: solid,
gradients, stripes, checkers, multi-scale colour noise, blobs, random
shapes, mixtures of these; never photographs), with colour, blur, noise and
JPEG augmentation, holes punched in the cut-outs and synthetic wire frames
(``punch_holes``, ``wire_object``). The test objects of the render roots are excluded.

Trained by ``pc4novis train-matte MESH_DIR --exclude-test RENDER_ROOT ... -o weights/matte.safetensors``;
shipped as safetensors with a JSON card. ``predict_mask`` runs it at a fixed
working size (longer side ``card["work_size"]``) and upsamples the probability.
"""

from __future__ import annotations

import io
import os
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from .errors import UserError

FORMAT = "pc4novis-matte/1"
WORK_SIZE = 160
DEFAULT_CHANNELS = (16, 32, 48, 64, 96)


# ---------------------------------------------------------------------------------------------- network
def _block(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, 1, 1), nn.GroupNorm(4, cout), nn.ReLU(inplace=True),
                         nn.Conv2d(cout, cout, 3, 1, 1), nn.GroupNorm(4, cout), nn.ReLU(inplace=True))


class _Adapter(nn.Module):
    """Residual block of width ``w`` on a ``c``-channel feature: f + out(body(f)), ``out`` starting at zero."""

    def __init__(self, c: int, w: int):
        super().__init__()
        self.body = nn.Sequential(nn.Conv2d(c, w, 1), nn.GroupNorm(4, w), nn.ReLU(inplace=True), _block(w, w))
        self.out = nn.Conv2d(w, c, 1)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, f: torch.Tensor) -> torch.Tensor:
        return f + self.out(self.body(f))


class MatteNet(nn.Module):
    """U-Net. image (B, 3, H, W) in 0..1, H and W multiples of ``multiple`` -> logits (B, 1, H, W).

    ``context``: one more level below the bottleneck plus an image-wide
    (global average) feature, added to the bottleneck through a 1x1 conv that
    starts at zero. Why: a large plain object (a lamp shade, a potty) is far
    wider than what the plain U-Net sees; its interior looked like background.
    Starting at zero, a context net initialised from a plain one computes the
    same mask until training changes it (``train_matte(init=..., context=True)``).

    ``border``: a fourth input channel, ``border_channel``: how far each pixel's
    colour is from the background colours seen on the image border (the colour
    method's evidence, nvs.data.images.border_colours). Why: the RGB-only net
    lost large plain parts (a green lamp shade, a bed cover) and saw big
    checker squares as objects, where the colour method is right; given the
    distance, the net learns when to trust it (not on noisy backgrounds). Its
    input weights start at zero when grown from a 3-channel net.

    ``adapters``: widths of residual blocks (``_Adapter``) on the coarsest
    features, the first on the bottleneck, the next on the first decoder
    level, and so on. Why: capacity where the feature maps are small (cheap)
    and see the whole object -- the errors left are whole parts of unseen
    objects (a plain table top, the background inside a frame), not edges.
    Their outputs start at zero, so a net grown from one without them
    computes the same mask until training changes it.
    """

    def __init__(self, channels=DEFAULT_CHANNELS, context: bool = False, border: bool = False,
                 adapters=()):
        super().__init__()
        self.channels = tuple(channels)
        self.context = bool(context)
        self.border = bool(border)
        self.adapters = tuple(int(w) for w in adapters)
        if len(self.adapters) > len(self.channels):
            raise ValueError(f"{len(self.adapters)} adapters for {len(self.channels)} levels")
        self.down = nn.ModuleList()
        cin = 3 + self.border
        for c in channels:
            self.down.append(_block(cin, c))
            cin = c
        self.up = nn.ModuleList()
        for c_skip, c in zip(channels[-2::-1], channels[:0:-1]):
            self.up.append(_block(c + c_skip, c_skip))
        self.head = nn.Conv2d(channels[0], 1, 1)
        if self.context:
            c, cc = channels[-1], 2 * channels[-1]
            self.ctx_down = _block(c, cc)
            self.ctx_global = nn.Linear(cc, cc)
            self.ctx_up = _block(cc + c, c)
            self.ctx_out = nn.Conv2d(c, c, 1)
            nn.init.zeros_(self.ctx_out.weight)
            nn.init.zeros_(self.ctx_out.bias)
        self.adapt = nn.ModuleList(_Adapter(c, w) for c, w in zip(channels[::-1], self.adapters))

    @property
    def multiple(self) -> int:
        return 2 ** (len(self.channels) - 1 + self.context)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x (B, 3 + border, H, W): RGB in 0..1 (and ``border_channel`` in -1..1)."""
        f = torch.cat([x[:, :3] * 2 - 1, x[:, 3:]], 1)
        skips = []
        for i, blk in enumerate(self.down):
            if i:
                f = F.max_pool2d(f, 2)
            f = blk(f)
            skips.append(f)
        if self.context:
            g = self.ctx_down(F.max_pool2d(f, 2))
            g = g + self.ctx_global(g.mean((2, 3)))[:, :, None, None]
            g = F.interpolate(g, size=f.shape[-2:], mode="bilinear", align_corners=False)
            f = f + self.ctx_out(self.ctx_up(torch.cat([g, f], 1)))
        if self.adapt:
            f = self.adapt[0](f)
        for i, (blk, s) in enumerate(zip(self.up, skips[-2::-1])):
            f = F.interpolate(f, size=s.shape[-2:], mode="bilinear", align_corners=False)
            f = blk(torch.cat([f, s], 1))
            if i + 1 < len(self.adapt):
                f = self.adapt[i + 1](f)
        return self.head(f)


# ---------------------------------------------------------------------------------------------- data
def render_cutouts(mesh_dir: str, out: str, size: int = 160, views: int = 6, exclude: set | None = None,
                   seed: int = 0, limit: int | None = None, progress: bool = True) -> dict:
    """RGBA cut-outs (N, size, size, 4) uint8 of every mesh of ``mesh_dir`` not in ``exclude``, from
    random azimuths (0..360) and elevations (-5..40 degrees), 2x2 anti-aliased; saved to ``out`` (.npz:
    rgba, ids, azimuths, elevations in degrees; the azimuth prior trains on them too)."""
    from tqdm import tqdm

    from .data.batch import find_meshes
    from .data.mesh import canonicalize, load_mesh
    from .data.render import Renderer
    from .export import atomic_path
    from .geometry import intrinsics_from_fov, pose_from_angles

    jobs = [j for j in find_meshes(mesh_dir) if j.object_id not in (exclude or set())]
    if limit:
        jobs = jobs[:limit]
    if not jobs:
        raise UserError(f"no meshes to render in {mesh_dir}")
    rng = np.random.default_rng(seed)
    K = intrinsics_from_fov(40.0, size, size, dtype=torch.float64).numpy()
    rgba, ids, angles, skipped = [], [], [], []
    for j in tqdm(jobs, desc="render cut-outs", disable=not progress, file=sys.stderr):
        az, el = rng.uniform(0, 360, views), rng.uniform(-5, 40, views)
        try:
            mesh = canonicalize(load_mesh(j.path), rotation=j.rotation)
            r = Renderer(mesh).render(pose_from_angles(torch.tensor(az), torch.tensor(el)).numpy(), K, size, size,
                                      samples=2)
        except Exception as exc:  # a broken mesh must not stop the set
            skipped.append(f"{j.object_id}: {type(exc).__name__}: {str(exc)[:80]}")
            continue
        for k in range(views):
            if r["alpha"][k].sum() < 16:
                continue
            a = r["alpha"][k][..., None]
            rgba.append(np.round(np.concatenate([r["rgb"][k], a], -1) * 255).clip(0, 255).astype(np.uint8))
            ids.append(j.object_id)
            angles.append((az[k], el[k]))
    if not rgba:
        raise UserError(f"nothing visible in any render of {mesh_dir}")
    with atomic_path(out) as tmp:
        with open(tmp, "wb") as f:
            np.savez_compressed(f, rgba=np.stack(rgba), ids=np.asarray(ids),
                                azimuths=np.asarray([x[0] for x in angles]), elevations=np.asarray([x[1] for x in angles]))
    return {"cutouts": len(rgba), "objects": len(set(ids)), "skipped": skipped}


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


def _jitter_object(rgb: np.ndarray, rng) -> np.ndarray:
    """Brightness, contrast, saturation, gamma: other lights than the renderer's."""
    g = rgb.mean(-1, keepdims=True)
    rgb = g + (rgb - g) * rng.uniform(0.5, 1.4)
    rgb = (rgb - 0.5) * rng.uniform(0.7, 1.3) + 0.5 + rng.uniform(-0.15, 0.15)
    rgb = rgb * rng.uniform(0.85, 1.15, 3)
    return np.clip(rgb, 0, 1) ** rng.uniform(0.7, 1.4)


def _clutter(img: np.ndarray, cutouts: np.ndarray, rng, max_side: float) -> np.ndarray:
    """Other objects behind the subject (smaller, often out of focus, often cut by the border): a
    photo's background has objects of its own, and they are not the foreground."""
    from scipy.ndimage import gaussian_filter
    from skimage.transform import resize

    size = img.shape[0]
    img = img.copy()
    for _ in range(rng.integers(2, 7)):
        c = cutouts[rng.integers(len(cutouts))].astype(np.float32) / 255.0
        ys, xs = np.nonzero(c[..., 3] > 0.02)
        c = c[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
        s = rng.uniform(0.25, 0.7) * max_side / max(c.shape[:2])
        h, w = max(2, int(round(c.shape[0] * s))), max(2, int(round(c.shape[1] * s)))
        c = resize(c, (h, w), order=1, anti_aliasing=s < 1)
        if rng.random() < 0.75:
            sig = rng.uniform(0.8, 3.0)
            c = np.stack([gaussian_filter(c[..., k], sig) for k in range(4)], -1)
        oy, ox = rng.integers(-h // 2, size - h // 2), rng.integers(-w // 2, size - w // 2)
        y0, x0, y1, x1 = max(oy, 0), max(ox, 0), min(oy + h, size), min(ox + w, size)
        if y1 <= y0 or x1 <= x0:
            continue
        patch = c[y0 - oy:y1 - oy, x0 - ox:x1 - ox]
        a = patch[..., 3:]
        img[y0:y1, x0:x1] = _jitter_object(patch[..., :3], rng) * a + img[y0:y1, x0:x1] * (1 - a)
    return img


def wire_object(rng, side: int) -> np.ndarray:
    """A synthetic wire-frame object (h, w, 4) float32 RGBA, longer side ``side`` px: a closed polygon
    and chords of 1 px up to 4 % of ``side`` thick, anti-aliased, one shaded colour. Why: the net filled
    the background enclosed by thin frames (folding chairs, stools); the rendered furniture has too few
    such frames for it to learn that what a frame encloses is background."""
    h = w = int(side)
    if rng.random() < 0.5:
        h = max(8, int(side * rng.uniform(0.4, 1.0)))
    else:
        w = max(8, int(side * rng.uniform(0.4, 1.0)))
    pts = rng.uniform(0, 1, (rng.integers(3, 7), 2)) * [h - 1, w - 1]
    ctr = pts.mean(0)
    pts = pts[np.argsort(np.arctan2(*(pts - ctr).T))]  # a simple polygon: vertices by angle
    segs = [(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
    for _ in range(rng.integers(1, 8)):  # chords and legs
        a = pts[rng.integers(len(pts))] if rng.random() < 0.5 else rng.uniform(0, 1, 2) * [h - 1, w - 1]
        segs.append((a, rng.uniform(0, 1, 2) * [h - 1, w - 1]))
    yy, xx = np.mgrid[:h, :w].astype(np.float32)
    q = np.stack([yy, xx], -1)
    dist = np.full((h, w), np.inf, np.float32)
    for a, b in segs:
        ab = (b - a).astype(np.float32)
        t = np.clip(((q - a) @ ab) / max(float(ab @ ab), 1e-6), 0, 1)
        dist = np.minimum(dist, np.linalg.norm(q - a - t[..., None] * ab, axis=-1))
    r = rng.uniform(0.5, max(0.75, 0.02 * side))
    alpha = np.clip(r + 0.5 - dist, 0, 1)
    col = rng.uniform(0.02, 0.8, 3) if rng.random() < 0.6 else np.full(3, rng.uniform(0.02, 0.9))
    shade = 0.6 + 0.4 * _smooth_noise(rng, h, w, rng.uniform(3, 15))[..., :1]
    return np.concatenate([np.clip(col * shade, 0, 1), alpha[..., None]], -1).astype(np.float32)


def punch_holes(c: np.ndarray, rng) -> np.ndarray:
    """A cut-out (h, w, 4) with parts of its alpha taken away: random elliptic holes, or a grille /
    lattice of the object's own surface inside a rim of its outline. Why: the net filled what railings,
    frames and chair legs enclose (it learnt the hull, not the pixels); here the background shows
    through the object's hull with the object's own texture and shading around it."""
    from scipy.ndimage import binary_erosion

    h, w = c.shape[:2]
    yy, xx = np.mgrid[:h, :w].astype(np.float32)
    keep = np.ones((h, w), np.float32)
    side = max(h, w)
    if rng.random() < 0.5:
        for _ in range(rng.integers(1, 7)):
            cy, cx = rng.uniform(0.1, 0.9) * h, rng.uniform(0.1, 0.9) * w
            ry, rx = rng.uniform(0.05, 0.25, 2) * side
            r = np.sqrt(((yy - cy) / ry) ** 2 + ((xx - cx) / rx) ** 2)  # 1 on the ellipse
            keep *= np.clip((r - 1) * min(ry, rx) + 0.5, 0, 1)  # a ~1 px soft edge
    else:
        period, duty = side / rng.uniform(3, 12), rng.uniform(0.12, 0.45)
        bars = np.zeros((h, w), bool)
        for _ in range(rng.integers(1, 3)):  # stripes, or a lattice of two
            ang = rng.uniform(0, np.pi)
            u = np.cos(ang) * xx + np.sin(ang) * yy + rng.uniform(0, period)
            bars |= (u % period) < duty * period
        solid = c[..., 3] > 0.5
        rim = solid & ~binary_erosion(solid, iterations=max(1, int(rng.uniform(0.02, 0.06) * side)))
        keep = (bars | rim).astype(np.float32)
    out = c.copy()
    out[..., 3] *= keep
    return out


def synth_example(cutouts: np.ndarray, rng, size: int, clutter: float = 0.0,
                  wire: float = 0.0, holes: float = 0.0, stretch: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """One training pair: image (size, size, 3) float32 and true coverage (size, size) float32 0..1.
    ``clutter``: probability of other (non-foreground) objects in the background; ``wire``: probability
    that an object is a synthetic wire frame (``wire_object``) instead of a cut-out; ``holes``: that
    a cut-out has holes punched in it (``punch_holes``); ``stretch``: that its aspect ratio is changed
    (up to 1.5x; new silhouettes from the same objects)."""
    from skimage.transform import resize

    bg = random_background(rng, size, size)
    n = rng.integers(1, 3) if rng.random() < 0.15 else 1  # sometimes a second object: keep both
    alpha_all = np.zeros((size, size), np.float32)
    img = bg
    for i in range(n):
        c = cutouts[rng.integers(len(cutouts))].astype(np.float32) / 255.0
        if rng.random() < 0.5:
            c = c[:, ::-1]
        ys, xs = np.nonzero(c[..., 3] > 0.02)
        c = c[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
        side = rng.uniform(0.3, 1.1) * size
        if i == 0 and clutter and rng.random() < clutter:  # (no extra draws without clutter: same batches)
            img = _clutter(img, cutouts, rng, side)
        if wire and rng.random() < wire:  # (no extra draws without wire: same batches)
            c = wire_object(rng, int(side))
            h, w = c.shape[:2]
        else:
            sy = sx = side / max(c.shape[:2])
            if stretch and rng.random() < stretch:  # (no extra draws without stretch)
                r = float(np.exp(rng.uniform(-0.4, 0.4)))  # new silhouettes: wider / taller, same longer side
                sy, sx = (sy, sy / r) if r > 1 else (sy * r, sx)
            h, w = max(2, int(round(c.shape[0] * sy))), max(2, int(round(c.shape[1] * sx)))
            c = resize(c, (h, w), order=1, anti_aliasing=min(sy, sx) < 1)
            if holes and rng.random() < holes:  # (no extra draws without holes)
                c = punch_holes(c, rng)
        oy, ox = rng.integers(-h // 6, size - h + h // 6 + 1), rng.integers(-w // 6, size - w + w // 6 + 1)
        y0, x0, y1, x1 = max(oy, 0), max(ox, 0), min(oy + h, size), min(ox + w, size)
        if y1 <= y0 or x1 <= x0:
            continue
        patch = c[y0 - oy:y1 - oy, x0 - ox:x1 - ox]
        a = patch[..., 3:]
        rgb = _jitter_object(patch[..., :3], rng)
        if rng.random() < 0.15:  # plain one-colour object with its shading: big plain parts are foreground too
            lum = rgb.mean(-1, keepdims=True)
            rgb = np.clip(rng.uniform(0.03, 1, 3) * (0.6 + 0.4 * lum / max(float(lum.max()), 1e-3)), 0, 1)
        if rng.random() < 0.3:  # soft contact shadow below the object on the background
            sh = np.zeros((size, size), np.float32)
            sh[y0:y1, x0:x1] = a[..., 0]
            from scipy.ndimage import gaussian_filter, shift

            sh = gaussian_filter(shift(sh, (rng.uniform(0, 0.08) * h, rng.uniform(-.05, .05) * w), order=0),
                                 rng.uniform(2, 8))
            img = img * (1 - rng.uniform(0.2, 0.6) * np.clip(sh, 0, 1))[..., None]
        img = img.copy()
        img[y0:y1, x0:x1] = rgb * a + img[y0:y1, x0:x1] * (1 - a)
        alpha_all[y0:y1, x0:x1] = np.maximum(alpha_all[y0:y1, x0:x1] * (1 - a[..., 0]), a[..., 0])
    if rng.random() < 0.3:
        from scipy.ndimage import gaussian_filter

        img = np.stack([gaussian_filter(img[..., k], rng.uniform(0.3, 1.2)) for k in range(3)], -1)
    if rng.random() < 0.4:
        img = img + rng.normal(0, rng.uniform(0.005, 0.04), img.shape)
    img = np.clip(img, 0, 1).astype(np.float32)
    if rng.random() < 0.3:
        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(np.round(img * 255).astype(np.uint8)).save(buf, "JPEG", quality=int(rng.integers(40, 95)))
        img = np.asarray(Image.open(buf), np.float32) / 255.0
    return img, alpha_all


def border_background(rgb: np.ndarray) -> tuple[np.ndarray, float]:
    """(centres (k, 3) Lab, threshold) of the background colours on ``rgb``'s border, for ``border_channel``."""
    from .data.images import border_colours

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
    from .data.images import border_colours, distance_to_border_colours

    if background is None:
        _, t, d = border_colours(rgb, segments=False)
    else:
        t, d = background[1], distance_to_border_colours(rgb, background[0], segments=False)
    return _evidence(d, t)


def enclosed_background(alpha: np.ndarray) -> np.ndarray:
    """(H, W) bool: the background inside the convex hull of ``alpha`` > 0.5 (H, W) -- what frames,
    legs and rails enclose, where the net's commonest error lies (it fills it)."""
    from skimage.morphology import convex_hull_image

    m = alpha > 0.5
    if m.sum() < 3:
        return np.zeros_like(m)
    return convex_hull_image(m) & ~m


def _batch(cutouts, rng, n: int, size: int, clutter: float = 0.0, border: bool = False, wire: float = 0.0,
           holes: float = 0.0, enclosed: float = 0.0,
           stretch: float = 0.0) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]:
    """(x (n, 3 + border, size, size), alpha (n, 1, size, size), per-pixel BCE weight or None)."""
    pairs = [synth_example(cutouts, rng, size, clutter=clutter, wire=wire, holes=holes, stretch=stretch)
             for _ in range(n)]
    imgs = [np.concatenate([p[0], border_channel(p[0])[..., None]], -1) if border else p[0] for p in pairs]
    x = torch.from_numpy(np.stack(imgs)).permute(0, 3, 1, 2).contiguous()
    y = torch.from_numpy(np.stack([p[1] for p in pairs]))[:, None]
    w = None
    if enclosed > 0:
        w = np.stack([1 + enclosed * enclosed_background(p[1]) for p in pairs]).astype(np.float32)
        w = torch.from_numpy(w)[:, None]
    return x, y, w


def matte_loss(logits: torch.Tensor, alpha: torch.Tensor, weight: torch.Tensor | None = None) -> torch.Tensor:
    """BCE on the coverage (per-pixel ``weight``, normalised to mean 1 per image) + soft IoU loss on the
    mask (the benchmark's measure)."""
    if weight is not None:
        weight = weight / weight.mean((1, 2, 3), keepdim=True)
    bce = F.binary_cross_entropy_with_logits(logits, alpha, weight)
    p, t = logits.sigmoid(), (alpha > 0.5).float()
    inter = (p * t).sum((1, 2, 3))
    union = (p + t - p * t).sum((1, 2, 3))
    return bce + (1 - (inter + 1) / (union + 1)).mean()


# ---------------------------------------------------------------------------------------------- training
def _card_path(path: str) -> str:
    """``path`` relative to the working directory when it lies below it (a shipped card names no
    machine's folders), else absolute."""
    rel = os.path.relpath(os.path.abspath(path))
    return os.path.abspath(path) if rel.startswith("..") else rel


def train_matte(cutouts_npz: str, out: str, steps: int = 3000, batch: int = 12, size: int = 160, lr: float = 2e-3,
                seed: int = 0, threads: int = 0, progress: bool = True, ckpt_every: int = 250,
                channels=None, init: str | None = None, clutter: float = 0.0,
                context: bool | None = None, border: bool | None = None, wire: float = 0.0,
                holes: float = 0.0, enclosed: float = 0.0, stretch: float = 0.0, adapters=None) -> dict:
    """Train on cut-outs (``render_cutouts``) pasted on random backgrounds; write ``out`` (.safetensors + .json).

    ``cutouts_npz`` may be several files joined by commas; ``channels``: U-Net widths per level, finest
    first (default ``DEFAULT_CHANNELS``); ``init``: start from these matte weights (their channels are used;
    giving ``channels`` too is an error). ``context`` (default: as ``init``, else off): the extra context level of
    ``MatteNet``; asked for on a plain ``init``, the net grows it (zero-initialised: same mask at step 0).
    ``border`` (default: as ``init``, else off): the border-colour input channel; grown the same way.
    ``adapters`` (default: as ``init``, else none): widths of ``MatteNet``'s residual adapters; more of them
    than ``init`` has grows the new ones (zero output: the same mask at step 0).
    ``enclosed``: the BCE weighs the background inside the object's convex hull ``1 + enclosed`` times
    (``enclosed_background``).

    Resumes from ``out``'s checkpoint (``.ckpt.safetensors``: weights, AdamW state, step) after a kill.
    """
    from tqdm import tqdm

    from .export import make_output_folder
    from .weights import load_resume_state, save_helper_net, save_resume_state

    if init and channels:
        raise UserError("channels are for a net trained from scratch; with init its channels are used")
    if threads:
        torch.set_num_threads(threads)
    make_output_folder(out)
    parts = []
    for path in cutouts_npz.split(","):
        try:
            with np.load(path) as z:
                parts.append((z["rgba"], z["ids"]))
        except (OSError, ValueError, KeyError) as exc:
            raise UserError(f"cannot read cut-outs {path}: {type(exc).__name__}: {str(exc)[:100]}")
    if len({p[0].shape[1:] for p in parts}) > 1:
        raise UserError(f"cut-out files of different sizes: {cutouts_npz}")
    cut, ids = np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    base = out[:-len(".safetensors")] if out.endswith(".safetensors") else out
    ck = base + ".ckpt.safetensors"
    torch.manual_seed(seed)
    if init:
        plain, init_card = load_matte_net(init)
        channels = tuple(init_card["channels"])
        context = bool(init_card.get("context", False)) if context is None else bool(context)
        had_border = bool(init_card.get("border", False))
        border = had_border if border is None else bool(border)
        if had_border and not border:
            raise UserError(f"cannot grow {init} into a net with border=False")
        had = tuple(init_card.get("adapters", ()))
        adapters = had if adapters is None else tuple(int(w) for w in adapters)
        if adapters[:len(had)] != had:
            raise UserError(f"cannot grow {init} (adapters {list(had)}) into a net with adapters {list(adapters)}")
        net = MatteNet(channels, context, border, adapters)
        sd = plain.state_dict()
        if border and not had_border:  # the new input channel starts at zero: the same logits at step 0
            w = sd["down.0.0.weight"]
            sd["down.0.0.weight"] = torch.cat([w, torch.zeros_like(w[:, :1])], 1)
        missing, unexpected = net.load_state_dict(sd, strict=False)
        if unexpected or any(not k.startswith(("ctx_", "adapt.")) for k in missing):
            raise UserError(f"cannot grow {init} into a net with context={context}")
        net.train()
    else:
        channels = tuple(channels or DEFAULT_CHANNELS)
        context, border, adapters = bool(context), bool(border), tuple(adapters or ())
        net = MatteNet(channels, context, border, adapters)
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, lr, total_steps=steps, pct_start=0.1)
    start, seconds = 0, 0.0
    if os.path.isfile(ck):
        start, meta = load_resume_state(ck, {"net": net}, {"opt": opt})
        seconds = float(meta.get("seconds", 0.0))
        import warnings

        with warnings.catch_warnings():  # replaying the schedule, not skipping an optimiser step
            warnings.simplefilter("ignore", UserWarning)
            for _ in range(start):
                sched.step()
    bar = tqdm(range(start, steps), desc="train-matte", disable=not progress, file=sys.stderr, initial=start,
               total=steps)
    t0 = time.perf_counter()
    for step in bar:
        rng = np.random.default_rng([seed, step])  # the batch depends only on the step: resuming is exact
        x, y, w = _batch(cut, rng, batch, size, clutter=clutter, border=border, wire=wire, holes=holes,
                         enclosed=enclosed, stretch=stretch)
        loss = matte_loss(net(x), y, w)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        if step % 20 == 0:
            bar.set_postfix(loss=f"{loss.item():.3f}")
        if (step + 1) % ckpt_every == 0 and step + 1 < steps:
            save_resume_state(ck, {"net": net}, {"opt": opt}, step + 1,
                              {"seconds": seconds + time.perf_counter() - t0})
    net.eval()
    card = {"format": FORMAT, "channels": list(channels), "context": context, "border": border,
            "adapters": list(adapters), "work_size": WORK_SIZE, "train_size": size,
            "cutouts": [_card_path(p) for p in cutouts_npz.split(",")], "init": init and _card_path(init), "images": int(len(cut)), "objects": int(len(set(ids.tolist()))),
            "steps": steps, "batch": batch, "lr": lr, "seed": seed, "clutter": clutter, "wire": wire, "holes": holes,
            "enclosed": enclosed, "stretch": stretch, "seconds": round(seconds + time.perf_counter() - t0, 1),
            "backgrounds": "procedural only (nvs.matte.random_background); no photographs"}
    save_helper_net(net, out, card)
    if os.path.exists(ck):
        os.remove(ck)
    return card


# ---------------------------------------------------------------------------------------------- inference
def load_matte_net(path: str) -> tuple[MatteNet, dict]:
    from .weights import load_helper_net

    return load_helper_net(path, FORMAT, lambda card: MatteNet(tuple(card["channels"]), bool(card.get("context", False)),
                                                                bool(card.get("border", False)),
                                                                tuple(card.get("adapters", ()))),
                           "matte")


def _resized(rgb: np.ndarray, work_size: int) -> torch.Tensor:
    """rgb (H, W, 3) -> (1, 3, h, w) float32 with the longer side ``work_size`` (area when shrinking)."""
    H, W = rgb.shape[:2]
    s = work_size / max(H, W)
    h, w = max(1, round(H * s)), max(1, round(W * s))
    x = torch.from_numpy(np.ascontiguousarray(rgb, dtype=np.float32)).permute(2, 0, 1)[None]
    return F.interpolate(x, size=(h, w), mode="area" if s < 1 else "bilinear",
                         **({} if s < 1 else {"align_corners": False}))


@torch.no_grad()
def predict_probability(net: MatteNet, rgb: np.ndarray, work_size: int = WORK_SIZE,
                        background: tuple | None = None) -> np.ndarray:
    """rgb (H, W, 3) 0..1 -> foreground probability (H, W) float32.

    The image is resized so its longer side is ``work_size``, padded by
    edge replication to a multiple the U-Net needs, and the probability is
    resized back (bilinear) to the photo's size. A ``border`` net gets its
    ``border_channel`` at that size, against ``background`` (centres,
    threshold; default: this image's own border).
    """
    H, W = rgb.shape[:2]
    x = _resized(rgb, work_size)
    h, w = x.shape[-2:]
    if net.border:
        ch = border_channel(x[0].permute(1, 2, 0).numpy(), background)
        x = torch.cat([x, torch.from_numpy(ch)[None, None]], 1)
    m = net.multiple
    ph, pw = (-h) % m, (-w) % m
    x = F.pad(x, (pw // 2, pw - pw // 2, ph // 2, ph - ph // 2), mode="replicate")
    p = net(x).sigmoid()[:, :, ph // 2:ph // 2 + h, pw // 2:pw // 2 + w]
    p = F.interpolate(p, size=(H, W), mode="bilinear", align_corners=False)
    return p[0, 0].numpy()


def guided_filter(guide: np.ndarray, p: np.ndarray, r: int, eps: float = 1e-3) -> np.ndarray:
    """He et al.'s guided filter with a colour guide: edge-aware smoothing of ``p`` (H, W) that follows
    the edges of ``guide`` (H, W, 3) 0..1; box radius ``r`` px, regulariser ``eps``. (H, W) float32."""
    from scipy.ndimage import uniform_filter

    I, p = guide.astype(np.float64), p.astype(np.float64)

    def box(x):
        return uniform_filter(x, 2 * r + 1, mode="reflect")

    mI = np.stack([box(I[..., k]) for k in range(3)], -1)
    mp = box(p)
    cov = np.stack([box(I[..., k] * p) for k in range(3)], -1) - mI * mp[..., None]
    var = np.empty(I.shape[:2] + (3, 3))
    for i in range(3):
        for j in range(i, 3):
            var[..., i, j] = var[..., j, i] = box(I[..., i] * I[..., j]) - mI[..., i] * mI[..., j]
    var += eps * np.eye(3)
    a = np.linalg.solve(var, cov[..., None])[..., 0]
    b = mp - (a * mI).sum(-1)
    q = (np.stack([box(a[..., k]) for k in range(3)], -1) * I).sum(-1) + box(b)
    return q.astype(np.float32)


def colour_weight(rgb_small: np.ndarray, p_small: np.ndarray, weight: float = 12.0,
                  conflict_scale: float = 0.05, foreground_scale: float = 0.4) -> tuple[float, tuple]:
    """(weight of the colour evidence, background (centres, threshold)) for ``predict_mask_probability``.

    The colour test (``nvs.data.images.border_colours``: far from every colour on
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
    from .data.images import border_colours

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

    from .data.images import distance_to_border_colours

    centres, t = background
    c = _evidence(distance_to_border_colours(rgb, centres), t)
    return expit(logit(np.clip(p, 1e-3, 1 - 1e-3)) + weight * c).astype(np.float32)


def predict_mask_probability(net: MatteNet, rgb: np.ndarray, work_size: int = WORK_SIZE, object_px: int = 200,
                             margin: float = 0.15, refine: bool = True, colour: float = 12.0) -> np.ndarray:
    """Foreground probability (H, W) of a photo at any resolution, coarse to fine.

    Pass 1 at ``work_size`` finds the object; pass 2 runs on the object's box
    (plus ``margin``) resized so the object spans about ``object_px`` pixels
    (the scales the net trained on), whatever the photo's resolution or the
    object's size in it; then a guided filter (the photo as guide, radius 2 %
    of the object) snaps the probability to the photo's edges -- thin legs
    and wires the half-resolution net blurs; then the colour test's evidence
    is added to the logit, weighted by how well that test agrees with the net
    on this photo (``colour_weight``, at most ``colour``; 0: off). Why: on clean
    backgrounds the colour test finds what the net misses on unseen objects
    (large plain parts, thin legs) and rejects what it wrongly takes (big
    checker squares); validation share IoU >= 0.9 0.821 -> 0.875. Outside the box: 0.
    """
    from skimage.transform import resize

    H, W = rgb.shape[:2]
    small1 = _resized(rgb, work_size)[0].permute(1, 2, 0).numpy()  # what pass 1 sees
    # a border net's background colours come from the whole photo's border, also for pass 2's crop
    background = border_background(small1) if net.border else None
    p1 = predict_probability(net, rgb, work_size, background)
    m = p1 > 0.5
    if not m.any():
        return p1
    k, colours = 0.0, None
    if colour > 0:  # the pass-1 probability at pass 1's pixels (their centres in the photo)
        iy = np.minimum(((np.arange(small1.shape[0]) + 0.5) * H / small1.shape[0]).astype(int), H - 1)
        ix = np.minimum(((np.arange(small1.shape[1]) + 0.5) * W / small1.shape[1]).astype(int), W - 1)
        k, colours = colour_weight(small1, p1[iy][:, ix], colour)
    ys, xs = np.nonzero(m)
    y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
    side = max(y1 - y0, x1 - x0)
    g = int(margin * side) + 4
    y0, y1, x0, x1 = max(0, y0 - g), min(H, y1 + g), max(0, x0 - g), min(W, x1 + g)
    crop = rgb[y0:y1, x0:x1]
    ws2 = max(16, int(round(max(crop.shape[:2]) * object_px / side)))
    p2 = predict_probability(net, crop, ws2, background)
    if refine or k > 0:
        # at most at twice the pass-2 resolution (a 24 MP photo stays cheap), then back to the photo
        s = min(1.0, 2.0 * ws2 / max(crop.shape[:2]))
        h, w = max(1, round(crop.shape[0] * s)), max(1, round(crop.shape[1] * s))
        small = crop if s == 1.0 else resize(crop, (h, w), order=1, anti_aliasing=True).astype(np.float32)
        q = p2 if s == 1.0 else resize(p2, (h, w), order=1, anti_aliasing=True)
        if refine:
            q = guided_filter(small, q, max(2, int(round(0.02 * side * s))))
        if k > 0:
            q = add_colour_evidence(q, small, colours, k)
        p2 = q if s == 1.0 else resize(q, crop.shape[:2], order=1)
    p = np.zeros((H, W), np.float32)
    p[y0:y1, x0:x1] = np.clip(p2, 0, 1)
    return p
