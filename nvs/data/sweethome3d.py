"""Import Debian's ``sweethome3d-furniture`` catalogues as a mesh folder with a manifest.

The package holds five ``.sh3f`` catalogues (zip files). Each has a
``PluginFurnitureCatalog.properties`` (Java properties: ``key#N=value``
giving name, category, model path, size in cm, ``modelRotation``...) and a
``LICENSE.TXT``; each model sits in its own folder with its OBJ, MTL,
textures and often a licence file of its own.

Output (``OUT_DIR``)::

    manifest.json                    {"source": ..., "objects": [{id, name, category, class,
                                      licence, creator, size_cm, model_rotation, mesh, licence_file}]}
    <catalog>__<model>/              the model's files as shipped
    <catalog>__<model>/LICENSE.txt   the catalogue licence + attribution line
"""

from __future__ import annotations

import io
import os
import re
import shutil
import subprocess
import tarfile
import tempfile
import zipfile

from dataclasses import dataclass
from typing import ClassVar

from .. import options as O
from ..errors import UserError

DEB_PACKAGE = "sweethome3d-furniture"
SYSTEM_DIR = "/usr/share/sweethome3d/furniture"
CLASSES = ("chairs", "cars", "sofas", "all")

_CHAIR = re.compile(r"\b(chair|armchair|stool)s?\b", re.I)
_SOFA = re.compile(r"\bsofas?\b", re.I)


def parse_properties(text: str) -> dict[str, str]:
    """Minimal Java .properties reader: comments, continuations, \\uXXXX and \\: escapes."""
    out: dict[str, str] = {}
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].lstrip()
        i += 1
        if not line or line[0] in "#!":
            continue
        while line.endswith("\\") and not line.endswith("\\\\") and i < len(lines):
            line = line[:-1] + lines[i].lstrip()
            i += 1
        m = re.match(r"((?:\\.|[^=:\s\\])+)\s*[=:\s]\s*(.*)", line)
        if not m:
            continue
        key, value = (_unescape(g) for g in m.groups())
        out[key] = value
    return out


def _unescape(s: str) -> str:
    def rep(m):
        c = m.group(1)
        if c.startswith("u"):
            return chr(int(c[1:], 16))
        return {"t": "\t", "n": "\n", "r": "\r", "f": "\f"}.get(c, c)

    return re.sub(r"\\(u[0-9a-fA-F]{4}|.)", rep, s)


def catalog_entries(props: dict[str, str]) -> list[dict]:
    """Group ``key#N`` properties into one dict per model, in N order."""
    items: dict[int, dict] = {}
    for k, v in props.items():
        m = re.fullmatch(r"(\w+)#(\d+)", k)
        if m:
            items.setdefault(int(m.group(2)), {})[m.group(1)] = v
    return [items[n] for n in sorted(items) if "model" in items[n]]


def licence_id(text: str) -> str:
    t = " ".join(text.split())
    if re.search(r"Creative Commons Zero|CC0|publicdomain/zero|choose/zero", t, re.I):
        return "CC0-1.0"
    m = re.search(r"Attribution (\d\.\d)", t)
    if m:
        return f"CC-BY-{m.group(1)}"
    return "see LICENSE.txt"


def classify(entry: dict) -> str:
    """chairs | cars | sofas | other.

    Cars are passenger-car-sized vehicles: in "Vehicles", footprint 1.5-2.3 m
    by 2.5-5 m, 1-2 m tall (excludes vans, trucks, bikes, fork lifts).
    """
    name = entry.get("name", "")
    if _SOFA.search(name):
        return "sofas"
    if _CHAIR.search(name):
        return "chairs"
    if entry.get("category") == "Vehicles":
        try:
            w, d, h = (float(entry[k]) for k in ("width", "depth", "height"))
        except (KeyError, ValueError):
            return "other"
        short, long_ = sorted((w, d))
        if 150 <= short <= 230 and 250 <= long_ <= 500 and 100 <= h <= 200:
            return "cars"
    return "other"


