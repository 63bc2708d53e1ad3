"""Procedural furniture (nvs.data.procedural): new training shapes for the depth network."""

import os

import numpy as np
import pytest

from pc4novis.nvs.data.procedural import KINDS, random_furniture, write_furniture


@pytest.mark.parametrize("kind", KINDS)
def test_each_kind_is_upright_mirror_symmetric_and_coloured(kind):
    """Every kind stands on the floor (lowest point y = 0 within 1 cm: a splayed leg's cap tilts), up +y, is
    mirror-symmetric about x = 0 (the conventions' symmetry plane) and carries per-vertex colours; the same seed
    gives the same object."""
    import open3d as o3d

    from pc4novis.nvs.data.mesh import sample_triangles

    mesh, k = random_furniture(7, kind)
    assert k == kind
    v = np.asarray(mesh.vertices)
    assert abs(v[:, 1].min()) < 0.01 and v[:, 1].max() > 0.2
    f = np.asarray(mesh.faces)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(v.astype(np.float32), f.astype(np.uint32))
    mirrored = (sample_triangles(v, f, 3000, seed=0) * [-1, 1, 1]).astype(np.float32)
    d = scene.compute_distance(o3d.core.Tensor(mirrored)).numpy()
    assert np.quantile(d, 0.99) < 1e-3 * np.ptp(v, 0).max(), "the mirror image of the surface is not the surface"
    assert mesh.visual.vertex_colors.shape == (len(v), 4)
    again, _ = random_furniture(7, kind)
    assert np.array_equal(np.asarray(again.vertices), v)


def test_kinds_differ_and_a_wrong_kind_is_refused():
    a, _ = random_furniture(1, "chair")
    b, _ = random_furniture(2, "chair")
    assert a.bounds.tolist() != b.bounds.tolist()  # another seed, another chair
    with pytest.raises(ValueError, match="kind must be one of"):
        random_furniture(0, "spaceship")


def test_write_furniture_keeps_existing_files_and_render_takes_the_folder(tmp_path):
    """PLYs in a folder that pc4novis render takes like any mesh folder (mesh-agnostic data path)."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.layout import list_render_folders

    paths = write_furniture(str(tmp_path / "shapes"), 3, seed=5, progress=False)
    assert len(paths) == 3 and all(p.endswith(".ply") for p in paths)
    mtimes = [tmp_path.joinpath("shapes", p.split("/")[-1]).stat().st_mtime_ns for p in paths]
    assert write_furniture(str(tmp_path / "shapes"), 3, seed=5, progress=False) == paths
    assert [tmp_path.joinpath("shapes", p.split("/")[-1]).stat().st_mtime_ns for p in paths] == mtimes
    out = tmp_path / "r"
    render_mesh_dir(str(tmp_path / "shapes"), str(out), RenderSettings(size=16, azimuths=(0.0,), elevations=(0.0,)),
                    progress=False)
    assert len(list_render_folders(str(out))) == 3


def test_make_shapes_script_writes_a_sheet_and_refuses_an_unknown_kind(tmp_path):
    """scripts/make_shapes.py: --kinds picks among the kinds (each file named by its kind), --sheet writes a
    picture of them; an unknown kind is one line on stderr and a non-zero exit, with nothing written."""
    import subprocess
    import sys

    from PIL import Image

    script = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts", "make_shapes.py")
    out, sheet = tmp_path / "s", tmp_path / "sheet.png"
    r = subprocess.run([sys.executable, script, str(out), "--n", "3", "--kinds", "lamp,vessel", "--sheet", str(sheet)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    names = sorted(os.listdir(out))
    assert len(names) == 3 and all(n.split("-")[1] in ("lamp", "vessel") for n in names)
    assert Image.open(sheet).size[0] > 96
    bad = subprocess.run([sys.executable, script, str(tmp_path / "b"), "--n", "2", "--kinds", "chair,sofa"],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "sofa" in bad.stderr and "Traceback" not in bad.stderr
    assert not (tmp_path / "b").exists()
