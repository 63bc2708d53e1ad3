"""Meshing a coloured, oriented point cloud: Open3D Poisson (density-trimmed), PyMeshLab screened
Poisson, Open3D ball pivoting. Vertex colours are carried over."""

from __future__ import annotations

import os

import numpy as np
import open3d as o3d
import trimesh
from scipy.spatial import cKDTree

from pc4novis.nvs.errors import UserError

from .checks import check_cloud, native_message, native_output
from .jobs import MeshingJob

# PoissonRecon prints "Found bad data" warnings for duplicate points; they are harmless here.
o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

MIN_POINTS = 10


def _check(cloud: o3d.geometry.PointCloud, allow_planar: bool = False) -> None:
    check_cloud(np.asarray(cloud.points), min_points=MIN_POINTS, allow_planar=allow_planar)
    if cloud.has_normals() and not np.isfinite(np.asarray(cloud.normals)).all():
        raise UserError("the cloud has non-finite normals (NaN or infinite)")
    if not cloud.has_normals():
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(20))
        cloud.orient_normals_towards_camera_location(cloud.get_center())
        cloud.normals = o3d.utility.Vector3dVector(-np.asarray(cloud.normals))


def point_spacing(cloud: o3d.geometry.PointCloud) -> float:
    """Median nearest-neighbour distance."""
    return float(np.median(np.asarray(cloud.compute_nearest_neighbor_distance())))


def _to_trimesh(v: np.ndarray, f: np.ndarray, cloud: o3d.geometry.PointCloud, tree: cKDTree | None = None
                ) -> trimesh.Trimesh:
    """trimesh with vertex colours taken from the nearest cloud point (meshers may move or add vertices);
    ``tree``: the cloud's k-d tree where the mesher has one."""
    m = trimesh.Trimesh(vertices=v, faces=f, process=False)
    if cloud.has_colors() and len(v):
        _, j = (tree or cKDTree(np.asarray(cloud.points))).query(v, workers=-1)
        c = np.asarray(cloud.colors)[j]
        m.visual.vertex_colors = np.concatenate([np.round(c * 255), np.full((len(c), 1), 255)], 1).astype(np.uint8)
    return m


def component_labels(m: trimesh.Trimesh) -> np.ndarray:
    """Each face's component (faces joined through shared edges, as trimesh's ``split``), (F,) int: trimesh's
    ``graph.connected_component_labels`` over the face adjacency (``split`` itself builds every component as a
    mesh: 6-9 s on a 300 000-face Poisson mesh, this 0.2 s)."""
    return trimesh.graph.connected_component_labels(m.face_adjacency, node_count=len(m.faces))


def _largest_component(m: trimesh.Trimesh) -> trimesh.Trimesh:
    """The component (``component_labels``) with the most faces."""
    if len(m.faces) == 0:
        return m
    label = component_labels(m)
    if label.max() == 0:
        return m
    m.update_faces(label == np.bincount(label).argmax())
    m.remove_unreferenced_vertices()
    return m


def _trim_to_cloud(m: trimesh.Trimesh, cloud: o3d.geometry.PointCloud, max_dist: float) -> trimesh.Trimesh:
    """Drop faces whose centre is farther than ``max_dist`` from every cloud point (Poisson balloons)."""
    d, _ = cKDTree(np.asarray(cloud.points)).query(m.triangles_center)
    keep = d <= max_dist
    m.update_faces(keep)
    m.remove_unreferenced_vertices()
    return m


# Poisson's octree depth: 7 is 3x faster with 1/5 of the faces, and F@1 % / F@2 % of the mesh .010 / .007 lower on
# validation objects (bench/bench_mesh_depth.py, docs/experiment-log.md): 8 stays, --octree-depth 7 for speed
OCTREE_DEPTH = 8


