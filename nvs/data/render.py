"""Headless CPU renderer on Open3D's RaycastingScene.

One ray per pixel through the pixel centre; colour from the texture (sampled
through the barycentric UVs of the hit), vertex colours or the material
colour, times a fixed Lambertian shading whose lights lie in the object's
symmetry plane x = 0, so a surface point has the same colour from every view
and a mirror-symmetric object is lit mirror-symmetrically.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import open3d as o3d
import torch

from ..conventions import PAPER_AZIMUTHS, PAPER_ELEVATIONS
from ..geometry.camera import DEFAULT_DISTANCE, DEFAULT_FOV_DEG, Camera
from .mesh import MeshData

# Lights in the object frame (x = 0 plane): key from the top-front, fill from the top-back.
_LIGHTS = (
    (np.array([0.0, 0.8, 0.6]), 0.55),
    (np.array([0.0, 0.5, -0.866]), 0.25),
)
_AMBIENT = 0.4
_MIN_CORNER_COS = 0.5  # a corner normal more than ~73 degrees off its face normal is not trusted



@dataclass
class Views:
    """Rendered views. rgb: (N, H, W, 3) float32 0..1, straight colour (1 = white where empty);
    alpha: (N, H, W) float32 coverage 0..1; hit: (N, H, W) bool, the pixel centre sees the object; depth: (N, H, W) float32 z-depth (0 = background);
    normal: (N, H, W, 3) object-frame true surface normals facing the camera;
    K: (3, 3); poses: (N, 4, 4) world-to-camera; azimuths/elevations: (N,) degrees.
    """

    rgb: np.ndarray
    alpha: np.ndarray
    hit: np.ndarray
    depth: np.ndarray
    normal: np.ndarray
    K: np.ndarray
    poses: np.ndarray
    azimuths: np.ndarray
    elevations: np.ndarray


def view_grid(azimuths=PAPER_AZIMUTHS, elevations=PAPER_ELEVATIONS) -> tuple[np.ndarray, np.ndarray]:
    """All (azimuth, elevation) pairs, elevation-major: (N,), (N,) degrees."""
    el, az = np.meshgrid(np.asarray(elevations, float), np.asarray(azimuths, float), indexing="ij")
    return az.reshape(-1), el.reshape(-1)


def _sample_texture(tex: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear, repeating texture lookup. tex: (h, w, 3); uv: (M, 2) with v up."""
    h, w = tex.shape[:2]
    x = (uv[:, 0] % 1.0) * w - 0.5
    y = ((1.0 - uv[:, 1]) % 1.0) * h - 0.5
    x0 = np.floor(x).astype(np.int64)
    y0 = np.floor(y).astype(np.int64)
    fx = (x - x0)[:, None]
    fy = (y - y0)[:, None]
    x0m, x1m = x0 % w, (x0 + 1) % w
    y0m, y1m = y0 % h, (y0 + 1) % h
    top = tex[y0m, x0m] * (1 - fx) + tex[y0m, x1m] * fx
    bot = tex[y1m, x0m] * (1 - fx) + tex[y1m, x1m] * fx
    return top * (1 - fy) + bot * fy


def _mip_pyramid(tex: np.ndarray) -> list[np.ndarray]:
    """Box-filtered levels, each half the size of the one before, down to 1 x 1."""
    levels = [tex]
    while max(levels[-1].shape[:2]) > 1:
        t = levels[-1]
        h, w = t.shape[:2]
        t = t[: h - h % 2 or 1, : w - w % 2 or 1]
        if t.shape[0] >= 2:
            t = 0.5 * (t[0::2] + t[1::2])
        if t.shape[1] >= 2:
            t = 0.5 * (t[:, 0::2] + t[:, 1::2])
        levels.append(t.astype(np.float32))
    return levels


def _sample_mip(levels: list[np.ndarray], uv: np.ndarray, lod: np.ndarray) -> np.ndarray:
    """Trilinear lookup: bilinear in the two mip levels around ``lod`` (M,), blended."""
    lod = np.clip(lod, 0.0, len(levels) - 1)
    lo = np.floor(lod).astype(np.int64)
    frac = (lod - lo)[:, None]
    out = np.zeros((len(uv), 3), np.float64)
    for k in np.unique(lo):
        sel = np.nonzero(lo == k)[0]
        a = _sample_texture(levels[k], uv[sel])
        b = _sample_texture(levels[min(k + 1, len(levels) - 1)], uv[sel])
        out[sel] = a * (1 - frac[sel]) + b * frac[sel]
    return out


