"""Output folders a user can trust: one run's files, one run at a time, nothing half-written, errors before work."""

import json
import os
import re
import random
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ROOT

PROGRESS = re.compile(r"^\[ *\d+\.\d s\] ")  # a single image's stage lines on stderr (not errors)


def cli(*args, timeout=300, **kw):
    return subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout, **kw)


def one_error_line(r, msg):
    lines = [ln for ln in r.stderr.splitlines() if ln.strip() and not PROGRESS.match(ln)]
    assert len(lines) == 1 and lines[0].startswith("error: ") and msg in lines[0], r.stderr
    assert "Traceback" not in r.stderr and "\x1b[" not in r.stderr + r.stdout


def beside(out):
    """Hidden things pc4novis left next to OUT (stage folders, lock)."""
    parent, name = os.path.split(str(out))
    return sorted(n for n in os.listdir(parent) if n.startswith(f".{name}."))


def test_a_run_leaves_exactly_its_files(tiny_weights, input_png, tmp_path):
    out = tmp_path / "out"
    base = ["reconstruct", input_png, "-o", str(out), "--weights", tiny_weights, "--views", "4", "--quiet"]
    r = cli(*base, "--mesh", "ball-pivoting", "--format", "glb", "--gif")
    assert r.returncode == 0, r.stderr
    first = json.load(open(out / "recon.json"))["files"]
    assert {"mesh.glb", "turntable.gif", "recon.json", "viewer.html"} <= set(first) == set(os.listdir(out))
    (out / "notes.txt").write_text("mine")  # not pc4novis's: never touched
    r = cli(*base)
    assert r.returncode == 0, r.stderr
    files = json.load(open(out / "recon.json"))["files"]
    assert "mesh.glb" not in files and "turntable.gif" not in files
    assert set(os.listdir(out)) == set(files) | {"notes.txt"} and (out / "notes.txt").read_text() == "mine"
    assert beside(out) == []


def test_a_second_run_into_a_folder_in_use_refuses_at_once(tiny_weights, input_png, tmp_path):
    out = tmp_path / "busy"
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time; from pc4novis.recon.outputs import output_lock\n"
                               "with output_lock(sys.argv[1]):\n    print('held', flush=True); time.sleep(120)", str(out)],
                              cwd=ROOT, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        t = time.perf_counter()
        r = cli("reconstruct", input_png, "-o", str(out), "--weights", tiny_weights, "--views", "4")
        assert r.returncode == 1
        one_error_line(r, "is in use by another pc4novis run")
        assert time.perf_counter() - t < 20  # before the model is loaded or anything reconstructed
        assert not out.exists()
        holder.send_signal(signal.SIGKILL)  # a killed run leaves no stuck lock
        holder.wait(10)
        r = cli("reconstruct", input_png, "-o", str(out), "--weights", tiny_weights, "--views", "4", "--quiet")
        assert r.returncode == 0, r.stderr
        assert beside(out) == []  # the lock file of the dead run is gone too
    finally:
        holder.kill()


def test_stage_folders_of_dead_runs_are_removed(tiny_weights, input_png, tmp_path):
    out = tmp_path / "o"
    dead = tmp_path / ".o.tmp-deadbeef"
    dead.mkdir()
    (dead / "cloud.ply").write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 9")  # partial
    r = cli("reconstruct", input_png, "-o", str(out), "--weights", tiny_weights, "--views", "4", "--quiet")
    assert r.returncode == 0, r.stderr
    assert beside(out) == []


def test_same_stem_images_get_their_own_folders(tiny_weights, input_png, tmp_path):
    from PIL import Image

    from pc4novis.recon.pipeline import output_names

    d = tmp_path / "photos"
    d.mkdir()
    Image.open(input_png).save(d / "obj.png")
    Image.open(input_png).convert("RGB").save(d / "obj.jpg", quality=95)
    r = cli("reconstruct", str(d), "-o", str(tmp_path / "batch"), "--weights", tiny_weights, "--views", "4", "--quiet")
    assert "2 of 2 reconstructed" in r.stdout, r.stdout + r.stderr
    assert sorted(os.listdir(tmp_path / "batch")) == ["obj_jpg", "obj_png"]
    for sub in ("obj_jpg", "obj_png"):
        assert json.load(open(tmp_path / "batch" / sub / "recon.json"))["image"].endswith(sub.replace("_", "."))
    assert output_names(["a/x.png", "b/x.png", "c/y.png", "x.PNG"]) == ["x_png", "x_png-2", "y", "x_png-3"]


# --- degenerate geometry: one line, never Open3D's own output (or a segfault) ---

def _cloud(kind, n=200):
    rng = np.random.default_rng(0)
    t = rng.random(n)
    return {"identical": np.ones((n, 3)), "few": rng.random((6, 3)),
            "collinear": np.c_[t, 2 * t, -t], "planar": np.c_[rng.random(n), rng.random(n), np.zeros(n)],
            "solid": rng.normal(size=(n, 3)), "nan": np.r_[rng.random((n - 1, 3)), [[np.nan, 0, 0]]]}[kind]


