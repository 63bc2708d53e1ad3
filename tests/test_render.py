"""Renderer, render folders, batch rendering and its failure modes."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch

from conftest import EXAMPLES, render_pair
from pc4novis.nvs.data.batch import RenderSettings, find_meshes, render_mesh_dir
from pc4novis.nvs.data.layout import RenderFolder, list_render_folders
from pc4novis.nvs.data.mesh import canonicalize, detect_symmetry_yaw, load_mesh, yaw_matrix
from pc4novis.nvs.errors import UserError

SMALL = RenderSettings(size=32, azimuths=(0.0, 120.0, 240.0), elevations=(0.0, 20.0))


def test_canonical_mesh_is_normalised(car_mesh):
    lo, hi = car_mesh.vertices.min(0), car_mesh.vertices.max(0)
    assert np.allclose((lo + hi) / 2, 0, atol=1e-9)
    assert np.isclose(np.linalg.norm(hi - lo) / 2, 1.0)
    # a car is longer (z, front-back) than wide (x) and than tall (y)
    ext = hi - lo
    assert ext[2] > ext[0] and ext[2] > ext[1]


def test_symmetry_plane_detected_after_a_turn(car_mesh):
    """A car turned by 12 degrees about y is turned back by canonicalize (no catalogue rotation)."""
    turned = car_mesh.transformed(yaw_matrix(12.0))
    assert abs(detect_symmetry_yaw(turned)["yaw_deg"] - 12.0) < 1.0
    fixed = canonicalize(turned)
    assert abs(fixed.info["symmetry"]["applied_yaw_deg"] - 12.0) < 1.0
    assert abs(detect_symmetry_yaw(fixed)["yaw_deg"]) < 1.0


def test_azimuth_zero_sees_the_front(car_mesh):
    """The front of the car (the +z end) is nearer to the azimuth-0 camera than the back is to azimuth 180."""
    v = render_pair(car_mesh, [0.0, 180.0], [0.0, 0.0], size=64)
    d0 = v["depth"][0][v["mask"][0] > 0].min()
    zmax = car_mesh.vertices[:, 2].max()
    assert abs(float(d0) - (3.0 - zmax)) < 0.02


def test_render_folder_layout_and_reader(tmp_path):
    res = render_mesh_dir(EXAMPLES, str(tmp_path), SMALL, progress=False)
    assert res["objects"] == 2 and res["views"] == 12 and not res["skipped"]
    ids = list_render_folders(str(tmp_path))
    assert ids == ["BlendSwap-CC-0__chair", "Scopia__smart-car"]
    f = RenderFolder(str(tmp_path / ids[1]))
    cams = f.cameras
    assert cams["image_size"] == [32, 32] and len(f) == 6
    assert cams["catalog"]["class"] == "cars"
    assert f.rgba(0).shape == (32, 32, 4) and f.depth(0).dtype == np.float32
    # the depth re-projects with nothing but cameras.json
    d = f.depth(3)
    assert d.max() > 2.0 and d.max() < 4.0
    assert f.find(120.0, 20.0) == 4
    with pytest.raises(UserError):
        f.find(33.0, 0.0)
    index = json.load(open(tmp_path / "renders.json"))
    assert [o["object_id"] for o in index["objects"]] == ids and index["objects"][0]["views"] == 6
    assert "yaw_deg" in index["objects"][1]["symmetry"]
    # a second run keeps what is there
    res2 = render_mesh_dir(EXAMPLES, str(tmp_path), SMALL, progress=False)
    assert res2["kept"] == 2 and res2["objects"] == 0


def test_bad_meshes_are_skipped_with_a_warning(tmp_path, capsys):
    src = tmp_path / "meshes"
    src.mkdir()
    (src / "empty.obj").write_bytes(b"")
    (src / "corrupt.glb").write_bytes(b"glTF\x02\x00\x00\x00garbage" * 3)
    (src / "nofaces.obj").write_text("v 0 0 0\nv 1 0 0\n")
    import trimesh

    trimesh.creation.box().export(src / "box.ply")
    res = render_mesh_dir(str(src), str(tmp_path / "out"), SMALL, progress=True)
    assert res["objects"] == 1 and len(res["skipped"]) == 3
    err = capsys.readouterr().err
    warnings = [line for line in err.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 3 and all(".obj" in w or ".glb" in w for w in warnings)
    assert list_render_folders(str(tmp_path / "out")) == ["box"]


def test_find_meshes_names_shapenet_like_trees(tmp_path):
    import trimesh

    for syn, model in [("02958343", "a1"), ("02958343", "b2")]:
        d = tmp_path / syn / model / "models"
        d.mkdir(parents=True)
        trimesh.creation.icosphere(1).export(d / "model_normalized.obj")
    jobs = find_meshes(str(tmp_path))
    assert [j.object_id for j in jobs] == ["02958343__a1__models", "02958343__b2__models"]
    with pytest.raises(UserError):
        find_meshes(str(tmp_path / "missing"))


def test_vertex_coloured_ply_renders_its_colours(tmp_path):
    import trimesh

    box = trimesh.creation.box()
    box.visual.vertex_colors = np.tile([255, 0, 0, 255], (len(box.vertices), 1))
    box.export(tmp_path / "red.ply")
    m = canonicalize(load_mesh(str(tmp_path / "red.ply")))
    v = render_pair(m, [30.0], [20.0], size=32)
    rgb = v["rgb"][0][:, v["mask"][0, 0] > 0]
    assert (rgb[0] > 0.3).all() and (rgb[1] < 0.05).all() and (rgb[2] < 0.05).all()


def test_killed_render_leaves_no_half_written_object(tmp_path):
    """SIGKILL in the middle of a run: every object folder present is complete; a rerun finishes the rest."""
    src = tmp_path / "meshes"
    src.mkdir()
    import trimesh

    for i in range(12):
        trimesh.creation.icosphere(3).export(src / f"s{i:02d}.ply")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "pc4novis.apps.cli", "render", str(src), str(out), "--size", "96", "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not (out.exists() and len(list_render_folders(str(out))) >= 2):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done = list_render_folders(str(out))
    assert 0 < len(done) < 12, "kill landed outside the run; make the run longer"
    for oid in done:
        cams = json.load(open(out / oid / "cameras.json"))
        for v in cams["views"]:
            assert (out / oid / v["rgba"]).is_file() and (out / oid / v["depth"]).is_file()
    # a rerun cleans the dead writer's temp folder and renders only the rest
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert f"kept {len(done)} already rendered" in r.stdout
    assert len(list_render_folders(str(out))) == 12
    assert not [d for d in os.listdir(out) if d.startswith(".tmp-")]


@pytest.mark.parametrize("fmt", ["glb", "obj"])
def test_textured_quad_renders_its_texture_the_right_way_round(tmp_path, fmt):
    """A +z-facing quad, texture left half red / right half blue: at azimuth 0 red is on the image's left."""
    import trimesh
    from PIL import Image

    tex = np.zeros((8, 16, 3), np.uint8)
    tex[:, :8] = [255, 0, 0]
    tex[:, 8:] = [0, 0, 255]
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    quad = trimesh.Trimesh(v, f, visual=trimesh.visual.TextureVisuals(uv=uv, image=Image.fromarray(tex)), process=False)
    path = tmp_path / f"quad.{fmt}"
    quad.export(path)
    m = load_mesh(str(path))
    assert any(mat.texture is not None for mat in m.materials)
    m = canonicalize(m, align_symmetry=False)
    r = render_pair(m, [0.0], [0.0], size=64)
    rgb, mask = r["rgb"][0], r["mask"][0, 0] > 0
    rows = mask.any(1).nonzero()[:, 0]
    mid = int(rows.float().mean())
    cols = mask[mid].nonzero()[:, 0]
    left, right = rgb[:, mid, int(cols.min()) + 2], rgb[:, mid, int(cols.max()) - 2]
    assert left[0] > 0.3 and left[2] < 0.1, left
    assert right[2] > 0.3 and right[0] < 0.1, right