class Renderer:
    """Ray-casts one normalised mesh from many cameras.

    Args:
        mesh: MeshData in the canonical object frame.
        threads: Open3D ray-casting threads (0 = all cores).
    """

    def __init__(self, mesh: MeshData, threads: int = 0):
        self.mesh = mesh
        self.threads = threads
        self.scene = o3d.t.geometry.RaycastingScene(nthreads=threads) if _accepts_nthreads() else o3d.t.geometry.RaycastingScene()
        self.scene.add_triangles(
            o3d.core.Tensor(np.ascontiguousarray(mesh.vertices, np.float32)),
            o3d.core.Tensor(np.ascontiguousarray(mesh.faces, np.uint32)),
        )
        self._vc_materials = set(mesh.info.get("vertex_colored_materials", []))
        self._mips = {k: _mip_pyramid(m.texture) for k, m in enumerate(mesh.materials) if m.texture is not None}
        self._texel_density = self._face_texel_density()

    def _face_texel_density(self) -> np.ndarray | None:
        """Texels per object unit along the surface, per face: sqrt(texel area / surface area)."""
        m = self.mesh
        if m.corner_uv is None or not self._mips:
            return None
        tri = m.vertices[m.faces]
        area3 = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        uv = m.corner_uv
        e1, e2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
        area_uv = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
        tex_px = np.array([m.materials[k].texture.shape[0] * m.materials[k].texture.shape[1]
                           if m.materials[k].texture is not None else 0 for k in range(len(m.materials))], float)
        return np.sqrt(area_uv * tex_px[m.face_material] / np.maximum(area3, 1e-20))

    def shade(self, face: np.ndarray, bary: np.ndarray, normal: np.ndarray,
              footprint: np.ndarray | None = None) -> np.ndarray:
        """Albedo times lighting for M hits.

        Args:
            face: (M,); bary: (M, 2) Open3D's (u, v); normal: (M, 3) facing the viewer.
            footprint: (M,) size of the pixel on the surface in object units
                (selects the texture's mip level; None = finest level).
        """
        m = self.mesh
        w = np.stack([1.0 - bary[:, 0] - bary[:, 1], bary[:, 0], bary[:, 1]], 1)
        mat_id = m.face_material[face]
        albedo = np.empty((len(face), 3), np.float32)
        for k, mat in enumerate(m.materials):
            sel = np.nonzero(mat_id == k)[0]
            if sel.size == 0:
                continue
            if k in self._vc_materials and m.corner_color is not None:
                albedo[sel] = (m.corner_color[face[sel]] * w[sel, :, None]).sum(1)
            elif mat.texture is not None and m.corner_uv is not None:
                uv = (m.corner_uv[face[sel]] * w[sel, :, None]).sum(1)
                if footprint is None or self._texel_density is None:
                    albedo[sel] = _sample_texture(mat.texture, uv)
                else:
                    texels = footprint[sel] * self._texel_density[face[sel]]
                    albedo[sel] = _sample_mip(self._mips[k], uv, np.log2(np.maximum(texels, 1e-6)))
            else:
                albedo[sel] = mat.color
        if m.corner_normal is not None:
            # Smooth shading, two-sided and blind to face winding: each corner normal is put on the side
            # of the viewer-facing face normal first (a flipped face's corners would otherwise point away
            # and cancel in the interpolation), corners far from the face normal (normals averaged over
            # faces of mixed winding) fall back to it, and the result faces the viewer.
            cn = m.corner_normal[face]
            d = np.einsum("mkc,mc->mk", cn, normal)
            cn = np.where((d < 0)[..., None], -cn, cn)
            cn = np.where((np.abs(d) < _MIN_CORNER_COS)[..., None], normal[:, None], cn)
            sn = (cn * w[:, :, None]).sum(1)
            sn /= np.maximum(np.linalg.norm(sn, axis=1, keepdims=True), 1e-12)
            normal = sn
        light = np.full(len(face), _AMBIENT)
        for direction, strength in _LIGHTS:
            d = direction / np.linalg.norm(direction)
            light += strength * np.clip(normal @ d, 0.0, None)
        return np.clip(albedo * light[:, None], 0.0, 1.0).astype(np.float32)

    def _cast(self, centres: np.ndarray, dirs: np.ndarray) -> dict:
        """centres: (N, 3); dirs: (N, M, 3) world-frame ray directions -> Open3D answers as numpy."""
        N, M, _ = dirs.shape
        rays = np.empty((N, M, 6), np.float32)
        rays[..., :3] = centres[:, None]
        rays[..., 3:] = dirs
        ans = self.scene.cast_rays(o3d.core.Tensor(rays))
        return {k: ans[k].numpy() for k in ("t_hit", "primitive_ids", "primitive_uvs", "primitive_normals")}

    def _colour(self, ans: dict, dirs: np.ndarray, pixel_angle: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Shaded colour (N, M, 3), hit mask (N, M), viewer-facing normals (N, M, 3).

        pixel_angle: 1 / focal length; a pixel at z-depth z covers z * pixel_angle
        object units facing the camera, more on a slanted surface.
        """
        hit = np.isfinite(ans["t_hit"])
        nrm = ans["primitive_normals"]
        # Two-sided: the normal faces the viewer.
        cos = np.einsum("nmc,nmc->nm", nrm, dirs)
        nrm[cos > 0] *= -1.0
        rgb = np.ones(hit.shape + (3,), np.float32)
        cos_h = np.abs(cos[hit]) / np.linalg.norm(dirs[hit], axis=-1)
        # Isotropic footprint: geometric mean of the ellipse's axes (z p, z p / cos).
        footprint = ans["t_hit"][hit] * pixel_angle / np.sqrt(np.maximum(cos_h, 0.05))
        rgb[hit] = self.shade(ans["primitive_ids"][hit].astype(np.int64), ans["primitive_uvs"][hit], nrm[hit],
                              footprint)
        return rgb, hit, nrm

    def render(self, poses: np.ndarray, K: np.ndarray, height: int, width: int, samples: int = 1) -> dict:
        """Ray-cast N views. poses: (N, 4, 4) world-to-camera; K: (3, 3).

        Depth, mask and normals come from one ray through each pixel centre;
        colour and alpha average ``samples`` x ``samples`` sub-pixel rays
        (anti-aliasing: textures far finer than a pixel would otherwise make
        colours flicker between neighbouring pixels and views).

        Returns dict of rgb (N,H,W,3) (straight, not premultiplied; white where
        nothing is hit), alpha (N,H,W) coverage 0..1, hit (N,H,W) bool (centre
        ray), depth (N,H,W), normal (N,H,W,3).
        """
        poses = np.asarray(poses, np.float64)
        N = len(poses)
        Kinv = np.linalg.inv(K)
        R = poses[:, :3, :3]
        centres = -np.einsum("nji,nj->ni", R, poses[:, :3, 3])
        v, u = np.meshgrid(np.arange(height, dtype=np.float64), np.arange(width, dtype=np.float64), indexing="ij")

        def world_dirs(du: float, dv: float) -> np.ndarray:
            pix = np.stack([u + du, v + dv, np.ones_like(u)], -1).reshape(-1, 3)
            cam = pix @ Kinv.T  # z component 1: t_hit is z-depth
            return np.matmul(cam[None], R).astype(np.float32)  # (N, HW, 3) = R^T d per view

        d0 = world_dirs(0.0, 0.0)
        ans = self._cast(centres, d0)
        rgb_c, hit, nrm = self._colour(ans, d0, 1.0 / K[0, 0])
        depth = np.where(hit, ans["t_hit"], 0.0).astype(np.float32)
        normal = np.where(hit[..., None], nrm, 0.0).astype(np.float32)
        if samples <= 1:
            rgb, alpha = rgb_c, hit.astype(np.float32)
        else:
            offs = (np.arange(samples) + 0.5) / samples - 0.5
            acc = np.zeros_like(rgb_c)
            cov = np.zeros(hit.shape, np.float32)
            for dv in offs:
                for du in offs:
                    d = world_dirs(du, dv)
                    c, h, _ = self._colour(self._cast(centres, d), d, 1.0 / (K[0, 0] * samples))
                    acc += c * h[..., None]
                    cov += h
            alpha = cov / samples**2
            rgb = np.where(cov[..., None] > 0, acc / np.maximum(cov, 1)[..., None], 1.0).astype(np.float32)
        shape = (N, height, width)
        return {"rgb": rgb.reshape(shape + (3,)), "alpha": alpha.reshape(shape), "hit": hit.reshape(shape),
                "depth": depth.reshape(shape), "normal": normal.reshape(shape + (3,))}


@functools.lru_cache(maxsize=1)
def _accepts_nthreads() -> bool:
    try:
        o3d.t.geometry.RaycastingScene(nthreads=1)
        return True
    except TypeError:
        return False


def render_views(mesh: MeshData, size: int = 256, azimuths=PAPER_AZIMUTHS, elevations=PAPER_ELEVATIONS,
                 fov_deg: float = DEFAULT_FOV_DEG, distance: float = DEFAULT_DISTANCE, threads: int = 0,
                 chunk: int = 18, samples: int = 1) -> Views:
    """Render the view grid of a canonical mesh (elevation-major order)."""
    az, el = view_grid(azimuths, elevations)
    cam = Camera.from_fov(fov_deg, size, torch.tensor(az), torch.tensor(el), distance, dtype=torch.float64)
    K, poses = cam.K[0].numpy(), cam.pose.numpy()
    r = Renderer(mesh, threads)
    parts = [r.render(poses[i:i + chunk], K, size, size, samples) for i in range(0, len(poses), chunk)]
    out = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return Views(out["rgb"], out["alpha"], out["hit"], out["depth"], out["normal"], K, poses, az, el)