def extract_deb(deb: str, dest: str, keep, flat: bool = True) -> str:
    """Unpack the files of a .deb's data archive (ar + tar, streamed: a 1.3 GB package is never held in memory)
    for which ``keep(path in the archive)`` is true into ``dest`` (flat, or under their archive paths), without
    dpkg; returns ``dest``."""
    with open(deb, "rb") as f:
        if f.read(8) != b"!<arch>\n":
            raise UserError(f"not a Debian package: {deb}")
        while True:
            header = f.read(60)
            if len(header) < 60:
                break
            name = header[:16].decode().strip().rstrip("/")
            size = int(header[48:58].decode().strip())
            if name.startswith("data.tar"):
                with tarfile.open(fileobj=io.BufferedReader(_Window(f, size)), mode="r|*") as tar:
                    for m in tar:
                        if m.isfile() and keep(m.name):
                            if flat:
                                m.name = os.path.basename(m.name)
                            tar.extract(m, dest, filter="data")
                return dest
            f.seek(size + size % 2, os.SEEK_CUR)
    raise UserError(f"no data archive in {deb}")


class _Window(io.RawIOBase):
    """``size`` bytes of an open file from where it stands, as a file (a member of an ar archive)."""

    def __init__(self, f, size: int):
        self.f, self.left = f, size

    def readable(self) -> bool:
        return True

    def readinto(self, b) -> int:
        data = self.f.read(min(len(b), self.left))
        self.left -= len(data)
        b[:len(data)] = data
        return len(data)


def _extract_deb(deb: str, dest: str, suffix: str = ".sh3f") -> str:
    """``extract_deb`` of the files whose names end in ``suffix``, flat into ``dest``."""
    return extract_deb(deb, dest, lambda name: name.endswith(suffix))


def apt_download(package: str, workdir: str) -> str:
    """``apt-get download PACKAGE`` into ``workdir``; the .deb's path."""
    if shutil.which("apt-get") is None:
        raise UserError(f"apt-get not found: pass --deb PATH to a downloaded {package} .deb")
    r = subprocess.run(["apt-get", "download", package], cwd=workdir, capture_output=True, text=True)
    if r.returncode != 0:
        hint = (r.stderr.strip().splitlines() or ["unknown error"])[-1]
        raise UserError(f"apt-get download {package} failed ({hint}); run 'apt-get update' or pass --deb")
    debs = [f for f in os.listdir(workdir) if f.endswith(".deb")]
    if not debs:
        raise UserError(f"apt-get download {package} produced no .deb")
    return os.path.join(workdir, debs[0])


def locate_catalogs(deb: str | None = None, workdir: str | None = None) -> tuple[list[str], str]:
    """Find the .sh3f files: a given .deb, the installed package, or ``apt-get download``.

    Returns (sh3f paths, description of the source).
    """
    if deb is None and os.path.isdir(SYSTEM_DIR):
        files = sorted(os.path.join(SYSTEM_DIR, f) for f in os.listdir(SYSTEM_DIR) if f.endswith(".sh3f"))
        if files:
            return files, f"installed {SYSTEM_DIR}"
    workdir = workdir or tempfile.mkdtemp(prefix="sh3d-")
    if deb is None:
        deb = apt_download(DEB_PACKAGE, workdir)
    if not os.path.isfile(deb):
        raise UserError(f"package file not found: {deb}")
    dest = _extract_deb(deb, os.path.join(workdir, "sh3f"))
    files = sorted(os.path.join(dest, f) for f in os.listdir(dest) if f.endswith(".sh3f"))
    if not files:
        raise UserError(f"no .sh3f catalogues in {deb}")
    return files, os.path.basename(deb)


@dataclass
class ImportOptions:
    """``pc4novis data sweethome3d``: Debian's sweethome3d-furniture catalogues (CC0 / CC-BY) as meshes."""

    EXAMPLES: ClassVar[str] = ('pc4novis data sweethome3d data/sh3d-chairs --category chairs\n'
                               'pc4novis render data/sh3d-chairs out/chairs --size 64')

    out_dir: str = O.option(help="output folder (one sub-folder per model, manifest.json)", positional=True)
    category: str = O.option("all", "which models", choices=CLASSES)
    deb: str | None = O.option(None, "a downloaded sweethome3d-furniture .deb (default: installed package, else "
                                     "'apt-get download')")