@pytest.mark.parametrize("kind,shape", [("identical", "identical"), ("collinear", "collinear"), ("planar", "planar"),
                                        ("solid", "solid"), ("nan", "non-finite")])
def test_cloud_shape_reference_values(kind, shape):
    from pc4novis.recon.checks import cloud_shape

    assert cloud_shape(_cloud(kind)) == shape
    assert cloud_shape(_cloud(kind) * 1e-5 + 1e3) == shape  # scale and offset do not matter


DEGENERATE = [("identical", "distinct points"), ("few", "6 distinct points"), ("collinear", "one line"),
              ("planar", "one plane"), ("nan", "non-finite")]


@pytest.mark.parametrize("kind,msg,method", [(k, m, meth) for k, m in DEGENERATE
                                             for meth in ("poisson", "screened-poisson", "ball-pivoting")
                                             if (k, meth) != ("planar", "ball-pivoting")])  # that one meshes (below)
def test_meshers_refuse_degenerate_clouds_in_one_line(kind, msg, method, tmp_path):
    import open3d as o3d

    src = tmp_path / "c.ply"
    pts = _cloud(kind)
    if kind == "nan":  # Open3D refuses to write NaN: write the PLY by hand
        src.write_text("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                       "end_header\n" % len(pts) + "".join(f"{x} {y} {z}\n" for x, y, z in pts))
    else:
        o3d.io.write_point_cloud(str(src), o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts)))
    r = cli("mesh", str(src), "-o", str(tmp_path / "m.ply"), "--method", method)
    assert r.returncode == 1, (r.returncode, r.stderr)
    one_error_line(r, msg if kind != "nan" else "non-finite")
    assert not (tmp_path / "m.ply").exists()


def test_ball_pivoting_meshes_a_flat_cloud_quietly(tmp_path):
    import open3d as o3d

    o3d.io.write_point_cloud(str(tmp_path / "c.ply"), o3d.geometry.PointCloud(o3d.utility.Vector3dVector(_cloud("planar"))))
    r = cli("mesh", str(tmp_path / "c.ply"), "-o", str(tmp_path / "m.ply"), "--method", "ball-pivoting")
    assert r.returncode == 0, r.stderr
    assert r.stderr == "" and "[Open3D" not in r.stdout


def test_fusion_refuses_a_degenerate_view_cloud():
    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.checks import check_cloud

    with pytest.raises(UserError, match="one line"):
        check_cloud(_cloud("collinear"), "the cloud of b.png")
    check_cloud(_cloud("planar"), "a view")  # fusion takes flat clouds (a photo of a card)


# --- errors before work ---

@pytest.mark.parametrize("args", [("--voxel", "0"), ("--voxel", "-1"), ("--voxel", "nan"), ("--voxel", "inf"),
                                  ("--orbit-elevations", "100"), ("--orbit-elevations", "0,x"), ("--views", "0"),
                                  ("--views", "1000"), ("--fill", "5"), ("--elevation", "95"), ("--fov", "0"),
                                  ("--input-azimuth", "nan"), ("--device", "gpu")])
def test_bad_numbers_are_usage_errors_within_a_second(args, input_png, tmp_path):
    t = time.perf_counter()
    r = cli("reconstruct", input_png, "-o", str(tmp_path / "o"), *args)
    assert r.returncode == 2 and "usage:" in r.stderr and args[0] in r.stderr and "Traceback" not in r.stderr
    elapsed = time.perf_counter() - t
    assert elapsed < 1.0 + _startup("reconstruct", elapsed)


_STARTUP: dict = {}


def _startup(command: str, elapsed: float) -> float:
    """This machine's cost of starting the CLI with ``command`` (its `--help`: Python, the command's modules
    imported), so 'within a second' means of our own work. Measured once per command, and again next to a
    check that looks over the limit (a busy machine slows both alike), with a quarter of slack."""
    def measure() -> float:
        t = time.perf_counter()
        cli(command, "--help")
        return 1.25 * (time.perf_counter() - t)

    if command not in _STARTUP:
        _STARTUP[command] = measure()
    if elapsed >= 1.0 + _STARTUP[command]:
        _STARTUP[command] = measure()
    return _STARTUP[command]


@pytest.mark.parametrize("cmd", [("reconstruct", "IMG", "-o", "/proc/pc4novis/out"),
                                 ("fuse", "IMG", "IMG", "-o", "/proc/pc4novis/out"),
                                 ("synthesize", "IMG", "--azimuth", "90", "-o", "/proc/x.png"),
                                 ("mesh", "CLOUD", "-o", "/proc/m.glb"),
                                 ("reconstruct", "IMG", "-o", "FILE")])
