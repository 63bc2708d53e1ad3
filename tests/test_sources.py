"""``pc4novis data SOURCE`` (issue 58): meshes with a licence and origin each, a class from their names,
duplicates and broken or flat meshes dropped with a count."""

import json
import os

import numpy as np
import trimesh

from pc4novis.apps.cli import main


def _fake_quaternius(root):
    """A clone's layout: public/glb/PACK/*.glb -- a chair, the same chair again, a car, a carpet, a broken file."""
    pack = root / "public" / "glb" / "house_interior_pack"
    pack.mkdir(parents=True)
    seat = trimesh.creation.box((1.0, 0.2, 1.0))
    back = trimesh.creation.box((1.0, 1.0, 0.2)).apply_translation((0, 0.6, -0.4))
    legs = [trimesh.creation.box((0.1, 0.8, 0.1)).apply_translation((x, -0.5, z)) for x in (-.4, .4) for z in (-.4, .4)]
    chair = trimesh.util.concatenate([seat, back, *legs])
    chair.export(pack / "Chair_1.glb")
    chair.export(pack / "Chair_2.glb")  # a duplicate
    trimesh.creation.box((2.0, 0.01, 3.0)).export(pack / "Carpet_1.glb")  # flat
    (pack / "Lamp_Broken.glb").write_bytes(b"glTF not really")
    street = root / "public" / "glb" / "street_pack"
    street.mkdir()
    trimesh.creation.box((1.8, 1.4, 4.2)).export(street / "Car_Taxi.glb")


def test_quaternius_import_keeps_objects_and_drops_with_reasons(tmp_path, capsys):
    from pc4novis.nvs.data.batch import find_meshes
    from pc4novis.nvs.data.sources import classify_name

    _fake_quaternius(tmp_path / "clone")
    out = tmp_path / "out"
    assert main(["data", "quaternius", str(out), "--from", str(tmp_path / "clone"), "--quiet"]) == 0
    said = capsys.readouterr().out
    m = json.load(open(out / "manifest.json"))
    ids = sorted(o["id"] for o in m["objects"])
    assert ids == ["quaternius__house_interior_pack__Chair_1", "quaternius__street_pack__Car_Taxi"], ids
    classes = {o["name"]: o["class"] for o in m["objects"]}
    assert classes == {"Chair_1": "seating", "Car_Taxi": "vehicle"}
    assert m["dropped"]["counts"] == {"duplicates": 1, "broken": 2} and "dropped 1 duplicates" in said
    reasons = {d["mesh"]: d["reason"] for d in m["dropped"]["broken"]}
    assert "flat" in reasons["house_interior_pack/Carpet_1"] and "Lamp_Broken" in " ".join(reasons)
    for o in m["objects"]:
        assert o["licence"] == "CC0-1.0" and os.path.isfile(out / o["mesh"]) and "CC0-1.0" in open(out / o["licence_file"]).read()
    jobs = find_meshes(str(out))  # what `pc4novis render` reads
    assert len(jobs) == 2 and all(j.meta["licence"] == "CC0-1.0" for j in jobs)
    assert classify_name("Table_Large house_interior_pack") == "table" and classify_name("Tree_1 nature") == "other"
    assert main(["data", "quaternius", str(tmp_path / "o2"), "--from", str(tmp_path / "nowhere"), "--quiet"]) == 1


def test_a_sources_training_split_keeps_its_held_out_objects_out(tiny_renders, tmp_path):
    import pytest

    from pc4novis.nvs.data.dataset import load_split, source_training_in
    from pc4novis.nvs.errors import UserError

    (root, ids), = source_training_in([tiny_renders])
    split = load_split(tiny_renders)
    assert root == tiny_renders and ids == split["train"] and not set(ids) & set(split["test"])
    with pytest.raises(UserError, match="no render folders"):
        source_training_in([str(tmp_path)])


