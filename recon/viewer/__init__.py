"""``viewer.html``: a self-contained page that shows a coloured cloud (and a mesh) in 3D.

The page inlines three.js (vendored from npm in ``vendor/viewer/viewer.bundle.js``,
built by ``scripts/build_viewer.sh`` from ``src/viewer.js``) and the geometry as base64 arrays, so it
works from a double click (``file://``), offline, with no server: browsers do
not let a ``file://`` page fetch its neighbours, so nothing is fetched.
Orbit (left drag), zoom (wheel), pan (right drag), point size, cloud/mesh toggle.
"""

from __future__ import annotations

import base64
import functools
import html
import json

import numpy as np

from pc4novis import shipped
from pc4novis.nvs.export import atomic_path

MAX_VIEWER_POINTS = 400_000  # more points are subsampled (seeded) for the page; the PLY keeps them all
MAX_VIEWER_FACES = 1_000_000

_PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
 html, body {{ margin: 0; height: 100%; font: 13px system-ui, sans-serif; overflow: hidden; }}
 #view {{ position: absolute; inset: 0; }}
 #bar {{ position: absolute; left: 8px; top: 8px; background: rgba(255,255,255,.85); padding: 6px 8px;
        border-radius: 6px; display: flex; gap: 10px; align-items: center; }}
 #info {{ position: absolute; left: 8px; bottom: 8px; color: #444; }}
</style></head>
<body>
<div id="view"></div>
<div id="bar">
 <label>show <select id="show"><option value="cloud">cloud</option><option value="mesh">mesh</option>
 <option value="both">both</option></select></label>
 <label>point size <input id="size" type="range" min="0.25" max="4" step="0.05" value="1"></label>
 <button id="reset" type="button">reset view</button>
</div>
<div id="info"></div>
<script type="application/json" id="pc4novis-data">{data}</script>
<script>{bundle}</script>
</body></html>
"""


@functools.lru_cache(maxsize=1)
def _bundle() -> str:
    """three.js + the viewer (560 kB), read once per process: the web app writes a page per request."""
    with open(shipped("vendor", "viewer", "viewer.bundle.js"), encoding="utf-8") as f:
        return f.read()


def _b64(a: np.ndarray, dtype) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


def _colours_u8(colors: np.ndarray | None, n: int) -> np.ndarray | None:
    if colors is None or len(colors) != n:
        return None
    c = np.asarray(colors)[:, :3]
    return np.round(np.clip(c, 0, 1) * 255) if c.dtype.kind == "f" else c


def viewer_page(points: np.ndarray, colors: np.ndarray | None = None, mesh=None, *, title: str = "pc4novis",
                info: str = "", point_size: float = 0.025, show: str = "cloud") -> str:
    """The HTML of the viewer.

    Args:
        points: (N, 3) cloud coordinates (object frame of docs/camera.md); colors: (N, 3) in 0..1 (or uint8).
        mesh: an optional ``trimesh.Trimesh`` (vertex colours used when it has them).
        point_size: point diameter as a fraction of the cloud's bounding radius (the slider scales it).
        show: what is shown first when there is a mesh: cloud | mesh | both.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    cols = None if colors is None else np.asarray(colors)
    note = ""
    if len(pts) > MAX_VIEWER_POINTS:
        keep = np.sort(np.random.default_rng(0).choice(len(pts), MAX_VIEWER_POINTS, replace=False))
        note = f" (showing {MAX_VIEWER_POINTS} of {len(pts)})"
        pts, cols = pts[keep], (None if cols is None or len(cols) != len(points) else cols[keep])
    cloud = {"positions": _b64(pts, np.float32)}
    c8 = _colours_u8(cols, len(pts))
    if c8 is not None:
        cloud["colors"] = _b64(c8, np.uint8)
    data = {"cloud": cloud, "point_size": float(point_size), "show": show,
            "info": (info or f"{len(points)} points") + note}
    if mesh is not None and len(mesh.faces) and len(mesh.faces) <= MAX_VIEWER_FACES:
        m = {"positions": _b64(mesh.vertices, np.float32), "faces": _b64(mesh.faces, np.uint32)}
        vc = getattr(mesh.visual, "vertex_colors", None) if getattr(mesh.visual, "kind", None) == "vertex" else None
        if vc is not None and len(vc) == len(mesh.vertices):
            m["colors"] = _b64(np.asarray(vc)[:, :3], np.uint8)
        data["mesh"] = m
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    return _PAGE.format(title=html.escape(title), data=payload, bundle=_bundle())


def write_viewer(path: str, points: np.ndarray, colors: np.ndarray | None = None, mesh=None, **kw) -> None:
    """Write ``viewer_page(...)`` to ``path`` atomically (see ``viewer_page`` for the arguments)."""
    page = viewer_page(points, colors, mesh, **kw)
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(page)
