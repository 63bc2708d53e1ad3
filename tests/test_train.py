"""Training: checkpoints and resume after a kill, DDP over 2 CPU processes, bad inputs."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest
import torch
import yaml

from conftest import ROOT, TINY_MODEL, tiny_config
from pc4novis.nvs.train import CHECKPOINT, Trainer, params_digest


def _yaml(path, root, out, steps, **train):
    cfg = {"data": {"root": root}, "model": dict(TINY_MODEL),
           "train": {"out_dir": str(out), "steps": steps, "batch_size": 2, "log_every": 1, "checkpoint_every": 1,
                     "threads": 1, **train}}
    path.write_text(yaml.safe_dump(cfg))
    return str(path)


def cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=600, **kw)


def test_resume_gives_the_same_weights_as_one_run(tiny_renders, tmp_path):
    t = Trainer(tiny_config(tiny_renders, tmp_path / "a", steps=4), log=lambda m: None)
    t.fit(progress=False)
    straight = params_digest(t.G, t.D)
    Trainer(tiny_config(tiny_renders, tmp_path / "b", steps=2), log=lambda m: None).fit(progress=False)
    t2 = Trainer(tiny_config(tiny_renders, tmp_path / "b", steps=4), log=lambda m: None)
    assert t2.step == 2
    t2.fit(progress=False)
    assert params_digest(t2.G, t2.D) == straight
    assert os.path.isfile(tmp_path / "b" / "model.safetensors") and os.path.isfile(tmp_path / "b" / "model.json")
    log = (tmp_path / "b" / "log.csv").read_text().splitlines()
    assert log[0].startswith("step,") and len(log) == 5


def test_resume_with_another_recipe_is_refused(tiny_renders, tmp_path):
    """More steps may follow a finished run; another learning rate or seed on its checkpoint is one error."""
    from pc4novis.nvs.errors import UserError

    Trainer(tiny_config(tiny_renders, tmp_path, steps=1), log=lambda m: None).fit(progress=False)
    for change, key in (({"lr": 1e-3}, "train.lr"), ({"seed": 3}, "train.seed")):
        with pytest.raises(UserError, match=key):
            Trainer(tiny_config(tiny_renders, tmp_path, steps=2, **change), log=lambda m: None)
    assert Trainer(tiny_config(tiny_renders, tmp_path, steps=2, log_every=5), log=lambda m: None).step == 1


def test_kill_then_resume(tiny_renders, tmp_path):
    """SIGKILL a CLI training run mid-way; the rerun resumes from the last checkpoint and ends where one run ends."""
    ref = _yaml(tmp_path / "ref.yaml", tiny_renders, tmp_path / "ref", 12)
    r = cli("train", "--config", ref, "--quiet")
    assert r.returncode == 0, r.stderr
    cfg = _yaml(tmp_path / "k.yaml", tiny_renders, tmp_path / "k", 12)
    proc = subprocess.Popen([sys.executable, "-m", "pc4novis.apps.cli", "train", "--config", cfg, "--quiet"], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = tmp_path / "k" / "log.csv"
    deadline = time.time() + 300
    while time.time() < deadline and not (log.exists() and len(log.read_text().splitlines()) >= 5):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert 2 <= _checkpoint_step(tmp_path / "k" / CHECKPOINT) < 12, "kill landed outside the run"
    r = cli("train", "--config", cfg, "--quiet")
    assert r.returncode == 0, r.stderr
    assert "resumed" in r.stderr
    from safetensors.torch import load_file

    assert _checkpoint_step(tmp_path / "ref" / CHECKPOINT) == _checkpoint_step(tmp_path / "k" / CHECKPOINT) == 12
    a, b = load_file(str(tmp_path / "ref" / CHECKPOINT)), load_file(str(tmp_path / "k" / CHECKPOINT))
    assert set(a) == set(b) and any(k.startswith("G.") for k in a) and any(k.startswith("opt_d.") for k in a)
    assert all(torch.equal(a[k], b[k]) for k in a)  # weights and optimiser states alike
    (tmp_path / "k" / CHECKPOINT).rename(tmp_path / "k" / "checkpoint.pt")  # an old pickled one: refused
    r = cli("train", "--config", cfg, "--quiet")
    assert r.returncode == 1 and "older, pickled checkpoint" in r.stderr and "Traceback" not in r.stderr


def _checkpoint_step(path) -> int:
    from safetensors import safe_open

    with safe_open(str(path), "pt") as f:
        return int(f.metadata()["step"])


def test_ddp_two_cpu_processes_agree(tiny_renders, tmp_path):
    cfg = _yaml(tmp_path / "ddp.yaml", tiny_renders, tmp_path / "ddp", 3, device="cpu")
    r = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", "2",
                        "-m", "pc4novis.apps.cli", "train", "--config", cfg, "--quiet"], capture_output=True, text=True,
                       cwd=ROOT, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    h0 = (tmp_path / "ddp" / "rank0.sha256").read_text()
    h1 = (tmp_path / "ddp" / "rank1.sha256").read_text()
    assert h0 == h1
    card = json.load(open(tmp_path / "ddp" / "model.json"))
    assert card["training"]["world_size"] == 2 and card["training"]["steps"] == 3


def _one_error_line(r, msg):
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert r.returncode == 1, r.stderr
    assert len(lines) == 1 and lines[0].startswith("error: ") and msg in lines[0], r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("bad,msg", [
    ({"train": {"stepz": 3}}, "unknown config key train.stepz"),
    ({"train": {"steps": "many"}}, "train.steps: expected an integer"),
    ({"model": {"ic": "yes"}}, "model.ic: expected true/false"),
    ({"nonsense": 1}, "unknown config key nonsense"),
])
def test_bad_configs(tmp_path, bad, msg):
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(bad))
    _one_error_line(cli("train", "--config", str(p)), msg)


def test_bad_yaml_and_missing_data(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("train: [unclosed")
    _one_error_line(cli("train", "--config", str(p)), "not valid YAML")
    _one_error_line(cli("train", "--root", str(tmp_path / "nope"), "-o", str(tmp_path / "o")), "data folder not found")
    _one_error_line(cli("train", "--config", str(tmp_path / "missing.yaml")), "cannot read config")


def test_wrong_resolution_is_refused(tiny_renders, tmp_path):
    cfg = _yaml(tmp_path / "c.yaml", tiny_renders, tmp_path / "o", 2)
    _one_error_line(cli("train", "--config", cfg, "--image-size", "64"), "render with --size 64")


def test_bad_weights_are_refused_and_nothing_is_overwritten(tiny_renders, tmp_path):
    run = tmp_path / "run"
    Trainer(tiny_config(tiny_renders, run, steps=1), log=lambda m: None).fit(progress=False)
    w = run / "model.safetensors"
    out = tmp_path / "eval.json"
    out.write_text("keep me")
    # another architecture: a card whose config does not match the tensors
    other = tmp_path / "other"
    other.mkdir()
    shutil.copy(w, other / "m.safetensors")
    card = json.load(open(run / "model.json"))
    card["model"]["completion_channels"] = [8, 16, 16, 32]
    (other / "m.json").write_text(json.dumps(card))
    _one_error_line(cli("evaluate", tiny_renders, "--weights", str(other / "m.safetensors"), "--json", str(out)),
                    "do not fit the architecture")
    # a tampered file
    tampered = tmp_path / "t"
    tampered.mkdir()
    data = bytearray(w.read_bytes())
    data[-10] ^= 0xFF
    (tampered / "m.safetensors").write_bytes(bytes(data))
    shutil.copy(run / "model.json", tampered / "m.json")
    _one_error_line(cli("evaluate", tiny_renders, "--weights", str(tampered / "m.safetensors"), "--json", str(out)),
                    "sha256")
    # garbage that is not safetensors at all (no hash in its card)
    junk = tmp_path / "j"
    junk.mkdir()
    (junk / "m.safetensors").write_bytes(b"\x00" * 64)
    card2 = dict(card)
    card2.pop("sha256")
    (junk / "m.json").write_text(json.dumps(card2))
    _one_error_line(cli("evaluate", tiny_renders, "--weights", str(junk / "m.safetensors")), "cannot read weights")
    _one_error_line(cli("evaluate", tiny_renders, "--weights", str(tmp_path / "none.safetensors")), "weights not found")
    assert out.read_text() == "keep me"


def test_evaluate_cli_end_to_end(tiny_renders, tmp_path):
    run = tmp_path / "run"
    Trainer(tiny_config(tiny_renders, run, steps=2), log=lambda m: None).fit(progress=False)
    out = tmp_path / "e.json"
    r = cli("evaluate", tiny_renders, "--weights", str(run / "model.safetensors"), "--inputs", "1,2", "--json", str(out),
            "--samples", str(tmp_path / "s.png"), "--quiet")
    assert r.returncode == 0, r.stderr
    res = json.load(open(out))["rows"]
    assert [x["inputs"] for x in res] == [1, 2]
    for k in ("l1", "ssim", "coarse_l1", "coarse_ssim", "input_l1", "input_ssim", "pairs"):
        assert k in res[0]
    assert res[0]["pairs"] == 1 * 2 * 6 * 5  # one test object, 2 elevations x 6 x 5 azimuth pairs
    far = res[0]["far"]  # turned >= 120 degrees: 120, 180 and 240 of the 5 azimuth steps of 60 (elevations 0, 30)
    assert far["pairs"] == 2 * 6 * 3 and {"l1", "ssim", "coarse_l1", "input_l1", "mirror_l1", "mirror_ssim"} <= set(far)
    # the mirrored input is the far side's silhouette up to perspective: nearer the turned views than the input is
    assert far["mirror_l1"] < far["input_l1"], far
    assert (tmp_path / "s.png").is_file()
    r = cli("evaluate", tiny_renders, "--weights", str(run / "model.safetensors"), "--protocol", "cross-elevation",
            "--quiet")
    assert r.returncode == 0 and "cross-elevation" in r.stdout


def test_vgg_weights_from_a_local_file(tiny_renders, tmp_path):
    """The VGG half of eq. 8 loads a local safetensors file; a wrong file is one error line."""
    from safetensors.torch import save_file

    from pc4novis.nvs.train import VGGFeatures

    cin, state, i = 3, {}, 0
    for c in VGGFeatures.CFG:
        if c == "M":
            i += 1
            continue
        state[f"features.{i}.weight"] = torch.randn(c, cin, 3, 3) * 0.05
        state[f"features.{i}.bias"] = torch.zeros(c)
        cin, i = c, i + 2
    save_file(state, str(tmp_path / "vgg.safetensors"))
    cfg = tiny_config(tiny_renders, tmp_path / "run", steps=1)
    cfg.loss.vgg_weights = str(tmp_path / "vgg.safetensors")
    t = Trainer(cfg, log=lambda m: None)
    assert t.vgg is not None
    _, _, stats = t.losses(next(iter(torch.utils.data.DataLoader(t.data, batch_size=2, collate_fn=__import__("pc4novis.nvs.train").nvs.train._collate))))
    assert stats["perc"] > 0
    save_file({"x": torch.zeros(2)}, str(tmp_path / "bad.safetensors"))
    y = _yaml(tmp_path / "c.yaml", tiny_renders, tmp_path / "o", 1)
    _one_error_line(cli("train", "--config", y, "--vgg-weights", str(tmp_path / "bad.safetensors")), "VGG16")
