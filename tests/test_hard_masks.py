"""The issue's hard cases of background removal, synthetic: each gives a mask with IoU >= 0.8 with the truth, or a
note naming --box (white on white, black on black, a cast shadow on a table, an object touching one border, an
object under 5 % of the image); and real (photos of ``bench/real_photos_rooms``): right, or stopped as doubtful,
and right with the box a user would draw."""

import os

import numpy as np
import pytest
from PIL import Image
from scipy.ndimage import gaussian_filter

pytestmark = pytest.mark.isa  # float thresholds: run again with the narrowest CPU kernels (scripts/test.sh)
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# real photos of the rooms test set, by the hard case they are (issue 57, item 2)
REAL_CASES = {"light on light": ("shiny-sneaker-01", "colorful-sneaker-01", "candle-04"),
              "light on dark": ("robot-toy-00", "robot-toy-03", "duck-toy-00"),
              "dark on dark": ("poop-emoji-00", "rc-car-04"),
              "busy background": ("backpack-dog-00", "backpack-dog-02"),
              "cast shadow": ("duck-toy-03", "wolf-plushie-00")}
KNOWN_FAILURES = {"rc-car-04": "issue 57: the black tyres on dark asphalt are left out (IoU .85) and nothing doubts "
                               "the mask; passing means that is fixed: drop it from KNOWN_FAILURES"}


