"""Headless Chromium for the browser tests (Debian's chromium, driven by Playwright's Python package).

Playwright's own browser download cannot run here, so the system Chromium is
launched with ``executable_path``. WebGL runs on SwiftShader (no GPU).
"""

from __future__ import annotations

import base64
import io
import os
import shutil

import numpy as np
import pytest

CHROMIUM_ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                 "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-dev-shm-usage"]


def chromium_path() -> str:
    """The system Chromium; a skip where there is none, except under CI (scripts/setup.sh installs it there)."""
    for name in ("chromium", "chromium-browser", "google-chrome"):
        p = shutil.which(name)
        if p:
            return p
    if os.environ.get("CI"):
        pytest.fail("no chromium on PATH (scripts/setup.sh installs Debian's chromium)")
    pytest.skip("no chromium on PATH: the browser tests need it (Debian: apt-get install chromium)")


def canvas_pixels(frame) -> np.ndarray:
    """(H, W, 3) uint8 of the viewer's WebGL canvas in a page or frame (drawn with preserveDrawingBuffer)."""
    from PIL import Image

    url = frame.evaluate("() => document.querySelector('#view canvas').toDataURL('image/png')")
    png = base64.b64decode(url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def object_share(px: np.ndarray, tol: int = 12) -> float:
    """Share of pixels that differ from the background (the colour of the canvas's corners) by more than tol."""
    corners = np.stack([px[0, 0], px[0, -1], px[-1, 0], px[-1, -1]]).astype(int)
    bg = np.median(corners, 0)
    return float((np.abs(px.astype(int) - bg).max(-1) > tol).mean())


def changed_share(a: np.ndarray, b: np.ndarray, tol: int = 12) -> float:
    return float((np.abs(a.astype(int) - b.astype(int)).max(-1) > tol).mean())


def drag(page, box: dict, dx: float = 0.25, dy: float = 0.05) -> None:
    """A left-button drag across the middle of ``box`` (an element's bounding box): OrbitControls rotates."""
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx * box["width"], y + dy * box["height"], steps=10)
    page.mouse.up()


def ply_vertex_count(data: bytes) -> int:
    head = data[:4096].split(b"end_header", 1)[0].decode("ascii", "replace")
    for line in head.splitlines():
        if line.startswith("element vertex"):
            return int(line.split()[-1])
    raise AssertionError("no 'element vertex' line in the PLY header")
