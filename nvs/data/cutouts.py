"""The matting net's training examples: RGBA cut-outs of the training meshes, pasted on backgrounds.

Cut-outs are rendered with Open3D's RaycastingScene (``render_cutouts``), pasted at random scale and
offset on ``nvs.data.backgrounds.random_background``, with colour, blur, noise and JPEG augmentation,
holes punched in the cut-outs and synthetic wire frames (``punch_holes``, ``wire_object``).
"""

from __future__ import annotations

import io
import sys
from dataclasses import dataclass

import numpy as np
import torch

from pc4novis.nvs.data.backgrounds import _smooth_noise, _tiled, photo_like_background, random_background
from pc4novis.nvs.errors import UserError
from pc4novis.nvs.photo.colour import border_channel


# ---------------------------------------------------------------------------------------------- data
def render_cutouts(mesh_dir: str, out: str, size: int = 160, views: int = 6, exclude: set | None = None,
                   render_seed: int = 0, limit: int | None = None, progress: bool = True) -> dict:
    """RGBA cut-outs (N, size, size, 4) uint8 of every mesh of ``mesh_dir`` not in ``exclude``, from
    random azimuths (0..360) and elevations (-5..40 degrees), 2x2 anti-aliased; saved to ``out`` (.npz:
    rgba, ids, azimuths, elevations in degrees; the azimuth prior trains on them too)."""
    from tqdm import tqdm

    from pc4novis.nvs.data.batch import find_meshes
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh
    from pc4novis.nvs.data.render import Renderer
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles

    jobs = [j for j in find_meshes(mesh_dir) if j.object_id not in (exclude or set())]
    if limit:
        jobs = jobs[:limit]
    if not jobs:
        raise UserError(f"no meshes to render in {mesh_dir}")
    rng = np.random.default_rng(render_seed)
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
    save_cutouts(out, np.stack(rgba), ids, [x[0] for x in angles], [x[1] for x in angles])
    return {"cutouts": len(rgba), "objects": len(set(ids)), "skipped": skipped}


def save_cutouts(out: str, rgba: np.ndarray, ids, azimuths, elevations) -> None:
    """Write a cut-out file (what ``render_cutouts`` makes and ``train-matte --cutouts`` reads) atomically:
    rgba (N, S, S, 4) uint8, ids (N,) object ids, azimuths / elevations (N,) degrees."""
    from pc4novis.nvs.export import atomic_path

    with atomic_path(out) as tmp:
        with open(tmp, "wb") as f:
            np.savez_compressed(f, rgba=rgba, ids=np.asarray(ids), azimuths=np.asarray(azimuths),
                                elevations=np.asarray(elevations))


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


def light_object(rgb: np.ndarray, a: np.ndarray, rng) -> np.ndarray:
    """Photo lighting on an object patch (h, w, 3): a key light from one side (a smooth brightness ramp across
    the object) and sometimes a soft highlight -- renders are lit evenly, photos are not."""
    h, w = rgb.shape[:2]
    yy, xx = np.mgrid[:h, :w].astype(np.float32) / max(h, w, 1)
    ang = rng.uniform(0, 2 * np.pi)
    ramp = np.cos(ang) * (xx - xx.mean()) + np.sin(ang) * (yy - yy.mean())
    out = rgb * (1 + rng.uniform(0.2, 0.9) * ramp)[..., None] * rng.uniform(0.6, 1.3)
    if rng.random() < 0.3:
        cy, cx, r = rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8), rng.uniform(0.03, 0.15)
        out = out + rng.uniform(0.2, 0.6) * np.exp(-((yy - cy) ** 2 + (xx - cx) ** 2) / (2 * r * r))[..., None]
    return np.clip(out, 0, 1)