def scene(kind: str, seed: int = 0, H: int = 240, W: int = 320):
    """A lit round object with a stem, and its true mask, on the background the case names."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[:H, :W].astype(np.float32)
    cy, cx, ry, rx = 130, 160, 60, 45
    if kind == "small":
        ry, rx = 14, 11
    if kind == "border":
        cx = 30
    obj = ((yy - cy) / ry) ** 2 + ((xx - cx) / rx) ** 2 < 1
    obj |= (np.abs(xx - cx) < rx * 0.25) & (yy > cy) & (yy < cy + ry * 1.4)
    shade = 0.75 + 0.25 * np.clip(1 - ((yy - cy + ry * 0.4) ** 2 + (xx - cx + rx * 0.4) ** 2) / (ry * ry * 2), 0, 1)
    if kind == "white":
        bg, col = np.full((H, W, 3), 0.94, np.float32) * (1 - 0.08 * (yy / H))[..., None], np.array([.97, .96, .93])
    elif kind == "black":
        bg, col = np.full((H, W, 3), 0.06, np.float32), np.array([0.12, 0.11, 0.10])
    else:  # a wooden table
        bg = np.empty((H, W, 3), np.float32)
        bg[:] = (0.55, 0.38, 0.22)
        bg += 0.08 * np.sin(xx / 4 + np.sin(yy / 17) * 3)[..., None]
        col = np.array([0.2, 0.5, 0.8])
    img = bg.copy()
    if kind == "shadow":
        img *= (1 - 0.55 * gaussian_filter(np.roll(np.roll(obj, 18, 0), 25, 1).astype(np.float32), 4))[..., None]
    img[obj] = (col * shade[..., None])[obj]
    return np.clip(img + rng.normal(0, 0.01, img.shape), 0, 1).astype(np.float32), obj


@pytest.mark.parametrize("kind", ["white", "black", "shadow", "border", "small"])
def test_hard_case_is_right_or_names_the_box(kind, tmp_path):
    from pc4novis.nvs.photo.load import load_image

    img, true = scene(kind)
    assert true.mean() < (0.05 if kind == "small" else 1)
    p = str(tmp_path / f"{kind}.png")
    Image.fromarray(np.round(img * 255).astype(np.uint8)).save(p)
    inp = load_image(p, 64)
    from pc4novis.nvs.photo.matte import remove_background

    mask = remove_background(img)
    iou = (mask & true).sum() / max((mask | true).sum(), 1)
    named = any("--box" in n for n in inp.notes)
    assert iou >= 0.8 or named, (kind, iou, inp.notes)


def test_close_colours_are_flagged_and_distinct_ones_are_not():
    from pc4novis.nvs.photo.matte import close_to_background

    img, true = scene("white")
    assert close_to_background(img, true)
    img, true = scene("shadow")
    assert not close_to_background(img, true)


@pytest.mark.parametrize("case, photo", [
    pytest.param(c, p, marks=[pytest.mark.xfail(strict=True, reason=KNOWN_FAILURES[p])] if p in KNOWN_FAILURES else [])
    for c, ps in REAL_CASES.items() for p in ps])
def test_real_hard_case_is_right_or_stopped_and_the_box_makes_it_right(case, photo):
    """The default mask of a real photo of each hard case has IoU >= .9 with the hand mask, or the doubt that stops
    reconstruct fires; with the box a user would draw (the hand mask's box grown by 4 %) IoU >= .88."""
    import sys

    sys.path.insert(0, ROOT)
    from bench.bench_real_photos import user_box
    from pc4novis.nvs.photo.matte import doubtful_mask, foreground, remove_background, unsure_reason

    folder = os.path.join(ROOT, "bench", "real_photos_rooms")
    rgb = np.asarray(Image.open(os.path.join(folder, "images", photo + ".jpg")).convert("RGB"), np.float32) / 255
    true = np.asarray(Image.open(os.path.join(folder, "masks", photo + ".png"))) > 127
    iou = lambda m: (m & true).sum() / max((m | true).sum(), 1)  # noqa: E731
    info: dict = {}
    mask = remove_background(rgb, info=info)
    doubt = doubtful_mask(mask, rgb, info) or unsure_reason(info)
    assert iou(mask) >= 0.9 or doubt, (case, photo, iou(mask))
    boxed, _ = foreground(np.concatenate([rgb, np.ones_like(rgb[..., :1])], -1), box=user_box(true))
    assert iou(boxed) >= 0.88, (case, photo, iou(boxed))


# right masks on photographed grounds that the honest stop refused while the renders-only net had a vote there
# (the rooms set's validation subjects; bench/experiments/busy_background.py)
BUSY_RIGHT = ("candle-00", "poop-emoji-04", "wolf-plushie-01")


@pytest.mark.parametrize("photo", BUSY_RIGHT)
def test_a_right_mask_on_a_busy_ground_is_not_stopped(photo):
    """On grass, stone or a sill the default is the salient net alone (``BUSY_BORDER``): IoU >= .9 and no doubt."""
    from pc4novis.nvs.photo.colour import border_busyness
    from pc4novis.nvs.photo.matte import BUSY_BORDER, doubtful_mask, remove_background, unsure_reason

    folder = os.path.join(ROOT, "bench", "real_photos_rooms")
    rgb = np.asarray(Image.open(os.path.join(folder, "images", photo + ".jpg")).convert("RGB"), np.float32) / 255
    true = np.asarray(Image.open(os.path.join(folder, "masks", photo + ".png"))) > 127
    assert border_busyness(rgb) > BUSY_BORDER
    info: dict = {}
    mask = remove_background(rgb, info=info)
    assert "busy" in info and "agree" not in info
    assert (mask & true).sum() / (mask | true).sum() >= 0.9
    assert doubtful_mask(mask, rgb, info) is None and unsure_reason(info) is None


def test_border_busyness_reference_values():
    from pc4novis.nvs.photo.colour import border_busyness

    yy, xx = np.mgrid[:200, :300].astype(np.float32)
    assert border_busyness(np.full((200, 300, 3), 0.4, np.float32)) == 0.0
    # a ramp of 0..1 over 256 px in L: 100 L units over 256 px, ~0.39 a pixel (Sobel / 8 is the per-pixel slope)
    ramp = np.repeat((xx / 299)[..., None], 3, -1)
    assert 0.2 < border_busyness(ramp) < 0.6
    stripes = np.repeat((0.5 + 0.4 * np.sin(xx / 2))[..., None], 3, -1)  # a fine texture: grass, gravel
    assert border_busyness(stripes) > 5
    img = np.full((200, 300, 3), 0.4, np.float32)
    img[40:160, 60:240] = stripes[40:160, 60:240]  # texture inside only: the object, not the ground
    assert border_busyness(img) == 0.0
