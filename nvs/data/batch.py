"""Render every mesh of a folder into render folders (``pc4novis render``)."""

from __future__ import annotations

import contextlib
import json
import os
import re
import sys
import time
import zlib
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from ..jobs import RenderOptions, RenderSettings
from ..errors import UserError
from .layout import STRETCH_SEP, clean_stale, is_render_folder, write_index, write_render_folder
from .mesh import MESH_SUFFIXES, canonicalize, load_mesh, repainted, stretched
from .render import render_views


@dataclass
class MeshJob:
    object_id: str
    path: str
    rotation: list | None = None
    meta: dict | None = None
    stretch: tuple | None = None  # per-axis scale of the canonical mesh (shape augmentation), or None
    repaint: list | None = None  # seed of the copy's new albedos (appearance augmentation), or None


def stretch_jobs(jobs: list[MeshJob], stretch: float, copies: int, repaint: bool = False) -> list[MeshJob]:
    """``copies`` stretched copies of every job: each axis scaled by exp(U(-stretch, stretch)), drawn from a
    generator seeded by the object id and the copy's number (the same factors on every machine and rerun);
    ``repaint``: each copy also repainted (``repainted``), seeded the same way; with stretch 0 it is only that."""
    out = []
    for j in jobs:
        for k in range(1, copies + 1):
            seed = [zlib.crc32(j.object_id.encode()), k]
            f = tuple(float(x) for x in np.exp(np.random.default_rng(seed).uniform(-stretch, stretch, 3))) \
                if stretch else None  # repainted only: the shape as it is
            out.append(MeshJob(f"{j.object_id}{STRETCH_SEP}{k}", j.path, j.rotation, j.meta, f,
                               seed + [1] if repaint else None))
    return out


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("_") or "object"


def find_meshes(mesh_dir: str) -> list[MeshJob]:
    """The meshes to render: a ``manifest.json`` (``pc4novis data``) if present, else every mesh file.

    Without a manifest each mesh file below mesh_dir is one object, named by
    its folder when the folder holds only that mesh (ShapeNet's
    ``synset/model/models/model_normalized.obj``), else by its path.
    """
    if not os.path.isdir(mesh_dir):
        raise UserError(f"mesh folder not found: {mesh_dir}")
    manifest = os.path.join(mesh_dir, "manifest.json")
    if os.path.isfile(manifest):
        try:
            with open(manifest) as f:
                entries = json.load(f)["objects"]
            return [MeshJob(e["id"], os.path.join(mesh_dir, e["mesh"]), e.get("model_rotation"),
                            {k: e[k] for k in ("name", "category", "class", "licence") if k in e}) for e in entries]
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise UserError(f"bad manifest {manifest}: {type(exc).__name__}: {exc}")
    found: dict[str, list[str]] = {}
    for root, dirs, files in os.walk(mesh_dir):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        meshes = sorted(f for f in files if f.lower().endswith(MESH_SUFFIXES) and not f.startswith("."))
        if meshes:
            found[root] = meshes
    jobs = []
    for root, meshes in sorted(found.items()):
        rel = os.path.relpath(root, mesh_dir)
        for m in meshes:
            if len(meshes) == 1 and rel != ".":
                oid = rel
            else:
                oid = os.path.splitext(m)[0] if rel == "." else os.path.join(rel, os.path.splitext(m)[0])
            jobs.append(MeshJob(_slug(oid.replace(os.sep, "__")), os.path.join(root, m)))
    return jobs