def test_outputs_get_normal_permissions(tmp_path):
    """Temp-then-rename writes must not leave tempfile's private 0600/0700 modes behind."""
    render_mesh_dir(EXAMPLES, str(tmp_path), RenderSettings(size=16, azimuths=(0.0,), elevations=(0.0,)), progress=False)
    um = os.umask(0)
    os.umask(um)
    folder = tmp_path / "Scopia__smart-car"
    assert (os.stat(folder).st_mode & 0o777) == (0o777 & ~um)
    assert (os.stat(folder / "cameras.json").st_mode & 0o777) == (0o666 & ~um)
    assert (os.stat(tmp_path / "renders.json").st_mode & 0o777) == (0o666 & ~um)


@pytest.mark.parametrize("which", ["chair", "car"])
def test_flipped_face_winding_is_lit_like_its_neighbours(which, chair_mesh, car_mesh):
    """Two-sided shading that ignores face winding: 30 % of the faces reversed render like the consistent mesh
    (before: 6-7 % of the object's pixels off by more than 0.05, black facets)."""
    from conftest import flip_winding, render_pair

    ref, flipped = flip_winding(chair_mesh if which == "chair" else car_mesh)
    a, b = render_pair(ref, [30, 150], [10, 10], size=128), render_pair(flipped, [30, 150], [10, 10], size=128)
    assert torch.equal(a["mask"], b["mask"]) and (a["depth"] - b["depth"]).abs().max() <= 2e-4  # 1e-4 steps
    hit = a["mask"][:, 0] > 0
    d = (a["rgb"] - b["rgb"]).abs().amax(1)[hit]
    print(f"{which}: mean colour difference {d.mean():.4f}, share > 0.05 {(d > 0.05).float().mean():.4f}")
    assert d.mean() <= 0.007 and (d > 0.05).float().mean() <= 0.03


