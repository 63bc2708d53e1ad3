"""The learnt matting net (nvs.models.matte, nvs.photo.matte, nvs.train_matte): shapes, data synthesis, training that helps, exact resume, errors."""

import os
import sys

import numpy as np
import pytest
import torch

from conftest import EXAMPLES


def train_matte(cutouts, out, progress=True, ckpt_every=250, **fields):
    """``nvs.train_matte.train_matte`` with its options given as keywords (the fields of ``MatteTrainOptions``)."""
    import pc4novis.nvs.train_matte as M
    from pc4novis.nvs.jobs import MatteTrainOptions

    return M.train_matte(cutouts, out, MatteTrainOptions(mesh_dir="", output=out, **fields), progress, ckpt_every)


@pytest.fixture(scope="module")
def cutouts(tmp_path_factory):
    from pc4novis.nvs.data.cutouts import render_cutouts

    p = str(tmp_path_factory.mktemp("matte") / "cut.npz")
    info = render_cutouts(EXAMPLES, p, size=48, views=4, progress=False)
    assert info["objects"] == 2 and info["cutouts"] == 8
    return p


def test_net_shapes_any_image_size():
    from pc4novis.nvs.models.matte import MatteNet
    from pc4novis.nvs.photo.matte import predict_probability

    net = MatteNet((4, 8, 8)).eval()
    assert net(torch.rand(2, 3, 16, 24)).shape == (2, 1, 16, 24)
    for H, W in ((37, 61), (200, 90), (9, 9)):
        p = predict_probability(net, np.random.rand(H, W, 3).astype(np.float32), work_size=40)
        assert p.shape == (H, W) and p.dtype == np.float32 and 0 <= p.min() and p.max() <= 1


def test_context_net_shapes_and_grows_from_a_plain_net(cutouts, tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.models.matte import MatteNet
    from pc4novis.nvs.photo.matte import load_matte_net, predict_probability
    from pc4novis.nvs.weights import save_helper_net

    torch.manual_seed(0)
    plain = MatteNet((4, 8, 8)).eval()
    grown = MatteNet((4, 8, 8), context=True).eval()
    assert grown.multiple == 2 * plain.multiple
    missing, unexpected = grown.load_state_dict(plain.state_dict(), strict=False)
    assert not unexpected and missing and all(k.startswith("ctx_") for k in missing)
    x = torch.rand(2, 3, 32, 40)
    with torch.no_grad():  # the context branch starts at zero: the same logits as the plain net
        assert torch.equal(grown(x), plain(x))
    for p in grown.parameters():  # and it does take part once trained
        p.data.add_(0.01)
    with torch.no_grad():
        assert not torch.allclose(grown(x), plain(x))
    assert predict_probability(grown, np.random.rand(37, 61, 3).astype(np.float32), work_size=40).shape == (37, 61)
    save_helper_net(plain, str(tmp_path / "plain.safetensors"), {"format": "pc4novis-matte/1", "channels": [4, 8, 8]})
    card = train_matte(cutouts, str(tmp_path / "g.safetensors"), steps=2, batch_size=2, train_size=32, threads=1,
                       progress=False, init=str(tmp_path / "plain.safetensors"), context=True)
    net, c2 = load_matte_net(str(tmp_path / "g.safetensors"))
    assert card["context"] is True and c2["context"] is True and net.context
    with pytest.raises(UserError, match="cannot grow"):  # a context net cannot lose its level
        train_matte(cutouts, str(tmp_path / "h.safetensors"), steps=2, batch_size=2, train_size=32, threads=1,
                    progress=False, init=str(tmp_path / "g.safetensors"), context=False)


def test_backgrounds_and_examples_are_valid_and_seeded(cutouts):
    from pc4novis.nvs.data.backgrounds import random_background
    from pc4novis.nvs.data.cutouts import synth_example

    cut = np.load(cutouts)["rgba"]
    for s in range(20):
        bg = random_background(np.random.default_rng(s), 40, 56)
        assert bg.shape == (40, 56, 3) and bg.dtype == np.float32 and 0 <= bg.min() and bg.max() <= 1
    a = synth_example(cut, np.random.default_rng(3), 48)
    b = synth_example(cut, np.random.default_rng(3), 48)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    covered = [synth_example(cut, np.random.default_rng(s), 48)[1].mean() for s in range(10)]
    assert all(0 <= c <= 1 for c in covered) and np.mean(covered) > 0.05


def test_cutouts_exclude_objects(tmp_path):
    from pc4novis.nvs.data.cutouts import render_cutouts

    info = render_cutouts(EXAMPLES, str(tmp_path / "c.npz"), size=32, views=2, exclude={"Scopia__smart-car"},
                          progress=False)
    ids = set(np.load(tmp_path / "c.npz")["ids"].tolist())
    assert ids == {"BlendSwap-CC-0__chair"} and info["objects"] == 1


def _iou_on_synthetic(net, cut, n=16, size=48):
    from pc4novis.nvs.photo.matte import predict_probability
    from pc4novis.nvs.data.cutouts import synth_example

    ious = []
    for s in range(n):
        img, a = synth_example(cut, np.random.default_rng(1000 + s), size)
        m, t = predict_probability(net, img, work_size=size) > 0.5, a > 0.5
        ious.append((m & t).sum() / max((m | t).sum(), 1))
    return float(np.mean(ious))


def test_training_learns_the_foreground(cutouts, tmp_path):
    from pc4novis.nvs.models.matte import MatteNet
    from pc4novis.nvs.photo.matte import load_matte_net

    cut = np.load(cutouts)["rgba"]
    torch.manual_seed(0)
    before = _iou_on_synthetic(MatteNet((8, 16, 16, 16)).eval(), cut)
    card = train_matte(cutouts, str(tmp_path / "m.safetensors"), steps=150, batch_size=6, train_size=48, lr=5e-3,
                       threads=2, progress=False, channels=(8, 16, 16, 16))
    net, c2 = load_matte_net(str(tmp_path / "m.safetensors"))
    after = _iou_on_synthetic(net, cut)
    assert card["steps"] == 150 and c2["format"] == "pc4novis-matte/1"
    assert after > before + 0.2 and after > 0.5, (before, after)


def _die_at_batch(M, monkeypatch, n: int):
    """Make train_matte's n-th batch raise KeyboardInterrupt (a kill mid-run); returns the real matte_batch."""
    real, calls = M.matte_batch, {"n": 0}

    def dying(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == n:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(M, "matte_batch", dying)
    return real


def test_training_resumes_exactly_after_a_kill(cutouts, tmp_path, monkeypatch):
    import pc4novis.nvs.train_matte as M
    from safetensors.torch import load_file

    kw = dict(steps=12, batch_size=2, train_size=32, threads=1, progress=False, ckpt_every=4, channels=(4, 8, 8))
    train_matte(cutouts, str(tmp_path / "new" / "a.safetensors"), **kw)  # the folder is made first
    real = _die_at_batch(M, monkeypatch, 7)
    with pytest.raises(KeyboardInterrupt):
        train_matte(cutouts, str(tmp_path / "b.safetensors"), **kw)
    assert os.path.isfile(tmp_path / "b.ckpt.safetensors") and not os.path.exists(tmp_path / "b.safetensors")
    monkeypatch.setattr(M, "matte_batch", real)
    train_matte(cutouts, str(tmp_path / "b.safetensors"), **kw)
    a, b = load_file(tmp_path / "new" / "a.safetensors"), load_file(tmp_path / "b.safetensors")
    assert all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)
    assert not os.path.exists(tmp_path / "b.ckpt.safetensors")
    # a checkpoint of the old two-file format (no step in its metadata) is one clear error, not a silent restart
    from safetensors.torch import save_file

    from pc4novis.nvs.errors import UserError

    save_file({"net.x": torch.zeros(1)}, str(tmp_path / "c.ckpt.safetensors"))
    with pytest.raises(UserError, match="cannot resume"):
        train_matte(cutouts, str(tmp_path / "c.safetensors"), **kw)
    assert not os.path.exists(tmp_path / "c.safetensors")


def test_training_device_is_a_session_setting(cutouts, tmp_path, monkeypatch):
    import pc4novis.nvs.train_matte as M
    from safetensors.torch import load_file

    from pc4novis.nvs.errors import UserError

    kw = dict(steps=8, batch_size=2, train_size=32, threads=1, progress=False, ckpt_every=4, channels=(4, 8, 8))
    train_matte(cutouts, str(tmp_path / "a.safetensors"), device="cpu", **kw)
    real = _die_at_batch(M, monkeypatch, 6)
    with pytest.raises(KeyboardInterrupt):
        train_matte(cutouts, str(tmp_path / "b.safetensors"), device="cpu", **kw)
    monkeypatch.setattr(M, "matte_batch", real)
    # resumed under another device name (auto: CUDA where there is one), not refused as a changed run
    train_matte(cutouts, str(tmp_path / "b.safetensors"), device="auto", **kw)
    a, b = load_file(tmp_path / "a.safetensors"), load_file(tmp_path / "b.safetensors")
    assert all(v.device.type == "cpu" for v in b.values())  # the weights are saved from the CPU
    if not torch.cuda.is_available():  # the same arithmetic: the same weights
        assert all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)
    with pytest.raises(UserError, match="unknown device"):
        train_matte(cutouts, str(tmp_path / "c.safetensors"), device="tpu", **kw)
    assert not os.path.exists(tmp_path / "c.safetensors")


