"""Mesh sources beside Sweet Home 3D (issue 58): ``pc4novis data SOURCE OUT [--from PATH]``.

Each source is a folder layout, a licence and a way to name each mesh's class. ``import_source`` writes, like
``data sweethome3d``::

    manifest.json            {"source", "licence", "objects": [{id, name, pack, class, licence, origin, mesh,
                              licence_file}], "dropped": {"duplicates": [...], "broken": [...]}}
    <source>__<pack>__<name>/ the mesh file as shipped (GLB: textures inside; OBJ: with its MTL and textures)
                             and LICENSE.txt (licence and origin)

Meshes are normalised by the renderer the one way every mesh is (``nvs.data.mesh.canonicalize``: y up, front
+z, the mirror plane turned to x = 0, half-diagonal 1; glTF is y-up, so no rotation is recorded). Dropped, with a
count and a reason each: meshes that do not load (a Draco-compressed GLB is decoded by DracoPy), have under 12 faces,
non-finite vertices, a flat box (a floor tile, a carpet: the shortest side under 2 % of the longest), and
duplicates (the same vertex and face counts, surface area and box shape, to 3 digits, as a mesh kept before).
The data is not committed; this command makes it.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from typing import Callable, ClassVar

from .. import options as O
from ..errors import UserError

CLASSES = ("seating", "table", "vehicle", "other")
_SEATING = re.compile(r"chair|stool|couch|sofa|armchair|bench|seat|throne", re.I)
_TABLE = re.compile(r"table|desk", re.I)
_VEHICLE = re.compile(r"car\b|car_|truck|bus\b|van\b|taxi|police|tractor|jeep|tank|ship|boat|sedan|vehicle|"
                      r"firetruck|ambulance|forklift|pickup|suv|train|bulldozer|motorcycle|bike", re.I)


def classify_name(name: str) -> str:
    """seating | table | vehicle | other, from a mesh's name (and its pack's)."""
    for cls, rx in (("seating", _SEATING), ("table", _TABLE), ("vehicle", _VEHICLE)):
        if rx.search(name.replace(" ", "_")):
            return cls
    return "other"


def _named_class(stem: str, pack: str) -> str:
    return classify_name(f"{stem} {pack}")


@dataclass(frozen=True)
class Source:
    """A mesh source: where its files are in a clone (or an unpacked Debian package), their licence and origin,
    how to get them, how to name each mesh's class."""

    repo: str  # github owner/name, cloned when no --from is given; or the package whose files ``keep`` picks
    licence: str
    origin: str  # who made the meshes, for LICENSE.txt
    files: Callable[[str], list[tuple[str, str, str]]]  # root -> [(mesh path relative to root, pack, name)]
    classify: Callable[[str, str], str] = _named_class  # (name, pack) -> one of CLASSES
    keep: Callable[[str], bool] | None = None  # a package (.deb or wheel): which of its files to unpack
    prepare: Callable[[str, str], str] | None = None  # (mesh path, work dir) -> a loadable mesh (a GLB, an OBJ + MTL)


def _quaternius_files(root: str) -> list[tuple[str, str, str]]:
    base = os.path.join(root, "public", "glb")
    if not os.path.isdir(base):
        raise UserError(f"{root} is not a clone of trebeljahr/quaternius-showcase (no public/glb)")
    return [(os.path.join("public", "glb", pack, f), pack, os.path.splitext(f)[0]) for pack in sorted(os.listdir(base))
            if os.path.isdir(os.path.join(base, pack)) for f in sorted(os.listdir(os.path.join(base, pack)))
            if f.lower().endswith(".glb")]


KENNEY_PACKS = ("Furniture Pack (1.0)",)  # the furniture; the kits (castle, space, dungeon) are building parts


