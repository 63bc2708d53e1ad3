"""GrabCut mask refinement (nvs.photo.refine) and the real-photo test set it is measured on."""

import os

import numpy as np
import pytest

from pc4novis.nvs.photo.refine import REFINE_METHODS, grabcut_refine, refine_mask

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _scene(seed=0):
    """A noisy orange disc on a noisy grey-blue textured background, and its true mask."""
    rng = np.random.default_rng(seed)
    H, W = 160, 200
    yy, xx = np.mgrid[:H, :W]
    true = (yy - 80) ** 2 + (xx - 95) ** 2 < 45 ** 2
    rgb = np.empty((H, W, 3), np.float32)
    rgb[:] = (0.35, 0.4, 0.5)
    rgb += 0.05 * np.sin(xx / 3.0)[..., None]
    rgb[true] = (0.9, 0.5, 0.1)
    rgb += rng.normal(0, 0.03, rgb.shape).astype(np.float32)
    return np.clip(rgb, 0, 1), true


def _iou(a, b):
    return (a & b).sum() / (a | b).sum()


def test_grabcut_snaps_a_blurred_mask_to_the_photo():
    rgb, true = _scene()
    yy, xx = np.mgrid[:160, :200]
    # a net's edge: wavy, 3 px out here, 3 px in there, and a blob of background taken for object
    r, th = np.hypot(yy - 80, xx - 95), np.arctan2(yy - 80, xx - 95)
    rough = (r < 45 + 3.5 * np.sin(7 * th)) | ((yy - 80) ** 2 + (xx - 143) ** 2 < 6 ** 2)
    before, after = _iou(rough, true), _iou(grabcut_refine(rgb, rough), true)
    assert before < 0.9 and after > 0.97, (before, after)


def test_grabcut_is_deterministic_and_keeps_degenerate_masks():
    rgb, true = _scene(1)
    rough = np.roll(true, 6, axis=1)
    assert np.array_equal(grabcut_refine(rgb, rough), grabcut_refine(rgb, rough))
    empty = np.zeros_like(true)
    assert not grabcut_refine(rgb, empty).any()
    assert grabcut_refine(rgb, ~empty).all()


def test_grabcut_on_a_large_photo_works_at_a_bounded_size():
    rgb, true = _scene(2)
    big = np.repeat(np.repeat(rgb, 8, 0), 8, 1)  # 1280 x 1600
    m = np.repeat(np.repeat(np.roll(true, 5, axis=0), 8, 0), 8, 1)
    out = grabcut_refine(big, m, max_side=200)
    ref = np.repeat(np.repeat(true, 8, 0), 8, 1)
    assert out.shape == big.shape[:2] and _iou(out, ref) > 0.93


def test_random_walker_snaps_a_rough_mask_and_keeps_thin_parts():
    """scikit-image's random walker in GrabCut's ring: the wavy edge snaps to the disc; a bar thinner than the ring
    keeps its seeds (the mask's skeleton), which the eroded core alone loses."""
    from pc4novis.nvs.photo.refine import random_walker_refine

    rgb, true = _scene()
    yy, xx = np.mgrid[:160, :200]
    r, th = np.hypot(yy - 80, xx - 95), np.arctan2(yy - 80, xx - 95)
    rough = r < 45 + 3 * np.sin(7 * th)
    assert _iou(rough, true) < 0.92 and _iou(random_walker_refine(rgb, rough, band=0.04, beta=400), true) > 0.97
    bar = np.zeros_like(true)
    bar[76:80, 20:180] = True  # 4 px thick, 160 long: the 4 % ring (6 px) erodes it away
    thin = np.where(true[..., None], np.roll(rgb, 100, axis=1), rgb)  # the background alone, no disc
    thin[bar] = (0.9, 0.5, 0.1)
    bar[76:78, 120:180] = False  # the mask misses half the bar's width over a stretch
    kept = random_walker_refine(thin, bar, band=0.04, beta=400)
    lost = random_walker_refine(thin, bar, band=0.04, beta=400, skeleton=False)
    whole = np.zeros_like(true)
    whole[76:80, 20:180] = True
    assert _iou(kept, whole) > 0.95 and _iou(lost, whole) == _iou(bar, whole) < 0.85, (_iou(kept, whole),
                                                                                        _iou(lost, whole))
    assert REFINE_METHODS["random-walker"] is random_walker_refine
    assert not random_walker_refine(rgb, np.zeros_like(true)).any()