def test_stretched_mesh_keeps_the_frame_the_mirror_plane_and_the_file_mapping(tmp_path):
    """A stretched copy: half-diagonal 1 and centred again, the x = 0 mirror kept (x scaled alone), unit shading
    normals that stay perpendicular to a stretched plane, and the recorded normalisation maps the file onto it."""
    from pc4novis.nvs.data.mesh import stretched

    from conftest import CAR

    raw = load_mesh(CAR)
    m = canonicalize(raw)
    s = stretched(m, (1.3, 0.8, 1.1))
    lo, hi = s.vertices.min(0), s.vertices.max(0)
    assert np.allclose((lo + hi) / 2, 0, atol=1e-9) and np.isclose(np.linalg.norm(hi - lo) / 2, 1.0)
    ext0, ext1 = m.vertices.max(0) - m.vertices.min(0), hi - lo
    assert np.allclose(ext1 / ext1[1], (ext0 / ext0[1]) * np.array([1.3, 0.8, 1.1]) / 0.8)  # proportions change
    assert detect_symmetry_yaw(s)["error"] < 1.5 * detect_symmetry_yaw(m)["error"] + 1e-3
    R, c, k = np.asarray(s.info["rotation"]), np.asarray(s.info["center"]), s.info["scale"]
    assert np.allclose(k * (raw.vertices @ R.T - c), s.vertices, atol=1e-9)  # the render folder's formula
    if s.corner_normal is not None:
        n = s.corner_normal.reshape(-1, 3)
        assert np.allclose(np.linalg.norm(n, axis=1), 1.0)
    # a tilted plane's normal after the stretch is perpendicular to the stretched plane
    from pc4novis.nvs.data.mesh import MeshData, Material

    tri = np.array([[0, 0, 0], [1, 0, 1], [0, 1, 1]], float)
    nrm = np.cross(tri[1] - tri[0], tri[2] - tri[0])
    plane = MeshData(tri, np.array([[0, 1, 2]]), np.zeros(1, int), [Material(np.ones(3))],
                     corner_normal=np.tile(nrm / np.linalg.norm(nrm), (1, 3, 1)))
    p = stretched(plane, (2.0, 1.0, 0.5))
    e1, e2 = p.vertices[1] - p.vertices[0], p.vertices[2] - p.vertices[0]
    assert abs(p.corner_normal[0, 0] @ e1) < 1e-9 and abs(p.corner_normal[0, 0] @ e2) < 1e-9
    with pytest.raises(UserError, match="positive"):
        stretched(m, (1.0, 0.0, 1.0))


def test_render_stretched_copies_are_named_seeded_and_recorded(tmp_path):
    """--stretch/--copies: ID~s1.. folders instead of ID, the same factors on a rerun, recorded in cameras.json;
    ground_truth_points of a copy lie on its own rendered depth."""
    from pc4novis.nvs.data.layout import base_object_id
    from pc4novis.nvs.geometry import transform_points, unproject
    from pc4novis.recon.evaluate import ground_truth_points

    s = RenderSettings(size=32, azimuths=(0.0, 90.0), elevations=(10.0,), stretch=0.3, copies=2)
    render_mesh_dir(EXAMPLES, str(tmp_path / "a"), s, progress=False)
    render_mesh_dir(EXAMPLES, str(tmp_path / "b"), s, progress=False)
    ids = list_render_folders(str(tmp_path / "a"))
    assert ids and all("~s" in i for i in ids) and {i.split("~s")[1] for i in ids} == {"1", "2"}
    assert {base_object_id(i) for i in ids} == {j.object_id for j in find_meshes(EXAMPLES)}
    f = {i: RenderFolder(str(tmp_path / "a" / i)) for i in ids}
    g = {i: RenderFolder(str(tmp_path / "b" / i)) for i in ids}
    assert all(f[i].cameras["stretch"] == g[i].cameras["stretch"] for i in ids)
    assert len({tuple(f[i].cameras["stretch"]) for i in ids}) == len(ids)
    assert all(np.all(np.abs(np.log(f[i].cameras["stretch"])) <= 0.3) for i in ids)
    from scipy.spatial import cKDTree

    render_mesh_dir(EXAMPLES, str(tmp_path / "plain"), RenderSettings(size=32, azimuths=(0.0,), elevations=(10.0,)),
                    progress=False)
    one = f[ids[0]]
    d = torch.from_numpy(one.depth(0))[None, None]
    pts = transform_points(torch.linalg.inv(torch.from_numpy(one.poses[0]).float()),
                           unproject(d, torch.from_numpy(one.K).float()))[0][d[0, 0] > 0].numpy()
    near = np.median(cKDTree(ground_truth_points(one, None, n=20000)).query(pts)[0])
    plain = RenderFolder(str(tmp_path / "plain" / base_object_id(ids[0])))
    off = np.median(cKDTree(ground_truth_points(plain, None, n=20000)).query(pts)[0])
    assert near < 0.012 and off > 2 * near, (near, off)
    with pytest.raises(UserError, match="goes with"):
        from pc4novis.nvs.jobs import RenderOptions

        RenderOptions("m", "o", stretch=0.3).settings()


