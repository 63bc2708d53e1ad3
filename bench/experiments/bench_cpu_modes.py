"""channels_last and bf16 autocast on the CPU (issue 17, item 5): speed and what they change.

    python bench/experiments/bench_cpu_modes.py [--weights W] [--sizes 64,128] [--threads 2] [--runs 7] [--json OUT]

For each image size: the default network (the shipped weights' channels,
random weights at sizes it was not trained for) in four modes — fp32,
fp32 + channels_last, bf16 autocast, bf16 autocast + channels_last — timed on
  * inference: one orbit's completion pass + depth, batch 18 (what reconstruct runs),
  * training: one generator forward + backward, batch 8 (what train runs, without the discriminator);
medians of --runs runs after a warm-up, and the largest change of the
generated image / depth against fp32 on the same inputs (quality: equal means
far below the completion error, ~0.05 L1).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODES = ("fp32", "fp32+channels_last", "bf16", "bf16+channels_last", "bf16-completion+channels_last")


def _inputs(size: int, batch: int, seed: int = 0):
    import torch

    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles, relative_transform

    g = torch.Generator().manual_seed(seed)
    mask = torch.zeros(batch, 1, size, size)
    mask[..., size // 5: -size // 5, size // 4: -size // 4] = 1
    rgb = torch.rand(batch, 3, size, size, generator=g) * mask + (1 - mask)
    az = torch.linspace(0, 340, batch)
    src = pose_from_angles(torch.zeros(batch), torch.full((batch,), 10.0))
    tgt = pose_from_angles(az, torch.full((batch,), 10.0))
    return rgb, mask, intrinsics_from_fov(40.0, size, size), relative_transform(src, tgt), src


def _run(model, inputs, mode: str, train: bool):
    import torch

    rgb, mask, K, theta, src = inputs
    fmt = torch.channels_last if "channels_last" in mode else torch.contiguous_format
    model.to(memory_format=fmt)
    rgb = rgb.contiguous(memory_format=fmt)
    amp = torch.autocast("cpu", dtype=torch.bfloat16) if mode.startswith("bf16") else contextlib.nullcontext()
    if mode.startswith("bf16-completion"):  # depth and geometry in fp32, only the completion net in bf16
        return _run_completion_bf16(model, rgb, mask, K, theta, src, train)
    if train:
        model.train()
        with amp:
            out = model(rgb, mask, K, theta, src)
            loss = (out["output"] - rgb).abs().mean() + out["depth"].mean()
        loss.backward()
        model.zero_grad(set_to_none=True)
        return None
    model.eval()
    with torch.no_grad(), amp:
        out = model(rgb, mask, K, theta, src)
    return out["output"].float(), out["depth"].float()


def _run_completion_bf16(model, rgb, mask, K, theta, src, train: bool):
    import torch

    model.train(train)
    with torch.set_grad_enabled(train):
        d = model.depth(rgb)
        cv = model.coarse(rgb, d["depth"], mask, K, theta, src)
        with torch.autocast("cpu", dtype=torch.bfloat16):
            out = model.completion(cv.image, cv.mask, d["features"], theta,
                                   cv.depth if model.cfg.rgbd else None).float()[:, :3]
        if train:
            ((out - rgb).abs().mean() + d["depth"].mean()).backward()
            model.zero_grad(set_to_none=True)
            return None
    return out, d["depth"]


def bench(size: int, runs: int, weights: str) -> dict:
    import torch

    from pc4novis.nvs.config import model_config_from_dict
    from pc4novis.nvs.models import NVSModel
    from pc4novis.nvs.weights import load_model, read_card

    card = read_card(weights)
    if card["model"].get("image_size") == size:
        model = load_model(weights)[0]
    else:
        torch.manual_seed(0)
        model = NVSModel(model_config_from_dict({**card["model"], "image_size": size}))
    res = {}
    ref = None
    for mode in MODES:
        row = {}
        for what, batch, train in (("inference", 18, False), ("training", 8, True)):
            inputs = _inputs(size, batch)
            _run(model, inputs, mode, train)  # warm-up (oneDNN picks its kernels)
            times = []
            for _ in range(runs):
                t = time.perf_counter()
                out = _run(model, inputs, mode, train)
                times.append(time.perf_counter() - t)
            row[f"{what}_s"] = round(statistics.median(times), 4)
            if not train:
                if ref is None:
                    ref = out
                row["max_image_change"] = round(float((out[0] - ref[0]).abs().max()), 4)
                row["mean_image_change"] = round(float((out[0] - ref[0]).abs().mean()), 5)
                row["max_depth_change_rel"] = round(float(((out[1] - ref[1]).abs() / ref[1]).max()), 4)
        res[mode] = row
        model.to(memory_format=torch.contiguous_format)
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", default=os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
    ap.add_argument("--sizes", default="64,128")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    import torch

    torch.set_num_threads(a.threads)
    out = {"threads": a.threads, "runs": a.runs, "torch": torch.__version__, "sizes": {}}
    print(f"{'size':>4s} {'mode':20s} {'infer s':>8s} {'train s':>8s} {'ratio inf':>9s} {'ratio tr':>8s} "
          f"{'max dImg':>8s} {'mean dImg':>9s} {'max dDepth':>10s}")
    for s in (int(x) for x in a.sizes.split(",")):
        r = bench(s, a.runs, a.weights)
        out["sizes"][s] = r
        base = r["fp32"]
        for mode, row in r.items():
            print(f"{s:4d} {mode:20s} {row['inference_s']:8.3f} {row['training_s']:8.3f} "
                  f"{base['inference_s'] / row['inference_s']:9.2f} {base['training_s'] / row['training_s']:8.2f} "
                  f"{row['max_image_change']:8.4f} {row['mean_image_change']:9.5f} {row['max_depth_change_rel']:10.4f}",
                  flush=True)
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
