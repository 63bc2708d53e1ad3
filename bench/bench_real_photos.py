"""Background removal on real photographs: the project's own test set ``bench/real_photos`` (issue 18).

    python bench/bench_real_photos.py [--set test|val|rooms|rooms-val] [--methods auto,salient,net,colour]
                                      [--refine none,grabcut]
                                      [--json docs/results/real_photos.json] [--box-worst 5]
                                      [--sheet docs/images/real_photo_failures.png] [--rotations 0,90,180,270]
                                      [--doubt]

For every photo of ``bench/real_photos/images`` (50 photos of single objects from four sources, see its
LICENSES; ``--set val``: the 12 photos of ``bench/real_photos_val``, other objects of one of those sources, for
choosing settings without the test set; ``--set rooms``: 38 of the 52 photos of ``bench/real_photos_rooms``, toys,
shoes and a backpack on grass, stone, brick, asphalt, benches and sills, issue 57's second test set, its bar mean
>= 0.90; ``--set rooms-val``: the other 14, three subjects kept apart for choosing settings) the automatic mask of
each method (``nvs.photo.matte.MATTE_METHODS``) and refinement
(``nvs.photo.refine.REFINE_METHODS``) is compared with the hand-checked mask in ``masks/``: IoU per photo,
the mean, the share of photos with IoU >= 0.9 (the issue's bars: >= 85 %, mean >= 0.92). ``--box-worst K``
reruns the K worst photos of the default (the first method with the default refinement, else the first listed)
with a ``--box`` a user would draw: the true mask's bounding box grown by 4 % of its size (``--box-all``: every
photo so, with the same method and refinement); ``--rotations``: every photo turned by each listed angle (multiples
of 90 degrees; a tool lies at any angle: the figures pool all turns). ``--sheet`` draws the photos under 0.9 of the
default method (photo, true mask, automatic mask) so every failure is seen. ``--doubt``: how often the honest
stop of ``reconstruct`` fires on the default's right masks (IoU >= 0.9) and on its wrong ones (under 0.8).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

SET = os.path.join(ROOT, "bench", "real_photos")
ROOMS = os.path.join(ROOT, "bench", "real_photos_rooms")
SETS = {"test": SET, "val": os.path.join(ROOT, "bench", "real_photos_val"), "rooms": ROOMS, "rooms-val": ROOMS}
# the rooms folder's subjects kept for choosing settings ("rooms-val"); "rooms" is the others (the test photos)
ROOMS_VAL = ("candle-", "poop-emoji-", "wolf-plushie-")


def set_photos(name: str) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """``load_set`` of the set called ``name`` (a ``SETS`` key): the rooms folder split by subject."""
    photos = load_set(SETS[name])
    if name.startswith("rooms"):
        photos = [p for p in photos if p[0].startswith(ROOMS_VAL) == (name == "rooms-val")]
    return photos


def load_set(folder: str = SET) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """[(name, rgb (H, W, 3) float32 0..1, true mask (H, W) bool)] of the test set (photos PNG or JPEG, masks PNG)."""
    from PIL import Image

    out = []
    for f in sorted(os.listdir(os.path.join(folder, "images"))):
        name = f[:-4]
        rgb = np.asarray(Image.open(os.path.join(folder, "images", f)).convert("RGB"), np.float32) / 255.0
        mask = np.asarray(Image.open(os.path.join(folder, "masks", name + ".png"))) > 127
        out.append((name, rgb, mask))
    return out


def iou(a: np.ndarray, b: np.ndarray) -> float:
    union = np.logical_or(a, b).sum()
    return float(np.logical_and(a, b).sum() / union) if union else 1.0


def user_box(mask: np.ndarray, grow: float = 0.04) -> tuple[int, int, int, int]:
    """The box a user would draw round the object: the true mask's bounding box grown by ``grow`` of its size."""
    ys, xs = np.nonzero(mask)
    H, W = mask.shape
    g = int(round(grow * max(ys.max() - ys.min(), xs.max() - xs.min())))
    return (max(0, xs.min() - g), max(0, ys.min() - g), min(W, xs.max() + 1 + g), min(H, ys.max() + 1 + g))