def recolour_object(rgb: np.ndarray, rng) -> np.ndarray:
    """Paint part of an object patch (h, w, 3) another, often vivid colour: a hue turned and the saturation
    raised on a random smooth region or on all of it -- red plastic handles, an orange grip, a blue casing.
    The rendered furniture is mostly wood, fabric and grey; without this the net learnt that saturated colours
    are background and dropped pliers' red handles on white."""
    from skimage.color import hsv2rgb, rgb2hsv

    h, w = rgb.shape[:2]
    hsv = rgb2hsv(np.clip(rgb, 0, 1))
    region = np.ones((h, w), bool) if rng.random() < 0.4 else \
        _smooth_noise(rng, h, w, rng.uniform(3, 12) * max(h, w) / 64)[..., 0] > rng.uniform(0.3, 0.7)
    hsv[..., 0] = np.where(region, (hsv[..., 0] + rng.uniform(0, 1)) % 1.0, hsv[..., 0])
    sat = np.maximum(hsv[..., 1], rng.uniform(0.3, 0.8)) * rng.uniform(1.0, 1.6)
    hsv[..., 1] = np.where(region, np.clip(sat, 0, 1), hsv[..., 1])
    hsv[..., 2] = np.where(region, np.clip(hsv[..., 2] * rng.uniform(0.9, 1.4), 0, 1), hsv[..., 2])
    return hsv2rgb(hsv).astype(np.float32)


def add_decals(rgb: np.ndarray, a: np.ndarray, rng, bank=None) -> np.ndarray:
    """1-3 labels, prints or displays inside the object (ellipses or rectangles kept off its edge), filled with a
    photograph's crop (``bank``), a procedural background or a flat colour; the alpha is unchanged. Why: on real
    photos the net drops a multimeter's display, a cup's print or a tape's label, parts unlike the object's body
    (the furniture renders have few). rgb (h, w, 3), a (h, w, 1) 0..1 -> rgb (h, w, 3)."""
    from scipy.ndimage import binary_erosion

    from .backgrounds import _crop, random_background

    h, w = a.shape[:2]
    inner = binary_erosion(a[..., 0] > 0.9, iterations=max(1, int(0.04 * max(h, w))))
    ys, xs = np.nonzero(inner)
    if len(ys) < 16:
        return rgb
    rgb, (yy, xx) = rgb.copy(), np.mgrid[:h, :w]
    for _ in range(rng.integers(1, 4)):
        i = rng.integers(len(ys))
        ry, rx = rng.uniform(0.06, 0.3) * h, rng.uniform(0.06, 0.3) * w
        dy, dx = (yy - ys[i]) / ry, (xx - xs[i]) / rx
        region = inner & ((dy ** 2 + dx ** 2 <= 1) if rng.random() < 0.5 else (np.abs(dy) <= 1) & (np.abs(dx) <= 1))
        kind = rng.random()
        if kind < 0.4 and bank is not None and bank.photos:
            fill = _crop(rng, bank.photos[rng.integers(len(bank.photos))], h, w)
        elif kind < 0.7:
            fill = random_background(rng, h, w)
        else:
            fill = np.broadcast_to(rng.uniform(0, 1, 3), (h, w, 3))
        rgb[region] = fill[region]
    return rgb