def _kenney_files(root: str) -> list[tuple[str, str, str]]:
    base = os.path.join(root, "Kenny NL Assets")
    if not os.path.isdir(base):
        raise UserError(f"{root} is not a clone of beep2bleep/FreeAssetsByKenneyNLandQuaternius (no 'Kenny NL Assets')")
    out = []
    for pack in KENNEY_PACKS:
        d = os.path.join(base, pack, "Models")
        for f in sorted(os.listdir(d)) if os.path.isdir(d) else []:
            if f.lower().endswith(".fbx"):
                out.append((os.path.join("Kenny NL Assets", pack, "Models", f), re.sub(r"\W+", "_", pack).strip("_"),
                            os.path.splitext(f)[0]))
    return out


FLIGHTGEAR_DIR = "usr/share/games/flightgear/Scenery/Models"
FLIGHTGEAR_FOLDERS = ("Transport", "Airport/Vehicle", "StreetFurniture")
_NOT_A_VEHICLE = re.compile(r"contain|kontener|barrel|station|platform|tunnel|carpark|gare|caisses|flash|stairs|"
                            r"passerelle|traffic|cone", re.I)


def _flightgear_files(root: str) -> list[tuple[str, str, str]]:
    base = next((b for b in (os.path.join(root, FLIGHTGEAR_DIR), os.path.join(root, "Scenery", "Models"), root)
                 if os.path.isdir(os.path.join(b, "Transport"))), None)
    if base is None:
        raise UserError(f"{root} holds no FlightGear scenery models (Scenery/Models/Transport)")
    out = []
    for folder in FLIGHTGEAR_FOLDERS:
        d = os.path.join(base, folder)
        for f in sorted(os.listdir(d)) if os.path.isdir(d) else []:
            if f.endswith(".ac"):
                out.append((os.path.relpath(os.path.join(d, f), root), folder.replace("/", "_"), f[:-3]))
    return out


def _flightgear_class(stem: str, pack: str) -> str:
    """The transport and airport folders hold vehicles but for containers, stations, stairs and the like."""
    listed = bool(_NOT_A_VEHICLE.search(stem))
    if pack != "StreetFurniture" and (not listed or re.search("truck", stem, re.I)):
        return "vehicle"
    return "other" if listed else classify_name(stem)


def _flightgear_keep(name: str) -> bool:
    name = name.lstrip("./")
    return any(name.startswith(f"{FLIGHTGEAR_DIR}/{d}/") for d in FLIGHTGEAR_FOLDERS)


REDECLIPSE_DIR = "usr/share/games/redeclipse/data/nieb"


def _redeclipse_files(root: str) -> list[tuple[str, str, str]]:
    """Every model folder of Nieb's office props: its obj.cfg (which names the OBJ it loads, perhaps in the folder
    above, and the textures; a few folders hold MD3 only)."""
    base = next((b for b in (os.path.join(root, REDECLIPSE_DIR), root) if os.path.isfile(os.path.join(b, "readme.txt"))
                 and os.path.isdir(b)), None)
    if base is None:
        raise UserError(f"{root} holds no Red Eclipse office props ({REDECLIPSE_DIR})")
    out = []
    for folder, _, files in sorted(os.walk(base)):
        obj = _cfg_obj(os.path.join(folder, "obj.cfg")) if "obj.cfg" in files else None
        if obj and os.path.isfile(os.path.join(folder, obj)):
            name = os.path.relpath(folder, base).replace(os.sep, "_")
            out.append((os.path.relpath(os.path.join(folder, "obj.cfg"), root), "nieb", name))
    return out


def _cfg_obj(cfg: str) -> str | None:
    with open(cfg, errors="replace") as f:
        return next((line.split()[1] for line in f if line.startswith("objload ") and len(line.split()) > 1), None)


