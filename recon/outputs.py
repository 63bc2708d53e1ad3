"""Output folders that hold exactly one run's files, appear complete or not at all, and one run at a time.

* Files are written into a hidden stage folder beside OUT (``.OUT.tmp-*``) and
  moved in (one rename each) only after every stage succeeded, so a failed or
  interrupted run leaves OUT as it was.
* The run's manifest (``recon.json`` / ``fuse.json``) lists its files
  (``"files"``); files that an earlier run listed and this run did not write
  are removed, and nothing else in OUT is touched.
* A lock (``flock`` on ``.OUT.lock`` beside OUT) keeps a second run out while
  one is writing; the kernel drops it when its process dies, so a killed run
  leaves no stuck lock. The run that holds the lock removes the stage folders
  of dead runs and, at its end, the lock file.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import glob
import json
import os
import shutil
import tempfile

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.export import publish_mode

MANIFESTS = ("recon.json", "fuse.json")
# what runs wrote before manifests listed their files (removed only beside such a manifest)
LEGACY_OUTPUTS = ("cloud.ply", "views.png", "coarse.png", "mask.png", "preview.png", "recon.json", "fuse.json",
                  "mesh.ply", "mesh.obj", "mesh.glb", "turntable.gif", "viewer.html")

_HELD: dict[str, list] = {}  # lock path -> [fd, depth]: re-entrant within one process


def _paths(out_dir: str) -> tuple[str, str, str]:
    out = os.path.abspath(out_dir)
    parent, name = os.path.dirname(out), os.path.basename(out)
    return out, parent, os.path.join(parent, f".{name}.lock")


def check_writable_folder(out_dir: str) -> None:
    """Fail now (one line) if ``out_dir`` cannot become a folder we write into: probe its nearest existing
    ancestor with a temp file, so a bad -o is found before any work and not at the end of it."""
    out = os.path.abspath(out_dir)
    if os.path.exists(out) and not os.path.isdir(out):
        raise UserError(f"output path exists and is not a folder: {out_dir}")
    probe = out
    while not os.path.isdir(probe):
        if os.path.exists(probe):
            raise UserError(f"cannot create {out_dir}: {probe} is not a folder")
        probe = os.path.dirname(probe)
    try:
        fd, tmp = tempfile.mkstemp(prefix=".pc4novis-probe-", dir=probe)
        os.close(fd)
        os.remove(tmp)
    except OSError as exc:
        raise UserError(f"cannot write to {out_dir}: cannot create files in {probe} ({exc.strerror})")


def check_writable_file(path: str) -> None:
    """The same for an output file: its folder must exist or be creatable, and the path must not be a folder."""
    if os.path.isdir(path):
        raise UserError(f"output path is a folder, not a file: {path}")
    check_writable_folder(os.path.dirname(os.path.abspath(path)) or ".")


@contextlib.contextmanager
def output_lock(out_dir: str):
    """Hold OUT's lock for the block; a clear error at once if another live run holds it."""
    out, parent, lock = _paths(out_dir)
    if lock in _HELD:
        _HELD[lock][1] += 1
        try:
            yield
        finally:
            _HELD[lock][1] -= 1
        return
    try:
        os.makedirs(parent, exist_ok=True)  # like `mkdir -p`: -o out/chair works on a fresh clone
    except OSError as exc:
        raise UserError(f"cannot create the output folder's parent {parent}: {exc.strerror}")
    while True:
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise UserError(f"cannot write to {parent}: {exc.strerror}")
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            os.close(fd)
            if exc.errno not in (errno.EAGAIN, errno.EACCES):
                raise
            try:
                holder = open(lock).read().strip() or "?"
            except OSError:
                holder = "?"
            raise UserError(f"{out_dir} is in use by another pc4novis run (pid {holder}); wait for it to end "
                            "or choose another output folder")
        # the holder before us may have removed the file between our open and our lock: lock the live one
        try:
            same = os.stat(lock).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)
    os.ftruncate(fd, 0)
    os.write(fd, str(os.getpid()).encode())
    _HELD[lock] = [fd, 1]
    try:
        for dead in glob.glob(os.path.join(glob.escape(parent), f".{glob.escape(os.path.basename(out))}.tmp-*")):
            shutil.rmtree(dead, ignore_errors=True)  # we hold the lock: whoever staged these is gone
        yield
    finally:
        del _HELD[lock]
        with contextlib.suppress(OSError):
            os.remove(lock)
        os.close(fd)


def _previous_files(out: str) -> set[str]:
    """The files an earlier run in OUT wrote, from its manifest(s)."""
    files: set[str] = set()
    for m in MANIFESTS:
        p = os.path.join(out, m)
        if not os.path.isfile(p):
            continue
        try:
            listed = json.load(open(p)).get("files")
        except (OSError, ValueError, AttributeError):
            listed = None
        files |= set(listed) if isinstance(listed, list) else set(LEGACY_OUTPUTS)
    return {f for f in files if isinstance(f, str) and f and os.path.basename(f) == f and not f.startswith(".")}


def _list_files(stage: str, manifest: str | None) -> list[str]:
    names = sorted(os.listdir(stage))
    if manifest:
        p = os.path.join(stage, manifest)
        if not os.path.isfile(p):
            raise RuntimeError(f"the run wrote no {manifest}")
        with open(p) as f:
            info = json.load(f)
        info["files"] = names
        with open(p, "w") as f:
            json.dump(info, f, indent=1)
    return names


@contextlib.contextmanager
def staged_dir(out_dir: str, manifest: str | None = None):
    """Yield a temp folder; on success its files replace OUT's, and an earlier run's other files are removed.

    ``manifest``: the JSON file (written into the stage by the caller) that gets the list of the run's files.
    """
    out, parent, _ = _paths(out_dir)
    if os.path.exists(out) and not os.path.isdir(out):
        raise UserError(f"output path exists and is not a folder: {out_dir}")
    with output_lock(out_dir):
        stage = tempfile.mkdtemp(prefix=f".{os.path.basename(out)}.tmp-", dir=parent)
        try:
            yield stage
            names = _list_files(stage, manifest)
            stale = _previous_files(out) - set(names)
            os.makedirs(out, exist_ok=True)
            for name in sorted(names, key=lambda n: n == manifest):  # the manifest last: it says the rest is in
                src = os.path.join(stage, name)
                publish_mode(src)
                os.replace(src, os.path.join(out, name))
            for name in sorted(stale):
                p = os.path.join(out, name)
                if os.path.isfile(p) and not os.path.islink(p):
                    os.remove(p)
        finally:
            shutil.rmtree(stage, ignore_errors=True)