def camouflage_part(rgb: np.ndarray, a: np.ndarray, under: np.ndarray, rng) -> np.ndarray:
    """Paint a part of the object the colour of the ground beneath it, keeping the object's own shading:
    all of it, one side of a straight split (a hammer's head, a wrench's jaw) or a smooth blob, sometimes with
    a metal-like highlight band. Why: on real photos the net drops pale parts on pale ground (a bulb, a cup,
    chrome on white); the renders seldom have an object the colour of its background. rgb, under (h, w, 3),
    a (h, w, 1) 0..1 -> rgb (h, w, 3); the alpha is unchanged."""
    from scipy.ndimage import binary_erosion
    from skimage.transform import resize

    h, w = rgb.shape[:2]
    inside = a[..., 0] > 0.5
    if inside.sum() < 8 or binary_erosion(inside, iterations=2).sum() < 0.3 * inside.sum():
        return rgb  # thin wire or legs only: painted the ground's colour they would be invisible, not a lesson
    yy, xx = np.mgrid[:h, :w].astype(np.float32) / max(h, w)
    kind = rng.random()
    if kind < 0.3:
        region = inside
    elif kind < 0.65:  # a straight split through the object
        ang, cy, cx = rng.uniform(0, 2 * np.pi), *(rng.uniform(0.3, 0.7, 2) * (h, w) / max(h, w))
        region = inside & (np.cos(ang) * (xx - cx) + np.sin(ang) * (yy - cy) > 0)
    else:
        region = inside & (_smooth_noise(rng, h, w, rng.uniform(3, 12) * max(h, w) / 64)[..., 0]
                           > rng.uniform(0.3, 0.6))
    if region.sum() < 4:
        return rgb
    n = int(rng.integers(2, 6))  # the ground's local colour, not its texture: block means, interpolated (cheap)
    edges = [np.linspace(0, m, n + 1).astype(int)[:-1] for m in (h, w)]
    sums = np.add.reduceat(np.add.reduceat(under, edges[0], 0), edges[1], 1)
    counts = np.outer(np.diff(edges[0], append=h), np.diff(edges[1], append=w))[..., None]  # the blocks' sizes
    ground = resize(sums / counts, (h, w), order=1, mode="edge")
    ground = np.clip(ground + rng.normal(0, 0.03, 3), 0, 1)
    lum = rgb.mean(-1)
    shade = 1 + rng.uniform(0.3, 1.0) * (lum / max(float(lum[region].mean()), 1e-3) - 1)
    paint = ground * np.clip(shade, 0.35, 1.3)[..., None]
    if rng.random() < 0.35:  # a specular band: polished metal, glazed china
        ang, off = rng.uniform(0, np.pi), rng.uniform(-0.3, 0.3)
        d = np.cos(ang) * (xx - xx.mean()) + np.sin(ang) * (yy - yy.mean()) - off
        paint = paint + rng.uniform(0.1, 0.4) * np.exp(-(d / rng.uniform(0.02, 0.08)) ** 2)[..., None] \
            - rng.uniform(0.0, 0.25) * np.exp(-((d - 0.1) / rng.uniform(0.03, 0.1)) ** 2)[..., None]
    out = rgb.copy()
    out[region] = np.clip(paint, 0, 1)[region]
    return out.astype(np.float32)


def cast_shadow(img: np.ndarray, alpha: np.ndarray, rng) -> np.ndarray:
    """The object's shadow on the ground plane behind or beside it: its silhouette flattened, sheared away
    from a light, blurred with distance, darkening the background (img (H, W, 3), alpha (H, W))."""
    from scipy.ndimage import affine_transform, gaussian_filter

    ys = np.nonzero(alpha.max(1) > 0.5)[0]
    if len(ys) == 0:
        return img
    base = float(ys.max())  # where the object stands
    squash, shear = rng.uniform(0.15, 0.6), rng.uniform(-1.2, 1.2)
    # output (y, x) samples the silhouette at y' = base + (y - base) / squash, x' = x + shear * (y' - base)
    m = np.array([[1 / squash, 0.0], [shear / squash, 1.0]])
    off = np.array([base - base / squash, -shear * base / squash])
    if rng.random() < 0.5:  # the shadow falls back (up in the image) rather than forward
        m[0, 0], off[0] = -m[0, 0], base + base / squash
        m[1, 0] = -m[1, 0]
        off[1] = shear * base / squash
    sh = affine_transform(alpha, m, off, order=1, mode="constant")
    sh = gaussian_filter(sh, rng.uniform(1, 6))
    return img * (1 - rng.uniform(0.25, 0.7) * np.clip(sh, 0, 1))[..., None]