def test_method_errors_and_colour_fallback(tmp_path, monkeypatch):
    from pc4novis.nvs.photo import matte as images
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.photo.matte import load_matte_net

    img = np.ones((40, 40, 3), np.float32)
    img[10:30, 12:28] = (0.8, 0.1, 0.1)
    with pytest.raises(UserError, match="must be one of"):
        images.remove_background(img, "magic")
    with pytest.raises(UserError, match="must be one of"):
        images.foreground(np.concatenate([img, np.ones_like(img[..., :1])], -1), matte="magic")
    missing = str(tmp_path / "none.safetensors")
    with pytest.raises(UserError, match="matte weights not found"):
        images.remove_background(img, "net", weights=missing)
    monkeypatch.setenv("PC4NOVIS_MATTE", missing)
    m = images.remove_background(img, "auto")  # no weights -> the colour method
    assert m[10:30, 12:28].all() and m.sum() == 20 * 16
    (tmp_path / "bad.json").write_text('{"format": "pc4novis-matte/1", "channels": [4, 8]}')
    (tmp_path / "bad.safetensors").write_bytes(b"not safetensors")
    with pytest.raises(UserError, match="cannot load matte weights"):
        load_matte_net(str(tmp_path / "bad.safetensors"))


def _guided_filter_reference(guide, p, r, eps):
    """He et al.'s guided filter as the paper writes it, in float64 numpy (scipy's box filter, LAPACK's solve)."""
    from scipy.ndimage import uniform_filter

    def box(x):
        return uniform_filter(x, 2 * r + 1, mode="reflect")

    mI = np.stack([box(guide[..., k]) for k in range(3)], -1)
    mp = box(p)
    cov = np.stack([box(guide[..., k] * p) for k in range(3)], -1) - mI * mp[..., None]
    var = np.stack([np.stack([box(guide[..., i] * guide[..., j]) - mI[..., i] * mI[..., j] for j in range(3)], -1)
                    for i in range(3)], -2) + eps * np.eye(3)
    a = np.linalg.solve(var, cov[..., None])[..., 0]
    b = mp - (a * mI).sum(-1)
    return (np.stack([box(a[..., k]) for k in range(3)], -1) * guide).sum(-1) + box(b)