def _fake_sweethome3d_jar(path):
    """Sweet Home 3D's jar as the importer reads it: the default catalogue's properties (a chair, the same chair
    again, a window, a bare light source), its lone OBJ files that name materials of no MTL, and an OBJ loader
    class whose string constants hold the default material library."""
    import zipfile

    chair = trimesh.util.concatenate([trimesh.creation.box((1.0, 0.2, 1.0)),
                                      trimesh.creation.box((1.0, 1.0, 0.2)).apply_translation((0, 0.6, -0.4))])
    lines = [f"v {x:.4f} {y:.4f} {z:.4f}" for x, y, z in chair.vertices] + ["usemtl amber"]
    obj = "\n".join(lines + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in chair.faces]) + "\n"
    res = "/com/eteks/sweethome3d/io/resources/"
    props = [f"id#1=eTeks#chair\nname#1=Chair\ncategory#1=Kitchen\nmodel#1={res}chair.obj\nwidth#1=42\n"
             "depth#1=51\nheight#1=90\ncreator#1=eTeks\n",
             f"name#2=Chair\nmodel#2={res}chair2.obj\n",  # the same mesh again
             f"name#3=Window\nmodel#3={res}window.obj\ndoorOrWindow#3=true\n",
             f"name#4=Red light source\nmodel#4={res}light.obj\n"]
    loader = (b"\xca\xfe\xba\xbe\x00\x01\x00\x40newmtl amber\nKa 0.05 0.05 0.05\nKd 0.5755 0.2678 0.0000\nillum 2\n"
              b"newmtl white\nKd 1.0 1.0 1.0\n\x01\x00\x04Code")
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("com/eteks/sweethome3d/io/DefaultFurnitureCatalog.properties", "\n".join(props))
        z.writestr("com/eteks/sweethome3d/j3d/OBJLoader.class", loader)
        for n in ("chair", "chair2", "window", "light"):
            z.writestr(f"com/eteks/sweethome3d/io/resources/{n}.obj", obj)


def test_sweethome3d_default_catalogue_keeps_its_colours_and_drops_doors_lights_and_duplicates(tmp_path):
    from pc4novis.nvs.data.mesh import load_mesh
    from pc4novis.nvs.data.sweethome3d_default import default_materials

    _fake_sweethome3d_jar(tmp_path / "sweethome3d.jar")
    out = tmp_path / "out"
    assert main(["data", "sweethome3d-default", str(out), "--deb", str(tmp_path / "sweethome3d.jar"), "--quiet"]) == 0
    m = json.load(open(out / "manifest.json"))
    assert [o["id"] for o in m["objects"]] == ["sh3d-default__chair"] and m["objects"][0]["class"] == "seating"
    assert m["dropped"]["counts"] == {"duplicates": 1, "broken": 0}
    o = m["objects"][0]
    assert o["licence"] == "GPL-2.0-or-later" and "GPL-2.0-or-later" in open(out / o["licence_file"]).read()
    mesh = load_mesh(str(out / o["mesh"]))  # the default library's amber, not the loader's grey
    colour = np.median([mesh.materials[i].color[:3] for i in mesh.face_material], 0)
    assert np.allclose(colour, (0.5755, 0.2678, 0.0), atol=0.02), colour
    assert default_materials(open(tmp_path / "sweethome3d.jar", "rb").read()).count("newmtl") == 2
    assert main(["data", "sweethome3d-default", str(tmp_path / "o2"), "--deb", str(tmp_path / "none.deb"),
                 "--quiet"]) == 1


