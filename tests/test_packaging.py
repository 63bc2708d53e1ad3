"""The installed distribution: one top-level package (pc4novis) carrying its weights.

The wheel is built from this checkout, installed into a fresh virtual
environment (its dependencies borrowed from the test environment through a
.pth line, so nothing is downloaded and the editable install stays out of
sight) and run from another working directory.
"""

import configparser
import json
import os
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT

EXAMPLE = os.path.join(ROOT, "examples", "images", "armchair_on_checker.png")  # needs the matting net


def _declared_packages() -> set:
    cfg = configparser.ConfigParser()
    cfg.read(os.path.join(ROOT, "setup.cfg"))
    return {p.strip() for p in cfg["options"]["packages"].split() if p.strip()}


def test_every_source_package_is_declared():
    found = {"pc4novis"}
    for top in ("nvs", "recon", "apps"):
        for dp, dirs, files in os.walk(os.path.join(ROOT, top)):
            dirs[:] = [d for d in dirs if d != "__pycache__"]
            if "__init__.py" in files:
                found.add("pc4novis." + os.path.relpath(dp, ROOT).replace(os.sep, "."))
    assert _declared_packages() == found


def test_no_generic_top_level_module_is_imported(tmp_path):
    code = ("import sys, pc4novis.apps.cli, pc4novis.recon.pipeline, pc4novis.apps.app; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('nvs', 'recon', 'apps')))")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    d = tmp_path_factory.mktemp("dist")
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(d), ROOT],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    (whl,) = [os.path.join(d, n) for n in os.listdir(d) if n.endswith(".whl")]
    return whl


def test_wheel_has_one_top_level_package_and_the_weights(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    assert {t for t in tops if not t.endswith(".dist-info")} == {"pc4novis"}
    for w in ("pc4novis64", "matte", "azimuth64"):
        assert f"pc4novis/weights/{w}.safetensors" in names and f"pc4novis/weights/{w}.json" in names
    assert "pc4novis/vendor/viewer/viewer.bundle.js" in names
    assert "pc4novis/examples/images/armchair.png" in names
    assert not any(n.startswith("pc4novis/tests/") or n.startswith("pc4novis/.venv") for n in names)


def test_installed_wheel_reconstructs_from_another_folder(wheel, tmp_path):
    import sysconfig

    env_dir = tmp_path / "fresh"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env_dir)], check=True, timeout=120)
    py = env_dir / "bin" / "python"
    fresh_site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                capture_output=True, text=True, check=True).stdout.strip()
    # dependencies (torch, open3d, ...) from this environment; its editable pc4novis is not picked up,
    # because .pth files inside a path added this way are not run
    deps = sysconfig.get_paths()["purelib"]
    with open(os.path.join(fresh_site, "deps.pth"), "w") as f:
        f.write(deps + "\n")
    r = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "-q", wheel],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith("PC4NOVIS_")}
    r = subprocess.run([str(py), "-c", "import pc4novis, nvs"], cwd=work, capture_output=True, text=True, env=env)
    assert r.returncode != 0 and "No module named 'nvs'" in r.stderr  # nothing generic installed
    r = subprocess.run([str(env_dir / "bin" / "pc4novis"), "reconstruct", EXAMPLE, "-o", "out", "--threads", "2"],
                       cwd=work, capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0, r.stderr
    assert "missing" not in r.stderr, r.stderr  # the matting net and the symmetry prior came with the wheel
    info = json.load(open(work / "out" / "recon.json"))
    assert info["weights"].startswith(fresh_site) and info["points"] > 100
    assert info["symmetry_estimate"]["source"] == "prior" and info["mask_source"] == "auto-salient+net"
    # --weights elsewhere: the auxiliary models still come from the package, not from beside the weights
    import shutil

    for ext in (".safetensors", ".json"):
        shutil.copy(os.path.join(ROOT, "weights", "pc4novis64" + ext), work / ("mine" + ext))
    r = subprocess.run([str(env_dir / "bin" / "pc4novis"), "reconstruct", EXAMPLE, "-o", "out2", "--weights",
                        "mine.safetensors", "--threads", "2"], cwd=work, capture_output=True, text=True, timeout=600,
                       env=env)
    assert r.returncode == 0 and "missing" not in r.stderr, r.stderr
    info = json.load(open(work / "out2" / "recon.json"))
    assert info["symmetry_estimate"]["source"] == "prior" and info["mask_source"] == "auto-salient+net"


def test_open3d_loads_without_its_plotly_viewer_until_it_is_called(tmp_path):
    # pc4novis' stand-in for open3d.visualization.draw_plotly (pc4novis/__init__.py): Dash stays out of every
    # command's start-up, and the viewer still works when called
    code = ("import sys, pc4novis.nvs.device, pc4novis.recon.export, numpy as np, open3d as o3d\n"
            "print('dash' in sys.modules, 'plotly' in sys.modules)\n"
            "pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.random.rand(5, 3)))\n"
            "fig = o3d.visualization.get_plotly_fig([pc])\n"
            "print(type(fig).__name__, len(fig.data), 'dash' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["False", "False", "Figure", "1", "True"]


def test_the_readmes_api_example_runs(tmp_path):
    """examples/api_example.py (the README's Python API, as a script) on its bundled photo: views, cloud and the
    volume's mesh written."""
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "api_example.py"),
                        os.path.join(ROOT, "examples", "images", "armchair.png"), str(tmp_path)],
                       capture_output=True, text=True, timeout=300, env={**os.environ, "OMP_NUM_THREADS": "2"})
    assert r.returncode == 0, r.stderr
    assert {"views.png", "preview.png", "cloud.ply", "mesh.glb"} <= set(os.listdir(tmp_path))
    import trimesh

    assert len(trimesh.load(tmp_path / "mesh.glb", force="mesh").faces) > 1000
