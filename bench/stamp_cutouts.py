"""Half of the photographed stamps as training cut-outs: a diagnostic of issue 18 (R58), never for a shipped net.

    python bench/stamp_cutouts.py [--stamps data/stamps] [--repeat 10] [-o data/stamps/cutouts_A_x10.npz]

Does the matting net fail on real photos because it never saw a real object? The stamps (``scripts/fetch_stamps.py``)
are real objects cut out by hand. This splits them in two by the md5 of their name without a trailing "-N" / "_N"
(so frog and frog-1 fall on the same side): A (parity 0) becomes a cut-out file for ``pc4novis train-matte
--cutouts data/matte/cutouts256.npz,OUT`` (each stamp padded square, 256², repeated ``--repeat`` times so that it is
a share of every batch), B stays held out; the split goes to OUT's ``.json``. A net trained on it is for measuring
only: the stamps are GPL-2 and our validation set, and pc4novis trains on Sweet Home 3D (docs/experiment-log.md, Real
photos: "Real objects in training").
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)


def stamp_half(image: str) -> str:
    """'A' or 'B': the md5 parity of the stamp's name without its extension and a trailing -N / _N."""
    stem = re.sub(r"[-_]\d+$", "", image.rsplit(".", 1)[0])
    return "AB"[int(hashlib.md5(stem.encode()).hexdigest(), 16) % 2]


def main() -> None:
    from PIL import Image

    from bench.bench_stamps import square_rgba
    from pc4novis.nvs.data.cutouts import save_cutouts
    from pc4novis.nvs.export import atomic_write_json

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--stamps", default=os.path.join(ROOT, "data", "stamps"))
    p.add_argument("--repeat", type=int, default=10)
    p.add_argument("-o", "--out", default=os.path.join(ROOT, "data", "stamps", "cutouts_A_x10.npz"))
    a = p.parse_args()
    manifest = os.path.join(a.stamps, "manifest.json")
    if not os.path.exists(manifest):
        sys.exit(f"error: {manifest} not found; run: python scripts/fetch_stamps.py {a.stamps}")
    names = [s["image"] for s in json.load(open(manifest))["stamps"]]
    split = {h: [n for n in names if stamp_half(n) == h] for h in "AB"}
    if not split["A"]:
        sys.exit(f"error: none of the {len(names)} stamps of {manifest} falls in half A")
    rgba = []
    for n in split["A"]:
        x = (square_rgba(os.path.join(a.stamps, "images", n)) * 255).round().astype(np.uint8)
        rgba.append(np.asarray(Image.fromarray(x, "RGBA").resize((256, 256), Image.LANCZOS)))
    rep = np.concatenate([np.stack(rgba)] * a.repeat)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    save_cutouts(a.out, rep, [f"stamp:{n}" for n in split["A"]] * a.repeat, np.zeros(len(rep)), np.zeros(len(rep)))
    atomic_write_json(a.out[:-len(".npz")] + ".json", split)
    print(f"{len(split['A'])} stamps (A) x {a.repeat} -> {a.out}; {len(split['B'])} held out (B)")


if __name__ == "__main__":
    main()
