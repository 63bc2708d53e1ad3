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
