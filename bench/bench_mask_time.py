"""Background-removal time on a large photo (issue 18: <= 0.3 s for 12 megapixels on 2 CPU threads).

    python bench/bench_mask_time.py [--size 4000x3000] [--runs 5] [--threads 2] [--matte net] [--dark] [--refine auto]

The bundled armchair photo (examples/images/armchair_on_checker.png) resized to SIZE stands in for a phone
photo (the time hardly depends on the content, except that ``--refine auto`` refines on a dark background:
``--dark`` darkens the photo to a fifth, so its border is dark and the random walker runs). Prints the median of --runs of ``remove_background`` (the
automatic mask at full resolution) and of ``load_image`` (read + mask + framing to 64x64) from a JPEG on disk.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="4000x3000")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--matte", default="auto")
    ap.add_argument("--refine", default="auto", help="mask refinement (nvs.photo.refine.REFINE_METHODS)")
    ap.add_argument("--dark", action="store_true", help="the photo at a fifth of its brightness (a dark background)")
    a = ap.parse_args()
    import numpy as np
    import torch
    from PIL import Image

    from pc4novis.nvs.photo.load import load_image
    from pc4novis.nvs.photo.matte import remove_background

    torch.set_num_threads(a.threads)
    W, H = (int(v) for v in a.size.split("x"))
    src = Image.open(os.path.join(ROOT, "examples", "images", "armchair_on_checker.png")).convert("RGB")
    big = src.resize((W, H), Image.BICUBIC)
    if a.dark:
        big = Image.eval(big, lambda v: v // 5)
    rgb = np.asarray(big, np.float32) / 255
    remove_background(rgb[:64, :64], a.matte)  # load the net once
    t_mask = []
    for _ in range(a.runs):
        t = time.perf_counter()
        m = remove_background(rgb, a.matte, refine=a.refine)
        t_mask.append(time.perf_counter() - t)
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, "photo.jpg")
        big.save(p, quality=92)
        t_load = []
        for _ in range(a.runs):
            t = time.perf_counter()
            load_image(p, 64, matte=a.matte, refine=a.refine)
            t_load.append(time.perf_counter() - t)
    print(f"{W}x{H} ({W * H / 1e6:.1f} MP){' dark' if a.dark else ''}, {a.threads} threads, matte {a.matte}, refine {a.refine}: "
          f"remove_background median "
          f"{statistics.median(t_mask):.3f} s (of {', '.join(f'{x:.3f}' for x in t_mask)}), mask share "
          f"{m.mean():.3f}; load_image from JPEG median {statistics.median(t_load):.3f} s")


if __name__ == "__main__":
    main()
