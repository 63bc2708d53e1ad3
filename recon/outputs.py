"""Output folders that appear complete or not at all.

Files are written into a hidden stage folder beside OUT_DIR and moved in
(one rename each) only after every stage succeeded, so a failed or
interrupted run leaves OUT_DIR as it was.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile

from nvs.errors import UserError
from nvs.export import publish_mode


@contextlib.contextmanager
def staged_dir(out_dir: str):
    """Yield a temp folder; on success its files replace those of the same name in ``out_dir``."""
    out = os.path.abspath(out_dir)
    parent = os.path.dirname(out)
    if os.path.exists(out) and not os.path.isdir(out):
        raise UserError(f"output path exists and is not a folder: {out_dir}")
    try:
        os.makedirs(parent, exist_ok=True)  # like `mkdir -p`: -o out/chair works on a fresh clone
    except OSError as exc:
        raise UserError(f"cannot create the output folder's parent {parent}: {exc.strerror}")
    stage = tempfile.mkdtemp(prefix=f".{os.path.basename(out)}.tmp-", dir=parent)
    try:
        yield stage
        os.makedirs(out, exist_ok=True)
        for name in sorted(os.listdir(stage)):
            src = os.path.join(stage, name)
            publish_mode(src)
            os.replace(src, os.path.join(out, name))
    finally:
        shutil.rmtree(stage, ignore_errors=True)