def test_repainted_copies_keep_the_geometry_and_change_the_colours(tmp_path):
    """--copies --repaint without --stretch: the same alpha and depth as the plain render, other colours, the same
    colours on a rerun (seeded by object and copy), recorded in cameras.json; --repaint alone is refused."""
    from pc4novis.nvs.data.layout import base_object_id
    from pc4novis.nvs.data.mesh import repainted
    from pc4novis.nvs.jobs import RenderOptions

    one = RenderSettings(size=32, azimuths=(0.0, 120.0), elevations=(10.0,))
    rep = RenderSettings(size=32, azimuths=(0.0, 120.0), elevations=(10.0,), copies=1, repaint=True)
    render_mesh_dir(EXAMPLES, str(tmp_path / "plain"), one, progress=False)
    render_mesh_dir(EXAMPLES, str(tmp_path / "a"), rep, progress=False)
    render_mesh_dir(EXAMPLES, str(tmp_path / "b"), rep, progress=False)
    ids = list_render_folders(str(tmp_path / "a"))
    assert ids and all(i.endswith("~s1") for i in ids)
    for i in ids:
        f, g = RenderFolder(str(tmp_path / "a" / i)), RenderFolder(str(tmp_path / "b" / i))
        p = RenderFolder(str(tmp_path / "plain" / base_object_id(i)))
        assert f.cameras["repainted"] is True
        for k in range(2):
            fa, pa = f.rgba(k), p.rgba(k)
            assert np.array_equal(fa[..., 3], pa[..., 3]) and np.allclose(f.depth(k), p.depth(k), atol=1e-3)
            assert np.array_equal(fa, g.rgba(k))  # seeded: a rerun paints the same
            obj = fa[..., 3] > 0.5
            assert obj.sum() > 20 and np.abs(fa[obj, :3] - pa[obj, :3]).mean() > 0.04
    m = canonicalize(load_mesh(find_meshes(EXAMPLES)[0].path))
    r = repainted(m, np.random.default_rng(0))
    assert np.array_equal(r.vertices, m.vertices) and np.array_equal(r.faces, m.faces) and r.corner_color is None
    assert len(r.materials) == max(1, len(m.materials)) and r.face_material.max() < len(r.materials)
    with pytest.raises(UserError, match="goes with"):
        RenderOptions("m", "o", repaint=True).settings()


def test_split_keeps_the_copies_of_one_mesh_together(tmp_path):
    """A root of stretched copies splits by mesh: no mesh has copies on both sides; a root without copies splits
    as before (the same ids as the split of the plain renders)."""
    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.data.layout import base_object_id

    ids = [f"obj{k:02d}" for k in range(10)]
    for root, names in (("plain", ids), ("copies", [f"{i}~s{c}" for i in ids for c in (1, 2, 3)])):
        for n in names:
            d = tmp_path / root / n
            d.mkdir(parents=True)
            (d / "cameras.json").write_text("{}")  # all that makes a render folder for the split
    plain, copies = load_split(str(tmp_path / "plain")), load_split(str(tmp_path / "copies"))
    train, test = {base_object_id(i) for i in copies["train"]}, {base_object_id(i) for i in copies["test"]}
    assert not train & test and train | test == set(ids) and len(copies["train"]) + len(copies["test"]) == 30
    assert test == set(plain["test"]) and train == set(plain["train"])
