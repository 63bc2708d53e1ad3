"""Import Sweet Home 3D's own default catalogue (Debian ``sweethome3d``, GPL-2+) as a mesh source (issue 58).

The program's jar holds ``com/eteks/sweethome3d/io/DefaultFurnitureCatalog.properties`` (the same ``key#N``
format as the furniture catalogues, ``nvs.data.sweethome3d``) and the models it names, mostly OBJ files in
``io/resources/`` whose ``usemtl`` names (amber, flblonde, …) refer to no MTL file: Sweet Home 3D colours them
from a default material library compiled into its OBJ loader (``j3d/OBJLoader.class``). That library is read
out of the class file and written beside each such OBJ as ``default.mtl``, so the meshes keep their colours.

Output as ``pc4novis data SOURCE`` (``nvs.data.sources``): one folder per model with its files and LICENSE.txt,
manifest.json with a class each (seating, table, vehicle, other), duplicates and broken meshes dropped with a
count. Doors, windows and the bare light sources (a point of light, no object) are left out.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from typing import ClassVar

from .. import options as O
from ..errors import UserError

DEB_PACKAGE = "sweethome3d"
SYSTEM_JAR = "/usr/share/sweethome3d/sweethome3d.jar"
CATALOG = "com/eteks/sweethome3d/io/DefaultFurnitureCatalog.properties"
LOADER = "com/eteks/sweethome3d/j3d/OBJLoader.class"
LICENCE = "GPL-2.0-or-later"
ORIGIN = "Emmanuel Puybaret, eTeks (Sweet Home 3D's default catalogue, Debian package sweethome3d)"


@dataclass
class DefaultCatalogOptions:
    """``pc4novis data sweethome3d-default``: Sweet Home 3D's own catalogue (Debian sweethome3d, GPL-2+)."""

    EXAMPLES: ClassVar[str] = ('pc4novis data sweethome3d-default data/sh3d-default\n'
                               'pc4novis render data/sh3d-default data/r64-sh3d-default --size 64')

    out_dir: str = O.option(help="output folder (one sub-folder per model, manifest.json)", positional=True)
    deb: str | None = O.option(None, "a downloaded sweethome3d .deb or its sweethome3d.jar (default: the installed "
                                     "program's jar, else 'apt-get download sweethome3d')")


def default_materials(loader_class: bytes) -> str:
    """The MTL text of the default material library inside Sweet Home 3D's OBJLoader class file: every
    ``newmtl`` block (its Ka / Kd / Ks / d / Ns / illum lines) among the class's string constants."""
    text = loader_class.decode("latin-1")
    blocks = re.findall(r"newmtl [^\s\x00]+\n(?:(?:Ka|Kd|Ks|Ns|Tr|d|illum|sharpness)[ \t][^\n\x00]*\n?)+", text)
    if not blocks:
        raise UserError("no default materials found in Sweet Home 3D's OBJ loader")
    return "".join(b if b.endswith("\n") else b + "\n" for b in blocks)


def locate_jar(deb: str | None, workdir: str) -> tuple[str, str]:
    """(path of sweethome3d.jar, a description of where it came from)."""
    from .sweethome3d import _extract_deb, apt_download

    if deb is None and os.path.isfile(SYSTEM_JAR):
        return SYSTEM_JAR, f"installed {SYSTEM_JAR}"
    if deb is None:
        deb = apt_download(DEB_PACKAGE, workdir)
    if not os.path.isfile(deb):
        raise UserError(f"package file not found: {deb}")
    if deb.endswith(".jar"):  # the program's jar itself
        return deb, os.path.basename(deb)
    jars = os.listdir(_extract_deb(deb, os.path.join(workdir, "jar"), suffix="sweethome3d.jar"))
    if not jars:
        raise UserError(f"no sweethome3d.jar in {deb}")
    return os.path.join(workdir, "jar", jars[0]), os.path.basename(deb)


def _wanted(e: dict) -> bool:
    return e.get("doorOrWindow") != "true" and not e.get("name", "").lower().endswith("light source")


