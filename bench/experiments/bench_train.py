"""Training and inference throughput on this machine.

    python bench/experiments/bench_train.py [--sizes 64,128] [--batch 8] [--steps 12] [--threads 2] [--device cpu]

For each size, in a fresh subprocess (so peak memory is that configuration's
own): the default model, synthetic batches (random images and masks, a
constant depth; speed does not depend on content), full training steps
(depth + completion + discriminator, all losses). Prints training images per
second (median over steps, after 2 warm-up steps), the process's peak
resident memory, and inference ms per novel view (batch 1, median of 20).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time


def worker(size: int, batch: int, steps: int, threads: int, device: str) -> dict:
    import resource

    import torch

    from pc4novis.nvs.config import Config
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles, relative_transform
    from pc4novis.nvs.models import NVSModel
    from pc4novis.nvs.models.nvs_model import build_discriminator
    from pc4novis.nvs.train import Trainer

    torch.set_num_threads(threads)
    cfg = Config()
    cfg.model.image_size = size
    t = Trainer.__new__(Trainer)  # models and optimisers only; no data folder needed
    t.cfg, t.device, t.vgg = cfg, torch.device(device), None
    t.G = NVSModel(cfg.model).to(t.device)
    t.D = build_discriminator(cfg.model).to(t.device)
    t.g_ddp, t.d_ddp = t.G, t.D
    t.opt_g = torch.optim.Adam(t.G.parameters(), 2e-4, betas=(0.5, 0.999))
    t.opt_d = torch.optim.Adam(t.D.parameters(), 2e-4, betas=(0.5, 0.999))
    t.step = 0
    B = batch
    K = intrinsics_from_fov(40.0, size).expand(B, 3, 3)
    Ts = pose_from_angles(torch.zeros(B), torch.zeros(B))
    Tt = pose_from_angles(torch.full((B,), 40.0), torch.zeros(B))
    yy, xx = torch.meshgrid(torch.linspace(-1, 1, size), torch.linspace(-1, 1, size), indexing="ij")
    mask = ((xx**2 + yy**2) < 0.5).float().expand(B, 1, size, size).contiguous()
    b = {"src_rgb": torch.rand(B, 3, size, size), "tgt_rgb": torch.rand(B, 3, size, size), "src_mask": mask,
         "tgt_mask": mask, "K": K, "theta": relative_transform(Ts, Tt), "src_pose": Ts}
    times = []
    for i in range(steps + 2):
        s = time.perf_counter()
        t.train_step(b)
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        if i >= 2:
            times.append(time.perf_counter() - s)
    G = t.G.eval()
    one = {k: v[:1] for k, v in b.items()}
    inf = []
    with torch.no_grad():
        for i in range(22):
            s = time.perf_counter()
            G(one["src_rgb"], one["src_mask"], one["K"], one["theta"], one["src_pose"])
            if i >= 2:
                inf.append((time.perf_counter() - s) * 1000)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB -> MiB on Linux
    return {"size": size, "batch": B, "train_img_per_s": B / statistics.median(times),
            "step_s": statistics.median(times), "infer_ms": statistics.median(inf), "peak_rss_mib": peak,
            "params": sum(p.numel() for p in t.G.parameters())}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="64,128")
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--steps", type=int, default=12)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--worker", type=int, default=None, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker is not None:
        print(json.dumps(worker(a.worker, a.batch, a.steps, a.threads, a.device)))
        return
    print(f"device {a.device}, {a.threads} threads, batch {a.batch}, median of {a.steps} steps")
    for size in (int(s) for s in a.sizes.split(",")):
        r = subprocess.run([sys.executable, __file__, "--worker", str(size), "--batch", str(a.batch), "--steps",
                            str(a.steps), "--threads", str(a.threads), "--device", a.device],
                           capture_output=True, text=True)
        if r.returncode:
            print(r.stderr[-2000:])
            sys.exit(1)
        res = json.loads(r.stdout.strip().splitlines()[-1])
        print(f"  {size}x{size}: train {res['train_img_per_s']:6.1f} img/s ({res['step_s']*1000:.0f} ms/step), "
              f"inference {res['infer_ms']:6.1f} ms/view (batch 1), peak RSS {res['peak_rss_mib']:.0f} MiB, "
              f"{res['params'] / 1e6:.2f} M generator parameters")


if __name__ == "__main__":
    main()
