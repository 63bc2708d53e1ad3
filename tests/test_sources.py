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