def _write_model(zf: zipfile.ZipFile, names: list[str], e: dict, mtl: str, tmp: str) -> str:
    """The entry's model files into ``tmp``; returns the mesh file's name there."""
    model = e["model"].lstrip("/")
    folder = os.path.dirname(model)
    os.makedirs(tmp)
    if os.path.basename(folder) == "resources":  # a lone OBJ among many: it and the default library
        obj = zf.read(model).decode("latin-1")
        if not re.search(r"^mtllib\s", obj, re.M):
            obj = "mtllib default.mtl\n" + obj
            with open(os.path.join(tmp, "default.mtl"), "w") as f:
                f.write(mtl)
        with open(os.path.join(tmp, os.path.basename(model)), "w", encoding="latin-1") as f:
            f.write(obj)
    else:  # a model folder of its own (OBJ, MTL, textures)
        for n in names:
            if n.startswith(folder + "/") and not n.endswith("/"):
                target = os.path.join(tmp, n[len(folder) + 1:])
                os.makedirs(os.path.dirname(target), exist_ok=True)
                with open(target, "wb") as f:
                    f.write(zf.read(n))
    return os.path.basename(model)


def import_default_catalog(o: DefaultCatalogOptions, progress: bool = True) -> dict:
    """Write the catalogue's models into ``o.out_dir`` with manifest.json (module doc); returns the manifest."""
    from tqdm import tqdm

    from ..export import atomic_write_json
    from .sources import classify_name, mesh_check
    from .sweethome3d import catalog_entries, parse_properties

    work = tempfile.mkdtemp(prefix="pc4novis-sh3d-default-")
    try:
        jar, where = locate_jar(o.deb, work)
        try:
            zf = zipfile.ZipFile(jar)
        except zipfile.BadZipFile:
            raise UserError(f"corrupt jar {jar}")
        with zf:
            names = zf.namelist()
            if CATALOG not in names or LOADER not in names:
                raise UserError(f"{jar} holds no default furniture catalogue")
            mtl = default_materials(zf.read(LOADER))
            entries = [e for e in catalog_entries(parse_properties(zf.read(CATALOG).decode("latin-1"))) if _wanted(e)]
            os.makedirs(o.out_dir, exist_ok=True)
            objects, seen, dropped = [], {}, {"duplicates": [], "broken": []}
            for e in tqdm(entries, desc="data sweethome3d-default", disable=not progress):
                stem = os.path.splitext(os.path.basename(e["model"]))[0]
                oid = re.sub(r"[^A-Za-z0-9._-]+", "_", f"sh3d-default__{stem}")
                dest, tmp = os.path.join(o.out_dir, oid), os.path.join(o.out_dir, oid + ".tmp")
                shutil.rmtree(tmp, ignore_errors=True)
                mesh = _write_model(zf, names, e, mtl, tmp)
                reason, key = mesh_check(os.path.join(tmp, mesh))
                label = f"{e.get('name', stem)} ({stem})"
                if reason or key in seen:
                    shutil.rmtree(tmp)
                    dropped["broken" if reason else "duplicates"].append(
                        {"mesh": label, **({"reason": reason} if reason else {"same_as": seen.get(key)})})
                    continue
                seen[key] = label
                with open(os.path.join(tmp, "LICENSE.txt"), "w") as f:
                    f.write(f"{e.get('name', stem)} by {e.get('creator', 'eTeks')}, from {ORIGIN}. Licence: "
                            f"{LICENCE} (Debian's copyright file of sweethome3d).\nFile: {e['model']}\n")
                shutil.rmtree(dest, ignore_errors=True)
                os.replace(tmp, dest)
                rot = e.get("modelRotation")
                objects.append({"id": oid, "name": e.get("name", stem), "pack": "default",
                                "category": e.get("category", ""),
                                "class": classify_name(f"{e.get('name', '')} {stem}"), "licence": LICENCE,
                                "creator": e.get("creator", ""), "origin": f"{DEB_PACKAGE}:{e['model']}",
                                "licence_file": f"{oid}/LICENSE.txt", "mesh": f"{oid}/{mesh}",
                                "size_cm": [float(e[k]) for k in ("width", "depth", "height") if k in e],
                                "model_rotation": [float(x) for x in rot.split()] if rot else None})
        manifest = {"source": f"sweethome3d-default: {ORIGIN} ({where})", "licence": LICENCE, "objects": objects,
                    "dropped": {**dropped, "counts": {k: len(v) for k, v in dropped.items()}}}
        atomic_write_json(os.path.join(o.out_dir, "manifest.json"), manifest)
        return manifest
    finally:
        shutil.rmtree(work, ignore_errors=True)
