"""The honest stop (issue 57): a doubtful automatic mask ends ``reconstruct`` before the model with exit 1 and one
line, leaving mask.png (the photo's resolution, reusable as --mask) and mask_overlay.png; ``--force`` goes on; a
later failure leaves the same files."""

import json
import os

import numpy as np
import pytest
from PIL import Image, ImageDraw

pytestmark = pytest.mark.isa  # float thresholds: run again with the narrowest CPU kernels (scripts/test.sh)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _armchair(side: int) -> np.ndarray:
    a = Image.open(os.path.join(ROOT, "examples", "images", "armchair.png")).convert("RGBA").resize((side, side))
    return np.asarray(a, np.float32) / 255


def _paste(canvas: np.ndarray, rgba: np.ndarray, y: int, x: int) -> None:
    h, w = rgba.shape[:2]
    a = rgba[..., 3:]
    canvas[y:y + h, x:x + w] = rgba[..., :3] * a + canvas[y:y + h, x:x + w] * (1 - a)


def _save(img: np.ndarray, path) -> str:
    Image.fromarray(np.round(np.clip(img, 0, 1) * 255).astype(np.uint8)).save(path)
    return str(path)


def two_objects(path) -> str:
    """Two armchairs side by side on a light wall: two objects, one photo."""
    img = np.full((240, 400, 3), (0.86, 0.84, 0.80), np.float32)
    _paste(img, _armchair(150), 45, 25)
    _paste(img, _armchair(150), 45, 225)
    return _save(img, path)


def screenshot(path) -> str:
    """A window with a title bar and lines of text: no object at all."""
    im = Image.new("RGB", (480, 320), "white")
    d = ImageDraw.Draw(im)
    d.rectangle((0, 0, 480, 28), fill=(40, 80, 160))
    d.text((10, 8), "Settings - pc4novis", fill="white")
    for i in range(12):
        d.text((14, 44 + 22 * i), f"Line {i}: the quick brown fox jumps over the lazy dog {i * 37}", fill="black")
    im.save(path)
    return str(path)


def _run(args, capsys):
    from pc4novis.apps.cli import main

    rc = main(args)
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip() and not ln.startswith("note:")]
    return rc, err


@pytest.mark.parametrize("make", [two_objects, screenshot], ids=["two_objects", "screenshot"])
def test_a_doubtful_mask_stops_before_the_model_and_leaves_the_mask(make, tiny_weights, tmp_path, capsys, monkeypatch):
    from pc4novis.recon import pipeline

    image = make(tmp_path / "photo.png")
    out = tmp_path / "out"
    called = []
    monkeypatch.setattr(pipeline, "reconstruct", lambda *a, **k: called.append(1))  # the model must not run
    rc, err = _run(["reconstruct", image, "-o", str(out), "--weights", tiny_weights, "--quiet"], capsys)
    assert rc == 1 and not called
    assert len(err) == 1 and err[0].startswith("error: ") and "--box" in err[0] and "--force" in err[0], err
    assert sorted(os.listdir(out)) == ["mask.png", "mask_overlay.png", "recon.json"]
    W, H = Image.open(image).size
    assert Image.open(out / "mask.png").size == (W, H) and Image.open(out / "mask_overlay.png").size == (W, H)
    info = json.load(open(out / "recon.json"))
    assert info["status"] == "stopped" and "--force" in info["reason"]


def test_force_goes_on_and_the_mask_is_reusable(tiny_weights, tmp_path, capsys):
    image = two_objects(tmp_path / "two.png")
    out = tmp_path / "out"
    rc, _ = _run(["reconstruct", image, "-o", str(out), "--weights", tiny_weights, "--quiet"], capsys)
    assert rc == 1
    rc, err = _run(["reconstruct", image, "-o", str(out), "--weights", tiny_weights, "--quiet", "--force"], capsys)
    assert rc == 0, err
    info = json.load(open(out / "recon.json"))
    assert info["mask_doubt"] and info["mask_source"] == "auto-salient+net"
    assert {"cloud.ply", "mask.png", "mask_overlay.png", "model_mask.png"} <= set(os.listdir(out))
    assert Image.open(out / "model_mask.png").size == (32, 32)  # the framed mask the model saw
    # mask.png, as written, is a mask this photo takes: given back it is used as it is, with no doubt
    again = tmp_path / "again"
    rc, err = _run(["reconstruct", image, "-o", str(again), "--weights", tiny_weights, "--quiet", "--mask",
                    str(out / "mask.png")], capsys)
    assert rc == 0, err
    info = json.load(open(again / "recon.json"))
    assert info["mask_source"] == "file" and info["mask_doubt"] is None
    assert np.array_equal(np.asarray(Image.open(again / "mask.png")), np.asarray(Image.open(out / "mask.png")))


def test_a_later_failure_still_leaves_the_mask(tiny_weights, tmp_path, capsys, monkeypatch):
    from pc4novis.nvs.errors import UserError
    from pc4novis.recon import pipeline

    def fail(*a, **k):
        raise UserError("the reconstruction has only 0 points")

    monkeypatch.setattr(pipeline, "reconstruct", fail)
    image = os.path.join(ROOT, "examples", "images", "armchair_on_checker.png")
    out = tmp_path / "out"
    rc, err = _run(["reconstruct", image, "-o", str(out), "--weights", tiny_weights, "--quiet"], capsys)
    assert rc == 1 and "0 points" in err[0]
    assert sorted(os.listdir(out)) == ["mask.png", "mask_overlay.png", "recon.json"]
    assert Image.open(out / "mask.png").size == Image.open(image).size
    assert json.load(open(out / "recon.json"))["status"] == "stopped"


def test_the_bundled_examples_are_not_doubted():
    """The demo's and the README's photos go through without a stop."""
    from pc4novis.nvs.photo.load import load_image

    for name in ("armchair_on_checker.png", "car_on_blobs.jpg"):
        inp = load_image(os.path.join(ROOT, "examples", "images", name), 64, force=False)
        assert inp.doubt is None and inp.mask_source == "auto-salient+net", (name, inp.doubt)
