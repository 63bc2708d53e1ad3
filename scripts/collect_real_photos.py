"""Collect the real-photo test set of background removal (``bench/real_photos/``) from its sources.

Sources (each photo's author and licence is written to ``bench/real_photos/LICENSES``):
- Debian's ``gcompris-qt-data`` (3.1-2): photos of tools and household objects of GCompris' categorization
  activity, CC0-1.0 or public domain (the activity's README files name author, source and licence).
- github:aws-samples/aws-smart-product-onboarding ``samples/``: product photos of the Amazon Berkeley Objects
  data set, CC BY 4.0 (Amazon.com).
- github:alicevision/dataset_buddha: a Buddha head on a table, CC BY 4.0 (Gasparini, Castan, Lanthony).
- github:KarmenKei/HiimelOyunUhaan ``bd2/photogrammetry_backend/jobs/skull01``: a copy of "Photogrammetry Test
  Set: Skull - Cameramoves - Flash - No Background" by alansartlog, CC BY 4.0.
- github:google/dreambooth ``dataset/``: the photos its authors took themselves (toys, shoes, a candle, a backpack
  on grass, stone, brick, asphalt, benches, window sills, desks), CC BY 4.0 (the repository's licence); its
  Unsplash photos are left out (another licence). ``--set rooms`` (``bench/real_photos_rooms``): issue 57's second
  set, objects where users photograph them.

Photos are resized so their longer side is at most 640 pixels (the only change) and written as PNG (the rooms set:
JPEG at quality 95, as its photos came).
Run once by a developer with the sources at hand (``--gcompris`` an extracted .deb, ``--mirror`` the fetched git
repositories); the set itself is kept in the repository, so nothing here runs in CI.

    python scripts/collect_real_photos.py --gcompris /tmp/gc --mirror /work/.mirror --out bench/real_photos
    python scripts/collect_real_photos.py --gcompris /tmp/gc --set val --out bench/real_photos_val
    python scripts/collect_real_photos.py --mirror /work/.mirror --set rooms

``--set val`` writes the validation set instead: 12 other GCompris photos (``GCOMPRIS_VAL``), for choosing
settings on real photos without looking at the test set.
"""

from __future__ import annotations

import argparse
import io
import os
import struct
import subprocess
import zlib

from PIL import Image, ImageOps

GCOMPRIS_TOOLS = ("cuttingTool hammer1 hammer2 hammer4 hammer5 hammer6 hammer7 measuringTape1 measuringTape2 "
                  "measuringTape3 measuringTape5 measuringTape6 multimeter2 multimeter3 nailCutter "
                  "plier1 plier2 plier3 plier4 scissors1 scissors2 scissors4 screwDriver screwDriver1 "
                  "screwDriver2 spray wrench wrench1").split()
GCOMPRIS_OTHERS = "blackslate buffetset bulb cup pan pencil plate weighingMachine".split()
# the validation set (``bench/real_photos_val``, ``--set val``): other photos of the same activity, no object of
# the test set; left out after a look, as above: a chair against a wall of its colour, a baseball and a tape
# measure white on white, spoons and tweezers on a woven cloth, side cutters on corrugated cardboard, a
# multimeter filling the frame, fish on a reef or half in the dark (GrabCut's masks of them were not right)
GCOMPRIS_VAL = {"tools": "hammer3 hammer8 hammer9 scissors3 screwDriver3 tweezer1".split(),
                "others": "erasers knife volleyball".split(), "fishes": "fish17 fish18 fish28".split()}
ABO = {"B074M5HPBD/dcace9b5.jpg": "led-bulb", "B0799CK52K/528c608a.jpg": "sports-bag",
       "B0799CK52K/d80a51d3.jpg": "sports-bag-strap",
       "B07GTFSCHB/844a1cce.jpg": "vitamin-jar"}
BUDDHA = ("00007", "00018", "00046", "00052")
SKULL = ("01", "09", "17", "25", "41", "57")
# DreamBooth's subjects photographed by its authors (references_and_licenses.txt); dogs left out (not objects),
# fancy_boot too (a fringe of thin strands with background between: no hand mask here would be sure enough),
# and after two tries at their hand masks the red monster toy (long thin limbs over windows and a monitor) and
# three photos (a sneaker's cast shadow, a sloth and a wolf with ground between their limbs): ``ROOMS_DROPPED``;
# red_cartoon too (an artist's drawing, permission given to the authors only). Subject -> who took the photos.
DREAMBOOTH = {"backpack_dog": "Yuanzhen Li", **{s: "Nataniel Ruiz" for s in (
    "bear_plushie candle colorful_sneaker duck_toy grey_sloth_plushie poop_emoji shiny_sneaker "
    "wolf_plushie").split()}, **{s: "Varun Jampani" for s in ("rc_car", "robot_toy")}}