def test_unknown_refinement_is_a_user_error():
    from pc4novis.nvs.errors import UserError

    rgb, true = _scene()
    with pytest.raises(UserError, match="grabcut"):
        refine_mask(rgb, true, "magic")
    with pytest.raises(ValueError):
        grabcut_refine(rgb, true[:10])
    assert set(REFINE_METHODS) >= {"none", "grabcut"}


@pytest.mark.parametrize("which, least", [("real_photos", 40), ("real_photos_val", 10), ("real_photos_rooms", 30)])
def test_real_photo_set_is_complete_and_licensed(which, least):
    """Every photo has a mask of its size and a LICENSES row naming an allowed licence; at least 40 test photos,
    10 validation photos, 30 of the second test set (issue 57's bar), and no photo in two sets."""
    from PIL import Image

    folder = os.path.join(ROOT, "bench", which)
    names = sorted(f for f in os.listdir(os.path.join(folder, "images")) if f.endswith((".png", ".jpg")))
    rows = {r.split("\t")[0]: r.split("\t") for r in open(os.path.join(folder, "LICENSES")).read().splitlines()
            if r and not r.startswith("#")}
    assert len(names) >= least and sorted(rows) == names
    for other in {"real_photos", "real_photos_val", "real_photos_rooms"} - {which}:
        assert not set(names) & set(os.listdir(os.path.join(ROOT, "bench", other, "images"))), other
    for n in names:
        assert rows[n][2] in ("CC0-1.0", "Public Domain", "CC-BY-4.0"), rows[n]
        im, m = Image.open(os.path.join(folder, "images", n)), Image.open(os.path.join(folder, "masks", n[:-4] + ".png"))
        mask = np.asarray(m) > 127
        assert im.size == m.size and 0.01 < mask.mean() < 0.95, n
    assert os.path.isfile(os.path.join(folder, "contact_sheet.png"))


def test_refine_option_reaches_load_image_and_the_cli_checks_it(tmp_path, capsys):
    from PIL import Image

    from pc4novis.apps.cli import main
    from pc4novis.nvs.photo.load import load_image

    rgb, true = _scene()
    p = str(tmp_path / "disc.png")
    Image.fromarray((rgb * 255).astype(np.uint8)).save(p)
    plain, refined = load_image(p, 32, matte="colour"), load_image(p, 32, matte="colour", refine="grabcut")
    assert plain.mask.sum() > 0 and refined.mask.sum() > 0
    with pytest.raises(SystemExit) as e:
        main(["reconstruct", p, "-o", str(tmp_path / "out"), "--refine", "magic"])
    assert e.value.code == 2 and "grabcut" in capsys.readouterr().err


def test_app_box_field_reaches_the_mask(tmp_path):
    from pc4novis.apps.app import AppOptions, Prompt, Reconstructor, parse_box
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import default_weights

    assert parse_box("") is None and parse_box(" 1,2,30,40 ") == (1, 2, 30, 40)
    with pytest.raises(UserError, match="x0,y0,x1,y1"):
        parse_box("3,3,1,1")
    photo = os.path.join(ROOT, "bench", "real_photos", "images", "gcompris-hammer2.png")
    r = Reconstructor(AppOptions(workdir=str(tmp_path))).run(photo, default_weights(), 4, "", "none", "auto",
                                                              refine="grabcut", prompt=Prompt("60,30,290,200"))
    assert r["summary"]["mask_source"] == "auto-salient+net+box"


def test_auto_refine_runs_the_random_walker_on_a_dark_background_only():
    """The default refinement: the random walker where the photo's border is dark (a dark cloth), the mask
    untouched on a lighter one."""
    from pc4novis.nvs.photo.refine import (AUTO_BAND, AUTO_BETA, DARK_BORDER, DEFAULT_REFINE, auto_refine,
                                           dark_background, random_walker_refine)

    assert DEFAULT_REFINE == "auto" and REFINE_METHODS["auto"] is auto_refine
    rgb, true = _scene(2)
    dark = rgb.copy()
    dark[~true] *= 0.25  # the same scene on a dark cloth: border luminance ~0.1
    assert dark_background(dark) and not dark_background(rgb)
    shrunk = true.copy()
    shrunk[:, 132:] = False  # a mask that lost a strip of the disc: the ring brings part of it back
    assert (auto_refine(rgb, shrunk) == shrunk).all()
    assert np.array_equal(auto_refine(dark, shrunk), random_walker_refine(dark, shrunk, band=AUTO_BAND,
                                                                          beta=AUTO_BETA))
    assert _iou(auto_refine(dark, shrunk), true) > _iou(shrunk, true)
    grey = np.full((40, 40, 3), DARK_BORDER + 0.01, np.float32)  # the threshold is on luminance
    assert not dark_background(grey) and dark_background(grey - 0.02)


