"""Forward-warp (z-buffer splat) speed on the CPU against the memory-bound floor.

    python bench/experiments/bench_warp.py [--size 256] [--batch 8] [--rounds 30] [--threads 2]

Each round times, back to back, one ``Tensor.index_put_`` of B*H*W int64
values at random positions of a flat buffer (the memory-bound floor), the bare
``splat``, and ``forward_warp`` (unproject + transform + project + z-buffer
splat of B x H x W points into B x 3 x H x W, paper eq. 4). It prints the
median ms of each and the median over rounds of the per-round ratios, which
is steadier than a ratio of medians on a noisy machine.
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from pc4novis.nvs.geometry import forward_warp, intrinsics_from_fov, pose_from_angles, relative_transform, splat, transform_points, unproject


def timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return (time.perf_counter() - t) * 1000


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--rounds", type=int, default=30)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    B, H = a.batch, a.size
    K = intrinsics_from_fov(40.0, H)
    img = torch.rand(B, 3, H, H)
    depth = 2.5 + 0.5 * torch.rand(B, 1, H, H)
    th = relative_transform(pose_from_angles(torch.zeros(B), torch.zeros(B)),
                            pose_from_angles(torch.full((B,), 40.0), torch.full((B,), 10.0)))
    pts = transform_points(th, unproject(depth, K)).reshape(B, -1, 3)
    vals = img.permute(0, 2, 3, 1).reshape(B, -1, 3)
    n = B * H * H
    idx = torch.randint(0, n, (n,))
    src = torch.randint(0, 2**40, (n,))
    buf = torch.zeros(n, dtype=torch.int64)
    jobs = {
        "floor": lambda: buf.index_put_((idx,), src),
        "splat": lambda: splat(pts, vals, K, H, H),
        "forward_warp": lambda: forward_warp(img, depth, K, th),
    }
    for fn in jobs.values():
        fn()
    ms = {k: [] for k in jobs}
    for _ in range(a.rounds):
        for k, fn in jobs.items():
            ms[k].append(timed(fn))
    med = {k: statistics.median(v) for k, v in ms.items()}
    ratio = {k: statistics.median(x / f for x, f in zip(ms[k], ms["floor"])) for k in ("splat", "forward_warp")}
    print(f"forward warp {B}x{H}x{H}, {a.threads} threads, median of {a.rounds} interleaved rounds:")
    print(f"  index_put_ floor ({n} int64)   {med['floor']:8.2f} ms")
    print(f"  splat (z-buffer + gather)      {med['splat']:8.2f} ms   {ratio['splat']:5.2f}x floor")
    print(f"  forward_warp (full, eq. 4)     {med['forward_warp']:8.2f} ms   {ratio['forward_warp']:5.2f}x floor")


if __name__ == "__main__":
    main()