def _write_model(zf: zipfile.ZipFile, e: dict, cat_name: str, by_folder: dict, cat_licence: str,
                 out_dir: str) -> dict:
    """One catalogue entry's files into OUT_DIR/ID/ (written to ID.tmp, then renamed) with its LICENSE.txt;
    its manifest entry."""
    model = e["model"].lstrip("/")
    folder = os.path.dirname(model)
    oid = f"{cat_name}__{os.path.basename(folder)}"
    dest = os.path.join(out_dir, oid)
    tmp = dest + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    own_licences = []
    for n in by_folder.get("/".join(folder.split("/")[:2]), []):
        if n.startswith(folder + "/"):
            rel = n[len(folder) + 1:]
            target = os.path.join(tmp, rel)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(target, "wb") as f:
                f.write(zf.read(n))
            if re.search(r"licen[cs]e", rel, re.I):
                own_licences.append(rel)
    lic = licence_id(cat_licence)
    with open(os.path.join(tmp, "LICENSE.txt"), "w") as f:
        f.write(f"{e.get('name', oid)} by {e.get('creator', 'unknown')}, from the Sweet Home 3D "
                f"catalogue {cat_name} (Debian package {DEB_PACKAGE}). Licence: {lic}.\n")
        if own_licences:
            f.write(f"The model's own licence file(s): {', '.join(own_licences)}\n")
        f.write("\n" + cat_licence)
    shutil.rmtree(dest, ignore_errors=True)
    os.replace(tmp, dest)
    rot = e.get("modelRotation")
    return {"id": oid, "name": e.get("name", ""), "category": e.get("category", ""), "class": classify(e),
            "catalog": cat_name, "catalog_id": e.get("id", ""), "creator": e.get("creator", ""), "licence": lic,
            "licence_file": f"{oid}/LICENSE.txt",
            "size_cm": [float(e[k]) for k in ("width", "depth", "height") if k in e],
            "model_rotation": [float(x) for x in rot.split()] if rot else None,
            "mesh": f"{oid}/{os.path.basename(model)}"}


def import_catalogs(out_dir: str, category: str = "all", deb: str | None = None, progress: bool = True) -> dict:
    """Write the selected models and manifest.json into out_dir (see module doc).

    Args:
        category: chairs | cars | sofas | all.
    Returns:
        the manifest dict.
    """
    if category not in CLASSES:
        raise UserError(f"unknown category {category!r}; choose one of {', '.join(CLASSES)}")
    from tqdm import tqdm

    from ..export import atomic_write_json

    work = tempfile.mkdtemp(prefix="sh3d-")
    try:
        files, source = locate_catalogs(deb, work)
        os.makedirs(out_dir, exist_ok=True)
        objects = []
        for path in files:
            cat_name = os.path.splitext(os.path.basename(path))[0]
            try:
                zf = zipfile.ZipFile(path)
            except zipfile.BadZipFile:
                raise UserError(f"corrupt catalogue {path}")
            with zf:
                names = set(zf.namelist())
                by_folder: dict[str, list[str]] = {}
                for n in sorted(names):
                    if not n.endswith("/"):
                        by_folder.setdefault("/".join(n.split("/")[:2]), []).append(n)
                props = parse_properties(zf.read("PluginFurnitureCatalog.properties").decode("latin-1"))
                cat_licence = zf.read("LICENSE.TXT").decode("utf-8", "replace") if "LICENSE.TXT" in names else ""
                entries = [e for e in catalog_entries(props) if category == "all" or classify(e) == category]
                for e in tqdm(entries, desc=cat_name, disable=not progress, leave=False):
                    objects.append(_write_model(zf, e, cat_name, by_folder, cat_licence, out_dir))
        manifest = {"source": f"Debian {DEB_PACKAGE} ({source})", "category": category, "objects": objects,
                    "notes": "model_rotation is Sweet Home 3D's row-major 3x3 matrix taking the OBJ into "
                             "y-up, front-toward-+z; null means the OBJ already is."}
        atomic_write_json(os.path.join(out_dir, "manifest.json"), manifest)
        return manifest
    finally:
        shutil.rmtree(work, ignore_errors=True)


def class_counts(manifest: dict) -> str:
    """'2 cars, 64 chairs, ...': the manifest's models per class."""
    counts: dict[str, int] = {}
    for o in manifest["objects"]:
        counts[o["class"]] = counts.get(o["class"], 0) + 1
    return ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