def poisson(cloud: o3d.geometry.PointCloud, octree_depth: int = OCTREE_DEPTH, density_quantile: float = 0.05,
            trim_factor: float = 3.0) -> trimesh.Trimesh:
    """Open3D screened Poisson at ``octree_depth``, then trimming: low-density vertices (the ``density_quantile``
    least supported), faces far from the cloud (> trim_factor x point spacing), all but the largest component."""
    _check(cloud)
    with native_output():  # PoissonRecon's "Found bad data" warnings for duplicate points
        mesh, dens = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(cloud, depth=octree_depth,
                                                                                 linear_fit=True)
    dens = np.asarray(dens)
    if len(dens):
        mesh.remove_vertices_by_mask(dens < np.quantile(dens, density_quantile))
    m = _to_trimesh(np.asarray(mesh.vertices), np.asarray(mesh.triangles), cloud)
    m = _trim_to_cloud(m, cloud, trim_factor * point_spacing(cloud))
    return _largest_component(m)


def screened_poisson(cloud: o3d.geometry.PointCloud, octree_depth: int = OCTREE_DEPTH,
                     trim_factor: float = 3.0) -> trimesh.Trimesh:
    """PyMeshLab's screened Poisson (``generate_surface_reconstruction_screened_poisson``), trimmed as ``poisson``."""
    import pymeshlab

    _check(cloud)
    ms = pymeshlab.MeshSet()
    pts = np.asarray(cloud.points, np.float64)
    cols = np.asarray(cloud.colors) if cloud.has_colors() else np.ones_like(pts)
    vc = np.concatenate([cols, np.ones((len(pts), 1))], 1)
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=pts, v_normals_matrix=np.asarray(cloud.normals, np.float64),
                               v_color_matrix=vc))
    try:
        with native_output():
            ms.generate_surface_reconstruction_screened_poisson(depth=octree_depth, preclean=True)
    except pymeshlab.PyMeshLabException as exc:
        raise UserError(f"screened-poisson meshing failed: {native_message(exc)}")
    out = ms.current_mesh()
    m = _to_trimesh(out.vertex_matrix(), out.face_matrix(), cloud)
    m = _trim_to_cloud(m, cloud, trim_factor * point_spacing(cloud))
    return _largest_component(m)


def ball_pivoting(cloud: o3d.geometry.PointCloud, radii_factors=(1.0, 2.0, 4.0)) -> trimesh.Trimesh:
    """Open3D ball pivoting with radii = factors x the median point spacing."""
    _check(cloud, allow_planar=True)
    s = point_spacing(cloud)
    radii = o3d.utility.DoubleVector([f * s for f in radii_factors])
    with native_output():  # Open3D's own warnings, colour codes and all
        mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(cloud, radii)
    return _to_trimesh(np.asarray(mesh.vertices), np.asarray(mesh.triangles), cloud)


def tsdf(cloud: o3d.geometry.PointCloud, fusion=None, voxel: float | None = None) -> trimesh.Trimesh:
    """The surface of the views' TSDF volume, the one the cloud was extracted from (``recon.fusion.tsdf_mesh``,
    marching cubes), without the vertices that have no cloud point within a voxel (what the silhouettes carved
    from the cloud), coloured from the nearest cloud point. ``fusion``: the ``FusionInput`` of the run that made
    ``cloud`` (``reconstruct`` and ``fuse`` pass it), ``voxel``: its voxel. Why: the volume already holds the
    surface; Poisson rebuilds one from the points at 5x the time for the same F-score (docs/experiment-log.md)."""
    from .fusion import tsdf_mesh

    if fusion is None or voxel is None:
        raise UserError("tsdf meshing needs the views the cloud was fused from: use it with reconstruct or fuse "
                        "(--mesh tsdf); for a cloud file choose poisson, screened-poisson or ball-pivoting")
    _check(cloud)
    mesh = tsdf_mesh(fusion, voxel)
    tree = cKDTree(np.asarray(cloud.points))
    if len(mesh.vertices):
        d, _ = tree.query(np.asarray(mesh.vertices), distance_upper_bound=voxel, workers=-1)
        mesh.remove_vertices_by_mask(~np.isfinite(d))
    return _to_trimesh(np.asarray(mesh.vertices), np.asarray(mesh.triangles), cloud, tree)


