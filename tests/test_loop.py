"""nvs.loop.Loop: resume is exact, the wall-clock limit stops with a checkpoint, the CSV log appends once-headed."""

import csv

import torch

from pc4novis.nvs.loop import Loop


def _run(tmp_path, steps, max_seconds=None, slow=0.0, settings=None):
    import time

    torch.manual_seed(0)
    net = torch.nn.Linear(3, 1)
    opt = torch.optim.Adam(net.parameters(), lr=1e-2)

    def step_fn(step):
        g = torch.Generator().manual_seed(step)  # the batch depends only on the step
        x = torch.randn(8, 3, generator=g)
        loss = (net(x) - x.sum(1, keepdim=True)).pow(2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        time.sleep(slow)
        return {"loss": loss.item()}

    loop = Loop(steps, str(tmp_path / "ck.safetensors"), {"net": net}, {"opt": opt}, checkpoint_every=5, log_every=1,
                csv=str(tmp_path / "log.csv"), progress=False, max_seconds=max_seconds,
                settings=settings if settings is not None else {"lr": 1e-2, "widths": (3, 1)})
    loop.resume()
    return loop, loop.run(step_fn), net


def test_a_limited_run_resumes_to_the_uninterrupted_result(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    _, whole, ref = _run(tmp_path / "a", 20)
    assert whole["finished"] and whole["steps"] == 20
    loop, first, _ = _run(tmp_path / "b", 20, max_seconds=0.05, slow=0.02)  # stops after a few steps
    assert not first["finished"] and 0 < first["steps"] < 20 and loop.step == first["steps"]
    assert (tmp_path / "b" / "ck.safetensors").is_file()
    loop, second, net = _run(tmp_path / "b", 20)
    assert second["finished"] and second["total_seconds"] >= first["seconds"]
    assert all(torch.equal(a, b) for a, b in zip(ref.state_dict().values(), net.state_dict().values()))
    rows = list(csv.DictReader(open(tmp_path / "b" / "log.csv")))
    assert [int(r["step"]) for r in rows] == list(range(1, 21))  # one header, every step once
    loop.finish()
    assert not (tmp_path / "b" / "ck.safetensors").exists()


def test_resuming_with_other_settings_is_refused_and_names_them(tmp_path):
    """The checkpoint keeps the run's settings: the same ones (tuples read back as lists) resume, others are one
    UserError naming each changed key and leave the checkpoint; run_settings drops the session keys."""
    import pytest

    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.loop import run_settings

    _run(tmp_path, 20, max_seconds=0.05, slow=0.02)
    ck = tmp_path / "ck.safetensors"
    assert ck.is_file()
    with pytest.raises(UserError, match=r"other settings \(lr: 0.01 then, 0.02 now\)"):
        _run(tmp_path, 20, settings={"lr": 2e-2, "widths": (3, 1)})
    with pytest.raises(UserError, match="seed: None then, 1 now"):
        _run(tmp_path, 20, settings={"lr": 1e-2, "widths": (3, 1), "seed": 1})
    assert ck.is_file()
    assert _run(tmp_path, 20)[1]["finished"]
    assert run_settings({"lr": 1, "threads": 2, "steps": 9, "sub": {"max_minutes": 3, "seed": 4}}, drop=("steps",),
                        root="r") == {"lr": 1, "sub.seed": 4, "root": "r"}
