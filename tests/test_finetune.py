"""finetune-depth: only the depth network changes, and the photometric error on held-out photos with another look drops."""

import os
import shutil

import numpy as np
import pytest
import torch
from PIL import Image

from pc4novis.nvs.data.layout import RenderFolder


def _write_turntable(folder: RenderFolder, out: str, bg=(0.55, 0.6, 0.7), tint=(1.1, 0.95, 0.8), gamma=0.8):
    """Elevation-0 views of a render folder as photos with another look: coloured background, other lighting."""
    os.makedirs(os.path.join(out, "masks"), exist_ok=True)
    views = [i for i in range(len(folder.azimuths)) if abs(folder.elevations[i]) < 1e-6]
    views.sort(key=lambda i: folder.azimuths[i])
    for k, i in enumerate(views):
        rgba = folder.rgba(i)
        a = rgba[..., 3:]
        rgb = np.clip(rgba[..., :3] ** gamma * np.array(tint), 0, 1)
        img = rgb * a + np.array(bg) * (1 - a)
        Image.fromarray(np.round(img * 255).astype(np.uint8)).save(os.path.join(out, f"{k:03d}.png"))
        Image.fromarray(((a[..., 0] > 0.5) * 255).astype(np.uint8)).save(os.path.join(out, "masks", f"{k:03d}.png"))
    return float(np.diff(sorted(folder.azimuths[views]))[0])


def test_finetune_depth_lowers_held_out_photometric_error(tiny_renders, tiny_weights, tmp_path):
    from pc4novis.apps.cli import main
    from pc4novis.nvs.finetune import FinetuneOptions, load_turntables, photometric_eval
    from pc4novis.nvs.weights import load_model, record_metrics

    ids = sorted(d for d in os.listdir(tiny_renders) if os.path.isdir(os.path.join(tiny_renders, d)))
    train_dir, held_dir = str(tmp_path / "photos"), str(tmp_path / "held")
    step = _write_turntable(RenderFolder(os.path.join(tiny_renders, ids[0])), os.path.join(train_dir, "obj"))
    _write_turntable(RenderFolder(os.path.join(tiny_renders, ids[1])), os.path.join(held_dir, "obj"))
    out, start = str(tmp_path / "ft.safetensors"), str(tmp_path / "start")
    for ext in (".safetensors", ".json"):  # a start card with a figure of its own, which must not carry over
        shutil.copy(tiny_weights.removesuffix(".safetensors") + ext, start + ext)
    record_metrics(start, "depth_test", {"within5": 0.5})
    rc = main(["finetune-depth", train_dir, "--azimuth-step", str(step), "--elevation", "0", "--steps", "60",
               "--batch-size", "4", "--lr", "1e-3", "--weights", start + ".safetensors", "-o", out, "--quiet"])
    assert rc == 0
    before, _ = load_model(tiny_weights)
    after, card = load_model(out)
    opts = FinetuneOptions(azimuth_step=step, elevation=0.0)
    rgbs, masks, pairs = load_turntables(held_dir, 32, opts)
    assert len(pairs) == 12  # 6 views, wrapping around, both ways
    e0, e1 = photometric_eval(before, rgbs, masks, pairs, opts), photometric_eval(after, rgbs, masks, pairs, opts)
    print(f"held-out photometric error {e0:.4f} -> {e1:.4f}")
    assert e1 < 0.97 * e0
    sd0, sd1 = before.state_dict(), after.state_dict()
    assert all(torch.equal(sd0[k], sd1[k]) for k in sd0 if k.startswith("completion."))
    assert any(not torch.equal(sd0[k], sd1[k]) for k in sd0 if k.startswith("depth."))
    assert card["finetune"][0]["photometric_after"] < card["finetune"][0]["photometric_before"]
    assert card["metrics"] == {}  # the start card's figures described the depth network before fine-tuning
    assert not os.path.exists(str(tmp_path / "ft.finetune.safetensors"))


def test_finetune_resumes_exactly_after_a_kill(tiny_renders, tiny_weights, tmp_path, monkeypatch):
    import pc4novis.nvs.finetune as FT
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import load_model

    ids = sorted(d for d in os.listdir(tiny_renders) if os.path.isdir(os.path.join(tiny_renders, d)))
    photos = str(tmp_path / "photos")
    step = _write_turntable(RenderFolder(os.path.join(tiny_renders, ids[0])), os.path.join(photos, "obj"))
    opts = FT.FinetuneOptions(azimuth_step=step, elevation=0.0, steps=4, batch_size=2, lr=1e-3, checkpoint_every=2)
    ref = str(tmp_path / "ref.safetensors")
    FT.finetune_depth(tiny_weights, photos, ref, opts, progress=False, log=lambda *_: None)

    import pc4novis.nvs.loop as loop  # the training loop's checkpoints (nvs.loop.Loop)

    real_save = loop.save_resume_state
    calls = []

    def killed_after_first_checkpoint(*args):
        real_save(*args)
        calls.append(args[3])  # the step
        raise KeyboardInterrupt

    out = str(tmp_path / "k.safetensors")
    monkeypatch.setattr(loop, "save_resume_state", killed_after_first_checkpoint)
    with pytest.raises(KeyboardInterrupt):
        FT.finetune_depth(tiny_weights, photos, out, opts, progress=False, log=lambda *_: None)
    monkeypatch.setattr(loop, "save_resume_state", real_save)
    ckpt = str(tmp_path / "k.finetune.safetensors")
    assert calls == [2] and os.path.isfile(ckpt) and not os.path.exists(out)
    logs = []
    FT.finetune_depth(tiny_weights, photos, out, opts, progress=False, log=logs.append)
    assert any("resumed" in m and "step 2" in m for m in logs) and not os.path.exists(ckpt)
    a, b = load_model(ref)[0].state_dict(), load_model(out)[0].state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)  # same batches, same optimiser state: the same weights

    with open(ckpt, "wb") as f:  # a damaged checkpoint: one clear error, nothing unpickled
        f.write(b"\x80\x04not a checkpoint")
    with pytest.raises(UserError, match="cannot resume"):
        FT.finetune_depth(tiny_weights, photos, out, opts, progress=False, log=lambda *_: None)