def camera_effects(img: np.ndarray, rng) -> np.ndarray:
    """What a camera does to the whole frame, object and background together: exposure, white balance,
    a colour cast, tone curve, vignetting, sensor noise that grows in the dark, a little defocus."""
    from scipy.ndimage import gaussian_filter

    H, W = img.shape[:2]
    img = img * rng.uniform(0.6, 1.4) * rng.uniform(0.85, 1.15, 3)
    img = np.clip(img, 0, 1) ** rng.uniform(0.75, 1.35)
    if rng.random() < 0.5:
        yy, xx = np.mgrid[:H, :W].astype(np.float32) / max(H, W)
        img = img * (1 - rng.uniform(0.1, 0.6) * ((yy - 0.5) ** 2 + (xx - 0.5) ** 2) * 2)[..., None]
    if rng.random() < 0.6:
        lum = img.mean(-1, keepdims=True)
        sigma = rng.uniform(0.005, 0.03) + rng.uniform(0, 0.04) * (1 - lum)
        img = img + sigma * rng.normal(0, 1, img.shape) + 0.5 * sigma * rng.normal(0, 1, (H, W, 1))
    if rng.random() < 0.3:
        img = np.stack([gaussian_filter(img[..., k], rng.uniform(0.4, 1.5)) for k in range(3)], -1)
    return np.clip(img, 0, 1).astype(np.float32)


