"""nvs.loop.Loop: resume is exact, the wall-clock limit stops with a checkpoint, the CSV log appends once-headed."""

import csv

import torch

from pc4novis.nvs.loop import Loop


def _run(tmp_path, steps, max_seconds=None, slow=0.0):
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
                csv=str(tmp_path / "log.csv"), progress=False, max_seconds=max_seconds)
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