def redeclipse_obj(cfg: str, work: str) -> str:
    """The OBJ a Red Eclipse model's ``cfg`` (obj.cfg) loads, made loadable: the cfg's ``objskin MESH DIFFUSE ...``
    lines give each group (``g``) of the OBJ its texture (the game's own MTL is not shipped); written with an MTL
    and the textures into a folder of ``work``; returns the new OBJ's path."""
    folder = os.path.dirname(cfg)
    path = os.path.normpath(os.path.join(folder, _cfg_obj(cfg) or "model.obj"))
    skins = {}
    with open(cfg, errors="replace") as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 3 and parts[0] == "objskin":
                skins.setdefault(parts[1], os.path.normpath(os.path.join(folder, parts[2])))
    dest = os.path.join(work, "redeclipse", re.sub(r"[^A-Za-z0-9._-]+", "_", os.path.relpath(cfg, "/")))
    os.makedirs(dest, exist_ok=True)
    lines, used = [], {}
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith(("mtllib", "usemtl")):
                continue
            lines.append(line.rstrip("\n"))
            if line.startswith("g "):
                group = line.split(maxsplit=1)[1].strip()
                tex = skins.get(group) or skins.get("*") or next(iter(skins.values()), None)
                if tex and os.path.isfile(tex):
                    mat = used.setdefault(tex, f"skin{len(used)}")
                    lines.append(f"usemtl {mat}")
    mtl = []
    for tex, mat in used.items():
        shutil.copy(tex, os.path.join(dest, f"{mat}{os.path.splitext(tex)[1]}"))
        mtl += [f"newmtl {mat}", "Kd 1 1 1", f"map_Kd {mat}{os.path.splitext(tex)[1]}", ""]
    with open(os.path.join(dest, "model.mtl"), "w") as f:
        f.write("\n".join(mtl))
    with open(os.path.join(dest, "model.obj"), "w") as f:
        f.write("mtllib model.mtl\n" + "\n".join(lines) + "\n")
    return os.path.join(dest, "model.obj")


def _redeclipse_keep(name: str) -> bool:
    return name.lstrip("./").startswith(REDECLIPSE_DIR + "/")


def _pybullet_files(root: str) -> list[tuple[str, str, str]]:
    base = os.path.join(root, "pybullet_data", "random_urdfs")
    if not os.path.isdir(base):
        raise UserError(f"{root} holds no pybullet_data/random_urdfs (the pybullet wheel)")
    return [(os.path.join("pybullet_data", "random_urdfs", d, f"{d}.obj"), "random_urdfs", d)
            for d in sorted(os.listdir(base)) if os.path.isfile(os.path.join(base, d, f"{d}.obj"))]


def _ycb_files(root: str) -> list[tuple[str, str, str]]:
    base = os.path.join(root, "pybullet_object_models", "ycb_objects")
    if not os.path.isdir(base):
        raise UserError(f"{root} is not a clone of eleramp/pybullet-object-models (no pybullet_object_models/ycb_objects)")
    out = []
    for obj in sorted(os.listdir(base)):
        d = os.path.join(base, obj)
        meshes = sorted(f for f in os.listdir(d) if f.endswith(".obj") and f.startswith("textured")) \
            if os.path.isdir(d) else []
        if meshes:
            out.append((os.path.join("pybullet_object_models", "ycb_objects", obj, meshes[0]), "ycb", obj))
    return out


class ToolMissing(UserError):
    """A program the import needs is not installed (every mesh would fail alike: the import stops)."""


def assimp_to_glb(path: str, work: str) -> str:
    """``path`` (FBX, AC3D) converted to a GLB in ``work`` by assimp (Debian ``assimp-utils``), its textures
    embedded (assimp runs in the file's folder, where the textures it names are)."""
    exe = shutil.which("assimp")
    if exe is None:
        raise ToolMissing(f"assimp not found: the {os.path.splitext(path)[1]} meshes need it (apt-get install "
                          "assimp-utils)")
    dest = os.path.join(work, "converted", re.sub(r"[^A-Za-z0-9._-]+", "_", os.path.relpath(path, "/")) + ".glb")
    os.makedirs(os.path.dirname(dest), exist_ok=True)
    r = subprocess.run([exe, "export", os.path.basename(path), dest, "-embtex"], capture_output=True, text=True,
                       cwd=os.path.dirname(os.path.abspath(path)))
    if r.returncode != 0 or not os.path.isfile(dest):
        raise UserError(f"assimp could not convert {os.path.basename(path)}: "
                        f"{((r.stdout + r.stderr).strip().splitlines() or ['?'])[-1]}")
    _drop_specular_glossiness(dest)
    return dest