def turn_cutout(c: np.ndarray, degrees: float) -> np.ndarray:
    """The cut-out ``c`` (h, w, 4) float 0..1 turned in the image plane by ``degrees`` and cropped to its object:
    a tool lying at any angle on a table, a photo taken with the camera rolled (the renders are all upright)."""
    from skimage.transform import rotate

    pre = np.concatenate([c[..., :3] * c[..., 3:], c[..., 3:]], -1)  # premultiplied: no dark fringe at the edges
    r = rotate(pre, degrees, resize=True, order=1, mode="constant", cval=0.0)
    ys, xs = np.nonzero(r[..., 3] > 0.02)
    if not len(ys):
        return c
    r = r[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
    r[..., :3] /= np.maximum(r[..., 3:], 1e-6)
    return np.clip(r, 0, 1).astype(np.float32)


def _posed(c: np.ndarray, rng, turn: float) -> np.ndarray:
    """A cut-out mirrored half the time, cropped to its object, turned with probability ``turn``."""
    if rng.random() < 0.5:
        c = c[:, ::-1]
    ys, xs = np.nonzero(c[..., 3] > 0.02)
    c = c[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
    if turn and rng.random() < turn:  # (no extra draws without turn: same batches)
        c = turn_cutout(c, float(rng.uniform(0, 360)))
    return c


def _paste(img: np.ndarray, rgb: np.ndarray, a: np.ndarray, box: tuple, hw: tuple, rng,
           looks_photo: bool) -> np.ndarray:
    """The object patch (rgb, alpha a) over ``img`` at box (y0, y1, x0, x1), after its shadows on the ground."""
    from scipy.ndimage import gaussian_filter, shift

    (y0, y1, x0, x1), (h, w), size = box, hw, img.shape[0]
    silhouette = np.zeros((size, size), np.float32)  # the object's alpha on the whole canvas, for its shadows
    silhouette[y0:y1, x0:x1] = a[..., 0]
    if rng.random() < 0.3:  # soft contact shadow below the object on the background
        sh = gaussian_filter(shift(silhouette, (rng.uniform(0, 0.08) * h, rng.uniform(-.05, .05) * w), order=0),
                             rng.uniform(2, 8))
        img = img * (1 - rng.uniform(0.2, 0.6) * np.clip(sh, 0, 1))[..., None]
    if looks_photo and rng.random() < 0.5:
        img = cast_shadow(img, silhouette, rng)
    img = img.copy()
    img[y0:y1, x0:x1] = rgb * a + img[y0:y1, x0:x1] * (1 - a)
    return img


def lay_sheet(img: np.ndarray, box: tuple, rng, bank=None) -> np.ndarray:
    """A sheet the object stands on (paper, card, a cutting mat, a cloth, a board: background), under its foot
    and round it, seen at an angle. Why: on real photos the net takes such a sheet in with the object (a figure
    on its cardboard). img (H, W, 3); box: the object's (y0, y1, x0, x1) on the canvas (it may reach outside)."""
    from scipy.ndimage import gaussian_filter
    from skimage.draw import polygon

    H, W = img.shape[:2]
    y0, y1, x0, x1 = box
    h, w = y1 - y0, x1 - x0
    foot = y1 - rng.uniform(0, 0.08) * h
    near, far = foot + rng.uniform(0.05, 0.5) * h, foot - rng.uniform(0.15, 0.8) * h
    cx, half = (x0 + x1) / 2 + rng.normal(0, 0.15) * w, rng.uniform(0.6, 1.6) * w
    narrow, skew = rng.uniform(0.55, 1.0), rng.normal(0, 0.2) * w  # perspective, a turn
    ys = np.array([near, near, far, far])
    xs = np.array([cx - half, cx + half, cx + skew + half * narrow, cx + skew - half * narrow])
    m = np.zeros((H, W), np.float32)
    m[polygon(ys, xs, (H, W))] = 1
    m = gaussian_filter(m, 0.6)[..., None]
    kind = rng.random()
    if kind < 0.15 and bank is not None and bank.textures:
        sheet = _tiled(rng, bank.textures[rng.integers(len(bank.textures))], H, W)
    else:
        base = (rng.uniform(0.82, 0.98) + rng.normal(0, 0.02, 3) if kind < 0.4 else  # paper
                np.array([0.55, 0.42, 0.28]) * rng.uniform(0.6, 1.3) if kind < 0.6 else  # cardboard
                rng.uniform(0.03, 0.25) * rng.uniform(0.6, 1.4, 3) if kind < 0.8 else  # a dark mat
                rng.uniform(0.05, 1, 3))  # coloured card
        sheet = base + rng.uniform(0.01, 0.06) * (_smooth_noise(rng, H, W, rng.uniform(2, 20)) - 0.5)
    ramp = np.linspace(-1, 1, H, dtype=np.float32)[:, None, None] * rng.uniform(-0.08, 0.08)
    return (img * (1 - m) + np.clip(sheet + ramp, 0, 1) * m).astype(np.float32)


def _dress_object(rgb: np.ndarray, a: np.ndarray, under: np.ndarray, rng, looks_photo: bool, bank,
                  decals: float, camouflage: float) -> np.ndarray:
    """An object patch's colours for ``synth_example``: jitter, labels, photo light, plain paint, camouflage."""
    rgb = _jitter_object(rgb, rng)
    if decals and rng.random() < decals:  # (no extra draws without decals: same batches)
        rgb = add_decals(rgb, a, rng, bank)
    if looks_photo:
        if rng.random() < 0.5:
            rgb = recolour_object(rgb, rng)
        rgb = light_object(rgb, a, rng)
    if rng.random() < 0.15:  # plain one-colour object with its shading: big plain parts are foreground too
        lum = rgb.mean(-1, keepdims=True)
        rgb = np.clip(rng.uniform(0.03, 1, 3) * (0.6 + 0.4 * lum / max(float(lum.max()), 1e-3)), 0, 1)
    if camouflage and rng.random() < camouflage:  # (no extra draws without camouflage: same batches)
        rgb = camouflage_part(rgb, a, under, rng)
    return rgb


@dataclass(frozen=True)
class Augment:
    """The probabilities of a synthetic example's variations (``synth_example``), and the weight of the enclosed
    background in the loss (``matte_batch``); the names of ``MatteTrainOptions``' fields that set them."""

    clutter: float = 0.0
    wire: float = 0.0
    holes: float = 0.0
    enclosed: float = 0.0
    stretch: float = 0.0
    photo: float = 0.0
    decals: float = 0.0
    camouflage: float = 0.0
    sheet: float = 0.0
    close_up: float = 0.0
    turn: float = 0.0
    box_crop: float = 0.0


def synth_example(cutouts: np.ndarray, rng, size: int, aug: Augment = Augment(),
                  bank=None) -> tuple[np.ndarray, np.ndarray]:
    """One training pair: image (size, size, 3) float32 and true coverage (size, size) float32 0..1.
    ``aug``'s probabilities (all 0: one cut-out, sometimes two, on a procedural ground): ``clutter``: of other
    (non-foreground) objects in the background; ``wire``: that an object is a synthetic wire frame (``wire_object``) instead of a cut-out; ``holes``: that
    a cut-out has holes punched in it (``punch_holes``); ``stretch``: that its aspect ratio is changed
    (up to 1.5x; new silhouettes from the same objects); ``photo``: that the example looks like a photo
    (``photo_like_background`` from ``bank``, ``light_object``, ``cast_shadow``, ``camera_effects``); ``decals`` /
    ``camouflage``: that an object gets labels inside it / a part the ground's colour (``camouflage_part``);
    ``sheet``: that the (first) object stands on a sheet of paper, card or a mat (``lay_sheet``); ``close_up``: that
    it fills the frame, 1-1.6 times the image, and leaves it, never a wire (a volleyball, a hammer shot close);
    ``turn``: that an object is turned in the image plane by a random angle (``turn_cutout``); ``box_crop``: that
    the example is what the ``--box`` prompt shows the net (``box_view``: the first object large, the view cut to
    its box, other objects intruders, not foreground)."""
    from skimage.transform import resize

    boxed = bool(aug.box_crop) and rng.random() < aug.box_crop  # (no extra draws without box_crop: same batches)
    looks_photo = bool(aug.photo) and rng.random() < aug.photo  # (no extra draws without photo: same batches)
    if looks_photo:  # the first object is drawn now: a background close to its colour needs it
        c0 = cutouts[rng.integers(len(cutouts))].astype(np.float32) / 255.0
        near = (c0[..., :3] * c0[..., 3:]).sum((0, 1)) / max(float(c0[..., 3].sum()), 1.0)
        bg = photo_like_background(rng, size, size, bank, near)
    else:
        bg = random_background(rng, size, size)
    # sometimes a second object: kept (boxed: an intruder, background)
    n = rng.integers(1, 3) if rng.random() < (0.5 if boxed else 0.15) else 1
    alpha_all, first = np.zeros((size, size), np.float32), np.zeros((size, size), np.float32)
    img = bg
    for i in (range(n)[::-1] if boxed else range(n)):  # boxed: the intruders first, the boxed object in front
        c = (c0 if looks_photo and i == 0 else cutouts[rng.integers(len(cutouts))].astype(np.float32) / 255.0)
        c = _posed(c, rng, aug.turn)
        close = i == 0 and aug.close_up and rng.random() < aug.close_up  # (no extra draws without close_up)
        side = (rng.uniform(1.0, 1.6) if close else rng.uniform(0.45, 0.95) if boxed and i == 0
                else rng.uniform(0.3, 1.1)) * size
        if i == 0 and aug.clutter and rng.random() < aug.clutter:  # (no extra draws without clutter: same batches)
            img = _clutter(img, cutouts, rng, side)
        if aug.wire and not close and rng.random() < aug.wire:  # (no extra draws without wire: same batches)
            c = wire_object(rng, int(side))
            h, w = c.shape[:2]
        else:
            sy = sx = side / max(c.shape[:2])
            if aug.stretch and rng.random() < aug.stretch:  # (no extra draws without stretch)
                r = float(np.exp(rng.uniform(-0.4, 0.4)))  # new silhouettes: wider / taller, same longer side
                sy, sx = (sy, sy / r) if r > 1 else (sy * r, sx)
            h, w = max(2, int(round(c.shape[0] * sy))), max(2, int(round(c.shape[1] * sx)))
            c = resize(c, (h, w), order=1, anti_aliasing=min(sy, sx) < 1)
            if aug.holes and rng.random() < aug.holes:  # (no extra draws without holes)
                c = punch_holes(c, rng)
        if close:  # a close-up: the object fills the frame and leaves it on one side or more
            oy, ox = (int(rng.integers(*sorted((-m // 3, size - m + m // 3)), endpoint=True)) for m in (h, w))
        else:
            oy, ox = rng.integers(-h // 6, size - h + h // 6 + 1), rng.integers(-w // 6, size - w + w // 6 + 1)
        y0, x0, y1, x1 = max(oy, 0), max(ox, 0), min(oy + h, size), min(ox + w, size)
        if y1 <= y0 or x1 <= x0:
            continue
        if i == 0 and aug.sheet and rng.random() < aug.sheet:  # (no extra draws without sheet: same batches)
            img = lay_sheet(img, (oy, oy + h, ox, ox + w), rng, bank)
        patch = c[y0 - oy:y1 - oy, x0 - ox:x1 - ox]
        a = patch[..., 3:]
        rgb = _dress_object(patch[..., :3], a, img[y0:y1, x0:x1], rng, looks_photo, bank, aug.decals, aug.camouflage)
        img = _paste(img, rgb, a, (y0, y1, x0, x1), (h, w), rng, looks_photo)
        alpha_all[y0:y1, x0:x1] = np.maximum(alpha_all[y0:y1, x0:x1] * (1 - a[..., 0]), a[..., 0])
        first[y0:y1, x0:x1] = a[..., 0] if i == 0 else first[y0:y1, x0:x1] * (1 - a[..., 0])
    if boxed and (first > 0.5).any():
        img, alpha_all = box_view(img, first, rng)
    return _camera(img, rng, looks_photo), alpha_all


def _camera(img: np.ndarray, rng, looks_photo: bool) -> np.ndarray:
    """A composed example as a camera gives it: a photo's effects (``camera_effects``) or the renders' own blur
    and noise, then sometimes JPEG."""
    if looks_photo:
        img = camera_effects(img, rng)
    else:  # the renders' own blur and noise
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
    return img


def box_view(img: np.ndarray, target: np.ndarray, rng, slack: float = 0.08) -> tuple[np.ndarray, np.ndarray]:
    """What the ``--box`` prompt shows the box net, made from a composed example: the box a user draws round
    ``target`` (its bounding box grown by up to ``slack`` of its longer side, clipped to the canvas), seen as
    ``nvs.photo.frame.box_context`` (square) frames it, resized back to the canvas's size.
    img (S, S, 3), target (S, S) 0..1 -> (img, target) at (S, S)."""
    from skimage.transform import resize

    from pc4novis.nvs.photo.frame import box_context

    S = img.shape[0]
    ys, xs = np.nonzero((target > 0.5).any(1))[0], np.nonzero((target > 0.5).any(0))[0]
    g = int(round(rng.uniform(0, slack) * max(ys[-1] + 1 - ys[0], xs[-1] + 1 - xs[0])))
    box = (max(0, xs[0] - g), max(0, ys[0] - g), min(S, xs[-1] + 1 + g), min(S, ys[-1] + 1 + g))
    x0, y0, x1, y1 = box_context(box, (S, S), square=True)
    crop = resize(img[y0:y1, x0:x1], (S, S), order=1)  # a crop of the canvas: only ever enlarged
    t = resize(target[y0:y1, x0:x1], (S, S), order=1)
    return crop.astype(np.float32), np.clip(t, 0, 1).astype(np.float32)


def enclosed_background(alpha: np.ndarray) -> np.ndarray:
    """(H, W) bool: the background inside the convex hull of ``alpha`` > 0.5 (H, W) -- what frames,
    legs and rails enclose, where the net's commonest error lies (it fills it)."""
    from skimage.morphology import convex_hull_image

    m = alpha > 0.5
    if m.sum() < 3:
        return np.zeros_like(m)
    return convex_hull_image(m) & ~m


def matte_batch(cutouts, rng, n: int, size: int, aug: Augment = Augment(), border: bool = False,
                bank=None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]:
    """(x (n, 3 + border, size, size), alpha (n, 1, size, size), per-pixel BCE weight or None: ``aug.enclosed``
    up-weights the background that the object encloses)."""
    pairs = [synth_example(cutouts, rng, size, aug, bank) for _ in range(n)]
    imgs = [np.concatenate([p[0], border_channel(p[0])[..., None]], -1) if border else p[0] for p in pairs]
    x = torch.from_numpy(np.stack(imgs)).permute(0, 3, 1, 2).contiguous()
    y = torch.from_numpy(np.stack([p[1] for p in pairs]))[:, None]
    w = None
    if aug.enclosed > 0:
        w = np.stack([1 + aug.enclosed * enclosed_background(p[1]) for p in pairs]).astype(np.float32)
        w = torch.from_numpy(w)[:, None]
    return x, y, w
