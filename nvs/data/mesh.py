"""Load textured meshes into flat arrays, normalise them, put them in the canonical frame.

Canonical object frame (docs/camera.md): y up, front toward +z, left-right
symmetry plane x = 0, bounding-box centre at the origin, bounding-box
half-diagonal 1.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np
import trimesh

from ..errors import UserError

MESH_SUFFIXES = (".obj", ".glb", ".gltf", ".ply", ".off", ".stl")

# Where the file's up / front axes point, as rotations into (y up, +z front).
_UP = {"y": np.eye(3), "z": np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float), "-y": np.diag([1.0, -1.0, -1.0])}
_FRONT = {"+z": 0.0, "-z": 180.0, "+x": -90.0, "-x": 90.0}


@dataclass
class Material:
    """Diffuse colour (RGB 0..1) and an optional texture (H, W, 3) float32 0..1."""

    color: np.ndarray
    texture: np.ndarray | None = None


@dataclass
class MeshData:
    """A triangle soup ready to render.

    vertices: (V, 3) float64; faces: (F, 3) int64.
    face_material: (F,) index into materials.
    corner_uv: (F, 3, 2) texture coordinates per face corner, or None.
    corner_color: (F, 3, 3) per-corner colours 0..1 (vertex colours), or None.
    corner_normal: (F, 3, 3) shading normals per corner (the file's, else
        trimesh's area-weighted vertex normals), or None for flat shading.
    """

    vertices: np.ndarray
    faces: np.ndarray
    face_material: np.ndarray
    materials: list[Material]
    corner_uv: np.ndarray | None = None
    corner_color: np.ndarray | None = None
    corner_normal: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    def transformed(self, R: np.ndarray, t: np.ndarray | None = None, s: float = 1.0) -> "MeshData":
        v = s * (self.vertices @ np.asarray(R, float).T)
        if t is not None:
            v = v + t
        R = np.asarray(R, float)
        flip = np.linalg.det(R) <= 0  # a reflection: keep faces' winding consistent

        def corners(a):
            return None if a is None else (a[:, ::-1].copy() if flip else a)

        faces = self.faces[:, ::-1].copy() if flip else self.faces
        cn = None if self.corner_normal is None else corners(self.corner_normal) @ R.T
        return MeshData(v, faces, self.face_material, self.materials, corners(self.corner_uv),
                        corners(self.corner_color), cn, dict(self.info))


def _image_to_float(img) -> np.ndarray | None:
    if img is None:
        return None
    arr = np.asarray(img.convert("RGB"), dtype=np.float32) / 255.0
    return arr if arr.size else None


def _material_of(visual) -> tuple[Material, np.ndarray | None, np.ndarray | None]:
    """Material, per-vertex UVs and per-vertex colours of one trimesh visual."""
    kind = getattr(visual, "kind", None)
    if kind == "vertex" or kind == "face":
        vc = np.asarray(visual.vertex_colors, dtype=np.float32)[:, :3] / 255.0
        return Material(np.array([0.8, 0.8, 0.8], np.float32)), None, vc
    mat = getattr(visual, "material", None)
    uv = getattr(visual, "uv", None)
    color = np.array([0.8, 0.8, 0.8], np.float32)
    tex = None
    if mat is not None:
        if isinstance(mat, trimesh.visual.material.PBRMaterial):
            if mat.baseColorFactor is not None:
                color = np.asarray(mat.baseColorFactor, np.float32)[:3] / (255.0 if np.max(mat.baseColorFactor) > 1 else 1.0)
            tex = _image_to_float(mat.baseColorTexture)
        else:
            diffuse = getattr(mat, "diffuse", None)
            if diffuse is not None:
                color = np.asarray(diffuse, np.float32)[:3] / 255.0
            tex = _image_to_float(getattr(mat, "image", None))
    if tex is not None and uv is None:
        tex = None
    if tex is not None and color.max() <= 0.0:
        color = np.ones(3, np.float32)
    return Material(color, tex), (np.asarray(uv, np.float64) if tex is not None else None), None


def load_mesh(path: str) -> MeshData:
    """Read OBJ (+MTL, image textures), GLB/GLTF, PLY (vertex colours), OFF, STL.

    Raises:
        UserError: missing, empty or unreadable files, meshes without triangles.
    """
    if not os.path.isfile(path):
        raise UserError(f"mesh not found: {path}")
    if os.path.getsize(path) == 0:
        raise UserError(f"mesh file is empty: {path}")
    try:
        scene = trimesh.load(path, force="scene", process=False)
    except Exception as exc:  # trimesh raises many types on corrupt input
        raise UserError(f"cannot read mesh {path}: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
    verts, faces, fmat, uvs, ccs, cns, materials = [], [], [], [], [], [], []
    offset = 0
    any_uv = any_cc = False
    try:
        geoms = scene.dump(concatenate=False) if hasattr(scene, "dump") else [scene]
    except Exception as exc:
        raise UserError(f"cannot read mesh {path}: {type(exc).__name__}")
    for g in geoms:
        if not isinstance(g, trimesh.Trimesh) or len(g.faces) == 0:
            continue
        mat, uv, vc = _material_of(g.visual)
        f = np.asarray(g.faces, np.int64)
        v = np.asarray(g.vertices, np.float64)
        if not np.all(np.isfinite(v)):
            continue
        materials.append(mat)
        verts.append(v)
        faces.append(f + offset)
        fmat.append(np.full(len(f), len(materials) - 1, np.int64))
        uvs.append(uv[f] if uv is not None and len(uv) == len(v) else None)
        ccs.append(vc[f] if vc is not None and len(vc) == len(v) else None)
        try:
            vn = np.asarray(g.vertex_normals, np.float64)
            cns.append(vn[f] if vn.shape == v.shape and np.all(np.isfinite(vn)) else None)
        except Exception:
            cns.append(None)
        any_uv |= uvs[-1] is not None
        any_cc |= ccs[-1] is not None
        offset += len(v)
    if not faces:
        raise UserError(f"mesh has no triangles: {path}")
    F_ = sum(len(f) for f in faces)
    corner_uv = None
    if any_uv:
        corner_uv = np.concatenate([u if u is not None else np.zeros((len(f), 3, 2)) for u, f in zip(uvs, faces)])
    corner_color = None
    if any_cc:
        corner_color = np.concatenate([
            c if c is not None else np.broadcast_to(materials[i].color, (len(f), 3, 3)).astype(np.float32)
            for i, (c, f) in enumerate(zip(ccs, faces))
        ]).astype(np.float32)
        # Faces with vertex colours use them; mark their materials as "vertex".
    corner_normal = None
    if all(c is not None for c in cns):
        corner_normal = np.concatenate(cns).astype(np.float32)
    mesh = MeshData(np.concatenate(verts), np.concatenate(faces), np.concatenate(fmat), materials,
                    corner_uv, corner_color, corner_normal, {"source": os.path.abspath(path), "faces": int(F_)})
    mesh.info["vertex_colored_materials"] = [i for i, c in enumerate(ccs) if c is not None]
    return mesh


def axis_rotation(up: str = "y", front: str = "+z") -> np.ndarray:
    """Rotation taking a file's (up, front) axes to the canonical (y up, +z front)."""
    if up not in _UP:
        raise UserError(f"unknown up axis {up!r}; choose one of {', '.join(_UP)}")
    if front not in _FRONT:
        raise UserError(f"unknown front axis {front!r}; choose one of {', '.join(_FRONT)}")
    return yaw_matrix(_FRONT[front]) @ _UP[up]


def yaw_matrix(deg: float) -> np.ndarray:
    """Rotation about +y by ``deg`` (counter-clockwise seen from above)."""
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def normalisation(vertices: np.ndarray) -> tuple[np.ndarray, float]:
    """Bounding-box centre and the scale that makes the half-diagonal 1."""
    lo, hi = vertices.min(0), vertices.max(0)
    centre = (lo + hi) / 2.0
    half_diag = float(np.linalg.norm(hi - lo) / 2.0)
    if not half_diag > 0:
        raise UserError("mesh is degenerate (zero-size bounding box)")
    return centre, 1.0 / half_diag


def stretched(mesh: MeshData, factors) -> MeshData:
    """A canonical mesh scaled by ``factors`` (3,) along x, y, z, then re-centred and re-scaled to half-diagonal 1.

    Shape augmentation for training renders (``pc4novis render --stretch``): a chair made wider, taller or deeper
    is another plausible chair, and an axis-aligned scale keeps the x = 0 mirror plane. Shading normals transform
    by the inverse scale. ``info``'s rotation / center / scale are updated so that the render folder's formula
    ``p_object = scale * (rotation @ p_file - center)`` still maps the file onto these vertices (``rotation`` is
    then a general linear map), and ``info["stretch"]`` records the factors.
    """
    S = np.asarray(factors, float).reshape(3)
    if not (S > 0).all():
        raise UserError(f"stretch factors must be positive, got {S.tolist()}")
    v = mesh.vertices * S
    c2, s2 = normalisation(v)
    cn = None
    if mesh.corner_normal is not None:
        cn = mesh.corner_normal / S
        cn = cn / np.maximum(np.linalg.norm(cn, axis=-1, keepdims=True), 1e-12)
    info = dict(mesh.info)
    if {"rotation", "center", "scale"} <= info.keys():
        s1 = float(info["scale"])
        info.update(rotation=(S[:, None] * np.asarray(info["rotation"], float)).tolist(),
                    center=(S * np.asarray(info["center"], float) + c2 / s1).tolist(), scale=s1 * s2)
    info["stretch"] = S.tolist()
    return MeshData((v - c2) * s2, mesh.faces, mesh.face_material, mesh.materials, mesh.corner_uv,
                    mesh.corner_color, cn, info)


def repainted(mesh: MeshData, rng) -> MeshData:
    """The mesh with every material given a new random albedo: a flat colour, or (where the mesh has texture
    coordinates, half the time) a procedural texture (``nvs.data.backgrounds.random_background``: stripes,
    checkers, noise, blobs ...); vertex colours are dropped. Appearance augmentation for training renders
    (``pc4novis render --repaint``): the depth network sees the same shapes in colours their files never had,
    so it cannot lean on a known object's texture (training objects' depth is much better than unseen ones').
    Geometry and shading normals are unchanged; ``info`` gains ``repainted``. ``rng``: a numpy Generator."""
    from .backgrounds import random_background

    mats = []
    for _ in range(max(1, len(mesh.materials))):  # a mesh without materials gets one
        colour = rng.uniform(0.05, 1.0, 3).astype(np.float32)
        textured = mesh.corner_uv is not None and rng.random() < 0.5
        mats.append(Material(colour, random_background(rng, 64, 64).astype(np.float32) if textured else None))
    fm = mesh.face_material if mesh.materials else np.zeros(len(mesh.faces), np.int64)
    return MeshData(mesh.vertices, mesh.faces, fm, mats, mesh.corner_uv, None, mesh.corner_normal,
                    dict(mesh.info, repainted=True))


def sample_surface(mesh: MeshData, n: int = 4000, seed: int = 0) -> np.ndarray:
    """Area-weighted random points on the surface: (n, 3)."""
    return sample_triangles(mesh.vertices, mesh.faces, n, seed)


def sample_triangles(vertices: np.ndarray, faces: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    """Area-weighted random points on a triangle mesh given as arrays: (n, 3) (trimesh's ``sample_surface``,
    seeded; the one surface sampler of the package). A mesh without area: its first n vertex slots."""
    import trimesh

    tri = vertices[faces]
    if len(faces) == 0 or not np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).any():
        return tri.reshape(-1, 3)[:n]
    mesh = trimesh.Trimesh(vertices, faces, process=False, validate=False)
    return np.asarray(trimesh.sample.sample_surface(mesh, n, seed=seed)[0])


def mirror_error(points: np.ndarray, yaw_deg: float, tree=None) -> float:
    """Mean distance from mirrored points to the cloud, for the vertical plane at ``yaw_deg``.

    The plane contains the y axis and has normal (cos yaw, 0, -sin yaw), i.e.
    it is the plane x = 0 turned by yaw about +y.
    """
    from scipy.spatial import cKDTree

    tree = tree or cKDTree(points)
    a = math.radians(yaw_deg)
    n = np.array([math.cos(a), 0.0, -math.sin(a)])
    mirrored = points - 2.0 * np.outer(points @ n, n)
    d, _ = tree.query(mirrored)
    return float(d.mean())


def detect_symmetry_yaw(mesh: MeshData, search_deg: float = 45.0, n_points: int = 4000, seed: int = 0) -> dict:
    """Find the vertical mirror plane that best maps the (normalised) mesh onto itself.

    Searches yaw in [-search_deg, search_deg) around the current x = 0 plane:
    2 degree steps, then 0.25 degree refinement.

    Returns:
        {"yaw_deg": best yaw, "error": mean mirror distance there,
         "error_at_zero": the same for x = 0} (distances in object units).
    """
    from scipy.spatial import cKDTree

    pts = sample_surface(mesh, n_points, seed)
    pts = pts - pts.mean(0) * np.array([1.0, 0.0, 1.0])  # plane through the vertical axis of the cloud
    tree = cKDTree(pts)
    coarse = np.arange(-search_deg, search_deg, 2.0)
    errs = [mirror_error(pts, a, tree) for a in coarse]
    best = float(coarse[int(np.argmin(errs))])
    fine = np.arange(best - 2.0, best + 2.0 + 1e-9, 0.25)
    ferrs = [mirror_error(pts, a, tree) for a in fine]
    i = int(np.argmin(ferrs))
    return {"yaw_deg": float(fine[i]), "error": float(ferrs[i]), "error_at_zero": mirror_error(pts, 0.0, tree)}


def canonicalize(mesh: MeshData, rotation: np.ndarray | None = None, up: str = "y", front: str = "+z",
                 align_symmetry: bool | None = None) -> MeshData:
    """Rotate into the canonical frame, centre, scale to half-diagonal 1.

    Args:
        rotation: 3x3 model rotation from a catalogue (Sweet Home 3D's
            ``modelRotation``, row-major); when given it defines the frame and
            the symmetry plane is only measured, not changed.
        up, front: the file's axes when no rotation is given.
        align_symmetry: turn the mesh about y so its detected mirror plane
            becomes x = 0 (default: only when no catalogue rotation is given).
    Returns:
        MeshData whose ``info`` records rotation, centre, scale and symmetry.
    """
    R = np.asarray(rotation, float).reshape(3, 3) if rotation is not None else axis_rotation(up, front)
    if align_symmetry is None:
        align_symmetry = rotation is None

    def place(R):
        v = mesh.vertices @ R.T
        c, s = normalisation(v)
        return mesh.transformed(R, -c * s, s), c, s

    m, centre, scale = place(R)
    sym = detect_symmetry_yaw(m)
    applied = 0.0
    # Turn only when it clearly helps: nearly round objects have no preferred plane.
    if align_symmetry and abs(sym["yaw_deg"]) > 0.5 and sym["error"] < 0.8 * sym["error_at_zero"]:
        applied = sym["yaw_deg"]
        R = yaw_matrix(-applied) @ R
        m, centre, scale = place(R)
    # p_canonical = scale * (R @ p_file - center)
    m.info.update({
        "rotation": R.tolist(),
        "center": centre.tolist(),
        "scale": float(scale),
        "symmetry": {**sym, "applied_yaw_deg": applied, "plane_normal": [1.0, 0.0, 0.0]},
    })
    return m