def test_guided_filter_matches_the_reference():
    from pc4novis.nvs.photo.matte import _reflect, guided_filter

    for n, r in [(4, 5), (3, 7), (10, 2)]:  # scipy's "reflect" is numpy's "symmetric", for any radius
        assert _reflect(n, r).tolist() == np.pad(np.arange(n), r, mode="symmetric").tolist()
    rng = np.random.default_rng(1)
    for (h, w), r, eps in [((37, 52), 3, 1e-3), ((20, 9), 6, 1e-4), ((64, 64), 1, 1e-2), ((5, 7), 9, 1e-3)]:
        guide = rng.uniform(0, 1, (h, w, 3))
        guide[:, w // 2:] *= 0.2  # an edge, and flat parts where the systems are eps-sized
        p = (rng.uniform(0, 1, (h, w)) > 0.5).astype(float)
        q = guided_filter(guide, p, r, eps)
        assert q.shape == (h, w) and q.dtype == np.float32
        np.testing.assert_allclose(q, _guided_filter_reference(guide, p, r, eps), atol=1e-5)  # measured ~4e-7


def test_guided_filter_reference_and_edges():
    from scipy.ndimage import uniform_filter

    from pc4novis.nvs.photo.matte import guided_filter

    rng = np.random.default_rng(0)
    guide = rng.uniform(0, 1, (40, 50, 3))
    q = guided_filter(guide, np.full((40, 50), 0.3), 3)
    assert q.shape == (40, 50) and np.allclose(q, 0.3, atol=1e-5)  # a constant input stays constant
    step = np.zeros((40, 50))
    step[:, 25:] = 1.0
    noisy = step + rng.normal(0, 0.3, step.shape)
    guide = np.repeat(step[..., None], 3, -1) * 0.8 + 0.1
    q = guided_filter(guide, noisy, 4, 1e-4)
    box = uniform_filter(noisy, 9, mode="reflect")  # the same window without the guide smears the edge
    err_q, err_box, err_in = (np.abs(x - step).mean() for x in (q, box, noisy))
    assert err_q < 0.5 * err_in and err_q < 0.5 * err_box, (err_q, err_box, err_in)


def test_coarse_to_fine_probability_shapes():
    from pc4novis.nvs.models.matte import MatteNet
    from pc4novis.nvs.photo.matte import predict_mask_probability

    torch.manual_seed(0)
    net = MatteNet((4, 8, 8)).eval()
    with torch.no_grad():
        net.head.bias.fill_(5.0)  # everything foreground: the box is the whole image
    for H, W in ((61, 37), (300, 120)):
        p = predict_mask_probability(net, np.random.rand(H, W, 3).astype(np.float32), work_size=40, object_px=48)
        assert p.shape == (H, W) and p.dtype == np.float32 and 0 <= p.min() and p.max() <= 1 and p.mean() > 0.9
    with torch.no_grad():
        net.head.bias.fill_(-5.0)  # nothing found: pass 1 is returned
    p = predict_mask_probability(net, np.random.rand(50, 50, 3).astype(np.float32), work_size=40)
    assert p.max() < 0.5


def _examples(raw, n, size=48, **kw):
    """``synth_example`` for seeds 0 .. n-1: a list of (image, coverage)."""
    from pc4novis.nvs.data.cutouts import Augment, synth_example

    bank = kw.pop("bank", None)
    return [synth_example(raw, np.random.default_rng(s), size, Augment(**kw), bank) for s in range(n)]


def _off_keeps_old_batches(raw, n, size=48, **off):
    """An augmentation at 0 draws nothing: the very examples (image and coverage) of before it existed."""
    plain, same = _examples(raw, n, size), _examples(raw, n, size, **off)
    assert all(np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) for a, b in zip(plain, same))
    return plain


def _drawn_when_on(raw, name, n=4):
    """``name`` at 0 keeps the old batches; at 1 the examples stay valid and most of them change."""
    plain = _off_keeps_old_batches(raw, n, **{name: 0.0})
    on = _examples(raw, n, **{name: 1.0})
    for img, cov in on:
        assert img.shape == (48, 48, 3) and 0 <= img.min() and img.max() <= 1 and 0 <= cov.min() and cov.max() <= 1
    assert sum(not np.array_equal(p[0], o[0]) for p, o in zip(plain, on)) >= 3


def test_clutter_adds_background_objects_not_foreground(cutouts):

    cut = np.load(cutouts)["rgba"]
    plain = _off_keeps_old_batches(cut, 6, clutter=0.0)
    busy = _examples(cut, 6, clutter=1.0)
    assert sum(not np.array_equal(a[0], b[0]) for a, b in zip(plain, busy)) >= 5  # clutter was drawn
    for img, a in busy:
        assert img.shape == (48, 48, 3) and 0 <= img.min() and img.max() <= 1 and 0 <= a.min() and a.max() <= 1
    # the clutter objects are in the image but not in the coverage: same share of foreground on average
    assert abs(np.mean([a.mean() for _, a in busy]) - np.mean([a.mean() for _, a in plain])) < 0.2


def test_wire_objects_are_thin_frames_that_enclose_background(cutouts):
    from scipy.ndimage import binary_fill_holes

    from pc4novis.nvs.data.cutouts import wire_object

    enclosing = 0
    for s in range(8):
        w = wire_object(np.random.default_rng(s), 64)
        assert w.dtype == np.float32 and w.shape[2] == 4 and max(w.shape[:2]) == 64 and min(w.shape[:2]) >= 8
        assert np.array_equal(w, wire_object(np.random.default_rng(s), 64))  # seeded
        a = w[..., 3]
        assert 0 <= w.min() and w.max() <= 1 and 0.01 < (a > 0.5).mean() < 0.5  # thin lines, not a blob
        enclosing += binary_fill_holes(a > 0.5).sum() > 1.3 * (a > 0.5).sum()
    assert enclosing >= 6  # the closed polygon encloses background (unless it is a thin sliver)
    cut = np.load(cutouts)["rgba"]
    plain = _off_keeps_old_batches(cut, 6, wire=0.0)
    wired = _examples(cut, 6, wire=1.0)
    for img, a in wired:
        assert img.shape == (48, 48, 3) and 0 <= a.min() and a.max() <= 1
    assert np.mean([a.mean() for _, a in wired]) < 0.5 * np.mean([a.mean() for _, a in plain])