def test_kenney_fbx_meshes_are_converted_by_assimp_and_keep_their_colour(tmp_path, monkeypatch):
    """The Kenney packs ship FBX only: the importer converts each to GLB with assimp (Debian assimp-utils), keeps
    its material colour, drops what assimp cannot read, and says how to get assimp when it is missing."""
    import shutil

    import pytest

    from pc4novis.nvs.data.mesh import load_mesh

    if shutil.which("assimp") is None:
        pytest.skip("assimp not installed (scripts/setup.sh installs assimp-utils where apt-get is there)")
    models = tmp_path / "clone" / "Kenny NL Assets" / "Furniture Pack (1.0)" / "Models"
    models.mkdir(parents=True)
    chair = trimesh.util.concatenate([trimesh.creation.box((1.0, 0.2, 1.0)),
                                      trimesh.creation.box((1.0, 1.0, 0.2)).apply_translation((0, 0.6, -0.4))])
    chair.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        baseColorFactor=(204, 51, 25, 255)))
    chair.export(tmp_path / "chair.glb")
    import subprocess  # ASCII FBX: assimp 5.2 cannot read back the binary FBX it writes

    subprocess.run(["assimp", "export", str(tmp_path / "chair.glb"), str(models / "chairDesk.fbx"), "-ffbxa"],
                   check=True, capture_output=True)
    (models / "lampBroken.fbx").write_bytes(b"Kaydara FBX Binary  \x00 not really")
    out = tmp_path / "out"
    assert main(["data", "kenney", str(out), "--from", str(tmp_path / "clone"), "--quiet"]) == 0
    m = json.load(open(out / "manifest.json"))
    (o,) = m["objects"]
    assert o["id"] == "kenney__Furniture_Pack_1_0__chairDesk" and o["class"] == "seating" and o["mesh"].endswith(".glb")
    assert o["origin"].endswith("Models/chairDesk.fbx") and o["licence"] == "CC0-1.0"
    assert m["dropped"]["counts"]["broken"] == 1 and "lampBroken" in m["dropped"]["broken"][0]["mesh"]
    mesh = load_mesh(str(out / o["mesh"]))
    assert len(mesh.faces) == 24 and np.ptp(mesh.vertices, 0).max() > 0.9
    colour = np.median([mesh.materials[i].color[:3] for i in mesh.face_material], 0)
    assert np.allclose(colour, (0.8, 0.2, 0.1), atol=0.03), colour
    monkeypatch.setattr(shutil, "which", lambda name: None)
    assert main(["data", "kenney", str(tmp_path / "o2"), "--from", str(tmp_path / "clone"), "--quiet"]) == 1