def _drop_specular_glossiness(glb: str) -> None:
    """Remove assimp's KHR_materials_pbrSpecularGlossiness from a GLB in place. Why: trimesh prefers that extension
    and turns its specular into a lighter base colour (the FBX diffuse .80 / .20 / .10 read as 1.0 / .41 / .31);
    the base colour assimp also writes is the FBX's diffuse colour itself."""
    import json
    import struct

    with open(glb, "rb") as fh:
        data = fh.read()
    (n,) = struct.unpack_from("<I", data, 12)
    doc = json.loads(data[20:20 + n])
    ext = "KHR_materials_pbrSpecularGlossiness"
    for m in doc.get("materials", []):
        m.get("extensions", {}).pop(ext, None)
        if "extensions" in m and not m["extensions"]:
            del m["extensions"]
    for key in ("extensionsUsed", "extensionsRequired"):
        left = [e for e in doc.pop(key, []) if e != ext]
        if left:
            doc[key] = left
    body = json.dumps(doc, separators=(",", ":")).encode()
    body += b" " * (-len(body) % 4)  # chunks are 4-byte aligned, JSON padded with spaces
    rest = data[20 + n:]
    with open(glb, "wb") as fh:
        fh.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(body) + len(rest)))
        fh.write(struct.pack("<I4s", len(body), b"JSON") + body + rest)


SOURCES = {
    "quaternius": Source("trebeljahr/quaternius-showcase", "CC0-1.0",
                         "Quaternius (quaternius.com), the packs as collected in github.com/trebeljahr/quaternius-"
                         "showcase, public/glb", _quaternius_files),
    "ycb": Source("eleramp/pybullet-object-models", "CC-BY-4.0",
                  "The YCB Object and Model Set (Calli, Walsman, Singh, Srinivasa, Abbeel, Dollar, 2015; ycbbenchmarks"
                  ".com), as packaged in github.com/eleramp/pybullet-object-models", _ycb_files),
    "kenney": Source("beep2bleep/FreeAssetsByKenneyNLandQuaternius", "CC0-1.0",
                     "Kenney (www.kenney.nl), the Furniture Pack 1.0 as collected in github.com/beep2bleep/"
                     "FreeAssetsByKenneyNLandQuaternius; FBX converted to GLB with assimp", _kenney_files,
                     prepare=assimp_to_glb),
    "flightgear": Source("flightgear-data-base", "GPL-2.0-or-later",
                         "the FlightGear team (Debian package flightgear-data-base, Scenery/Models: transport, "
                         "airport vehicles, street furniture); AC3D converted to GLB with assimp",
                         _flightgear_files, _flightgear_class, _flightgear_keep,
                         prepare=assimp_to_glb),
    "redeclipse": Source("redeclipse-data", "CC0-1.0",
                         "Nieb (Red Eclipse's office props, Debian package redeclipse-data, data/nieb; readme.txt: "
                         "CC0 1.0)", _redeclipse_files, keep=_redeclipse_keep, prepare=redeclipse_obj),
    "pybullet-shapes": Source("pybullet==3.2.7", "Zlib",
                              "the Bullet Physics authors (pybullet's pybullet_data/random_urdfs: random shapes, "
                              "untextured), the PyPI wheel pybullet 3.2.7", _pybullet_files,
                              lambda stem, pack: "other",
                              keep=lambda n: n.startswith("pybullet_data/random_urdfs/") and n.endswith((".obj", ".mtl"))),
}