def box_prompt_mask(rgb: np.ndarray, true: np.ndarray, **kw) -> np.ndarray:
    """The box prompt's mask of the photo ``rgb`` (H, W, 3) with the box a user would draw round ``true``
    (``user_box``); ``kw``: ``foreground``'s (matte, refine)."""
    from pc4novis.nvs.photo.matte import foreground

    opaque = np.concatenate([rgb, np.ones_like(rgb[..., :1])], -1)
    return foreground(opaque, box=user_box(true), **kw)[0]


def turned(photos: list, rotations: list[int]) -> list:
    """``photos`` turned by each of ``rotations`` (multiples of 90 degrees), the masks with them; 0 keeps a name."""
    if any(r % 90 for r in rotations):
        raise SystemExit("error: --rotations takes multiples of 90")
    return [(name if r % 360 == 0 else f"{name}@{r % 360}", np.ascontiguousarray(np.rot90(rgb, r // 90)),
             np.ascontiguousarray(np.rot90(mask, r // 90))) for r in rotations for name, rgb, mask in photos]


def summary(ious: list[float]) -> dict:
    a = np.asarray(ious)
    return {"mean_iou": round(float(a.mean()), 4), "median_iou": round(float(np.median(a)), 4),
            "share_iou_0.9": round(float((a >= 0.9).mean()), 4), "n": int(a.size)}


def failure_sheet(rows, masks, path: str, tile: int = 120) -> None:
    """Photo | true mask | automatic mask, one row per photo under IoU 0.9."""
    from PIL import Image, ImageDraw

    bad = [r for r in rows if r["iou"] < 0.9]
    sheet = Image.new("RGB", (3 * tile, max(1, len(bad)) * (tile + 14)), "white")
    draw = ImageDraw.Draw(sheet)
    for i, r in enumerate(bad):
        rgb, true, auto = masks[r["photo"]]
        for k, im in enumerate((rgb, true, auto)):
            im = Image.fromarray((im * 255).astype(np.uint8))
            im.thumbnail((tile - 4, tile - 4))
            sheet.paste(im, (k * tile, i * (tile + 14)))
        draw.text((2, i * (tile + 14) + tile), f"{r['photo']}  IoU {r['iou']:.3f}", fill="black")
    tmp = path + ".tmp.png"
    sheet.save(tmp)
    os.replace(tmp, path)


def doubt_rates(rows: list[dict]) -> dict:
    """How often ``reconstruct``'s honest stop (rows' "doubt": ``doubtful_mask`` or ``unsure_reason``, as
    ``load_image`` asks them) fires on the default's masks: among those with IoU >= 0.9 (a stop the user did not
    need) and under 0.8."""
    good, bad = [r for r in rows if r["iou"] >= 0.9], [r for r in rows if r["iou"] < 0.8]
    return {"stopped_of_right": f"{sum(r['doubt'] is not None for r in good)} of {len(good)}",
            "stopped_of_wrong": f"{sum(r['doubt'] is not None for r in bad)} of {len(bad)}"}  # (per photo: the rows)


def main() -> None:
    from pc4novis.nvs.photo.matte import MATTE_METHODS, doubtful_mask, remove_background, unsure_reason
    from pc4novis.nvs.photo.refine import DEFAULT_REFINE, REFINE_METHODS

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", choices=tuple(SETS), default="test",
                    help="test: bench/real_photos; val: bench/real_photos_val; rooms: bench/real_photos_rooms (issue "
                         "57's second test set) but rooms-val's three subjects, kept for choosing settings")
    ap.add_argument("--methods", default="auto,salient,net,colour",
                    help="nvs.photo.matte.MATTE_METHODS, the first is the default's (auto: salient + matting net)")
    ap.add_argument("--refine", default=",".join(REFINE_METHODS))
    ap.add_argument("--box-worst", type=int, default=5)
    ap.add_argument("--box-all", action="store_true", help="also every photo with a user's box")
    ap.add_argument("--doubt", action="store_true", help="also how often the honest stop fires on right / wrong masks")
    ap.add_argument("--json", default=None)
    ap.add_argument("--sheet", default=None)
    ap.add_argument("--rotations", default="0",
                    help="each photo turned by these multiples of 90 degrees (e.g. 0,90,180,270: objects lying at "
                         "any angle), its true mask with it; the figures pool every turn")
    a = ap.parse_args()
    photos = turned(set_photos(a.set), [int(r) for r in a.rotations.split(",")])
    methods = a.methods.split(",")
    if any(m not in MATTE_METHODS for m in methods):
        sys.exit(f"error: --methods takes {','.join(MATTE_METHODS)}")
    import torch

    torch.set_num_threads(2)  # as recorded: the benches run on 2 threads
    refines = a.refine.split(",")
    results: dict = {"set": a.set, "photos": len(photos), "rotations": a.rotations, "methods": {}}
    default = f"{methods[0]}+{DEFAULT_REFINE if DEFAULT_REFINE in refines else refines[0]}"  # what users get
    per_photo: dict = {}
    shown: dict = {}
    for m in methods:
        for r in refines:
            key = f"{m}+{r}"
            rows, times = [], []
            for name, rgb, true in photos:
                info: dict = {}
                t0 = time.perf_counter()
                auto = remove_background(rgb, m, refine=r, info=info)
                times.append(time.perf_counter() - t0)
                rows.append({"photo": name, "iou": round(iou(auto, true), 4)})
                if a.doubt and key == default:  # the honest stop's question, as load_image asks it
                    rows[-1]["doubt"] = doubtful_mask(auto, rgb, info) or unsure_reason(info)
                if key == default:
                    shown[name] = (rgb, true, auto)
            results["methods"][key] = {**summary([x["iou"] for x in rows]),
                                       "median_seconds": round(float(np.median(times)), 4)}
            per_photo[key] = rows
            print(f"{key:16s} " + "  ".join(f"{k} {v}" for k, v in results["methods"][key].items()))
    worst = sorted(per_photo[default], key=lambda x: x["iou"])[:a.box_worst]
    box_rows = []
    for w in worst:
        name, rgb, true = next(p for p in photos if p[0] == w["photo"])
        mask = box_prompt_mask(rgb, true, matte=methods[0], refine=default.split("+")[1])
        box_rows.append({"photo": name, "iou_auto": w["iou"], "iou_box": round(iou(mask, true), 4)})
        print(f"--box on {name}: {w['iou']:.3f} -> {box_rows[-1]['iou_box']:.3f}")
    if a.box_all:
        ious = []
        for name, rgb, true in photos:
            ious.append(iou(box_prompt_mask(rgb, true, matte=methods[0], refine=default.split("+")[1]), true))
        results["box_all"] = summary(ious)
        print("--box on every photo: " + "  ".join(f"{k} {v}" for k, v in results["box_all"].items()))
    if a.doubt:
        results["doubt"] = doubt_rates(per_photo[default])
        print(f"the honest stop: {results['doubt']['stopped_of_right']} masks with IoU >= 0.9, "
              f"{results['doubt']['stopped_of_wrong']} under 0.8")
    results["default"] = default
    results["box_on_worst"] = box_rows
    results["per_photo"] = per_photo
    if a.sheet:
        failure_sheet(per_photo[default], shown, a.sheet)
    if a.json:
        tmp = a.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump(results, f, indent=1)
        os.replace(tmp, a.json)


if __name__ == "__main__":
    main()
