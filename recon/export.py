"""Writing clouds and meshes atomically (temp file in the same folder + rename).

Open3D writes PLY clouds; trimesh writes meshes as PLY, OBJ (vertex colours
as ``v x y z r g b``) or GLB (COLOR_0).
"""

from __future__ import annotations

import os

import numpy as np
import open3d as o3d

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.export import atomic_path

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)  # Open3D's C++ warnings are noise here

MESH_FORMATS = ("ply", "obj", "glb")


def save_cloud(cloud: o3d.geometry.PointCloud, path: str) -> None:
    ext = os.path.splitext(path)[1].lower()
    if ext == ".ply":
        with atomic_path(path) as tmp:
            if not o3d.io.write_point_cloud(tmp, cloud, write_ascii=False):
                raise UserError(f"Open3D could not write {path}")
    elif ext in (".glb", ".obj"):
        import trimesh  # here, not at import: a run that writes no mesh does not pay for it (issue 59)

        pts = trimesh.PointCloud(np.asarray(cloud.points),
                                 colors=(np.asarray(cloud.colors) * 255).astype(np.uint8) if cloud.has_colors() else None)
        with atomic_path(path) as tmp:
            pts.export(tmp, file_type=ext[1:])
    else:
        raise UserError(f"cannot write a point cloud as {ext or 'no extension'} (use .ply, .glb or .obj)")


def load_cloud(path: str) -> o3d.geometry.PointCloud:
    """Read a point cloud (PLY / PCD / XYZ via Open3D); a clear error for anything unreadable."""
    if not os.path.isfile(path):
        raise UserError(f"point cloud not found: {path}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".ply", ".pcd", ".xyz", ".xyzn", ".xyzrgb", ".pts"):
        raise UserError(f"cannot read a point cloud from {ext or 'a file without extension'} (use .ply or .pcd)")
    with open(path, "rb") as f:
        head = f.read(3)
    if ext == ".ply" and head != b"ply":
        raise UserError(f"{path} is not a PLY file")
    cloud = o3d.io.read_point_cloud(path)
    pts = np.asarray(cloud.points)
    if len(pts) and not np.isfinite(pts).all():
        raise UserError(f"{path} has non-finite coordinates")
    return cloud


def save_mesh(mesh, path: str) -> None:
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in MESH_FORMATS:
        raise UserError(f"cannot write a mesh as .{ext} (use {', '.join('.' + f for f in MESH_FORMATS)})")
    with atomic_path(path) as tmp:
        mesh.export(tmp, file_type=ext)