@dataclass
class SourceImportOptions:
    """``pc4novis data SOURCE``: a mesh source's meshes, a licence and origin each, duplicates and broken ones
    dropped with a count."""

    EXAMPLES: ClassVar[str] = ('pc4novis data quaternius data/quaternius --from ~/clones/quaternius-showcase\n'
                               'pc4novis render data/quaternius data/r64-quaternius --size 64')

    out_dir: str = O.option(help="output folder (one sub-folder per mesh, manifest.json)", positional=True)
    clone: str | None = O.option(None, "a clone of the source's repository (default: git clone --depth 1 from "
                                       "GitHub); flightgear, redeclipse: the .deb or its unpacked folder (default: "
                                       "apt-get download); pybullet-shapes: the wheel or its unpacked folder "
                                       "(default: pip download)", short="--from")
    limit: int | None = O.option(None, "import only the first N meshes", parse=O.positive_int)


def _clone(repo: str, work: str) -> str:
    if shutil.which("git") is None:
        raise UserError("git not found: pass --from PATH to a clone")
    dest = os.path.join(work, repo.replace("/", "+"))
    r = subprocess.run(["git", "clone", "--depth", "1", f"https://github.com/{repo}", dest], capture_output=True,
                       text=True)
    if r.returncode != 0:
        raise UserError(f"git clone {repo} failed ({(r.stderr.strip().splitlines() or ['?'])[-1]}); pass --from PATH")
    return dest


def _pip_download(spec: str, work: str) -> str:
    """``pip download SPEC --no-deps`` into ``work``; the wheel's path."""
    import sys

    r = subprocess.run([sys.executable, "-m", "pip", "download", spec, "--no-deps", "-d", work, "-q"],
                       capture_output=True, text=True)
    wheels = [f for f in os.listdir(work) if f.endswith(".whl")]
    if r.returncode != 0 or not wheels:
        hint = ((r.stderr or r.stdout).strip().splitlines() or ["no wheel"])[-1]
        raise UserError(f"pip download {spec} failed ({hint}); pass --from PATH to the wheel")
    return os.path.join(work, wheels[0])


def _unpack(src: Source, given: str | None, work: str) -> str:
    """A package source's files: ``given`` (an unpacked folder, a .deb or a wheel), else the package fetched
    (``apt-get download``, or ``pip download`` for a PyPI spec ``NAME==VERSION``)."""
    import zipfile

    from .sweethome3d import apt_download, extract_deb

    if given and os.path.isdir(given):
        return given
    pkg = given or (_pip_download(src.repo, work) if "==" in src.repo else apt_download(src.repo, work))
    if not os.path.isfile(pkg):
        raise UserError(f"--from {pkg}: not a folder, .deb or wheel")
    dest = os.path.join(work, "unpacked")
    if pkg.endswith((".whl", ".zip")):
        try:
            with zipfile.ZipFile(pkg) as z:
                z.extractall(dest, [n for n in z.namelist() if src.keep(n) and not n.endswith("/")])
        except zipfile.BadZipFile:
            raise UserError(f"--from {pkg}: not a wheel")
        return dest
    return extract_deb(pkg, dest, src.keep, flat=False)


def mesh_check(path: str):
    """(reason the mesh is dropped or None, its fingerprint for duplicates)."""
    import numpy as np
    import trimesh

    from .mesh import load_mesh

    with open(path, "rb") as fh:
        draco = b"KHR_draco_mesh_compression" in fh.read(1 << 16)  # the glTF JSON header
    if draco:
        import importlib.util

        if importlib.util.find_spec("DracoPy") is None:  # trimesh would give placeholder zeros
            return "Draco-compressed (needs DracoPy)", None
    try:
        m = load_mesh(path)
    except UserError as exc:
        return str(exc), None
    v, f = m.vertices, m.faces
    if len(f) < 12:
        return f"{len(f)} faces", None
    if not np.isfinite(v).all():
        return "non-finite vertices", None
    ext = np.sort(v.max(0) - v.min(0))
    if ext[2] <= 0 or ext[0] < 0.02 * ext[2]:
        return "flat (a plane, not an object)", None
    area = float(trimesh.Trimesh(v, f, process=False).area) / float(ext[2]) ** 2
    key = (len(v), len(f), round(area, 3), tuple(np.round(ext / ext[2], 3)))
    return None, key


