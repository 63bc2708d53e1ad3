"""Make the masks of the real-photo test set (``bench/real_photos``) semi-automatically, and their contact sheet.

Each mask is OpenCV's GrabCut seeded by hints a person wrote in ``hints.json`` after looking at the photo (never
by pc4novis' own background removal, which the set measures): ``box`` (x0, y0, x1, y1) holds the object
(default: the photo inset by 2 %), ``fg`` / ``bg`` rectangles are surely object / surely background (``cut``: removed afterwards), ``t``
a colour-distance start for plain light backgrounds (``threshold_init``; ``parts`` keeps every part of it at least
that share of the largest, for photos of several objects), ``holes`` opens the object's holes
that show background (``open_holes``; ``holes_t``: those within that colour distance of the border's median),
``fg_poly`` / ``bg_poly`` polygons [[x, y], ...] surely object / background (a white part on white, a shadowed
hole: no colour tells them; they and ``fg`` hold after the holes are opened), ``iters``
the GrabCut iterations. ``contact_sheet.png`` shows every photo with its mask's outline and the background
dimmed, for the check by eye; a mask that looks wrong there gets more hints and is made again.

    python scripts/make_photo_masks.py bench/real_photos [NAME ...]
"""

from __future__ import annotations

import json
import os
import sys

import cv2
import numpy as np
from PIL import Image, ImageDraw


def threshold_init(rgb: np.ndarray, hint: dict, box: tuple) -> np.ndarray:
    """GrabCut labels from a colour distance to the photo's border colour (median) above ``t``: for plain light
    backgrounds, where GrabCut from a box takes the background's brightest part for object. Pixels ``band`` or more
    inside that mask are surely object, those ``band`` or more outside surely background, GrabCut decides between."""
    H, W = rgb.shape[:2]
    x = rgb.astype(np.float32)
    border = np.concatenate([x[0], x[-1], x[:, 0], x[:, -1]])
    init = np.linalg.norm(x - np.median(border, 0), axis=-1) > hint["t"]
    x0, y0, x1, y1 = box
    inside = np.zeros((H, W), bool)
    inside[y0:y1, x0:x1] = True
    k = np.ones((3, 3), np.uint8)
    init = cv2.morphologyEx((init & inside).astype(np.uint8), cv2.MORPH_CLOSE, k, iterations=hint.get("close", 2))
    n, lab, stats, _ = cv2.connectedComponentsWithStats(init, connectivity=8)
    if n > 1:  # the largest part, or with ``parts`` every part at least that share of the largest (a set of spoons)
        area = stats[1:, cv2.CC_STAT_AREA]
        init = np.isin(lab, 1 + np.nonzero(area >= hint.get("parts", 1.0) * area.max())[0]).astype(np.uint8)
    flood = np.pad(1 - init, 1, constant_values=1)  # fill holes: what the outside cannot reach
    cv2.floodFill(flood, None, (0, 0), 2)
    init = (flood[1:-1, 1:-1] != 2).astype(np.uint8)
    band = hint.get("band", 2)
    sure = cv2.erode(init, k, iterations=band).astype(bool)
    maybe = cv2.dilate(init, k, iterations=band).astype(bool)
    labels = np.full((H, W), cv2.GC_BGD, np.uint8)
    labels[maybe & inside] = cv2.GC_PR_BGD
    labels[init.astype(bool) & inside] = cv2.GC_PR_FGD
    labels[sure] = cv2.GC_FGD
    return labels


def gmm_loglik(x: np.ndarray, model: np.ndarray) -> np.ndarray:
    """Log-likelihood (N,) of colours x (N, 3) under GrabCut's 5-component colour model (1, 65): weights, means,
    covariances, as OpenCV packs them."""
    w, mu, cov = model[0, :5], model[0, 5:20].reshape(5, 3), model[0, 20:65].reshape(5, 3, 3)
    out = np.full(len(x), -np.inf)
    for k in range(5):
        if w[k] <= 0:
            continue
        c = cov[k] + 1e-3 * np.eye(3)
        d = x - mu[k]
        m = np.einsum("ni,ij,nj->n", d, np.linalg.inv(c), d)
        out = np.logaddexp(out, np.log(w[k]) - 0.5 * (m + np.log(np.linalg.det(c)) + 3 * np.log(2 * np.pi)))
    return out


def open_holes(bgr: np.ndarray, out: np.ndarray, bgd: np.ndarray, fgd: np.ndarray) -> np.ndarray:
    """Enclosed regions of the mask whose colours the background model explains better than the object model
    (a scissors' finger holes, the gaps of a chair's back: GrabCut's smoothness term keeps them closed)."""
    x = bgr.reshape(-1, 3).astype(np.float64)
    bg = (gmm_loglik(x, bgd) > gmm_loglik(x, fgd) + 2.0).reshape(out.shape) & out
    n, lab, stats, _ = cv2.connectedComponentsWithStats(bg.astype(np.uint8), connectivity=4)
    keep = out.copy()
    for i in range(1, n):
        if stats[i, cv2.CC_STAT_AREA] >= 0.002 * out.size:
            keep[lab == i] = False
    return cv2.morphologyEx(keep.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)).astype(bool)


def polygons(polys, shape: tuple[int, int]) -> np.ndarray:
    """(H, W) bool: inside any of the polygons [[x, y], ...] (a white part on a white background, which no colour
    separates: drawn by hand)."""
    out = np.zeros(shape, np.uint8)
    for p in polys:
        cv2.fillPoly(out, [np.asarray(p, np.int32)], 1)
    return out.astype(bool)


