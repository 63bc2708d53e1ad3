"""Atomic file writes: a temp file in the same folder, renamed into place."""

from __future__ import annotations

import contextlib
import json
import os
import tempfile

from PIL import Image

from .errors import UserError


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m


def publish_mode(path: str) -> None:
    """Give a temp file/folder (created 0600/0700 by tempfile) the usual mode under the umask."""
    os.chmod(path, (0o777 if os.path.isdir(path) else 0o666) & ~_umask())


def make_output_folder(path: str) -> None:
    """Create the folder ``path`` will be written to. Trainers call it first, so a bad output path
    fails at once and not at the first checkpoint or at the end, minutes or hours in."""
    try:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot create the output folder of {path}: {exc.strerror}")


@contextlib.contextmanager
def atomic_path(path: str):
    """Yield a temp path next to ``path``; on success it replaces ``path``, on failure it is removed.

    So ``path`` is always either the old file or the complete new one.
    """
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UserError(f"output folder does not exist: {d}")
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=os.path.splitext(path)[1], dir=d)
    os.close(fd)
    try:
        yield tmp
        publish_mode(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def atomic_save_image(img: Image.Image, path: str, **kw) -> None:
    """Save a PIL image atomically; the format follows the extension (PNG without one)."""
    fmt = kw.pop("format", None) or (None if os.path.splitext(path)[1] else "PNG")
    with atomic_path(path) as tmp:
        img.save(tmp, format=fmt, **kw)


def atomic_write_json(path: str, obj) -> None:
    with atomic_path(path) as tmp:
        with open(tmp, "w") as f:
            json.dump(obj, f, indent=1)
