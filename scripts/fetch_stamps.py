"""Photographs of real objects cut out with their true alpha, for validating background removal (issue 18).

    python scripts/fetch_stamps.py data/stamps

Downloads Debian's ``tuxpaint-stamps-default`` (``apt-get download``, no root needed) and keeps its photographic
stamps: real objects (tools, dishes, fruit, instruments, animals, vehicles, ...) photographed and cut out by hand
by the stamps' authors, so each alpha channel is a mask that no part of pc4novis made. Drawn stamps are left out:
those in ``cartoon`` folders or with an SVG beside them, the symbol, sign, flag, letter and space folders, and any
whose opaque pixels hold few distinct colours (``colour_share`` below ``MIN_COLOUR_SHARE``: flat-shaded drawings
and the grey "tintable" stamps). Writes ``images/<folder>__<name>.png`` (RGBA, longer side at most 256) and
``manifest.json``. The stamps are validation data only: never shipped with pc4novis, never trained on (the
package is GPL-2, see its copyright file); ``bench/bench_stamps.py`` pastes them on backgrounds.
"""

from __future__ import annotations

import glob
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

SKIP_FOLDERS = ("symbols", "town/roadsigns", "town/flags", "space", "cartoon")
MIN_COLOUR_SHARE = 0.05  # drawings: < 0.05 of their opaque pixels have a colour of their own (64 levels a channel)
MIN_OPAQUE = 2000  # pixels
MAX_SIDE = 256


def colour_share(rgba: np.ndarray) -> float:
    """Distinct colours (RGB at 64 levels each) per opaque pixel of ``rgba`` (H, W, 4) uint8: photos ~0.1-0.9,
    flat drawings ~0-0.04."""
    c = rgba[..., :3][rgba[..., 3] > 200].astype(np.int64) // 4
    return len(np.unique(c[:, 0] * 4096 + c[:, 1] * 64 + c[:, 2])) / max(len(c), 1)


def is_photo_stamp(path: str, root: str) -> bool:
    rel = os.path.relpath(path, root)
    stem = path[:-4]
    if any(f"/{f}/" in "/" + rel for f in SKIP_FOLDERS) or os.path.exists(stem + ".svg"):  # a folder at any depth
        return False
    return not stem.endswith(("_back", "_mirror", "_flip"))


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "data/stamps"
    os.makedirs(os.path.join(out, "images"), exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        got = subprocess.run(["apt-get", "download", "tuxpaint-stamps-default"], cwd=tmp, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
        if got.returncode:  # no network, no apt: one line, not a traceback
            last = (got.stderr.strip().splitlines() or ["?"])[-1]
            sys.exit(f"error: apt-get download tuxpaint-stamps-default failed: {last}")
        deb = glob.glob(os.path.join(tmp, "*.deb"))[0]
        subprocess.run(["dpkg-deb", "-x", deb, os.path.join(tmp, "x")], check=True)
        root = os.path.join(tmp, "x/usr/share/tuxpaint/stamps")
        for path in sorted(glob.glob(os.path.join(root, "**/*.png"), recursive=True)):
            if not is_photo_stamp(path, root):
                continue
            im = Image.open(path).convert("RGBA")
            a = np.asarray(im)
            opaque = int((a[..., 3] > 200).sum())
            share = colour_share(a)
            if opaque < MIN_OPAQUE or share < MIN_COLOUR_SHARE or (a[..., 3] > 200).mean() > 0.97:
                continue  # too small, drawn, or not cut out
            rel = os.path.relpath(path, root)
            name = rel[:-4].replace("/", "__")
            s = MAX_SIDE / max(im.size)
            if s < 1:
                im = im.resize((round(im.width * s), round(im.height * s)), Image.LANCZOS)
            im.save(os.path.join(out, "images", name + ".png"))
            rows.append({"image": name + ".png", "source": "tuxpaint-stamps-default/" + rel,
                         "colour_share": round(share, 4)})
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump({"package": "tuxpaint-stamps-default", "licence": "GPL-2 (the package's copyright file)",
                   "stamps": rows}, f, indent=1)
    print(f"{len(rows)} photographic stamps -> {out}")


if __name__ == "__main__":
    main()
