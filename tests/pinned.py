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


def run_case(image: str, extra: tuple, out: str, env: dict | None = None) -> tuple[np.ndarray, np.ndarray, dict]:
    """Reconstruct one bundled example into ``out`` (``env``: more environment variables); its cloud's points,
    colours and recon.json."""
    import open3d as o3d

    cmd = [sys.executable, "-m", "pc4novis.apps.cli", "reconstruct", os.path.join(ROOT, "examples", "images", image),
           "-o", out, "--threads", "2", "--quiet", *extra]
    subprocess.run(cmd, check=True, cwd=out.rsplit(os.sep, 1)[0], env={**os.environ, **(env or {})})
    cloud = o3d.io.read_point_cloud(os.path.join(out, "cloud.ply"))
    with open(os.path.join(out, "recon.json")) as f:
        info = json.load(f)
    return np.asarray(cloud.points, np.float32), np.asarray(cloud.colors, np.float32), info


def stable(info: dict) -> dict:
    """recon.json without what changes from run to run (timings, absolute paths)."""
    return {k: v for k, v in info.items() if k not in VOLATILE}


# the CPU kernels' instruction sets a test machine may have (issue 60): torch's ATen dispatch and oneDNN's
# convolutions each pick the widest the CPU has; these settings force narrower ones on the same machine
ISA_SETTINGS = {"native": {}, "aten-default": {"ATEN_CPU_CAPABILITY": "default"},
                "aten-avx2": {"ATEN_CPU_CAPABILITY": "avx2"}, "dnnl-avx2": {"DNNL_MAX_CPU_ISA": "AVX2"},
                "narrowest": {"ATEN_CPU_CAPABILITY": "default", "DNNL_MAX_CPU_ISA": "SSE41"}}
# the setting scripts/test.sh runs the numerically sensitive tests (marker ``isa``) under a second time
ISA_SECOND_PASS = ISA_SETTINGS["narrowest"]


def measure_isa(out_json: str | None = None) -> dict:
    """Each case under each ``ISA_SETTINGS`` entry against the pinned files: the point count's change, the share
    of points with a twin at several tolerances (both ways, the worse), the largest relative change of a
    recon.json number. What the test's tolerances are read from (``python tests/pinned.py --isa``)."""
    import tempfile

    from test_pinned import json_drift, twinned

    rows = {}
    for setting, env in ISA_SETTINGS.items():
        for name, image, extra in CASES:
            ref = np.load(os.path.join(PINNED, f"{name}.npz"))
            with open(os.path.join(PINNED, f"{name}.json")) as f:
                ref_info = json.load(f)
            with tempfile.TemporaryDirectory() as tmp:
                pts, cols, info = run_case(image, extra, os.path.join(tmp, "out"), env)
            row = {"points": len(pts), "pinned": len(ref["points"])}
            for pos, col in ((1e-4, 1e-4), (1e-3, 1e-3), (3e-3, 1e-2), (1e-2, 3e-2)):
                row[f"twinned@{pos:g}/{col:g}"] = round(min(
                    twinned(pts, cols, ref["points"], ref["colors"], pos, col),
                    twinned(ref["points"], ref["colors"], pts, cols, pos, col)), 5)
            row["json_max_rel"] = json_drift(stable(info), ref_info)
            rows[f"{setting}/{name}"] = row
            print(setting, name, row, flush=True)
    if out_json:
        with open(out_json, "w") as f:
            json.dump(rows, f, indent=1)
    return rows


def main() -> None:
    import tempfile

    if sys.argv[1:2] == ["--isa"]:
        measure_isa(sys.argv[2] if len(sys.argv) > 2 else None)
        return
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