# name -> method (cloud -> trimesh); the CLI's --mesh / --method choices, the API and the web app read this dict.
# A method that takes ``fusion`` and ``voxel`` gets the views the cloud came from (``mesh_cloud``).
MESH_METHODS = {"poisson": poisson, "screened-poisson": screened_poisson, "ball-pivoting": ball_pivoting,
                "tsdf": tsdf}


def _takes(method: str) -> set[str]:
    """The keyword arguments the registered meshing ``method`` takes."""
    import inspect

    return set(inspect.signature(MESH_METHODS[method]).parameters)


def uses_octree(method: str) -> bool:
    """Whether the registered meshing ``method`` builds an octree (takes ``octree_depth``: the Poisson ones)."""
    return method in MESH_METHODS and "octree_depth" in _takes(method)


def mesh_cloud(cloud: o3d.geometry.PointCloud, method: str = "poisson", octree_depth: int = OCTREE_DEPTH,
               fusion=None, voxel: float | None = None, **kw) -> trimesh.Trimesh:
    """The registered meshing ``method`` on ``cloud`` (``octree_depth``: for the methods that build an octree, the
    Poisson ones; ``fusion``, ``voxel``: the views the cloud was fused from, for the methods that mesh their volume);
    one clean error line when it fails or makes nothing."""
    if method not in MESH_METHODS:
        raise UserError(f"unknown meshing method {method!r}; choose one of {', '.join(MESH_METHODS)}")
    fn, params = MESH_METHODS[method], _takes(method)
    for name, value in (("octree_depth", octree_depth), ("fusion", fusion), ("voxel", voxel)):
        if name in params:
            kw[name] = value
    try:
        m = fn(cloud, **kw)
    except RuntimeError as exc:  # Open3D / PyMeshLab: one clean line, no colour codes
        raise UserError(f"{method} meshing failed: {native_message(exc)}")
    if len(m.faces) == 0:
        raise UserError(f"{method} produced an empty mesh from {len(cloud.points)} points")
    return m


def mesh_report(m: trimesh.Trimesh, cloud: o3d.geometry.PointCloud, n: int = 20000) -> dict:
    """Components, watertightness and the mean distance mesh surface -> cloud (a balloon shows up here)."""
    pts = np.asarray(cloud.points)
    diag = float(np.linalg.norm(pts.max(0) - pts.min(0)))
    samples, _ = trimesh.sample.sample_surface(m, n, seed=0)
    d, _ = cKDTree(pts).query(samples)
    return {"vertices": int(len(m.vertices)), "faces": int(len(m.faces)),
            "components": int(component_labels(m).max() + 1) if len(m.faces) else 0,
            "watertight": bool(m.is_watertight),
            "surface_to_cloud_mean": float(d.mean()), "surface_to_cloud_mean_rel": float(d.mean() / diag),
            "diagonal": diag}


def write_mesh(job: MeshingJob) -> dict:
    """Mesh ``job.cloud`` by ``job.method``, write the mesh and viewer.html beside it; ``mesh_report``'s figures."""
    from .export import load_cloud, save_mesh
    from .viewer import write_viewer

    cloud = load_cloud(job.cloud)
    m = mesh_cloud(cloud, job.method, octree_depth=job.octree_depth)
    save_mesh(m, job.output)
    r = mesh_report(m, cloud)
    page = os.path.join(os.path.dirname(os.path.abspath(job.output)), "viewer.html")
    write_viewer(page, np.asarray(cloud.points), np.asarray(cloud.colors) if cloud.has_colors() else None, m,
                 title=f"pc4novis: {os.path.basename(job.output)}", show="mesh",
                 info=f"{os.path.basename(job.cloud)}: {len(cloud.points)} points; "
                      f"{os.path.basename(job.output)}: {r['faces']} faces")
    return r