def render_one(job: MeshJob, out_dir: str, s: RenderSettings) -> tuple[str, int, str | None]:
    """Render one mesh; returns (object_id, views written, warning or None)."""
    try:
        mesh = canonicalize(load_mesh(job.path), rotation=job.rotation, up=s.up, front=s.front)
        if job.stretch is not None:
            mesh = stretched(mesh, job.stretch)
        if job.repaint is not None:
            mesh = repainted(mesh, np.random.default_rng(job.repaint))
        views = render_views(mesh, s.size, s.azimuths, s.elevations, s.fov_deg, s.distance, s.threads,
                             samples=s.samples)
        if not views.alpha.any():
            return job.object_id, 0, f"skipping {job.path}: nothing visible in any view"
        meta = {
            "source_mesh": os.path.abspath(job.path),
            "fov_deg": s.fov_deg,
            "distance": s.distance,
            "normalization": {k: mesh.info[k] for k in ("rotation", "center", "scale")},
            "normalization_formula": "p_object = scale * (rotation @ p_file - center)",
            "symmetry": mesh.info["symmetry"],
            **({"stretch": list(job.stretch)} if job.stretch is not None else {}),
            **({"repainted": True} if job.repaint is not None else {}),
            **({"catalog": job.meta} if job.meta else {}),
        }
        write_render_folder(out_dir, job.object_id, views, meta)
        return job.object_id, len(views.rgb), None
    except UserError as exc:
        return job.object_id, 0, f"skipping {job.path}: {exc}"
    except MemoryError:
        return job.object_id, 0, f"skipping {job.path}: out of memory"
    except Exception as exc:  # a broken file must not stop the batch
        return job.object_id, 0, f"skipping {job.path}: {type(exc).__name__}: {exc}"


def _render_star(args):
    return render_one(*args)


def render_mesh_dir(mesh_dir: str, out_dir: str, settings: RenderSettings, workers: int = 1,
                    overwrite: bool = False, limit: int | None = None, progress: bool = True) -> dict:
    """Render all meshes of mesh_dir into out_dir/OBJECT_ID/.

    Already complete folders are kept unless ``overwrite`` (so a killed run
    resumes). Broken meshes are skipped with one warning line each.

    Returns:
        {"objects": rendered, "skipped": [...warnings], "views": n, "seconds": t, "kept": already there}
    """
    jobs = find_meshes(mesh_dir)
    if limit:
        jobs = jobs[:limit]
    if settings.copies:
        jobs = stretch_jobs(jobs, settings.stretch, settings.copies, settings.repaint)
    if not jobs:
        raise UserError(f"no meshes ({', '.join(MESH_SUFFIXES)}) found in {mesh_dir}")
    os.makedirs(out_dir, exist_ok=True)
    clean_stale(out_dir)
    todo = [j for j in jobs if overwrite or not is_render_folder(os.path.join(out_dir, j.object_id))]
    kept = len(jobs) - len(todo)
    t0 = time.perf_counter()
    warnings, n_views, n_obj = [], 0, 0
    bar = tqdm(total=len(todo), desc="render", unit="obj", disable=not progress, file=sys.stderr)
    args = [(j, out_dir, settings) for j in todo]
    with contextlib.ExitStack() as stack:
        if workers > 1:
            # Each worker ray-casts with one thread; the pool spreads objects over cores.
            settings.threads = 1
            results = stack.enter_context(ProcessPoolExecutor(workers)).map(_render_star, args)
        else:
            results = map(_render_star, args)
        for _oid, n, warn in results:
            n_views += n
            n_obj += n > 0
            if warn:
                warnings.append(warn)
                tqdm.write(f"warning: {warn}", file=sys.stderr)
            bar.update(1)
    bar.close()
    write_index(out_dir)
    return {"objects": n_obj, "kept": kept, "skipped": warnings, "views": n_views,
            "seconds": time.perf_counter() - t0}


def render_meshes(o: RenderOptions, progress: bool = True) -> dict:
    """``render_mesh_dir`` with ``RenderOptions``; an error when nothing could be rendered."""
    res = render_mesh_dir(o.mesh_dir, o.out_dir, o.settings(), workers=o.workers, overwrite=o.overwrite,
                          limit=o.limit, progress=progress)
    if res["objects"] == 0 and res["kept"] == 0:
        raise UserError(f"no mesh in {o.mesh_dir} could be rendered ({len(res['skipped'])} skipped)")
    return res
