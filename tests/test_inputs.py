"""Input images: every format in, a corpus of malformed files out with one clear line, masks, framing."""

import math
import os
import signal

import numpy as np
import pytest
from PIL import Image

from malformed import build_corpus


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    return build_corpus(str(tmp_path_factory.mktemp("corpus")))


def test_corpus_is_large_enough(corpus):
    assert len(corpus) >= 30


def test_every_malformed_input_ends_cleanly(corpus, tiny_weights, tmp_path, capsys):
    """Each file: exit 0 with a valid output, or exit 1 with one 'error:' line; never a traceback,
    a hang (alarm), or a partial file."""
    from pc4novis.apps.cli import main

    def alarm(*_):
        raise TimeoutError("input took over 60 s")

    old = signal.signal(signal.SIGALRM, alarm)
    results = {}
    try:
        for name, path in sorted(corpus.items()):
            out = tmp_path / f"{name}.out.png"
            signal.alarm(60)
            try:
                rc = main(["synthesize", path, "--azimuth", "30", "-o", str(out), "--weights", tiny_weights])
            finally:
                signal.alarm(0)
            err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip() and not ln.startswith("note:")]
            results[name] = rc
            if rc == 0:
                assert out.is_file() and Image.open(out).size == (32, 32), name
                assert not err, (name, err)
            else:
                assert rc == 1, (name, rc)
                assert len(err) == 1 and err[0].startswith("error: ") and "Traceback" not in err[0], (name, err)
                assert not out.exists(), name
                assert "Error:" not in err[0].split(":", 2)[1] or "cannot read" in err[0], (name, err)
            assert not [p for p in os.listdir(tmp_path) if p.startswith(".tmp")], name
    finally:
        signal.signal(signal.SIGALRM, old)
    valid = {"gray16.png", "gray8.png", "palette_transparent.png", "rgba_cutout.png", "la.png", "cmyk.jpg",
             "photo.webp", "photo.bmp", "photo.tiff", "png_named.jpg", "animated.gif", "exif_rotated.jpg",
             "trailing_garbage.jpg"}
    ok = {n for n, rc in results.items() if rc == 0}
    assert valid <= ok and ok - valid <= {"full_frame_object.png"}, ok ^ valid  # noise: either answer is fair
    print(f"{len(results)} inputs: {len(ok)} valid results, {len(results) - len(ok)} clear errors")


def test_exif_orientation_and_16_bit(corpus):
    from pc4novis.nvs.photo.read import read_rgba

    a = read_rgba(corpus["exif_rotated.jpg"])
    b = read_rgba(corpus["png_named.jpg"])
    assert a.shape == b.shape and np.abs(a - b).mean() < 0.05  # turned back upright
    g = read_rgba(corpus["gray16.png"])
    assert g.dtype == np.float32 and 0.0 <= g.min() and g.max() <= 1.0 and len(np.unique(g[..., 0])) > 2


def _paste(rgba: np.ndarray, bg: np.ndarray, scale: float, oy: int, ox: int):
    from skimage.transform import resize

    h = int(rgba.shape[0] * scale)
    small = resize(rgba, (h, h), order=1, anti_aliasing=True)
    out = bg.copy()
    a = small[..., 3:]
    out[oy:oy + h, ox:ox + h] = small[..., :3] * a + out[oy:oy + h, ox:ox + h] * (1 - a)
    gt = np.zeros(bg.shape[:2], bool)
    gt[oy:oy + h, ox:ox + h] = a[..., 0] > 0.5
    return out, gt