def import_source(name: str, o: SourceImportOptions, progress: bool = True) -> dict:
    """Write source ``name``'s meshes into ``o.out_dir`` with manifest.json (module doc); returns the manifest."""
    from tqdm import tqdm

    from ..export import atomic_write_json

    if name not in SOURCES:
        raise UserError(f"unknown mesh source {name!r}; one of {', '.join(SOURCES)}")
    src = SOURCES[name]
    work = tempfile.mkdtemp(prefix=f"pc4novis-{name}-")
    try:
        root = _unpack(src, o.clone, work) if src.keep else o.clone or _clone(src.repo, work)
        if not os.path.isdir(root):
            raise UserError(f"--from {root}: not a folder")
        files = src.files(root)[:o.limit] if o.limit else src.files(root)
        os.makedirs(o.out_dir, exist_ok=True)
        objects, seen, dropped = [], {}, {"duplicates": [], "broken": []}
        for rel, pack, stem in tqdm(files, desc=f"data {name}", disable=not progress):
            path = os.path.join(root, rel)
            label = f"{pack}/{stem}"
            try:
                mesh = src.prepare(path, work) if src.prepare else path
            except ToolMissing:
                raise
            except UserError as exc:  # this file alone: assimp could not read it
                dropped["broken"].append({"mesh": label, "reason": str(exc)})
                continue
            reason, key = mesh_check(mesh)
            if reason:
                dropped["broken"].append({"mesh": label, "reason": reason})
            elif key in seen:
                dropped["duplicates"].append({"mesh": label, "same_as": seen[key]})
            else:
                seen[key] = label
                objects.append(_write_object(name, src, root, rel, pack, stem, o.out_dir, mesh))
        manifest = {"source": f"{name}: {src.origin}", "licence": src.licence, "objects": objects,
                    "dropped": {**dropped, "counts": {k: len(v) for k, v in dropped.items()}}}
        atomic_write_json(os.path.join(o.out_dir, "manifest.json"), manifest)
        return manifest
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _write_object(name: str, src: Source, root: str, rel: str, pack: str, stem: str, out_dir: str,
                  mesh: str) -> dict:
    """The mesh (``mesh``: the file at ``rel``, or its conversion; an OBJ with its folder's MTL and textures) into
    OUT/ID/ with LICENSE.txt; its manifest entry."""
    oid = re.sub(r"[^A-Za-z0-9._-]+", "_", f"{name}__{pack}__{stem}")
    dest, tmp = os.path.join(out_dir, oid), os.path.join(out_dir, oid + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    path = os.path.join(root, rel)
    # a conversion: STEM.glb; an OBJ keeps its name (its MTL names the textures beside it)
    fname = os.path.basename(mesh) if mesh == path or mesh.lower().endswith(".obj") else stem + os.path.splitext(mesh)[1]
    if mesh.lower().endswith(".obj"):  # the MTL and textures it names sit beside it
        for f in os.listdir(os.path.dirname(mesh)):
            if f.lower().endswith((".mtl", ".png", ".jpg", ".jpeg")) or f == os.path.basename(mesh):
                shutil.copy(os.path.join(os.path.dirname(mesh), f), tmp)
    else:
        shutil.copy(mesh, os.path.join(tmp, fname))
    with open(os.path.join(tmp, "LICENSE.txt"), "w") as f:
        f.write(f"{stem} ({pack}) by {src.origin}. Licence: {src.licence}.\nFile: {rel}\n")
    shutil.rmtree(dest, ignore_errors=True)
    os.replace(tmp, dest)
    return {"id": oid, "name": stem, "pack": pack, "category": pack, "class": src.classify(stem, pack),
            "licence": src.licence, "origin": f"{src.repo}:{rel}", "licence_file": f"{oid}/LICENSE.txt",
            "mesh": f"{oid}/{fname}"}


def class_counts(manifest: dict) -> str:
    counts: dict[str, int] = {}
    for ob in manifest["objects"]:
        counts[ob["class"]] = counts.get(ob["class"], 0) + 1
    return ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