def test_unwritable_output_fails_before_any_work(cmd, input_png, tmp_path):
    (tmp_path / "file").write_text("x")
    args = [{"IMG": input_png, "CLOUD": input_png, "FILE": str(tmp_path / "file")}.get(c, c) for c in cmd]
    t = time.perf_counter()
    r = cli(*args)
    assert r.returncode == 1
    one_error_line(r, "not a folder" if "FILE" in cmd else "cannot write to")
    assert "tmp-" not in r.stderr  # names the user's path, not a stage folder
    elapsed = time.perf_counter() - t
    assert elapsed < 1.0 + _startup(cmd[0], elapsed)


def test_cuda_asked_for_and_absent_is_one_clear_error(input_png, tmp_path):
    import torch

    if torch.cuda.is_available():
        pytest.skip("this machine has CUDA")
    r = cli("reconstruct", input_png, "-o", str(tmp_path / "o"), "--device", "cuda")
    assert r.returncode == 1
    one_error_line(r, "--device cuda")
    assert "AssertionError" not in r.stderr


def test_common_flags_on_every_subcommand_that_can_use_them():
    from pc4novis.apps.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command").choices
    networks = {"train", "train-depth", "train-matte", "evaluate", "reconstruct", "synthesize", "fuse",
                "evaluate-recon", "app"}
    cpu_trainers = {"finetune-depth", "train-azimuth"}  # their loops run on the CPU
    for name, p in sub.items():
        flags = {s for a in p._actions for s in a.option_strings}
        if name == "data":
            flags = {s for a in next(a for a in p._actions if a.dest == "source").choices["sweethome3d"]._actions
                     for s in a.option_strings}
        assert "--quiet" in flags, name
        assert ("--device" in flags) == (name in networks), name
        if name in networks | cpu_trainers:
            assert "--threads" in flags, name
    devices = [next(a for a in sub[n]._actions if "--device" in a.option_strings).default for n in networks - {"train"}]
    assert set(devices) == {"auto"}


# --- fault injection ---

def _complete(path) -> bool:
    """Is this output file whole (parses to the end)?"""
    import trimesh
    from PIL import Image

    ext = os.path.splitext(path)[1]
    try:
        if ext in (".png", ".gif"):
            with Image.open(path) as im:
                im.load()
        elif ext == ".json":
            json.load(open(path))
        elif ext == ".ply" and b"element face" not in open(path, "rb").read(2048):  # a cloud
            from browser import ply_vertex_count

            data = open(path, "rb").read()
            n = ply_vertex_count(data)
            body = len(data) - data.index(b"end_header\n") - len(b"end_header\n")
            return n > 0 and body % n == 0
        elif ext in (".glb", ".obj", ".ply"):
            return len(trimesh.load(path, force="mesh").faces) > 0
        elif ext == ".html":
            return open(path, encoding="utf-8").read().rstrip().endswith("</html>")
        return True
    except Exception:
        return False


def test_sigkill_at_random_moments_never_leaves_a_partial_file(tiny_weights, input_png, tmp_path):
    out = tmp_path / "out"
    args = [sys.executable, "-m", "pc4novis.apps.cli", "reconstruct", input_png, "-o", str(out), "--weights",
            tiny_weights, "--views", "6", "--mesh", "poisson", "--gif", "--quiet"]
    # Kill moments are drawn between the first file's appearance and the end of the fastest uninterrupted run
    # so far (the first run is often the slowest: cold file cache): the seconds of imports before anything is
    # written teach nothing, so every kill lands while files are being written, however busy the machine.
    t = time.perf_counter()
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    first = None
    while p.poll() is None:
        if first is None and out.is_dir() and os.listdir(out):
            first = time.perf_counter() - t
        if time.perf_counter() - t > 300:
            p.kill()
            pytest.fail("an uninterrupted reconstruct took over 300 s")
        time.sleep(0.01)
    full = time.perf_counter() - t
    assert p.returncode == 0, p.stderr.read().decode()
    first = full if first is None else first
    rng = random.Random(0)
    kills = runs = 0
    while kills < 6 and runs < 20:  # runs vary in length: go on until six were killed (a slow machine once had 4 of 10)
        runs += 1
        t = time.perf_counter()
        p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:  # inside the first 90 % of the writing window, so that a slightly faster run is still caught
            p.wait(rng.uniform(min(first, full), min(first, full) + 0.9 * max(full - first, 0.0)))
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGKILL)
            kills += 1
        else:
            full = min(full, time.perf_counter() - t)
        p.wait(30)
        for name in os.listdir(out):
            assert not name.startswith("."), f"a temp file in the output folder: {name}"
            assert _complete(out / name), f"{name} is not complete after a kill"
    print(f"first file after {first:.1f} s of {full:.1f} s; {kills} of {runs} runs killed")
    assert kills >= 6, f"only {kills} of {runs} runs were killed"
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    files = json.load(open(out / "recon.json"))["files"]
    assert set(files) == set(os.listdir(out)) and all(_complete(out / f) for f in files)
    assert beside(out) == []
