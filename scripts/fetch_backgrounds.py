"""Photographic training backgrounds for the matting net, from Debian packages (issue 18).

    python scripts/fetch_backgrounds.py data/backgrounds

Downloads (``apt-get download``, no root needed) and unpacks:
- ``plasma-workspace-wallpapers``: KDE's photographic wallpapers (water, a jetty, cups, leaves, a forest, ...);
- ``mate-backgrounds``: the "nature" photographs;
- ``gcompris-qt-data``: the photographs of GCompris' erase, explore and photo-hunter activities (landscapes,
  rooms, animals, monuments, instruments) -- never its categorization activity, whose photos are the real-photo
  test set (``bench/real_photos``);
- ``gimp-data``: GIMP's patterns (wood, marble, fabric, leather, stone: table tops and cloths), tiled when used.
Writes ``photos/*.jpg`` (longer side at most 1024) and ``textures/*.png``; the images stay training data
(not shipped with pc4novis; their packages' licences are GPL / CC-BY-SA / CC0, see each package's copyright).
"""

from __future__ import annotations

import glob
import io
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from collect_real_photos import rcc_files  # noqa: E402

PLASMA = ("BytheWater", "ColdRipple", "ColorfulCups", "DarkestHour", "EveningGlow", "FallenLeaf", "Grey", "Kite",
          "OneStandsOut", "Path", "summer_1am")
GCOMPRIS = ("erase", "explore_monuments", "explore_world_animals", "explore_farm_animals", "explore_world_music",
            "photo_hunter")
MAX_SIDE = 1024


def read_pat(data: bytes) -> Image.Image:
    """A GIMP pattern (.pat: big-endian header size, version, width, height, bytes per pixel, 'GPAT', name)."""
    header, _, w, h, bpp = (int.from_bytes(data[i:i + 4], "big") for i in range(0, 20, 4))
    px = np.frombuffer(data[header:header + w * h * bpp], np.uint8).reshape(h, w, bpp)
    mode = {1: "L", 2: "LA", 3: "RGB", 4: "RGBA"}[bpp]
    return Image.fromarray(px if bpp > 1 else px[..., 0], mode).convert("RGB")


def save_photo(im: Image.Image, path: str) -> None:
    im = im.convert("RGB")
    s = MAX_SIDE / max(im.size)
    if s < 1:
        im = im.resize((round(im.width * s), round(im.height * s)), Image.LANCZOS)
    im.save(path, quality=92)


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "data/backgrounds"
    os.makedirs(os.path.join(out, "photos"), exist_ok=True)
    os.makedirs(os.path.join(out, "textures"), exist_ok=True)
    n = {"photos": 0, "textures": 0}
    with tempfile.TemporaryDirectory() as tmp:
        pkgs = ["plasma-workspace-wallpapers", "mate-backgrounds", "gcompris-qt-data", "gimp-data"]
        subprocess.run(["apt-get", "download", *pkgs], cwd=tmp, check=True, capture_output=True)
        root = os.path.join(tmp, "x")
        for deb in glob.glob(os.path.join(tmp, "*.deb")):
            subprocess.run(["dpkg-deb", "-x", deb, root], check=True)
        for name in PLASMA:
            imgs = glob.glob(os.path.join(root, f"usr/share/wallpapers/{name}/contents/images/*.*"))
            best = max(imgs, key=lambda p: Image.open(p).size[0] if Image.open(p).size[0] <= 2560 else 0)
            save_photo(Image.open(best), os.path.join(out, "photos", f"plasma-{name}.jpg"))
            n["photos"] += 1
        for p in sorted(glob.glob(os.path.join(root, "usr/share/backgrounds/mate/nature/*.jpg"))):
            save_photo(Image.open(p), os.path.join(out, "photos", f"mate-{os.path.basename(p)}"))
            n["photos"] += 1
        for act in GCOMPRIS:
            files = rcc_files(os.path.join(root, f"usr/share/gcompris-qt/rcc/{act}.rcc"))
            for k, data in sorted(files.items()):
                if not k.lower().endswith((".webp", ".jpg", ".jpeg", ".png")):
                    continue
                im = Image.open(io.BytesIO(data))
                if min(im.size) < 400 or im.mode in ("RGBA", "LA", "P"):  # cut-outs and drawings are not photos
                    continue
                save_photo(im, os.path.join(out, "photos", f"gcompris-{act}-{n['photos']:03d}.jpg"))
                n["photos"] += 1
        for p in sorted(glob.glob(os.path.join(root, "usr/share/gimp/2.0/patterns/**/*.pat"), recursive=True)):
            im = read_pat(open(p, "rb").read())
            if min(im.size) >= 48:
                im.save(os.path.join(out, "textures", f"gimp-{os.path.basename(p)[:-4]}.png"))
                n["textures"] += 1
    print(f"{n['photos']} photos, {n['textures']} textures -> {out}")


if __name__ == "__main__":
    main()
