"""How the cost grows (issue 59, item 4): time and peak memory against orbit views, photo size and fused photos.

    python bench/bench_cost.py [--views 9,18,36,72] [--sizes 1,4,12,24,48] [--photos 2,4,8,16] [--json OUT]
                               [--plot OUT.png]

Each point is a fresh process (so peak memory is that run's): ``reconstruct`` of the bundled armchair photo with
N orbit views; the photo resized to S megapixels (4:3 JPEG) through ``load_image`` (read, mask, framing); ``fuse``
of N renders of the bundled chair mesh taken at equal turns, with their true poses (the registration's own cost
comes on top; 2 threads). Prints a table; ``--plot`` draws the three curves (seconds, peak MB) with Pillow.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
from bench_whole import photo  # noqa: E402  the same synthetic photo of N megapixels

CHILD = r'''
import json, resource, sys, time, torch
torch.set_num_threads(2)
kind, n, work = sys.argv[1], float(sys.argv[2]), sys.argv[3]
from pc4novis.nvs.weights import default_weights, load_model
model = load_model(default_weights(None), "cpu")[0]
t0 = time.perf_counter()
if kind == "views":
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct
    inp = load_image(sys.argv[4], model.cfg.image_size)
    t0 = time.perf_counter()
    reconstruct(model, inp.rgb, inp.mask, ReconOptions(views=int(n), input_azimuth=0.0, input_elevation=10.0))
elif kind == "size":
    from pc4novis.nvs.photo.load import load_image
    load_image(sys.argv[4], model.cfg.image_size)
else:
    import numpy as np
    sys.path.insert(0, sys.argv[5])
    from conftest import CHAIR, render_pair
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh
    from pc4novis.recon.multiview import fuse_images
    from pc4novis.recon.reconstruct import ReconOptions
    az = [i * 360.0 / n for i in range(int(n))]
    v = render_pair(canonicalize(load_mesh(CHAIR)), az, [10.0] * len(az), size=model.cfg.image_size)
    rgb = v["rgb"] * v["mask"] + (1 - v["mask"])
    t0 = time.perf_counter()
    fuse_images(model, rgb, v["mask"], v["T"], ReconOptions(views=18, input_azimuth=0.0, input_elevation=10.0))
print(json.dumps({"seconds": time.perf_counter() - t0, "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
'''


def run(kind: str, n: float, work: str, image: str = "") -> dict:
    r = subprocess.run([sys.executable, "-c", CHILD, kind, str(n), work, image, os.path.join(ROOT, "tests")],
                       capture_output=True, text=True, cwd=ROOT)
    if r.returncode:
        raise SystemExit(f"error: {kind} {n}: {r.stderr.strip().splitlines()[-1] if r.stderr.strip() else '?'}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def plot(rows: dict, path: str) -> None:
    from PIL import Image, ImageDraw

    panels = [("orbit views", "views"), ("photo megapixels", "size"), ("fused photos", "photos")]
    W, H, pad = 300, 220, 40
    im = Image.new("RGB", (W * 3, H * 2), "white")
    d = ImageDraw.Draw(im)
    for c, (title, key) in enumerate(panels):
        pts = rows[key]
        for r_, (metric, colour) in enumerate((("seconds", (200, 40, 40)), ("peak_mb", (40, 80, 200)))):
            x0, y0 = c * W + pad, r_ * H + 20
            xs, ys = [p["n"] for p in pts], [p[metric] for p in pts]
            sx = (W - 2 * pad) / max(max(xs) - min(xs), 1e-9)
            sy = (H - 60) / max(max(ys), 1e-9)
            xy = [(x0 + (x - min(xs)) * sx, y0 + H - 60 - y * sy) for x, y in zip(xs, ys)]
            d.line([(x0, y0), (x0, y0 + H - 60), (x0 + W - 2 * pad, y0 + H - 60)], fill="black")
            d.line(xy, fill=colour, width=2)
            for (px, py), x, y in zip(xy, xs, ys):
                d.ellipse([px - 3, py - 3, px + 3, py + 3], fill=colour)
                d.text((px - 8, py - 14), f"{y:.1f}" if metric == "seconds" else f"{y:.0f}", fill=colour)
                d.text((px - 6, y0 + H - 56), f"{x:g}", fill="black")
            d.text((x0, y0 - 16), f"{title}: {'seconds' if metric == 'seconds' else 'peak MB'}", fill="black")
    im.save(path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--views", default="9,18,36,72")
    ap.add_argument("--sizes", default="1,4,12,24,48")
    ap.add_argument("--photos", default="2,4,8,16")
    ap.add_argument("--json", default=None)
    ap.add_argument("--plot", default=None)
    a = ap.parse_args()
    rows: dict = {"views": [], "size": [], "photos": []}
    with tempfile.TemporaryDirectory() as d:
        base = os.path.join(ROOT, "examples", "images", "armchair_on_checker.png")
        for n in (int(x) for x in a.views.split(",")):
            rows["views"].append({"n": n, **run("views", n, d, base)})
        for mp in (float(x) for x in a.sizes.split(",")):
            rows["size"].append({"n": mp, **run("size", mp, d, photo(d, mp))})
        for n in (int(x) for x in a.photos.split(",")):
            rows["photos"].append({"n": n, **run("photos", n, d)})
    for key, pts in rows.items():
        print(key.ljust(7) + "  ".join(f"{p['n']:g}: {p['seconds']:.2f} s / {p['peak_mb']:.0f} MB" for p in pts))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    if a.plot:
        plot(rows, a.plot)


if __name__ == "__main__":
    main()
