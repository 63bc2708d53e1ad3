"""Pictures without a display: point clouds splatted from a few cameras, contact sheets of views."""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from PIL import Image, ImageDraw

from pc4novis.nvs.geometry import Camera, splat, transform_points


def render_cloud(points: np.ndarray, colors: np.ndarray, azimuths, elevations, size: int = 192,
                 fov_deg: float = 40.0, distance: float = 3.0, point_px: int = 3) -> torch.Tensor:
    """Z-buffered splat of a coloured cloud (N, 3) from cameras on the viewing sphere, on white.

    Each point covers a ``point_px`` x ``point_px`` footprint (nearest depth wins),
    so a cloud from 64 px views still reads as a surface at 192 px.
    Returns (V, 3, size, size) in 0..1.

    An odd footprint is one 1-px splat on a canvas ``point_px // 2`` wider each side, each pixel then taking the
    nearest point of its window (``_footprint``): what ``render_cloud_reference`` gets by splatting every point at
    each of the footprint's offsets, with one splat instead of ``point_px``² (the preview's six views 0.45 -> 0.07 s;
    tested against it).
    """
    if point_px % 2 == 0:
        return render_cloud_reference(points, colors, azimuths, elevations, size, fov_deg, distance, point_px)
    pc, C, K = _in_cameras(points, colors, azimuths, elevations, size, fov_deg, distance)
    if pc is None:
        return torch.ones(len(C), 3, size, size)
    r = point_px // 2
    K = K.clone()
    K[:2, 2] += r  # the canvas is r px wider each side: points just outside the picture still cover its edge
    return _footprint(splat(pc, C, K, size + 2 * r, size + 2 * r), r, size)


def _in_cameras(points: np.ndarray, colors: np.ndarray, azimuths, elevations, size: int, fov_deg: float,
                distance: float):
    """(points (V, N, 3) in each camera's frame, colours (V, N, 3), K (3, 3)) of the viewing-sphere cameras;
    (None, (V,) placeholder, None) for an empty cloud."""
    az = torch.as_tensor(azimuths, dtype=torch.float32).reshape(-1)
    el = torch.as_tensor(elevations, dtype=torch.float32).reshape(-1).expand_as(az)
    V = len(az)
    if len(points) == 0:
        return None, torch.zeros(V), None
    cam = Camera.from_fov(fov_deg, size, az, el, distance)
    P = torch.from_numpy(np.asarray(points, np.float32))[None].expand(V, -1, -1)
    C = torch.from_numpy(np.asarray(colors, np.float32))[None].expand(V, -1, -1)
    return transform_points(cam.pose, P), C, cam.K[0]