def test_punched_holes_only_take_alpha_away(cutouts):
    from pc4novis.nvs.data.cutouts import punch_holes

    raw = np.load(cutouts)["rgba"]
    cut = raw.astype(np.float32) / 255.0
    took = 0
    for s in range(8):
        c = cut[s % len(cut)]
        out = punch_holes(c, np.random.default_rng(s))
        assert out.shape == c.shape and np.array_equal(out[..., :3], c[..., :3])  # colours untouched
        assert np.all(out[..., 3] <= c[..., 3] + 1e-6) and out[..., 3].min() >= 0
        took += out[..., 3].sum() < 0.97 * c[..., 3].sum()
    assert took >= 5  # most draws remove some of the object
    _off_keeps_old_batches(raw, 4, holes=0.0)


def test_decals_repaint_only_the_inside_of_the_object_and_keep_its_alpha(cutouts):
    from scipy.ndimage import binary_erosion

    from pc4novis.nvs.data.cutouts import add_decals

    yy, xx = np.mgrid[:40, :60]
    a = ((((yy - 20) / 16.0) ** 2 + ((xx - 30) / 24.0) ** 2) <= 1).astype(np.float32)[..., None]  # an ellipse
    rgb = np.full((40, 60, 3), 0.5, np.float32)
    changed = 0
    for s in range(8):
        out = add_decals(rgb, a, np.random.default_rng(s))
        assert out.shape == rgb.shape and np.array_equal(out, add_decals(rgb, a, np.random.default_rng(s)))
        diff = np.abs(out - rgb).max(-1) > 1e-6
        assert not (diff & ~binary_erosion(a[..., 0] > 0.9)).any()  # only inside, off the edge
        changed += diff.sum() > 0.02 * a.sum()
    assert changed >= 6  # most draws paint something visible
    assert np.array_equal(add_decals(rgb, np.zeros_like(a), np.random.default_rng(0)), rgb)  # nothing inside
    raw = np.load(cutouts)["rgba"]
    plain = _off_keeps_old_batches(raw, 4, decals=0.0)
    on = _examples(raw, 4, decals=1.0)
    for img, cov in on:
        assert img.shape == (48, 48, 3) and 0 <= img.min() and img.max() <= 1 and 0 <= cov.min() and cov.max() <= 1
    assert sum(not np.array_equal(p[0], o[0]) for p, o in zip(plain, on)) >= 3  # decals were drawn


def test_stretch_changes_the_silhouette_aspect_only_when_asked(cutouts):

    raw = np.load(cutouts)["rgba"][:1]  # one object: any change of aspect is the stretch's

    def aspect(alpha):
        ys, xs = np.nonzero(alpha > 0.5)
        return (np.ptp(ys) + 1) / (np.ptp(xs) + 1)

    _off_keeps_old_batches(raw, 6, 64, stretch=0.0)
    spread = [np.std([np.log(aspect(cov)) for _, cov in _examples(raw, 24, 64, stretch=p)]) for p in (0.0, 1.0)]
    assert spread[1] > 1.5 * spread[0], spread  # one object: the stretch, not the cropping, spreads its aspect