def test_background_removal_on_a_coloured_checker(input_png):
    from pc4novis.nvs.photo.matte import remove_background

    rgba = np.asarray(Image.open(input_png).convert("RGBA"), np.float32) / 255
    yy, xx = np.mgrid[:240, :240]
    ch = ((yy // 30 + xx // 30) % 2)[..., None]
    bg = ch * np.array([0.2, 0.5, 0.3]) + (1 - ch) * np.array([0.85, 0.75, 0.3])
    img, gt = _paste(rgba, bg.astype(np.float32), 2.0, 30, 25)
    for method in ("colour", "net"):  # the shipped matting net (weights/matte.safetensors) must be there
        m = remove_background(img, method)
        iou = (m & gt).sum() / (m | gt).sum()
        assert iou > 0.9, (method, iou)


def test_framing_centres_and_fills(input_png):
    from pc4novis.nvs.photo.load import load_image

    rgba = np.asarray(Image.open(input_png).convert("RGBA"), np.float32) / 255
    bg = np.full((200, 300, 3), (0.3, 0.4, 0.8), np.float32)
    img, gt = _paste(rgba, bg, 0.9, 100, 10)  # off-centre, partly small
    p = os.path.join(os.path.dirname(input_png), "offcentre.png")
    Image.fromarray(np.round(img * 255).astype(np.uint8)).save(p)
    inp = load_image(p, 64)
    assert inp.mask_source == "auto-salient+net"
    ys, xs = np.nonzero(inp.mask[0].numpy())
    side = max(ys.max() - ys.min() + 1, xs.max() - xs.min() + 1)
    assert abs(side / 64 - 0.73) < 0.06
    assert abs((ys.max() + ys.min()) / 2 - 31.5) <= 1.5 and abs((xs.max() + xs.min()) / 2 - 31.5) <= 1.5
    # the frame transform maps the original box centre to the model image centre
    gy, gx = np.nonzero(gt)
    cx, cy = (gx.min() + gx.max() + 1) / 2 - 0.5, (gy.min() + gy.max() + 1) / 2 - 0.5
    s, (ox, oy) = inp.frame["scale"], inp.frame["offset"]
    assert abs(s * cx + ox - 31.5) < 1.5 and abs(s * cy + oy - 31.5) < 1.5


def test_a_mask_reaching_the_borders_is_flagged(tmp_path, monkeypatch):
    from pc4novis.nvs.photo import matte as images
    from pc4novis.nvs.photo.frame import borders_touched
    from pc4novis.nvs.photo.load import load_image

    m = np.zeros((100, 100), bool)
    m[30:70, 30:70] = True
    assert borders_touched(m) == 0
    m[0:70, 30:100] = True
    assert borders_touched(m) == 2
    img = np.full((120, 160, 3), 0.9, np.float32)
    img[40:80, 50:110] = (0.2, 0.3, 0.7)
    p = str(tmp_path / "box.png")
    Image.fromarray(np.round(img * 255).astype(np.uint8)).save(p)
    assert not any("image borders" in n for n in load_image(p, 32, matte="colour").notes)
    band = np.zeros((120, 160), bool)
    band[40:80, :] = True  # an automatic mask across the whole image: the note says so
    monkeypatch.setattr(images, "remove_background", lambda rgb, method="auto", weights=None, refine="none", **kw: band)
    inp = load_image(p, 32, matte="colour")
    assert inp.mask_source == "auto-colour" and any("image borders" in n for n in inp.notes)


def test_an_unsure_net_names_the_box_and_keeps_its_mask(tmp_path, monkeypatch):
    from pc4novis.nvs.photo import matte
    from pc4novis.nvs.photo.load import load_image

    prob = np.zeros((100, 100), np.float32)
    prob[20:80, 20:80] = 0.95
    prob[20:80, 20:30] = 0.5  # 600 of the mask's 3600 pixels in the unsure band
    assert matte.unsure_share(prob) == pytest.approx(600 / 3600)
    assert matte.unsure_share(np.zeros((8, 8))) == 0.0
    assert matte.unsure_reason({"unsure": 0.1}) is None and matte.unsure_reason({}) is None
    img = np.full((100, 100, 3), 0.9, np.float32)
    img[20:80, 20:80] = (0.2, 0.3, 0.7)
    p = str(tmp_path / "obj.png")
    Image.fromarray(np.round(img * 255).astype(np.uint8)).save(p)
    for band, named in ((0.5, True), (0.95, False)):
        q = prob.copy()
        q[20:80, 20:30] = band
        monkeypatch.setattr(matte, "predict_mask_probability", lambda net, rgb, ws, q=q: q)
        inp = load_image(p, 32, matte="net", refine="none")
        notes = [n for n in inp.notes if "--box" in n]
        assert bool(notes) == named and all("uncertain" in n for n in notes), inp.notes
        assert inp.mask_source == "auto-net"  # the note only: the mask is the net's either way


def test_box_prompt_restricts_the_mask_and_a_doubtful_mask_names_it(tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.nvs.photo.matte import foreground

    img = np.full((100, 140, 3), 0.92, np.float32)
    img[20:60, 15:55] = (0.8, 0.15, 0.1)  # the object
    img[30:70, 90:125] = (0.1, 0.2, 0.8)  # something else on the table
    p = str(tmp_path / "two.png")
    Image.fromarray(np.round(img * 255).astype(np.uint8)).save(p)
    rgba = np.concatenate([img, np.ones_like(img[..., :1])], -1)
    both, src = foreground(rgba, matte="colour")
    assert src == "auto-colour" and both[40, 30] and both[50, 100]
    inp = load_image(p, 32, matte="colour")
    assert any("--box" in n and "pieces" in n for n in inp.notes), inp.notes
    only, src = foreground(rgba, matte="colour", box=(10, 15, 60, 65))
    truth = np.zeros((100, 140), bool)
    truth[20:60, 15:55] = True
    assert src == "auto-colour+box" and (only & truth).sum() / (only | truth).sum() > 0.95 and not only[:, 60:].any()
    boxed = load_image(p, 32, matte="colour", box=(10, 15, 60, 65))
    assert not any("--box" in n for n in boxed.notes) and boxed.mask_source == "auto-colour+box"
    with pytest.raises(UserError, match="outside"):
        foreground(rgba, matte="colour", box=(200, 10, 300, 50))


@pytest.mark.parametrize("text", ["5,5,2,2", "1,2,3", "a,b,c,d", "-1,0,4,4"])
def test_bad_boxes_are_usage_errors(text):
    import argparse

    from pc4novis.nvs.options import box

    with pytest.raises(argparse.ArgumentTypeError):
        box(text)
    assert box("1,2,30.4,40") == (1, 2, 30, 40)


def test_clean_mask_on_the_object_box_equals_the_whole_image():
    """The fast path (a small object in a big photo: cleaned on its box) against the plain whole-image one."""
    from pc4novis.nvs.photo.colour import _clean, clean_mask

    rng = np.random.default_rng(1)
    for _ in range(60):
        H, W = rng.integers(60, 200, 2)
        fg = np.zeros((H, W), bool)
        cy, cx = rng.integers(0, H), rng.integers(0, W)
        for _ in range(rng.integers(1, 6)):
            y, x = cy + rng.integers(-15, 15), cx + rng.integers(-15, 15)
            h, w = rng.integers(1, 20, 2)
            fg[max(0, y):y + h, max(0, x):x + w] = True
        fg &= ~(rng.random((H, W)) < 0.08)  # pinholes to fill, specks to drop
        for hf in (0.002, 0.0, 0.01):
            assert np.array_equal(clean_mask(fg, hf), _clean(fg, max(1, int(hf * H * W)) if hf > 0 else 0, 0.05))


def test_phone_formats_heic_and_avif(tmp_path):
    from pc4novis.nvs.photo.read import read_photo

    yy, xx = np.mgrid[:48, :64]
    im = Image.fromarray(np.stack([xx * 4, yy * 5, 128 + 0 * xx], -1).astype(np.uint8))  # smooth: lossy keeps it
    for fmt in ("heic", "avif"):
        p = str(tmp_path / f"photo.{fmt}")
        if fmt == "heic":
            import pillow_heif

            pillow_heif.from_pillow(im).save(p, quality=90)
        else:
            im.save(p, quality=90)
        ph = read_photo(p)
        assert ph.rgba.shape == (48, 64, 4) and ph.scale == 1.0 and ph.original_size == (64, 48), fmt
        assert np.abs(ph.rgba[..., :3] - np.asarray(im) / 255).mean() < 0.03, fmt


def test_a_large_photo_is_scaled_down_and_a_huge_header_is_refused_in_our_words(tmp_path):
    from malformed import _huge_png_header

    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.photo import read

    w, h = 5000, 3600  # 18 MP: over WORK_PIXELS
    grad = (np.linspace(0, 255, w, dtype=np.float32)[None, :, None] * np.ones((h, 1, 3), np.float32)).astype(np.uint8)
    for fmt in ("jpg", "png"):
        p = str(tmp_path / f"big.{fmt}")
        Image.fromarray(grad).save(p)
        notes: list = []
        ph = read.read_photo(p, notes)
        H, W = ph.rgba.shape[:2]
        assert ph.original_size == (w, h) and W * H <= read.WORK_PIXELS and abs(ph.scale - W / w) < 1e-9, fmt
        assert abs(W / H - w / h) < 0.01 and not notes, fmt  # scaled silently: mask.png keeps the photo's size
        assert abs(ph.rgba[H // 2, W // 2, 0] - 0.5) < 0.02, fmt  # the content, not a crop
    p = tmp_path / "bomb.png"
    p.write_bytes(_huge_png_header(20000, 20000))
    with pytest.raises(UserError, match="too large to decode") as e:
        read.read_photo(str(p))
    assert "DOS" not in str(e.value) and "DecompressionBomb" not in str(e.value)


def test_exif_focal_length_is_read(tmp_path):
    from pc4novis.nvs.photo.read import read_photo

    exif = Image.Exif()
    exif.get_ifd(0x8769)[0xA405] = 26  # FocalLengthIn35mmFilm
    p = str(tmp_path / "phone.jpg")
    Image.new("RGB", (64, 48), "grey").save(p, exif=exif.tobytes())
    assert read_photo(p).focal_35mm == 26.0
    q = str(tmp_path / "plain.jpg")
    Image.new("RGB", (64, 48), "grey").save(q)
    assert read_photo(q).focal_35mm is None
    # no 35 mm value (a Canon EOS 1100D's tags, the photo resized after capture): 55 mm on a 22.99 x 15.11 mm sensor
    exif = Image.Exif()
    ifd = exif.get_ifd(0x8769)
    ifd[0x920A], ifd[0xA20E], ifd[0xA20F], ifd[0xA210] = 55.0, 4720.441988950276, 4786.55462184874, 2
    ifd[0xA002], ifd[0xA003] = 4272, 2848
    c = str(tmp_path / "canon.jpg")
    Image.new("RGB", (64, 43), "grey").save(c, exif=exif.tobytes())
    assert read_photo(c).focal_35mm == pytest.approx(55.0 * 43.2666 / math.hypot(22.987, 15.113), rel=1e-4)