def _footprint(s, r: int, size: int) -> torch.Tensor:
    """Each pixel of the (size, size) picture inside splat ``s`` (a canvas ``r`` px wider each side) takes the
    nearest of the points within r px of it, on white. (V, 3, size, size)."""
    V, C, S, _ = s.image.shape
    k = 2 * r + 1
    d = torch.where(s.mask > 0, s.depth.float(), torch.full_like(s.depth, float("inf"), dtype=torch.float32))
    win = F.unfold(d, k)  # (V, k * k, size * size): window row-major, its top-left at the output pixel
    best = win.argmin(1)
    hit = torch.isfinite(win.gather(1, best[:, None])[:, 0])
    y, x = torch.meshgrid(torch.arange(size), torch.arange(size), indexing="ij")
    src = (y.reshape(-1) + best // k) * S + x.reshape(-1) + best % k  # (V, size * size) in the canvas
    img = s.image.reshape(V, C, S * S).gather(2, src[:, None].expand(V, C, -1)).reshape(V, C, size, size)
    m = hit.reshape(V, 1, size, size).to(img.dtype)
    return img * m + (1 - m)


def render_cloud_reference(points: np.ndarray, colors: np.ndarray, azimuths, elevations, size: int = 192,
                           fov_deg: float = 40.0, distance: float = 3.0, point_px: int = 3) -> torch.Tensor:
    """``render_cloud`` by replicating every point at each offset of its footprint (scaled by depth / f, so a
    copy lands whole pixels away) and splatting them all: the slow reference, and the path of even footprints."""
    pc, C, K = _in_cameras(points, colors, azimuths, elevations, size, fov_deg, distance)
    if pc is None:
        return torch.ones(len(C), 3, size, size)
    offs = [(dx, dy) for dx in range(point_px) for dy in range(point_px)]
    shift = torch.tensor(offs, dtype=torch.float32) - (point_px - 1) / 2
    # replicate each point at sub-footprint offsets in the image plane (offset scaled by depth / f)
    z = pc[..., 2:3]
    rep = []
    for dx, dy in shift.tolist():
        q = pc.clone()
        q[..., 0] = q[..., 0] + dx * z[..., 0] / K[0, 0]
        q[..., 1] = q[..., 1] + dy * z[..., 0] / K[1, 1]
        rep.append(q)
    pts = torch.cat(rep, 1)
    cols = C.repeat(1, len(offs), 1)
    s = splat(pts, cols, K, size, size)
    return s.image * s.mask + (1 - s.mask)


def to_pil(img: torch.Tensor) -> Image.Image:
    """(3, H, W) 0..1 -> PIL RGB."""
    return Image.fromarray(np.round(img.clamp(0, 1).permute(1, 2, 0).numpy() * 255).astype(np.uint8))


def contact_sheet(images: torch.Tensor, labels: list[str] | None = None, cols: int = 6, scale: int = 2,
                  highlight: int | None = 0) -> Image.Image:
    """A grid of (N, 3, H, W) images, enlarged ``scale`` x (nearest), optional labels, the input framed."""
    N, _, H, W = images.shape
    if scale != 1:
        images = F.interpolate(images, scale_factor=scale, mode="nearest")
    h, w = H * scale, W * scale
    rows = (N + cols - 1) // cols
    pad, lab = 4, 12 if labels else 0
    sheet = Image.new("RGB", (cols * (w + pad) + pad, rows * (h + pad + lab) + pad), (235, 235, 235))
    draw = ImageDraw.Draw(sheet)
    for i in range(N):
        x = pad + (i % cols) * (w + pad)
        y = pad + (i // cols) * (h + pad + lab)
        sheet.paste(to_pil(images[i]), (x, y + lab))
        if labels:
            draw.text((x + 1, y), labels[i], fill=(40, 40, 40))
        if highlight is not None and i == highlight:
            draw.rectangle([x - 2, y + lab - 2, x + w + 1, y + lab + h + 1], outline=(220, 60, 40), width=2)
    return sheet


def cloud_preview(points: np.ndarray, colors: np.ndarray, azimuths=(0, 60, 120, 180, 240, 300),
                  elevation: float = 20.0, size: int = 192) -> Image.Image:
    imgs = render_cloud(points, colors, azimuths, [elevation] * len(azimuths), size)
    return contact_sheet(imgs, [f"az {a:g}" for a in azimuths], cols=len(azimuths), scale=1, highlight=None)


def turntable_gif(points: np.ndarray, colors: np.ndarray, path: str, frames: int = 36, elevation: float = 20.0,
                  size: int = 192, ms: int = 80) -> None:
    """A looping GIF of the cloud turning once about the vertical axis (headless; written by the caller's stage)."""
    az = np.arange(frames) * 360.0 / frames
    imgs = render_cloud(points, colors, az, [elevation] * frames, size)
    pil = [to_pil(i) for i in imgs]
    pil[0].save(path, save_all=True, append_images=pil[1:], duration=ms, loop=0, optimize=True)


def show(cloud) -> bool:
    """Open Open3D's viewer where a display exists; False (nothing shown) otherwise."""
    import os

    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return False
    import open3d as o3d

    o3d.visualization.draw_geometries([cloud], window_name="pc4novis")
    return True


def photo_mask_pictures(rgb: np.ndarray, mask: np.ndarray, original_size: tuple[int, int]
                        ) -> tuple[Image.Image, Image.Image]:
    """(mask.png, mask_overlay.png) of a photo's mask: the mask (white = object, mode L) at the photo's own
    ``original_size`` (W, H), so it can be given back as ``--mask``, and the photo with the background darkened
    and tinted and the mask's outline drawn, at the size the photo was used (its own up to 3 MP, ``nvs.photo.read.WORK_PIXELS``).
    rgb (H, W, 3) 0..1, mask (H, W) bool. In 8-bit with OpenCV: a 12 MP photo's pair in ~0.1 s."""
    import cv2

    m8 = mask.astype(np.uint8) * 255
    if (m8.shape[1], m8.shape[0]) != tuple(original_size):
        m8 = (cv2.resize(m8, tuple(original_size), interpolation=cv2.INTER_LINEAR) > 127).astype(np.uint8) * 255
    from pc4novis.nvs.photo.read import contiguous_source

    src, k = contiguous_source(rgb)  # the RGBA photo itself where rgb is its view: no 12 MP copy
    im = np.ascontiguousarray(cv2.convertScaleAbs(src, alpha=255.0)[..., :k])  # rounds and saturates
    tint = np.empty_like(im)
    tint[:] = (140, 25, 25)
    out = cv2.copyTo(im, mask.astype(np.uint8), cv2.addWeighted(im, 0.35, tint, 0.65, 0))
    w = max(1, round(max(mask.shape) / 400))  # an outline seen at any size
    edge = cv2.dilate(mask.astype(np.uint8), np.ones((2 * w + 1, 2 * w + 1), np.uint8)).astype(bool) & ~mask
    out[edge] = (25, 242, 76)
    return Image.fromarray(m8, "L"), Image.fromarray(out)