ROOMS_DROPPED = ("colorful_sneaker/03.jpg", "grey_sloth_plushie/01.jpg", "wolf_plushie/04.jpg")
DREAMBOOTH_CREDIT = ("DreamBooth dataset, Ruiz et al. 2023", "CC-BY-4.0", "https://github.com/google/dreambooth")
# left out after a look: an open bag filling the frame, white tape on white, a wooden sickle handle on a beige
# cloth, pliers whose shadow is as dark as they are, a bucket seen through its handle -- no mask we could
# make of them by hand here was sure enough to measure others against (also: a chair against a wall of its
# colour, scissors whose finger holes GrabCut would not open)
MAX_SIDE = 640
README_TYPOS = {"screwDriver.webp": "screDriver.webp"}

ABO_CREDIT = ("Amazon.com (Amazon Berkeley Objects; Collins et al. 2022)", "CC-BY-4.0",
              "https://amazon-berkeley-objects.s3.amazonaws.com/index.html via "
              "github.com/aws-samples/aws-smart-product-onboarding/tree/main/samples")
BUDDHA_CREDIT = ("Simone Gasparini, Fabien Castan, Yann Lanthony (Buddha dataset, doi:10.5281/zenodo.1203283)",
                 "CC-BY-4.0", "https://github.com/alicevision/dataset_buddha")
SKULL_CREDIT = ('alansartlog, "Photogrammetry Test Set: Skull - Cameramoves - Flash - No Background"', "CC-BY-4.0",
                "https://gitlab.com/photogrammetry-test-sets/skull-cameramoves-flash-no-background via "
                "github.com/KarmenKei/HiimelOyunUhaan")


def rcc_files(path: str) -> dict[str, bytes]:
    """The files of a Qt resource bundle (.rcc, format 1-3): name -> bytes."""
    b = open(path, "rb").read()
    if b[:4] != b"qres":
        raise ValueError(f"{path} is not a Qt resource bundle")
    version, tree, data, names = struct.unpack(">IIII", b[4:20])
    entry = 22 if version >= 2 else 14
    out: dict[str, bytes] = {}

    def name(off: int) -> str:
        n, = struct.unpack(">H", b[names + off:names + off + 2])
        return b[names + off + 6:names + off + 6 + 2 * n].decode("utf-16-be")

    def walk(i: int, prefix: str) -> None:
        e = tree + i * entry
        noff, flags = struct.unpack(">IH", b[e:e + 6])
        nm = name(noff) if i else ""
        if flags & 2:  # a directory
            count, first = struct.unpack(">II", b[e + 6:e + 14])
            for c in range(count):
                walk(first + c, prefix + nm + "/")
            return
        doff, = struct.unpack(">I", b[e + 10:e + 14])
        size, = struct.unpack(">I", b[data + doff:data + doff + 4])
        blob = b[data + doff + 4:data + doff + 4 + size]
        out[prefix + nm] = zlib.decompress(blob[4:]) if flags & 1 else blob

    walk(0, "")
    return out


def readme_credits(text: str) -> dict[str, tuple[str, str, str]]:
    """GCompris' image README (blocks of Copyright/Source/License/Files) -> file -> (author, licence, source)."""
    out = {}
    for block in text.strip().split("\n\n"):
        fields, files = {}, []
        for line in block.splitlines():
            key, _, value = line.partition(":")
            if key in ("Copyright", "Source", "License") and value:
                fields[key] = value.strip()
            elif line.strip() and key != "Files":
                files.append(line.strip())
        for f in files:
            out[f] = (fields.get("Copyright", "?"), fields.get("License", "?"), fields.get("Source", "?"))
    return out


def save(im: Image.Image, path: str) -> None:
    """Resized to at most ``MAX_SIDE``; a .jpg path is written at quality 95 (a set of JPEG photos stays small)."""
    im = ImageOps.exif_transpose(im).convert("RGB")
    s = MAX_SIDE / max(im.size)
    if s < 1:
        im = im.resize((round(im.width * s), round(im.height * s)), Image.LANCZOS)
    im.save(path, **({"quality": 95} if path.endswith(".jpg") else {}))