def test_output_folder_is_made_first_or_one_clear_error(tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.export import make_output_folder

    make_output_folder(str(tmp_path / "a" / "b" / "w.safetensors"))
    assert (tmp_path / "a" / "b").is_dir()
    (tmp_path / "file").write_text("x")
    with pytest.raises(UserError, match="cannot create the output folder"):
        make_output_folder(str(tmp_path / "file" / "w.safetensors"))


def test_enclosed_background_is_what_frames_and_legs_enclose():
    import torch

    from pc4novis.nvs.data.cutouts import enclosed_background

    from pc4novis.nvs.train_matte import matte_loss

    a = np.zeros((40, 40), np.float32)
    a[5:35, 5:8] = a[5:35, 32:35] = a[5:8, 5:35] = 1  # an upside-down U: a top rail on two legs
    e = enclosed_background(a)
    assert e[20, 20] and e[33, 20]  # between the legs, also where the U is open
    assert not e[20, 2] and not e[38, 20] and not e[20, 6]  # outside, and the object itself
    assert not enclosed_background(np.zeros((8, 8), np.float32)).any()
    # weights of one are the plain loss; the weighted loss grows where the enclosed pixels are wrong
    logits = torch.zeros(1, 1, 40, 40, requires_grad=True)
    y = torch.from_numpy(a)[None, None]
    assert torch.allclose(matte_loss(logits, y), matte_loss(logits, y, torch.ones_like(y)))
    w = torch.from_numpy(1 + 4.0 * e.astype(np.float32))[None, None]
    matte_loss(logits, y, w).backward()
    g = logits.grad[0, 0].abs()
    assert g[20, 20] > 2 * g[20, 2]  # an enclosed background pixel pulls harder than an outside one


def _distance_reference(x, centres, segments=True):
    """Obviously correct: nearest centre, then every segment between two centres, one at a time."""
    d = np.array([min(np.linalg.norm(p - c) for c in centres) for p in x])
    if segments:
        for i in range(len(centres)):
            for j in range(i + 1, len(centres)):
                a, ab = centres[i], centres[j] - centres[i]
                if ab @ ab <= 1e-9:
                    continue
                t = np.clip((x - a) @ ab / (ab @ ab), 0, 1)
                d = np.minimum(d, np.linalg.norm(x - a - t[:, None] * ab, axis=1))
    return d


def test_distance_to_colours_matches_the_loop_reference():
    from pc4novis.nvs.photo.colour import _distance_to_colours

    rng = np.random.default_rng(0)
    x = rng.uniform(-60, 100, (700, 3))
    centres = rng.uniform(-60, 100, (6, 3))
    centres[4] = centres[3]  # a repeated centre: a zero-length segment is skipped
    for seg in (True, False):
        d = _distance_to_colours(x, centres, seg, chunk=256)  # several chunks
        # float32 (centred): ~1e-4 Lab at the thresholds' distances, a few hundredths right at 0
        ref = _distance_reference(x, centres, seg)
        np.testing.assert_allclose(d, ref, rtol=1e-4, atol=0.05)
        far = ref > 5
        np.testing.assert_allclose(d[far], ref[far], rtol=1e-4, atol=1e-3)
    mid = (centres[0] + centres[1]) / 2  # a mix of two border colours is background only with segments
    assert _distance_to_colours(mid[None], centres)[0] < 0.05 < 1 < _distance_to_colours(mid[None], centres, False)[0]


def test_border_channel_sees_what_the_border_does_not_have():
    from pc4novis.nvs.photo.colour import border_background, border_channel

    img = np.zeros((40, 40, 3), np.float32)
    img[:] = (0.2, 0.4, 0.8)
    img[15:25, 15:25] = (0.9, 0.6, 0.1)  # an orange object on blue
    ch = border_channel(img)
    assert ch.shape == (40, 40) and ch.dtype == np.float32 and ch.min() >= -1 and ch.max() <= 1
    assert ch[20, 20] == 1.0 and ch[2, 2] < -0.99
    # pass 2 sees a crop whose border is the object: the whole photo's background still applies
    crop = img[14:26, 14:26]
    assert border_channel(crop, border_background(img))[6, 6] == 1.0 and border_channel(crop)[6, 6] < -0.99


def test_adapters_grow_from_a_net_without_them_and_train(cutouts, tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.models.matte import MatteNet
    from pc4novis.nvs.photo.matte import load_matte_net, predict_mask_probability
    from pc4novis.nvs.weights import save_helper_net

    torch.manual_seed(0)
    plain = MatteNet((4, 8, 8), context=True).eval()
    grown = MatteNet((4, 8, 8), context=True, adapters=(16, 8)).eval()
    missing, unexpected = grown.load_state_dict(plain.state_dict(), strict=False)
    assert not unexpected and missing and all(k.startswith("adapt.") for k in missing)
    x = torch.rand(2, 3, 32, 40)
    with torch.no_grad():  # zero outputs: the same logits as the net without adapters
        assert torch.equal(grown(x), plain(x))
    logits = grown.train()(x)  # the zero output convs get a gradient, so the adapters do learn
    logits.square().mean().backward()
    assert grown.adapt[0].out.weight.grad.abs().sum() > 0 and grown.adapt[1].out.weight.grad.abs().sum() > 0
    with pytest.raises(ValueError, match="adapters"):
        MatteNet((4, 8), adapters=(8, 8, 8))
    save_helper_net(plain, str(tmp_path / "p.safetensors"),
                    {"format": "pc4novis-matte/1", "channels": [4, 8, 8], "context": True})
    card = train_matte(cutouts, str(tmp_path / "a.safetensors"), steps=2, batch_size=2, train_size=32, threads=1,
                       progress=False, init=str(tmp_path / "p.safetensors"), adapters=(16, 8))
    net, c2 = load_matte_net(str(tmp_path / "a.safetensors"))
    assert card["adapters"] == c2["adapters"] == [16, 8] and net.adapters == (16, 8) and net.context
    assert not torch.equal(net.adapt[0].out.weight, torch.zeros_like(net.adapt[0].out.weight))
    p = predict_mask_probability(net, np.random.rand(70, 50, 3).astype(np.float32), work_size=40, object_px=48)
    assert p.shape == (70, 50) and 0 <= p.min() and p.max() <= 1
    card = train_matte(cutouts, str(tmp_path / "b.safetensors"), steps=1, batch_size=2, train_size=32, threads=1,
                       progress=False, init=str(tmp_path / "a.safetensors"))  # default: as --init
    assert card["adapters"] == [16, 8]
    with pytest.raises(UserError, match="cannot grow"):  # adapters are kept, only added
        train_matte(cutouts, str(tmp_path / "c.safetensors"), steps=1, batch_size=2, train_size=32, threads=1,
                    progress=False, init=str(tmp_path / "a.safetensors"), adapters=(16,))
    with pytest.raises(UserError, match="trained from scratch"):  # an init's channels are its own
        train_matte(cutouts, str(tmp_path / "c.safetensors"), steps=1, batch_size=2, train_size=32, threads=1,
                    progress=False, init=str(tmp_path / "a.safetensors"), channels=(8, 8))


def test_border_net_grows_from_an_rgb_net(cutouts, tmp_path):
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.models.matte import MatteNet
    from pc4novis.nvs.photo.matte import load_matte_net, predict_mask_probability
    from pc4novis.nvs.weights import save_helper_net

    torch.manual_seed(0)
    plain = MatteNet((4, 8, 8), context=True).eval()
    save_helper_net(plain, str(tmp_path / "rgb.safetensors"),
                    {"format": "pc4novis-matte/1", "channels": [4, 8, 8], "context": True})
    card = train_matte(cutouts, str(tmp_path / "b.safetensors"), steps=1, batch_size=2, train_size=32, threads=1, lr=1e-12,
                       progress=False, init=str(tmp_path / "rgb.safetensors"), border_colours=True)
    net, c2 = load_matte_net(str(tmp_path / "b.safetensors"))
    assert card["border"] is True and c2["border"] is True and net.border and net.context
    assert net.down[0][0].weight.shape[1] == 4
    x = torch.rand(2, 3, 32, 40)
    with torch.no_grad():  # the grown input starts at zero (lr ~0: one step barely moves it)
        np.testing.assert_allclose(net(torch.cat([x, torch.rand(2, 1, 32, 40)], 1)).numpy(), plain(x).numpy(),
                                   atol=1e-4)
    p = predict_mask_probability(net, np.random.rand(70, 50, 3).astype(np.float32), work_size=40, object_px=48)
    assert p.shape == (70, 50) and 0 <= p.min() and p.max() <= 1
    with pytest.raises(UserError, match="cannot grow"):  # a border net cannot lose its input
        train_matte(cutouts, str(tmp_path / "c.safetensors"), steps=1, batch_size=2, train_size=32, threads=1,
                    progress=False, init=str(tmp_path / "b.safetensors"), border_colours=False)


def test_colour_evidence_is_weighted_by_its_agreement_with_the_net():
    from pc4novis.nvs.photo.colour import add_colour_evidence, colour_weight

    img = np.zeros((60, 60, 3), np.float32)
    img[:] = (0.2, 0.4, 0.8)
    img[20:40, 20:40] = (0.9, 0.6, 0.1)
    p = np.full((60, 60), 0.05, np.float32)
    p[20:40, 20:40] = 0.95
    w, bg = colour_weight(img, p, weight=12.0)  # a clean background that agrees with the net: full weight
    assert w == 12.0
    q = add_colour_evidence(np.full((60, 60), 0.5, np.float32), img, bg, w)  # an unsure net follows the colours
    assert q.shape == (60, 60) and q.dtype == np.float32 and q[20:40, 20:40].min() > 0.99 and q[:15].max() < 0.01
    assert np.allclose(add_colour_evidence(p, img, bg, 0.0), p, atol=1e-6)  # weight 0: the net's own
    noisy = np.random.default_rng(0).uniform(0, 1, (60, 60, 3)).astype(np.float32)
    assert colour_weight(noisy, p)[0] == 0.0  # the colour test calls much of the net's background foreground
    assert colour_weight(img, np.full((60, 60), 0.9, np.float32))[0] == 0.0  # no background to check it on
    same = np.zeros_like(img)
    same[:] = (0.2, 0.4, 0.8)  # the object has the border's colour: the colour test sees nothing, the net does
    assert colour_weight(same, p)[0] == 0.0


def test_photo_like_examples_are_valid_seeded_and_keep_old_batches(cutouts, tmp_path):
    from PIL import Image

    from pc4novis.nvs.data.backgrounds import BackgroundBank, photo_like_background, studio_background
    from pc4novis.nvs.data.cutouts import Augment, camera_effects, cast_shadow, synth_example
    from pc4novis.nvs.errors import UserError

    cut = np.load(cutouts)["rgba"]
    _off_keeps_old_batches(cut, 4, photo=0.0)
    with pytest.raises(UserError, match="fetch_backgrounds"):
        BackgroundBank(str(tmp_path))
    os.makedirs(tmp_path / "photos")
    os.makedirs(tmp_path / "textures")
    rng = np.random.default_rng(0)
    Image.fromarray((rng.uniform(0, 1, (90, 120, 3)) * 255).astype(np.uint8)).save(tmp_path / "photos" / "a.jpg")
    Image.fromarray((rng.uniform(0, 1, (20, 30, 3)) * 255).astype(np.uint8)).save(tmp_path / "textures" / "t.png")
    bank = BackgroundBank(str(tmp_path))
    for s in range(12):
        bg = photo_like_background(np.random.default_rng(s), 40, 56, bank, np.array([0.9, 0.9, 0.9]))
        assert bg.shape == (40, 56, 3) and bg.dtype == np.float32 and 0 <= bg.min() and bg.max() <= 1
    dark = studio_background(np.random.default_rng(1), 64, 64)
    assert 0 <= dark.min() and dark.max() <= 1
    a = synth_example(cut, np.random.default_rng(5), 48, Augment(photo=1.0), bank)
    b = synth_example(cut, np.random.default_rng(5), 48, Augment(photo=1.0), bank)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    for s in range(8):
        img, al = synth_example(cut, np.random.default_rng(s), 48, Augment(photo=1.0), bank)
        assert img.shape == (48, 48, 3) and 0 <= img.min() and img.max() <= 1 and 0 <= al.min() and al.max() <= 1
    # a cast shadow only darkens, and only off the object's own rows above its foot
    img = np.full((40, 40, 3), 0.8, np.float32)
    alpha = np.zeros((40, 40), np.float32)
    alpha[10:30, 15:25] = 1
    shaded = cast_shadow(img, alpha, np.random.default_rng(2))
    assert shaded.max() <= 0.8 + 1e-6 and shaded.min() < 0.75
    assert camera_effects(img, np.random.default_rng(3)).shape == img.shape


def test_recolour_paints_vivid_colours_and_keeps_the_range():
    from pc4novis.nvs.data.cutouts import recolour_object

    grey = np.full((32, 32, 3), 0.5, np.float32)
    outs = [recolour_object(grey, np.random.default_rng(s)) for s in range(8)]
    assert all(o.shape == grey.shape and 0 <= o.min() and o.max() <= 1 for o in outs)
    sat = [float((o.max(-1) - o.min(-1)).max()) for o in outs]
    assert min(sat) > 0.1  # grey became coloured somewhere, every time


def test_closed_form_3x3_solve_matches_lapack():
    """The guided filter's per-pixel 3x3 systems: the adjugate solve against numpy's LAPACK solve."""
    from pc4novis.nvs.photo.matte import _solve3

    rng = np.random.default_rng(0)
    M = rng.random((500, 3, 3))
    A = M @ M.transpose(0, 2, 1) + 1e-3 * np.eye(3)  # covariances + eps, as in the filter; some nearly singular
    b = rng.random((500, 3))
    x = _solve3(torch.from_numpy(A), torch.from_numpy(b)).numpy()
    np.testing.assert_allclose(x, np.linalg.solve(A, b[..., None])[..., 0], rtol=1e-6, atol=1e-8)
    assert _solve3(torch.eye(3)[None] * 2, torch.tensor([[2.0, 4.0, 6.0]])).tolist() == [[1.0, 2.0, 3.0]]


def test_camouflage_paints_a_part_the_ground_colour_and_keeps_the_shading(cutouts):
    from pc4novis.nvs.data.cutouts import camouflage_part

    yy, xx = np.mgrid[:40, :60]
    a = ((((yy - 20) / 16.0) ** 2 + ((xx - 30) / 24.0) ** 2) <= 1).astype(np.float32)[..., None]
    rgb = np.zeros((40, 60, 3), np.float32)
    rgb[..., 0], rgb[..., 2] = 0.8, 0.1 + 0.4 * (xx / 60.0)  # a red object with a shading ramp
    under = np.full((40, 60, 3), (0.9, 0.9, 0.85), np.float32)  # a pale ground
    painted, shading = 0, []
    for s in range(10):
        out = camouflage_part(rgb, a, under, np.random.default_rng(s))
        assert out.shape == rgb.shape and out.dtype == np.float32 and np.array_equal(
            out, camouflage_part(rgb, a, under, np.random.default_rng(s)))
        diff = np.abs(out - rgb).max(-1) > 1e-6
        assert not (diff & (a[..., 0] <= 0.5)).any()  # only the object changes
        if diff.sum() > 0.1 * a.sum():
            painted += 1
            part = out[diff]
            assert np.median(np.abs(part - under[diff]).max(-1)) < 0.25  # near the ground's colour
            shading.append(np.corrcoef(part.mean(-1), rgb[diff].mean(-1))[0, 1])
    assert painted >= 7
    assert np.median(shading) > 0.9 and min(shading) > 0.3  # the object's shading is kept (a highlight aside)
    assert np.array_equal(camouflage_part(rgb, np.zeros_like(a), under, np.random.default_rng(0)), rgb)
    wire = np.zeros_like(a)
    wire[5:35, 29:31] = 1  # a 2-px wire: left alone
    assert np.array_equal(camouflage_part(rgb, wire, under, np.random.default_rng(0)), rgb)
    _drawn_when_on(np.load(cutouts)["rgba"], "camouflage")


def test_cutout_cache_in_a_new_folder_is_made_before_the_render(tmp_path):
    """The cache's folder is made first: it used to fail after the render, minutes in, on a new folder."""
    from pc4novis.nvs.jobs import MatteTrainOptions
    from pc4novis.nvs.train_matte import train_matte_job

    cut = tmp_path / "new" / "cut.npz"
    o = MatteTrainOptions(EXAMPLES, str(tmp_path / "w.safetensors"), cutouts=str(cut), size=32, views=1, limit=1,
                          render_only=True)
    assert train_matte_job(o, progress=False) is None
    assert cut.is_file() and len(np.load(cut)["rgba"]) == 1


def test_sheet_lies_under_the_objects_foot_and_is_background(cutouts):
    from pc4novis.nvs.data.cutouts import lay_sheet

    img = np.full((64, 80, 3), 0.5, np.float32)
    box = (20, 50, 30, 50)  # the object's (y0, y1, x0, x1): its foot at row 50
    laid = 0
    for s in range(10):
        out = lay_sheet(img, box, np.random.default_rng(s))
        assert out.shape == img.shape and out.dtype == np.float32 and 0 <= out.min() and out.max() <= 1
        assert np.array_equal(out, lay_sheet(img, box, np.random.default_rng(s)))
        changed = np.abs(out - img).max(-1) > 0.02
        assert not changed[:box[0] - 2].any()  # nothing far above the object: the sheet is on the ground
        laid += changed[47:50, 36:44].mean() > 0.5  # under the foot (a sheet may be as grey as the ground)
    assert laid >= 8
    _drawn_when_on(np.load(cutouts)["rgba"], "sheet")


def test_close_ups_fill_the_frame_and_leave_it(cutouts):
    raw = np.load(cutouts)["rgba"]
    plain = _off_keeps_old_batches(raw, 6, close_up=0.0)
    close = _examples(raw, 6, close_up=1.0)
    for img, cov in close:
        assert img.shape == (48, 48, 3) and 0 <= cov.min() and cov.max() <= 1
    touching = [sum(bool((edge > 0.5).any()) for edge in (c[0], c[-1], c[:, 0], c[:, -1])) for _, c in close]
    assert min(touching) >= 1  # every close-up leaves the frame
    assert np.mean([c.mean() for _, c in close]) > 1.5 * np.mean([c.mean() for _, c in plain])


def test_turned_cutouts_keep_their_object_at_any_angle(cutouts):
    from pc4novis.nvs.data.cutouts import turn_cutout

    bar = np.zeros((10, 40, 4), np.float32)
    bar[2:8, 2:38] = (0.2, 0.6, 0.9, 1.0)  # a 36 x 6 bar lying flat, with a colour
    up = turn_cutout(bar, 90.0)
    assert up.shape[0] > 30 and up.shape[1] < 10  # now standing, cropped to its object
    assert abs(up[..., 3].sum() - bar[..., 3].sum()) < 0.05 * bar[..., 3].sum()  # the same object, not cut
    inside = up[..., 3] > 0.99
    np.testing.assert_allclose(up[inside][:, :3], np.broadcast_to((0.2, 0.6, 0.9), (inside.sum(), 3)), atol=1e-4)
    diag = turn_cutout(bar, 45.0)
    assert abs(diag.shape[0] - diag.shape[1]) <= 2 and diag.shape[0] > 25
    edge = (diag[..., 3] > 0.1) & (diag[..., 3] < 0.9)  # premultiplied: its edge keeps its colour, no dark fringe
    assert edge.sum() > 20 and np.abs(diag[edge][:, :3] - (0.2, 0.6, 0.9)).max() < 0.02
    _drawn_when_on(np.load(cutouts)["rgba"], "turn")


def test_box_crops_show_one_object_spanning_the_view_as_the_box_prompt_does(cutouts):
    """--box-crop: the example is the view the --box prompt shows the box net: the object's box (a little slack)
    with a tenth's margin, squared, so the object spans most of it; a second object in it is background."""
    from pc4novis.nvs.data.cutouts import box_view

    raw = np.load(cutouts)["rgba"]
    _drawn_when_on(raw, "box_crop")
    for img, cov in _examples(raw, 8, box_crop=1.0):
        ys, xs = np.nonzero((cov > 0.5).any(1))[0], np.nonzero((cov > 0.5).any(0))[0]
        assert max(ys[-1] + 1 - ys[0], xs[-1] + 1 - xs[0]) >= 0.65 * 48
    img = np.zeros((60, 60, 3), np.float32)
    target = np.zeros((60, 60), np.float32)
    target[20:40, 10:50] = 1.0  # a 40 x 20 object; an intruder's pixels are simply not in the target
    img[target > 0] = 1.0
    out, t = box_view(img, target, np.random.default_rng(0), slack=0.0)
    assert out.shape == (60, 60, 3) and t.shape == (60, 60)
    cols = np.nonzero((t > 0.5).any(0))[0]  # 40 px + a 4 px margin each side, at 60 / 48
    assert abs((cols[-1] + 1 - cols[0]) - 40 * 60 / 48) <= 2
    np.testing.assert_allclose(out[..., 0], t, atol=1e-5)  # the image and its target cut alike


def test_photo_stamps_filter_keeps_photos_and_drops_drawings(tmp_path):
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
    from fetch_stamps import MIN_COLOUR_SHARE, colour_share, is_photo_stamp

    rng = np.random.default_rng(0)
    photo = np.zeros((64, 64, 4), np.uint8)
    photo[8:56, 8:56, :3] = rng.integers(0, 256, (48, 48, 3))
    photo[8:56, 8:56, 3] = 255
    drawing = photo.copy()
    drawing[8:56, 8:56, :3] = (200, 30, 30)  # flat shading, one colour
    drawing[8:20, 8:56, :3] = 0  # and a black outline band
    assert colour_share(photo) > 0.5 and colour_share(drawing) < MIN_COLOUR_SHARE
    root = tmp_path / "stamps"
    for rel in ("household/tools/hammer.png", "food/fruit/cartoon/apple.png", "symbols/math/plus.png",
                "animals/fish/cod.png", "animals/fish/cod_back.png", "food/fruit/pear.png"):
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_bytes(b"")
    (root / "food/fruit/pear.svg").write_bytes(b"")  # a drawing shipped as SVG with a PNG beside it
    keep = [rel for rel in ("household/tools/hammer.png", "food/fruit/cartoon/apple.png", "symbols/math/plus.png",
                            "animals/fish/cod.png", "animals/fish/cod_back.png", "food/fruit/pear.png")
            if is_photo_stamp(str(root / rel), str(root))]
    assert keep == ["household/tools/hammer.png", "animals/fish/cod.png"]


def test_bench_stamps_scores_a_folder_and_says_how_to_make_one(tmp_path):
    import json
    import subprocess

    from PIL import Image

    bench = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bench", "bench_stamps.py")
    bad = subprocess.run([sys.executable, bench, "--stamps", str(tmp_path / "none")], capture_output=True, text=True)
    assert bad.returncode == 1 and "scripts/fetch_stamps.py" in bad.stderr and "Traceback" not in bad.stderr
    (tmp_path / "images").mkdir()
    yy, xx = np.mgrid[:60, :90]
    disc = np.zeros((60, 90, 4), np.uint8)
    disc[..., :3] = (40, 90, 200)
    disc[..., 3] = 255 * ((yy - 30) ** 2 / 28 ** 2 + (xx - 45) ** 2 / 40 ** 2 < 1)
    Image.fromarray(disc).save(tmp_path / "images" / "household__disc.png")
    (tmp_path / "manifest.json").write_text(json.dumps({"stamps": [{"image": "household__disc.png"}]}))
    out = tmp_path / "r.json"
    r = subprocess.run([sys.executable, bench, "--stamps", str(tmp_path), "--kinds", "solid", "--json", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.loads(out.read_text())
    assert s["summary"]["all"]["n"] == 1 and s["summary"]["by_group"]["objects"]["n"] == 1
    assert s["rows"][0]["iou"] > 0.9  # a blue disc on one flat colour: any working mask finds it


def test_stamp_cutouts_split_keeps_variants_together_and_writes_half_a(tmp_path):
    import json
    import subprocess

    from PIL import Image

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    sys.path.insert(0, os.path.join(root, "bench"))
    from stamp_cutouts import stamp_half

    assert stamp_half("animals__frog.png") == stamp_half("animals__frog-1.png") == stamp_half("animals__frog_2.png")
    assert {stamp_half(f"food__fruit{i}x.png") for i in range(20)} == {"A", "B"}  # both halves occur
    (tmp_path / "images").mkdir()
    names = [f"household__thing{i}x.png" for i in range(6)]
    for n in names:
        Image.fromarray(np.full((30, 50, 4), 200, np.uint8)).save(tmp_path / "images" / n)
    (tmp_path / "manifest.json").write_text(json.dumps({"stamps": [{"image": n} for n in names]}))
    out = tmp_path / "o" / "cut.npz"
    script = os.path.join(root, "bench", "stamp_cutouts.py")
    r = subprocess.run([sys.executable, script, "--stamps", str(tmp_path), "--repeat", "3", "-o", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    split = json.loads((tmp_path / "o" / "cut.json").read_text())
    assert sorted(split["A"] + split["B"]) == sorted(names) and split["A"] == [n for n in names if stamp_half(n) == "A"]
    with np.load(out) as z:
        assert z["rgba"].shape == (3 * len(split["A"]), 256, 256, 4)
        assert z["rgba"][0, 0, 0, 3] == 0 and z["rgba"][0, 128, 128, 3] == 200  # padded square, centred


def test_the_photos_rgb_view_goes_to_opencv_without_a_copy_and_the_same_pictures():
    """``read.contiguous_source``: the first three channels of a float RGBA photo (a view) are handed to OpenCV as the
    RGBA array itself (a 12 MP photo's copy cost 0.3 s each time); anything else is copied. The mask pictures and
    the downscale for the mask come out the same either way."""
    import cv2

    from pc4novis.nvs.photo.read import contiguous_source
    from pc4novis.recon.preview import photo_mask_pictures

    g = np.random.default_rng(0)
    rgba = g.random((300, 400, 4), dtype=np.float32)
    view, copy = rgba[..., :3], np.ascontiguousarray(rgba[..., :3])
    src, k = contiguous_source(view)
    assert src is rgba and k == 3
    assert contiguous_source(copy)[0] is copy and contiguous_source(rgba[1:, :, :3])[0] is not rgba
    small = cv2.resize(src, (100, 75), interpolation=cv2.INTER_AREA)[..., :k]
    assert np.array_equal(small, cv2.resize(copy, (100, 75), interpolation=cv2.INTER_AREA))
    mask = np.zeros((300, 400), bool)
    mask[50:250, 100:300] = True
    for a, b in zip(photo_mask_pictures(view, mask, (800, 600)), photo_mask_pictures(copy, mask, (800, 600))):
        assert np.array_equal(np.asarray(a), np.asarray(b))
