"""Speed of ``reconstruct`` end to end on this machine.

    python bench/bench_recon.py [--weights W] [--image examples/images/chair.png] [--views 18] [--runs 5] [--threads 2]
        [--no-carve]

In a fresh subprocess (so peak memory is the job's own): Python start-up and
imports are excluded; each run times load weights -> load image -> symmetry plane (prior) -> orbit ->
depth -> back-projection -> fusion -> write cloud.ply, and the stage split.
Prints medians of ``--runs`` runs (after one warm-up) and the peak resident memory.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def worker(weights: str, image: str, views: int, runs: int, threads: int, carve: bool = True) -> dict:
    import resource

    import torch

    sys.path.insert(0, ROOT)
    from pc4novis.nvs.weights import load_model
    from pc4novis.recon.export import save_cloud
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct

    torch.set_num_threads(threads)
    rows = []
    out = tempfile.mkdtemp()
    for i in range(runs + 1):
        t0 = time.perf_counter()
        model, _ = load_model(weights)
        t_load = time.perf_counter() - t0
        inp = load_image(image, model.cfg.image_size)
        t_img = time.perf_counter() - t0 - t_load
        r = reconstruct(model, inp.rgb, inp.mask, ReconOptions(views=views, input_azimuth=None, carve=carve))  # as the CLI: plane estimated
        t1 = time.perf_counter()
        save_cloud(r.cloud, os.path.join(out, "cloud.ply"))
        t_save = time.perf_counter() - t1
        total = time.perf_counter() - t0
        if i:
            rows.append({"load_weights": t_load, "load_image": t_img, **{k: v for k, v in r.timings.items() if k != "total"},
                         "write_ply": t_save, "end_to_end": total, "points": len(r.cloud.points)})
    med = {k: statistics.median(r[k] for r in rows) for k in rows[0]}
    med["peak_rss_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    med["views"] = views
    med["image_size"] = model.cfg.image_size
    return med


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", default=os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
    p.add_argument("--image", default=os.path.join(ROOT, "examples", "images", "chair.png"))
    p.add_argument("--views", type=int, default=18)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--no-carve", action="store_true", help="without the input-silhouette carve (recon.carve)")
    p.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.worker:
        print(json.dumps(worker(a.weights, a.image, a.views, a.runs, a.threads, not a.no_carve)))
        return
    r = subprocess.run([sys.executable, __file__, "--worker", "--weights", a.weights, "--image", a.image, "--views",
                        str(a.views), "--runs", str(a.runs), "--threads", str(a.threads)] + ["--no-carve"] * a.no_carve, capture_output=True, text=True)
    if r.returncode:
        sys.exit(r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "worker failed")
    m = json.loads(r.stdout.strip().splitlines()[-1])
    print(f"reconstruct, {m['views']} views at {m['image_size']}x{m['image_size']}, {a.threads} threads, "
          f"median of {a.runs} runs (after a warm-up):")
    for k in ("load_weights", "load_image", "symmetry", "orbit", "depth", "backproject", "fusion", "write_ply",
              "end_to_end"):
        print(f"  {k:14s} {1000 * m[k]:8.1f} ms")
    print(f"  points         {m['points']:8.0f}")
    print(f"  peak RSS       {m['peak_rss_mib']:8.0f} MiB")


if __name__ == "__main__":
    main()
