"""The bundled examples' ``reconstruct`` outputs, pinned (issue 21: a refactor changes no output).

``python tests/pinned.py`` rewrites ``tests/data/pinned/`` -- only when an output is meant to change
(new default weights), in the same commit as that change. The test is ``test_pinned.py``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
PINNED = os.path.join(HERE, "data", "pinned")
# (name, image, extra arguments): the alpha path, the matting path, the paper model's depth-net path
CASES = (("chair", "chair.png", ()), ("armchair_on_checker", "armchair_on_checker.png", ()),
         ("chair_paper", "chair.png", ("--weights", os.path.join(ROOT, "weights", "pc4novis64-paper.safetensors"))))
VOLATILE = ("seconds", "timings", "image", "weights", "files")


def run_case(image: str, extra: tuple, out: str) -> tuple[np.ndarray, np.ndarray, dict]:
    """Reconstruct one bundled example into ``out``; its cloud's points, colours and recon.json."""
    import open3d as o3d

    cmd = [sys.executable, "-m", "pc4novis.apps.cli", "reconstruct", os.path.join(ROOT, "examples", "images", image),
           "-o", out, "--threads", "2", "--quiet", *extra]
    subprocess.run(cmd, check=True, cwd=out.rsplit(os.sep, 1)[0])
    cloud = o3d.io.read_point_cloud(os.path.join(out, "cloud.ply"))
    with open(os.path.join(out, "recon.json")) as f:
        info = json.load(f)
    return np.asarray(cloud.points, np.float32), np.asarray(cloud.colors, np.float32), info


def stable(info: dict) -> dict:
    """recon.json without what changes from run to run (timings, absolute paths)."""
    return {k: v for k, v in info.items() if k not in VOLATILE}


def main() -> None:
    import tempfile

    os.makedirs(PINNED, exist_ok=True)
    for name, image, extra in CASES:
        with tempfile.TemporaryDirectory() as tmp:
            pts, cols, info = run_case(image, extra, os.path.join(tmp, "out"))
        np.savez_compressed(os.path.join(PINNED, f"{name}.npz"), points=pts, colors=cols)
        with open(os.path.join(PINNED, f"{name}.json"), "w") as f:
            json.dump(stable(info), f, indent=1, sort_keys=True)
        print(f"{name}: {len(pts)} points")


if __name__ == "__main__":
    main()
