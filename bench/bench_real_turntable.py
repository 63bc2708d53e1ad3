"""Real photos taken round an object, fused without poses: ``fuse --turntable`` against the turns COLMAP found.

    python bench/bench_real_turntable.py [--set bench/real_turntable/skull] [--weights W] [--threads 2] [--json OUT]
    python bench/bench_real_turntable.py --from-colmap FRAMES.bin --picks 20,25,29,34 > colmap_turns.json

The set (``bench/real_turntable/skull``, see its LICENSES): four hand-held photos of a skull on a stand, a dark
room, flash, about 90 degrees apart round it (COLMAP's turns 0 / 85 / 176 / 279). Runs ``pc4novis fuse IMGS
--turntable --force`` (the mask's doubt is a false alarm on two of them: the skull's stand) as a user would, then
``--turntable --azimuth-step S`` with S the true mean step, and prints each run's step, every photo's turn error
against COLMAP's (the turn direction that fits best) and the registration fitness. Issue 59's bar: "one cloud,
registered".

``--from-colmap``: the turns from a COLMAP 3.12 ``frames.bin`` (one frame per photo, image id = frame's data id,
photos named by id): each camera's centre about the point nearest every optical axis, turned about the mean
image-up axis, counter-clockwise seen from above (pc4novis' azimuth, docs/camera.md), from the first pick.
"""

from __future__ import annotations

import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial.transform import Rotation

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def colmap_cameras(path: str) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """{image id: (R world-to-camera (3, 3), centre (3,))} from a COLMAP ``frames.bin``."""
    b = open(path, "rb").read()
    n, off, out = struct.unpack_from("<Q", b, 0)[0], 8, {}
    for _ in range(n):
        off += 8  # frame id, rig id
        w, x, y, z = struct.unpack_from("<4d", b, off)
        t = np.array(struct.unpack_from("<3d", b, off + 32))
        nd = struct.unpack_from("<I", b, off + 56)[0]
        image_id = struct.unpack_from("<iIQ", b, off + 60)[2]
        off += 60 + 16 * nd
        R = Rotation.from_quat([x, y, z, w]).as_matrix()  # COLMAP stores (w, x, y, z)
        out[image_id] = (R, -R.T @ t)
    return out


def colmap_turns(path: str, picks: list[int]) -> list[dict]:
    """[{"image", "turn", "elevation"}] of the picked photos (degrees; turn from the first pick)."""
    cams = colmap_cameras(path)
    A, b = np.zeros((3, 3)), np.zeros(3)
    for R, C in cams.values():  # the point nearest every optical axis: what the photos look at
        d = R.T @ np.array([0.0, 0.0, 1.0])
        P = np.eye(3) - np.outer(d, d)
        A, b = A + P, b + P @ C
    X = np.linalg.solve(A, b)
    up = np.mean([R.T @ np.array([0.0, -1.0, 0.0]) for R, _ in cams.values()], 0)
    up /= np.linalg.norm(up)
    e1 = np.cross(up, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(up, e1)
    angles = {}
    for i in picks:
        v = cams[i][1] - X
        angles[i] = (np.degrees(np.arctan2(v @ e2, v @ e1)), np.degrees(np.arcsin(v @ up / np.linalg.norm(v))))
    a0 = angles[picks[0]][0]
    return [{"image": f"{i}.jpg", "turn": round(float((angles[i][0] - a0) % 360), 1),
             "elevation": round(float(angles[i][1]), 1)} for i in picks]


def turn_errors(step: float, true_turns: list[float]) -> list[float]:
    """|i x step - true turn i| (mod 360), in the direction that fits best."""
    errs = []
    for sign in (1, -1):
        e = [abs((sign * step * i - t + 180) % 360 - 180) for i, t in enumerate(true_turns)]
        errs.append(e)
    return min(errs, key=sum)


def fuse(images: list[str], out: str, threads: int, extra: list[str]) -> dict | str:
    """fuse.json of the run, or the one-line error of a run that stopped (a registration refused)."""
    r = subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", "fuse", *images, "-o", out, "--turntable",
                        "--force", "--threads", str(threads), "--quiet", *extra], cwd=ROOT, capture_output=True,
                       text=True)
    if r.returncode != 0:
        return (r.stderr.strip().splitlines() or ["exit code %d" % r.returncode])[-1]
    return json.load(open(os.path.join(out, "fuse.json")))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", default=os.path.join(ROOT, "bench", "real_turntable", "skull"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--weights", default=None, help="another model (default: the shipped one)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--from-colmap", default=None, metavar="FRAMES.bin")
    ap.add_argument("--picks", default="20,25,29,34")
    a = ap.parse_args()
    if a.from_colmap:
        print(json.dumps({"views": colmap_turns(a.from_colmap, [int(p) for p in a.picks.split(",")])}, indent=1))
        return
    truth = json.load(open(os.path.join(a.set, "colmap_turns.json")))["views"]
    images = [os.path.join(a.set, v["image"]) for v in truth]
    true_turns = [v["turn"] for v in truth]
    mean_step = round(float(np.mean(np.diff(true_turns))), 1)
    rows, w = {}, (["--weights", a.weights] if a.weights else [])
    with tempfile.TemporaryDirectory() as d:
        for name, extra in (("step estimated", []), (f"step given ({mean_step:g})", ["--azimuth-step", str(mean_step)])):
            info = fuse(images, os.path.join(d, "out") + str(len(rows)), a.threads, extra + w)
            if isinstance(info, str):
                rows[name] = {"refused": info}
                print(f"{name:22s} refused: {info}", flush=True)
                continue
            step = info["turntable"]["step"]
            rows[name] = {"step": step, "turn_errors": [round(e, 1) for e in turn_errors(abs(step), true_turns)],
                          "fitness": [v["fitness"] for v in info["views"]]}
            print(f"{name:22s} step {step:g} (COLMAP's mean {mean_step:g}); turn errors {rows[name]['turn_errors']}; "
                  f"fitness {rows[name]['fitness']}", flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"set": os.path.relpath(a.set, ROOT), "weights": a.weights or "shipped", "colmap_turns": true_turns,
                       "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