def _ac3d_box(sx: float, sy: float, sz: float, rgb=(0.8, 0.1, 0.1)) -> str:
    """An AC3D file (FlightGear's format) of one box, one material."""
    v = [(x * sx / 2, y * sy / 2, z * sz / 2) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    lines = ["AC3Db", f'MATERIAL "paint" rgb {rgb[0]} {rgb[1]} {rgb[2]}  amb 0.2 0.2 0.2  emis 0 0 0  spec 0 0 0  '
             "shi 10  trans 0", "OBJECT world", "kids 1", "OBJECT poly", 'name "box"', f"numvert {len(v)}",
             *[f"{x} {y} {z}" for x, y, z in v], f"numsurf {len(quads)}"]
    for q in quads:
        lines += ["SURF 0x10", "mat 0", "refs 4", *[f"{i} 0 0" for i in q]]
    return "\n".join(lines + ["kids 0", ""])


def _fake_deb(path, files: dict) -> None:
    """A .deb (ar: debian-binary, control.tar.xz, data.tar.xz) whose data archive holds ``files`` (path -> text)."""
    import io
    import tarfile

    def tar_xz(entries: dict) -> bytes:
        buf = io.BytesIO()
        with tarfile.open(fileobj=buf, mode="w:xz") as t:
            for name, text in entries.items():
                data = text.encode()
                info = tarfile.TarInfo("./" + name)
                info.size = len(data)
                t.addfile(info, io.BytesIO(data))
        return buf.getvalue()

    members = [("debian-binary", b"2.0\n"), ("control.tar.xz", tar_xz({"control": "Package: x\n"})),
               ("data.tar.xz", tar_xz(files))]
    with open(path, "wb") as f:
        f.write(b"!<arch>\n")
        for name, data in members:
            f.write(f"{name:<16}{0:<12}{0:<6}{0:<6}{100644:<8}{len(data):<10}`\n".encode())
            f.write(data + (b"\n" if len(data) % 2 else b""))


def test_flightgear_vehicles_come_from_the_debian_package_converted_and_classed(tmp_path):
    """``data flightgear --from PACKAGE.deb``: only the transport, airport-vehicle and street-furniture models are
    unpacked (streamed, never the whole package in memory), AC3D converted by assimp with its colours, a container
    is not a vehicle, a truck of containers is."""
    import shutil

    import pytest

    from pc4novis.nvs.data.mesh import load_mesh

    if shutil.which("assimp") is None:
        pytest.skip("assimp not installed (scripts/setup.sh installs assimp-utils where apt-get is there)")
    base = "usr/share/games/flightgear/Scenery/Models/"
    _fake_deb(tmp_path / "fg.deb", {
        base + "Transport/hatchback_red.ac": _ac3d_box(1.8, 1.4, 4.2),
        base + "Transport/container_20ft_ISO.ac": _ac3d_box(2.4, 2.6, 6.1, (0.1, 0.3, 0.8)),
        base + "Transport/BlueContainerTruck.ac": _ac3d_box(2.5, 3.5, 12.0, (0.1, 0.1, 0.8)),
        base + "Airport/Vehicle/beltloader.ac": _ac3d_box(1.8, 2.0, 7.4),
        base + "StreetFurniture/Bench.ac": _ac3d_box(1.8, 0.5, 0.6),
        base + "Aircraft/plane.ac": _ac3d_box(10, 3, 12),  # not a folder the importer takes
    })
    out = tmp_path / "out"
    assert main(["data", "flightgear", str(out), "--from", str(tmp_path / "fg.deb"), "--quiet"]) == 0
    m = json.load(open(out / "manifest.json"))
    classes = {o["name"]: o["class"] for o in m["objects"]}
    assert classes == {"hatchback_red": "vehicle", "container_20ft_ISO": "other", "BlueContainerTruck": "vehicle",
                       "beltloader": "vehicle", "Bench": "seating"}, classes
    o = next(o for o in m["objects"] if o["name"] == "hatchback_red")
    assert o["licence"] == "GPL-2.0-or-later" and o["origin"] == "flightgear-data-base:" + base + "Transport/hatchback_red.ac"
    mesh = load_mesh(str(out / o["mesh"]))
    assert np.allclose(np.sort(np.ptp(mesh.vertices, 0)), [1.4, 1.8, 4.2], atol=1e-3)
    colour = np.median([mesh.materials[i].color[:3] for i in mesh.face_material], 0)
    assert np.allclose(colour, (0.8, 0.1, 0.1), atol=0.03), colour
    assert main(["data", "flightgear", str(tmp_path / "o2"), "--from", str(tmp_path / "none.deb"), "--quiet"]) == 1


def test_redeclipse_props_get_their_textures_from_obj_cfg(tmp_path):
    """``data redeclipse --from PACKAGE.deb``: Nieb's props ship an OBJ without its MTL; each group takes the
    texture its obj.cfg's objskin line names (a named skin before "*"), a variant folder loads the OBJ above it,
    an MD3-only folder is not a mesh."""
    import base64
    import io

    from PIL import Image

    from pc4novis.nvs.data.mesh import load_mesh

    def png(rgb) -> str:
        buf = io.BytesIO()
        Image.new("RGB", (4, 4), rgb).save(buf, "PNG")
        return base64.b64encode(buf.getvalue()).decode()

    box = trimesh.creation.box((1.0, 2.0, 1.0))
    v = "\n".join(f"v {x} {y} {z}" for x, y, z in box.vertices)
    vt = "vt 0.5 0.5"
    f = [" ".join(f"{i + 1}/1" for i in face) for face in box.faces]
    obj = (f"mtllib model.mtl\no model.obj\n{v}\n{vt}\ng seat\nusemtl Default\n" + "\n".join(f"f {x}" for x in f[:6])
           + "\ng legs\n" + "\n".join(f"f {x}" for x in f[6:]) + "\n")
    base = "usr/share/games/redeclipse/data/nieb/"
    files = {base + "readme.txt": "CC0 1.0", base + "chair_office/model.obj": obj,
             base + "chair_office/obj.cfg": "objload model.obj\nobjskin legs legs.png x 0 0\nobjskin * seat.png x 0 0\n",
             base + "chair_office/flip/obj.cfg": "objload ../model.obj\nobjskin legs ../legs.png\nobjskin * ../seat.png\n",
             base + "computer_case_v/on/md3.cfg": "md3load model.md3\n"}
    _fake_deb(tmp_path / "re.deb", files)
    # textures are binary: add them beside the text files through a second, unpacked copy of the layout
    root = tmp_path / "unpacked"
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    for name, rgb in (("seat.png", (200, 30, 30)), ("legs.png", (20, 20, 200))):
        (root / base / "chair_office" / name).write_bytes(base64.b64decode(png(rgb)))
    out = tmp_path / "out"
    assert main(["data", "redeclipse", str(out), "--from", str(root), "--quiet"]) == 0
    m = json.load(open(out / "manifest.json"))
    assert [o["name"] for o in m["objects"]] == ["chair_office"] and m["objects"][0]["class"] == "seating"
    assert m["dropped"]["counts"] == {"duplicates": 1, "broken": 0}  # the flipped variant: the same mesh
    o = m["objects"][0]
    assert o["licence"] == "CC0-1.0" and o["origin"].endswith("nieb/chair_office/obj.cfg")
    mesh = load_mesh(str(out / o["mesh"]))
    colours = sorted(tuple(np.round(mesh.materials[i].color[:3], 1)) for i in set(mesh.face_material.tolist()))
    assert len(colours) == 2 and colours[0][2] > 0.6 and colours[1][0] > 0.6, colours  # legs blue, seat red
    assert main(["data", "redeclipse", str(tmp_path / "o2"), "--from", str(tmp_path / "re.deb"), "--quiet"]) == 0
    assert len(json.load(open(tmp_path / "o2" / "manifest.json"))["objects"]) == 1  # from the .deb: no textures


def test_pybullet_random_shapes_come_from_the_wheel(tmp_path):
    """``data pybullet-shapes --from pybullet.whl``: the random shapes (OBJ + MTL) unpacked from the wheel alone."""
    import zipfile

    shape = trimesh.creation.icosphere(1).apply_scale((1.0, 0.6, 0.3))
    obj = trimesh.exchange.obj.export_obj(shape, include_texture=False)
    with zipfile.ZipFile(tmp_path / "pybullet.whl", "w") as z:
        z.writestr("pybullet_data/random_urdfs/000/000.obj", obj)
        z.writestr("pybullet_data/random_urdfs/000/000.urdf", "<robot/>")
        z.writestr("pybullet_data/random_urdfs/001/001.obj", "v 0 0 0\n")  # broken: no faces
        z.writestr("pybullet_data/r2d2.urdf", "<robot/>")
    out = tmp_path / "out"
    assert main(["data", "pybullet-shapes", str(out), "--from", str(tmp_path / "pybullet.whl"), "--quiet"]) == 0
    m = json.load(open(out / "manifest.json"))
    assert [(o["name"], o["class"], o["licence"]) for o in m["objects"]] == [("000", "other", "Zlib")]
    assert m["dropped"]["counts"] == {"duplicates": 0, "broken": 1}
    assert main(["data", "pybullet-shapes", str(tmp_path / "o2"), "--from", str(tmp_path / "out" / "manifest.json"),
                 "--quiet"]) == 1  # not a wheel
