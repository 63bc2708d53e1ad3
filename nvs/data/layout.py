"""The on-disk render folder: one folder per object.

    OBJECT_ID/
      cameras.json        K, image size, every view's world-to-camera pose,
                          azimuth/elevation, depth encoding, mesh normalisation
      rgba_000.png ...    8-bit RGBA, straight alpha = pixel coverage (RGB white where 0)
      depth_000.png ...   16-bit grey, z-depth * depth_scale at the pixel centre,
                          0 = background; depth > 0 is the geometric mask
      preview.png         a contact sheet of the first elevation's views
    renders.json          (in the root) one entry per complete object folder

Everything needed to re-project the depth is in cameras.json; the
convention is docs/camera.md.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile

import numpy as np
from PIL import Image

from ..errors import UserError
from ..export import atomic_write_json, publish_mode
from .render import Views

DEPTH_SCALE = 10000.0  # uint16 / DEPTH_SCALE = depth in object units (max 6.55)
FORMAT_VERSION = 1


def write_render_folder(out_dir: str, object_id: str, views: Views, meta: dict) -> str:
    """Write one object's views atomically: a temp folder renamed into place.

    Returns the final folder path. An existing folder of that name is replaced.
    """
    os.makedirs(out_dir, exist_ok=True)
    final = os.path.join(out_dir, object_id)
    tmp = tempfile.mkdtemp(prefix=f".tmp-{os.getpid()}-", dir=out_dir)
    try:
        records = []
        for i in range(len(views.rgb)):
            rgb8 = np.round(views.rgb[i] * 255).astype(np.uint8)
            a8 = np.round(views.alpha[i] * 255).astype(np.uint8)
            Image.fromarray(np.dstack([rgb8, a8]), "RGBA").save(os.path.join(tmp, f"rgba_{i:03d}.png"), compress_level=3)
            d16 = np.clip(np.round(views.depth[i] * DEPTH_SCALE), 0, 65535).astype(np.uint16)
            Image.fromarray(d16).save(os.path.join(tmp, f"depth_{i:03d}.png"), compress_level=3)
            records.append({
                "index": i,
                "rgba": f"rgba_{i:03d}.png",
                "depth": f"depth_{i:03d}.png",
                "azimuth_deg": float(views.azimuths[i]),
                "elevation_deg": float(views.elevations[i]),
                "world_to_camera": np.asarray(views.poses[i], float).round(9).tolist(),
            })
        H, W = views.rgb.shape[1:3]
        cams = {
            "format_version": FORMAT_VERSION,
            "convention": "opencv camera (x right, y down, z forward); object frame y up, front +z, "
                          "symmetry plane x=0; pose = world-to-camera; see docs/camera.md",
            "object_id": object_id,
            "image_size": [int(H), int(W)],
            "K": np.asarray(views.K, float).round(9).tolist(),
            "depth_scale": DEPTH_SCALE,
            "depth_encoding": "uint16 png, z-depth = value / depth_scale, 0 = background",
            "views": records,
            **meta,
        }
        with open(os.path.join(tmp, "cameras.json"), "w") as f:
            json.dump(cams, f, indent=1)
        preview_sheet(views).save(os.path.join(tmp, "preview.png"))
        publish_mode(tmp)
        if os.path.exists(final):
            trash = tempfile.mkdtemp(prefix=f".tmp-{os.getpid()}-old-", dir=out_dir)
            os.replace(final, os.path.join(trash, "x"))
            os.replace(tmp, final)
            shutil.rmtree(trash, ignore_errors=True)
        else:
            os.replace(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final


def preview_sheet(views: Views, max_views: int = 9, tile: int = 128) -> Image.Image:
    """Up to ``max_views`` views of the first elevation side by side, on white."""
    first = np.nonzero(np.isclose(views.elevations, views.elevations[0]))[0]
    pick = first[np.linspace(0, len(first) - 1, min(max_views, len(first))).round().astype(int)]
    tiles = []
    for i in pick:
        rgb = views.rgb[i] * views.alpha[i][..., None] + (1.0 - views.alpha[i][..., None])
        im = Image.fromarray(np.round(rgb * 255).astype(np.uint8))
        tiles.append(np.asarray(im.resize((tile, tile), Image.BILINEAR) if im.size[0] > tile else im))
    return Image.fromarray(np.concatenate(tiles, 1))


def clean_stale(out_dir: str) -> int:
    """Remove temp folders left by killed writers (their pid is gone). Returns how many."""
    n = 0
    if not os.path.isdir(out_dir):
        return 0
    for d in os.listdir(out_dir):
        m = re.match(r"\.tmp-(\d+)-", d)
        if not m:
            continue
        pid = int(m.group(1))
        try:
            os.kill(pid, 0)
            alive = True
        except ProcessLookupError:
            alive = False
        except PermissionError:
            alive = True
        if not alive:
            shutil.rmtree(os.path.join(out_dir, d), ignore_errors=True)
            n += 1
    return n


def write_index(out_dir: str) -> dict:
    """Write ``out_dir/renders.json``: one line of facts per complete render folder.

    Rebuilt from the folders themselves, so it is right after resumed or partial runs.
    """
    objects = []
    for oid in list_render_folders(out_dir):
        with open(os.path.join(out_dir, oid, "cameras.json")) as f:
            c = json.load(f)
        objects.append({k: c[k] for k in ("object_id", "image_size", "source_mesh", "symmetry", "catalog") if k in c}
                       | {"views": len(c["views"])})
    index = {"format_version": FORMAT_VERSION, "objects": objects}
    atomic_write_json(os.path.join(out_dir, "renders.json"), index)
    return index


def is_render_folder(path: str) -> bool:
    return os.path.isfile(os.path.join(path, "cameras.json"))


STRETCH_SEP = "~s"  # ID~s1, ID~s2 ...: the stretched copies of object ID (``base_object_id`` strips it)


def base_object_id(object_id: str) -> str:
    """The mesh an object folder was rendered from: ``ID`` for ``ID`` and for its stretched copies ``ID~sK``."""
    return object_id.split(STRETCH_SEP)[0]


def list_render_folders(root: str) -> list[str]:
    """Object ids (sorted) of the complete render folders under root."""
    if not os.path.isdir(root):
        raise UserError(f"render folder not found: {root}")
    return sorted(d for d in os.listdir(root) if not d.startswith(".") and is_render_folder(os.path.join(root, d)))


class RenderFolder:
    """Reads one object's render folder (lazily, view by view)."""

    def __init__(self, path: str):
        self.path = path
        try:
            with open(os.path.join(path, "cameras.json")) as f:
                self.cameras = json.load(f)
            self.K = np.asarray(self.cameras["K"], np.float64)
            self.views = self.cameras["views"]
            self.depth_scale = float(self.cameras["depth_scale"])
        except (OSError, ValueError, KeyError) as exc:
            raise UserError(f"not a valid render folder {path}: {type(exc).__name__}: {exc}")
        self.object_id = os.path.basename(os.path.normpath(path))
        self.azimuths = np.array([v["azimuth_deg"] for v in self.views])
        self.elevations = np.array([v["elevation_deg"] for v in self.views])
        self.poses = np.array([v["world_to_camera"] for v in self.views], np.float64)

    def __len__(self) -> int:
        return len(self.views)

    def rgba(self, i: int) -> np.ndarray:
        """(H, W, 4) float32 0..1."""
        with Image.open(os.path.join(self.path, self.views[i]["rgba"])) as im:
            return np.asarray(im.convert("RGBA"), np.float32) / 255.0

    def depth(self, i: int) -> np.ndarray:
        """(H, W) float32 z-depth, 0 = background."""
        with Image.open(os.path.join(self.path, self.views[i]["depth"])) as im:
            return np.asarray(im, np.float32) / self.depth_scale

    def find(self, azimuth_deg: float, elevation_deg: float) -> int:
        """Index of the view at these angles (to 1e-3 degrees)."""
        d = np.abs((self.azimuths - azimuth_deg + 180) % 360 - 180) + np.abs(self.elevations - elevation_deg)
        i = int(np.argmin(d))
        if d[i] > 1e-3:
            raise UserError(f"{self.object_id}: no view at azimuth {azimuth_deg}, elevation {elevation_deg}")
        return i