def _scene_with_patch():
    """The disc scene with a green patch of background inside a user's box, a colour seen nowhere outside it."""
    rgb, true = _scene(5)
    rgb = rgb.copy()
    rgb[22:45, 128:152] = (0.2, 0.7, 0.25)  # in the box, off the disc
    return rgb, true, (30, 20, 155, 140)


def test_box_prompt_keeps_a_right_mask_and_drops_what_lies_outside_the_box():
    """grabcut_in_box starts from the mask (probably object) and the rest of the box (probably background): a
    right mask stays right, a patch of background inside the box stays out, and what lies outside the box goes."""
    from pc4novis.nvs.photo.refine import grabcut_in_box

    rgb, true, box = _scene_with_patch()
    patch = np.zeros_like(true)
    patch[22:45, 128:152] = True
    spilled = true.copy()
    spilled[:, 160:] = True  # the mask also took background outside the box
    out = grabcut_in_box(rgb, spilled, box)
    assert _iou(out, true) > 0.95 and not out[:, 155:].any()
    assert (out & patch).sum() < 0.05 * patch.sum()
    assert not grabcut_in_box(rgb, np.zeros_like(true), box).any()  # nothing of the mask in the box: nothing


def test_foreground_box_masks_the_box_with_its_margin_and_cuts_to_it(monkeypatch):
    """With --box the automatic mask is made on the box and a tenth of margin (``box_context``), then GrabCut in the
    box; nothing outside the box is foreground."""
    import pc4novis.nvs.photo.matte as M

    rgb, true, box = _scene_with_patch()
    rgba = np.concatenate([rgb, np.ones_like(rgb[..., :1])], -1)
    seen = []
    real = M.remove_background
    monkeypatch.setattr(M, "remove_background", lambda img, *a, **k: seen.append(img.shape[:2]) or real(img, *a, **k))
    mask, src = M.foreground(rgba, matte="colour", box=box)
    x0, y0, x1, y1 = M.box_context(box, rgb.shape[:2])
    assert seen == [(y1 - y0, x1 - x0)] and src == "auto-colour+box"
    assert not mask[:, 155:].any() and not mask[:20].any() and _iou(mask, true) > 0.9


def test_holes_of_the_objects_colours_are_filled_and_gaps_showing_background_stay_open():
    """An orange disc on a textured grey-blue background whose mask lost a patch of the disc (a hole of the
    object's colour: filled) and has a real gap the background shows through (a hole of the background's
    colour: kept); a mask without holes and an empty one come back unchanged."""
    from pc4novis.nvs.photo.refine import fill_object_holes

    rgb, true = _scene()
    yy, xx = np.mgrid[:160, :200]
    gap = (yy - 80) ** 2 + (xx - 80) ** 2 < 10 ** 2  # the background shows through here
    rgb[gap] = rgb[0, 0]
    true = true & ~gap
    lost = (yy - 80) ** 2 + (xx - 112) ** 2 < 9 ** 2  # the net dropped this part of the disc
    got = fill_object_holes(rgb, true & ~lost)
    assert got[lost].all() and not got[gap].any()
    assert (got == true).all()
    assert (fill_object_holes(rgb, true) == true).all()
    assert not fill_object_holes(rgb, np.zeros_like(true)).any()
    with pytest.raises(ValueError, match="disagree"):
        fill_object_holes(rgb[:10], true)


def test_box_context_grows_the_box_by_a_tenth_and_squares_it_inside_the_image():
    from pc4novis.nvs.photo.frame import box_context

    assert box_context((10, 20, 50, 40), (100, 200)) == (6, 18, 54, 42)  # a tenth per axis, at least 2 px
    assert box_context((10, 20, 50, 40), (100, 200), square=True) == (6, 6, 54, 54)  # the shorter side grown
    assert box_context((0, 0, 200, 30), (100, 200), square=True) == (0, 0, 200, 100)  # clipped to the image
    assert box_context((150, 80, 198, 98), (100, 200), square=True) == (146, 46, 200, 100)  # kept inside it
