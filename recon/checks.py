"""Checks on clouds before Open3D / PyMeshLab see them, and their native output kept from the terminal.

Degenerate input (too few points, all identical, on a line, on a plane,
NaN) makes the C++ meshers crash (Poisson segfaults on identical points) or
print raw, colour-coded warnings; here it becomes one clear error line.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import sys
import tempfile

import numpy as np

from pc4novis.nvs.errors import UserError

_ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")
_REL = 1e-6  # a spread below this share of the largest one counts as none


def cloud_shape(points: np.ndarray) -> str:
    """"empty" | "non-finite" | "identical" | "collinear" | "planar" | "solid": the cloud's dimensionality."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(pts) == 0:
        return "empty"
    if not np.isfinite(pts).all():
        return "non-finite"
    c = pts - pts.mean(0)
    scale = np.abs(c).max()
    if scale <= 1e-12 * max(1.0, float(np.abs(pts).max())):
        return "identical"
    ev = np.sqrt(np.clip(np.linalg.eigvalsh((c / scale).T @ (c / scale) / len(c)), 0, None))[::-1]  # descending
    if ev[1] <= _REL * ev[0]:
        return "collinear"
    if ev[2] <= _REL * ev[0]:
        return "planar"
    return "solid"


def check_cloud(points: np.ndarray, what: str = "the cloud", min_points: int = 10, allow_planar: bool = True) -> None:
    """One clear UserError if ``points`` (N, 3) cannot be meshed or fused."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    shape = cloud_shape(pts)
    if shape == "non-finite":
        raise UserError(f"{what} has non-finite coordinates (NaN or infinite)")
    distinct = len(np.unique(pts, axis=0)) if shape != "empty" else 0
    if distinct < min_points:
        same = f" ({len(pts)} with repeats)" if distinct < len(pts) else ""
        raise UserError(f"{what} has {distinct} distinct points{same}; at least {min_points} are needed")
    if shape == "identical":
        raise UserError(f"{what}: all {len(pts)} points are at the same place")
    if shape == "collinear":
        raise UserError(f"{what}: all {len(pts)} points lie on one line; there is no surface to build")
    if shape == "planar" and not allow_planar:
        raise UserError(f"{what}: all {len(pts)} points lie on one plane; this mesher needs a cloud with depth "
                        "(ball-pivoting meshes flat clouds)")


def _libc_flush() -> None:
    with contextlib.suppress(Exception):
        ctypes.CDLL(None).fflush(None)


@contextlib.contextmanager
def native_output():
    """Keep what C++ code prints on file descriptors 1 and 2 (Open3D, PoissonRecon) off the terminal.

    Yields a list that, after the block, holds that text with terminal colour codes removed
    (``PC4NOVIS_DEBUG=1`` lets it through instead).
    """
    caught: list[str] = []
    if os.environ.get("PC4NOVIS_DEBUG"):
        yield caught
        return
    for s in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            s.flush()
    saved = [os.dup(1), os.dup(2)]
    with tempfile.TemporaryFile() as tmp:
        try:
            os.dup2(tmp.fileno(), 1)
            os.dup2(tmp.fileno(), 2)
            yield caught
        finally:
            _libc_flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            tmp.seek(0)
            caught.append(_ANSI.sub("", tmp.read().decode("utf-8", "replace")).strip())


def native_message(exc: BaseException) -> str:
    """The first line of a native library's exception text, without colour codes or log prefixes."""
    text = _ANSI.sub("", str(exc)).strip()
    text = re.sub(r"^\[Open3D (ERROR|WARNING|INFO)\]\s*", "", text.splitlines()[0] if text else "")
    return text or type(exc).__name__
