"""The time a user waits (issue 59): ``pc4novis reconstruct`` as a whole process, start to files written.

    python bench/bench_whole.py [--runs 5] [--sizes 1,12] [--meshes poisson,tsdf] [--threads 2] [--fuse] [--json OUT]
                                [--against REV]

The bundled armchair on a checker (examples/images/armchair_on_checker.png) resized to 1 MP and 12 MP (4:3) and
saved as a JPEG stands in for a phone photo. Each size runs ``--runs`` times without a mesh and with each of
``--meshes`` (``--mesh poisson``, ``--mesh tsdf``)
(a fresh process each: imports, weights, the photo, the mask, the orbit, fusion, files). Prints the median wall
time of each and the stages of the last run (``recon.json``'s timings, and the rest: reading, masking, start-up,
writing, by difference). ``--fuse`` adds ``pc4novis fuse --turntable`` of four photos without poses: the
bundled smart car (examples/meshes, held out) rendered at 512 px, azimuths 40 / 130 / 220 / 310 (the first as
the bundled examples'), elevation 10, on white, saved as JPEGs (issue 59's bar: <= 10 s). ``--against REV``: each
run alternates with one of git revision REV (a worktree of it, run as ``pc4novis``), so a change is timed against
its baseline in the same minutes of a machine whose speed drifts. The package's bytecode is written first, as ``scripts/setup.sh`` and
pip's wheel install do (``--no-bytecode``: time every run compiling the package, as under PYTHONDONTWRITEBYTECODE).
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


def turntable_photos(folder: str, size: int = 512) -> list[str]:
    """Four renders of the bundled smart car 90 degrees apart, composited on white and saved as JPEGs."""
    import numpy as np
    import torch
    from PIL import Image

    sys.path.insert(0, ROOT)
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh
    from pc4novis.nvs.data.render import Renderer
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles

    mesh = canonicalize(load_mesh(os.path.join(ROOT, "examples", "meshes", "Scopia__smart-car", "smart-car.obj")))
    K = intrinsics_from_fov(40.0, size, size, dtype=torch.float64).numpy()
    T = pose_from_angles(torch.tensor([40.0, 130.0, 220.0, 310.0], dtype=torch.float64),
                         torch.tensor([10.0] * 4, dtype=torch.float64)).numpy()
    r = Renderer(mesh).render(T, K, size, size, 2)
    paths = []
    for i in range(4):
        a = r["alpha"][i][..., None]
        img = r["rgb"][i] * a + (1 - a)
        paths.append(os.path.join(folder, f"turn{i}.jpg"))
        Image.fromarray(np.round(img * 255).astype(np.uint8)).save(paths[-1], quality=92)
    return paths


def run(image: str | list[str], out: str, threads: int, extra: list[str], command: str = "reconstruct",
        package: str | None = None) -> float:
    """Seconds of one whole ``pc4novis COMMAND`` process; ``package``: a folder holding another checkout as
    ``pc4novis`` (``baseline_package``), run instead of this one."""
    images = [image] if isinstance(image, str) else image
    env = {**os.environ, "PYTHONPATH": package} if package else None  # before the editable install's finder
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pc4novis.apps.console", command, *images, "-o", out, "--threads",
                    str(threads), "--quiet", "--force", *extra], check=True, cwd=ROOT, env=env)
    return time.perf_counter() - t


def baseline_package(rev: str, folder: str) -> str:
    """A git worktree of ``rev`` in ``folder``, compiled, reachable as ``pc4novis`` from the returned folder."""
    tree, pkg = os.path.join(folder, "tree"), os.path.join(folder, "pkg")
    subprocess.run(["git", "worktree", "add", "--detach", "-q", tree, rev], check=True, cwd=ROOT)
    os.makedirs(pkg)
    os.symlink(tree, os.path.join(pkg, "pc4novis"))
    subprocess.run([sys.executable, "-m", "compileall", "-q", "__init__.py", "apps", "nvs", "recon"], check=True,
                   cwd=tree, stdout=subprocess.DEVNULL)
    return pkg


def timed(runs: int, baseline: str | None, f) -> tuple[list[float], list[float]]:
    """``runs`` times of ``f(package)`` for this checkout and, alternating with it, for ``baseline`` (or none)."""
    now, before = [], []
    for _ in range(runs):
        if baseline:
            before.append(f(baseline))
        now.append(f(None))
    return now, before


def row(now: list[float], before: list[float]) -> dict:
    r = {"median_s": round(statistics.median(now), 3), "runs": [round(t, 3) for t in now]}
    if before:
        r.update(baseline_median_s=round(statistics.median(before), 3), baseline_runs=[round(t, 3) for t in before])
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--sizes", default="1,12", help="megapixels")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--meshes", default="poisson,tsdf", help="the --mesh methods timed beside no mesh")
    ap.add_argument("--fuse", action="store_true", help="also fuse --turntable of 4 photos without poses")
    ap.add_argument("--no-bytecode", action="store_true", help="leave the package's bytecode as it is")
    ap.add_argument("--against", default=None, metavar="REV",
                    help="also time git revision REV, each run alternating with this checkout's (a paired A/B)")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    if not a.no_bytecode:
        subprocess.run([sys.executable, "-m", "compileall", "-q", "__init__.py", "apps", "nvs", "recon"], check=True,
                       cwd=ROOT, stdout=subprocess.DEVNULL)
    rows = {}
    with tempfile.TemporaryDirectory() as d:
        base = baseline_package(a.against, os.path.join(d, "baseline")) if a.against else None
        try:
            _rows(a, d, base, rows)
        finally:
            if base:
                subprocess.run(["git", "worktree", "remove", "--force", os.path.join(d, "baseline", "tree")], cwd=ROOT)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"threads": a.threads, "bytecode": not a.no_bytecode, "against": a.against, "rows": rows}, f,
                      indent=1)


def _against(r: dict) -> str:
    return f"; {r['baseline_median_s']:.2f} s before" if "baseline_median_s" in r else ""


def _rows(a, d: str, base: str | None, rows: dict) -> None:
    for mp in (float(x) for x in a.sizes.split(",")):
        img = photo(d, mp)
        for mesh in [None] + [m for m in a.meshes.split(",") if m]:
            extra = ["--mesh", mesh] if mesh else []
            out = os.path.join(d, f"out_{mp:g}_{mesh}")
            times, before = timed(a.runs, base, lambda pkg: run(img, out, a.threads, extra, package=pkg))
            info = json.load(open(os.path.join(out, "recon.json")))
            core = info["timings"]
            key = f"{mp:g} MP{f' + mesh {mesh}' if mesh else ''}"
            rows[key] = {**row(times, before),
                         "stages_last_run": {**{k: round(v, 3) for k, v in core.items()},
                                             "read+mask+write (in-process)": round(info["seconds"] - core["total"], 3),
                                             "mesh": info.get("mesh", {}).get("seconds"),
                                             "start-up and imports": round(times[-1] - info["seconds"], 3)}}
            print(f"{key:24s} median {rows[key]['median_s']:.2f} s of {rows[key]['runs']}{_against(rows[key])}; "
                  f"last run: {json.dumps(rows[key]['stages_last_run'])}", flush=True)
    if a.fuse:
        imgs, out = turntable_photos(d), os.path.join(d, "out_fuse")
        times, before = timed(a.runs, base, lambda pkg: run(imgs, out, a.threads, ["--turntable"], "fuse", pkg))
        info = json.load(open(os.path.join(out, "fuse.json")))
        key = "fuse 4 photos --turntable"
        rows[key] = {**row(times, before), "step_estimated": info["turntable"]["step"], "true_step": "±90",
                     "fitness": [v["fitness"] for v in info["views"]], "in_process_s_last_run": info["seconds"]}
        print(f"{key:24s} median {rows[key]['median_s']:.2f} s of {rows[key]['runs']}{_against(rows[key])}; step "
              f"{info['turntable']['step']:g} (true ±90), fitness {rows[key]['fitness']}", flush=True)


if __name__ == "__main__":
    main()