def grabcut_mask(rgb: np.ndarray, hint: dict) -> np.ndarray:
    """rgb (H, W, 3) uint8, hints -> mask (H, W) bool."""
    H, W = rgb.shape[:2]
    m = int(0.02 * max(H, W))
    x0, y0, x1, y1 = hint.get("box", (m, m, W - m, H - m))
    if "t" in hint:
        mask = threshold_init(rgb, hint, (x0, y0, x1, y1))
    else:
        mask = np.full((H, W), cv2.GC_BGD, np.uint8)
        mask[y0:y1, x0:x1] = cv2.GC_PR_FGD
    for a, b, c, d in hint.get("bg", ()):
        mask[b:d, a:c] = cv2.GC_BGD
    for a, b, c, d in hint.get("fg", ()):
        mask[b:d, a:c] = cv2.GC_FGD
    sure, never = polygons(hint.get("fg_poly", ()), (H, W)), polygons(hint.get("bg_poly", ()), (H, W))
    mask[sure], mask[never] = cv2.GC_FGD, cv2.GC_BGD
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(0)  # GrabCut's k-means start: the same mask whichever photos run before
    cv2.grabCut(np.ascontiguousarray(rgb[..., ::-1]), mask, None, bgd, fgd, hint.get("iters", 8), cv2.GC_INIT_WITH_MASK)
    out = (mask == cv2.GC_FGD) | (mask == cv2.GC_PR_FGD)
    if hint.get("holes"):
        out = open_holes(np.ascontiguousarray(rgb[..., ::-1]), out, bgd, fgd)
    if "holes_t" in hint:  # holes by colour: parts of the mask within holes_t of the border's median colour
        x = rgb.astype(np.float32)
        border = np.concatenate([x[0], x[-1], x[:, 0], x[:, -1]])
        like_bg = (np.linalg.norm(x - np.median(border, 0), axis=-1) < hint["holes_t"]) & out
        n, lab, stats, _ = cv2.connectedComponentsWithStats(like_bg.astype(np.uint8), connectivity=4)
        for i in range(1, n):
            if stats[i, cv2.CC_STAT_AREA] >= 0.002 * out.size:
                out[lab == i] = False
        out = cv2.morphologyEx(out.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)).astype(bool)
    for a, b, c, d in hint.get("fg", ()):  # surely object also after the holes are opened (a shiny blade)
        out[b:d, a:c] = True
    out = (out | sure) & ~never
    for a, b, c, d in hint.get("cut", ()):  # not the object, whatever GrabCut says (a thing beside it)
        out[b:d, a:c] = False
    if hint.get("largest", True):  # one object: keep its largest piece (and what touches it)
        n, lab, stats, _ = cv2.connectedComponentsWithStats(out.astype(np.uint8), connectivity=8)
        if n > 2:
            keep = 1 + np.argmax(stats[1:, cv2.CC_STAT_AREA])
            out = lab == keep
    return out


def overlay(rgb: np.ndarray, mask: np.ndarray) -> Image.Image:
    """The photo with the background dimmed and the mask's outline in red."""
    out = rgb.astype(np.float32)
    out[~mask] = out[~mask] * 0.35 + np.array([0, 0, 90]) * 0.65
    edge = mask ^ cv2.erode(mask.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    out[edge] = (255, 0, 0)
    return Image.fromarray(out.clip(0, 255).astype(np.uint8))


def image_path(folder: str, name: str) -> str:
    """The photo called ``name`` in ``folder``/images: a PNG, or a JPEG (a set collected from JPEG photos)."""
    png = os.path.join(folder, "images", name + ".png")
    return png if os.path.exists(png) else png[:-4] + ".jpg"


def contact_sheet(folder: str, names: list[str], tile: int = 150, cols: int = 6) -> None:
    rows = (len(names) + cols - 1) // cols
    sheet = Image.new("RGB", (cols * 2 * tile, rows * (tile + 14)), "white")
    draw = ImageDraw.Draw(sheet)
    for i, n in enumerate(names):
        rgb = np.asarray(Image.open(image_path(folder, n)).convert("RGB"))
        mask = np.asarray(Image.open(os.path.join(folder, "masks", n + ".png"))) > 127
        x, y = (i % cols) * 2 * tile, (i // cols) * (tile + 14)
        for k, im in enumerate((Image.fromarray(rgb), overlay(rgb, mask))):
            im.thumbnail((tile - 4, tile - 4))
            sheet.paste(im, (x + k * tile, y))
        draw.text((x + 2, y + tile), n, fill="black")
    tmp = os.path.join(folder, ".contact_sheet.tmp.png")
    sheet.quantize(256, dither=Image.Dither.NONE).save(tmp, optimize=True)  # a picture to check by eye: 256 colours do
    os.replace(tmp, os.path.join(folder, "contact_sheet.png"))


def main() -> None:
    folder, only = sys.argv[1], set(sys.argv[2:])
    hints_path = os.path.join(folder, "hints.json")
    hints = json.load(open(hints_path)) if os.path.exists(hints_path) else {}
    names = sorted(f[:-4] for f in os.listdir(os.path.join(folder, "images")) if f.endswith((".png", ".jpg")))
    os.makedirs(os.path.join(folder, "masks"), exist_ok=True)
    for n in names:
        out = os.path.join(folder, "masks", n + ".png")
        if only and n not in only and os.path.exists(out):
            continue
        rgb = np.asarray(Image.open(image_path(folder, n)).convert("RGB"))
        Image.fromarray(grabcut_mask(rgb, hints.get(n, {})).astype(np.uint8) * 255).save(out)
    contact_sheet(folder, names)
    print(f"{len(names)} masks, contact sheet {os.path.join(folder, 'contact_sheet.png')}")


if __name__ == "__main__":
    main()
