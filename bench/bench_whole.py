"""The time a user waits (issue 59): ``pc4novis reconstruct`` as a whole process, start to files written.

    python bench/bench_whole.py [--runs 5] [--sizes 1,12] [--threads 2] [--json OUT]

The bundled armchair on a checker (examples/images/armchair_on_checker.png) resized to 1 MP and 12 MP (4:3) and
saved as a JPEG stands in for a phone photo. Each size runs ``--runs`` times without and with ``--mesh poisson``
(a fresh process each: imports, weights, the photo, the mask, the orbit, fusion, files). Prints the median wall
time of each and the stages of the last run (``recon.json``'s timings, and the rest: reading, masking, start-up,
writing, by difference).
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


def photo(folder: str, mp: float) -> str:
    from PIL import Image

    W = int(round((mp * 1e6 * 4 / 3) ** 0.5))
    H = int(round(W * 3 / 4))
    p = os.path.join(folder, f"photo_{mp:g}mp.jpg")
    src = Image.open(os.path.join(ROOT, "examples", "images", "armchair_on_checker.png")).convert("RGB")
    canvas = Image.new("RGB", (W, H), src.getpixel((2, 2)))
    s = min(W, H)
    canvas.paste(src.resize((s, s), Image.BICUBIC), ((W - s) // 2, 0))
    canvas.save(p, quality=92)
    return p


def run(image: str, out: str, threads: int, extra: list[str]) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", "reconstruct", image, "-o", out, "--threads",
                    str(threads), "--quiet", "--force", *extra], check=True, cwd=ROOT)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--sizes", default="1,12", help="megapixels")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    rows = {}
    with tempfile.TemporaryDirectory() as d:
        for mp in (float(x) for x in a.sizes.split(",")):
            img = photo(d, mp)
            for mesh in (False, True):
                extra = ["--mesh", "poisson"] if mesh else []
                out = os.path.join(d, f"out_{mp:g}_{mesh}")
                times = [run(img, out, a.threads, extra) for _ in range(a.runs)]
                info = json.load(open(os.path.join(out, "recon.json")))
                core = info["timings"]
                key = f"{mp:g} MP{' + mesh poisson' if mesh else ''}"
                rows[key] = {"median_s": round(statistics.median(times), 3), "runs": [round(t, 3) for t in times],
                             "stages_last_run": {**{k: round(v, 3) for k, v in core.items()},
                                                 "read+mask+write (in-process)": round(info["seconds"] - core["total"], 3),
                                                 "mesh": info.get("mesh", {}).get("seconds"),
                                                 "start-up and imports": round(times[-1] - info["seconds"], 3)}}
                print(f"{key:24s} median {rows[key]['median_s']:.2f} s of {rows[key]['runs']}; last run: "
                      + json.dumps(rows[key]["stages_last_run"]), flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"threads": a.threads, "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
