"""Atomic file writes: a temp file in the same folder, renamed into place."""

from __future__ import annotations

import os
import tempfile

from PIL import Image

from .errors import UserError


def atomic_save_image(img: Image.Image, path: str, **kw) -> None:
    """Save a PIL image so that ``path`` is either the old file or the complete new one."""
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UserError(f"output folder does not exist: {d}")
    ext = os.path.splitext(path)[1].lower() or ".png"
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=ext, dir=d)
    os.close(fd)
    try:
        img.save(tmp, **kw)
        publish_mode(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m


def publish_mode(path: str) -> None:
    """Give a temp file/folder (created 0600/0700 by tempfile) the usual mode under the umask."""
    os.chmod(path, (0o777 if os.path.isdir(path) else 0o666) & ~_umask())


def atomic_write_json(path: str, obj) -> None:
    """Write JSON so that ``path`` is either the old file or the complete new one."""
    import json

    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UserError(f"output folder does not exist: {d}")
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".json", dir=d)
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(obj, f, indent=1)
        publish_mode(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