def git_blob(repo: str, path: str) -> bytes:
    return subprocess.run(["git", "-C", repo, "show", f"HEAD:{path}"], check=True, capture_output=True).stdout


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gcompris", help="gcompris-qt-data extracted (dpkg-deb -x); the test and val sets need it")
    ap.add_argument("--mirror", help="folder of fetched repositories (owner+name/repo); test and rooms need it")
    ap.add_argument("--set", choices=("test", "val", "rooms"), default="test")
    ap.add_argument("--out", default=None, help="default: bench/real_photos (test), bench/real_photos_val (val), "
                    "bench/real_photos_rooms (rooms)")
    a = ap.parse_args()
    a.out = a.out or {"test": "bench/real_photos", "val": "bench/real_photos_val",
                      "rooms": "bench/real_photos_rooms"}[a.set]
    if a.set in ("test", "rooms") and not a.mirror:
        ap.error(f"the {a.set} set needs --mirror")
    if a.set in ("test", "val") and not a.gcompris:
        ap.error(f"the {a.set} set needs --gcompris")
    os.makedirs(os.path.join(a.out, "images"), exist_ok=True)
    if a.set == "rooms":
        rows = _dreambooth(a.mirror, a.out)
        _write_licenses(a.out, rows, a.set)
        print(f"{len(rows)} photos -> {a.out}")
        return
    rows = []
    rcc = rcc_files(os.path.join(a.gcompris, "usr/share/gcompris-qt/rcc/categorization.rcc"))
    base = "/gcompris/src/activities/categorization/resource/images/"
    groups = (("tools", GCOMPRIS_TOOLS), ("others", GCOMPRIS_OTHERS)) if a.set == "test" else GCOMPRIS_VAL.items()
    for folder, names in groups:
        credits = readme_credits(rcc[base + folder + "/README"].decode())
        for n in names:
            out = f"gcompris-{n}.png"
            save(Image.open(io.BytesIO(rcc[f"{base}{folder}/{n}.webp"])), os.path.join(a.out, "images", out))
            # the README spells one name wrong
            author, licence, source = credits.get(f"{n}.webp") or credits[README_TYPOS[f"{n}.webp"]]
            rows.append((out, author, licence, f"{source} via Debian gcompris-qt-data 3.1-2 ({folder}/{n}.webp)"))
    if a.set == "test":
        rows += _other_sources(a.mirror, a.out)
    _write_licenses(a.out, rows, a.set)
    print(f"{len(rows)} photos -> {a.out}")


def _other_sources(mirror: str, out_dir: str) -> list[tuple]:
    """The test set's photos from fetched repositories (ABO, the Buddha, the skull): their LICENSES rows."""
    rows = []
    repo = os.path.join(mirror, "aws-samples+aws-smart-product-onboarding/repo")
    for path, n in ABO.items():
        out = f"abo-{n}.png"
        save(Image.open(io.BytesIO(git_blob(repo, "samples/" + path))), os.path.join(out_dir, "images", out))
        rows.append((out, *ABO_CREDIT[:2], f"{ABO_CREDIT[2]} ({path})"))
    repo = os.path.join(mirror, "alicevision+dataset_buddha/repo")
    for n in BUDDHA:
        out = f"buddha-{n}.png"
        save(Image.open(io.BytesIO(git_blob(repo, f"buddha/{n}._c.png"))), os.path.join(out_dir, "images", out))
        rows.append((out, *BUDDHA_CREDIT[:2], f"{BUDDHA_CREDIT[2]} (buddha/{n}._c.png)"))
    repo = os.path.join(mirror, "KarmenKei+HiimelOyunUhaan/repo")
    for n in SKULL:
        out = f"skull-{n}.png"
        p = f"bd2/photogrammetry_backend/jobs/skull01/images/{n}.JPG"
        save(Image.open(io.BytesIO(git_blob(repo, p))), os.path.join(out_dir, "images", out))
        rows.append((out, *SKULL_CREDIT[:2], f"{SKULL_CREDIT[2]} (skull01/images/{n}.JPG)"))
    return rows


def _dreambooth(mirror: str, out_dir: str) -> list[tuple]:
    """The rooms set: every photo of ``DREAMBOOTH``'s subjects, their LICENSES rows."""
    repo = os.path.join(mirror, "google+dreambooth/repo")
    rows = []
    for subject, author in DREAMBOOTH.items():
        files = subprocess.run(["git", "-C", repo, "ls-tree", "--name-only", "HEAD", f"dataset/{subject}/"],
                               check=True, capture_output=True, text=True).stdout.split()
        for path in sorted(files):
            if path.endswith(ROOMS_DROPPED):
                continue
            out = f"{subject.replace('_', '-')}-{os.path.basename(path)[:-4]}.jpg"
            save(Image.open(io.BytesIO(git_blob(repo, path))), os.path.join(out_dir, "images", out))
            rows.append((out, f"{author} ({DREAMBOOTH_CREDIT[0]})", DREAMBOOTH_CREDIT[1],
                         f"{DREAMBOOTH_CREDIT[2]} ({path})"))
    return rows


def _write_licenses(out_dir: str, rows: list[tuple], which: str) -> None:
    kind = {"test": "test set", "val": "validation set",
            "rooms": "second test set (objects where users photograph them)"}[which]
    with open(os.path.join(out_dir, "LICENSES"), "w") as f:
        f.write(f"# Real-photo {kind} of background removal: file, "
                "author, licence, source.\n"
                "# Every photo was resized to at most 640 pixels on its longer side; the masks in masks/ are ours\n"
                "# (made with scripts/make_photo_masks.py, checked by eye on contact_sheet.png), CC0-1.0.\n")
        for r in rows:
            f.write("\t".join(r) + "\n")


if __name__ == "__main__":
    main()
