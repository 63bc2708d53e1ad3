"""Sweet Home 3D importer on a small package built in the test (same format as Debian's)."""

import io
import json
import tarfile
import zipfile

import pytest
import trimesh

from pc4novis.nvs.data.sweethome3d import catalog_entries, classify, import_catalogs, licence_id, parse_properties
from pc4novis.nvs.errors import UserError

PROPS = r"""# Sweet Home 3D catalogue
id#1=Test#chair
name#1=Oak chair
category#1=Living room
model#1=/test/oakChair/oakChair.obj
width#1=49.1
depth#1=61.2
height#1=117.8
creator#1=Someone
modelRotation#1=0 0 1 0 1 0 -1 0 0
id#2=Test#car
name#2=Sedan \u00e9l\u00e9gante
category#2=Vehicles
model#2=/test/sedan/sedan.obj
width#2=184.9
depth#2=455.9
height#2=155.0
creator#2=Other
id#3=Test#truck
name#3=Truck
category#3=Vehicles
model#3=/test/truck/truck.obj
width#3=271.8
depth#3=630
height#3=340
id#4=Test#sofa
name#4=Corner sofa
category#4=Living room
model#4=/test/sofa/sofa.obj
width#4=200
depth#4=90
height#4=80
"""


def _obj_bytes() -> bytes:
    return trimesh.creation.box().export(file_type="obj").encode()


def make_deb(path):
    zbuf = io.BytesIO()
    with zipfile.ZipFile(zbuf, "w") as z:
        z.writestr("PluginFurnitureCatalog.properties", PROPS)
        z.writestr("LICENSE.TXT", "This file is under the Creative Commons Attribution 3.0 license")
        for m in ("oakChair", "sedan", "truck", "sofa"):
            z.writestr(f"test/{m}/{m}.obj", _obj_bytes())
        z.writestr("test/oakChair/BLENDSWAP_LICENSE.txt", "CC-BY by Someone")
    data = io.BytesIO()
    with tarfile.open(fileobj=data, mode="w:xz") as t:
        info = tarfile.TarInfo("./usr/share/sweethome3d/furniture/Test.sh3f")
        info.size = len(zbuf.getvalue())
        t.addfile(info, io.BytesIO(zbuf.getvalue()))
    members = [("debian-binary", b"2.0\n"), ("control.tar.xz", b""), ("data.tar.xz", data.getvalue())]
    with open(path, "wb") as f:
        f.write(b"!<arch>\n")
        for name, blob in members:
            f.write(f"{name + '/':<16}{0:<12}{0:<6}{0:<6}{100644:<8}{len(blob):<10}`\n".encode())
            f.write(blob)
            if len(blob) % 2:
                f.write(b"\n")


def test_properties_parser():
    p = parse_properties("a#1=x\\\n  y\nb\\:c#2 = d\n! comment\nname#3=caf\\u00e9\n")
    assert p == {"a#1": "xy", "b:c#2": "d", "name#3": "café"}
    entries = catalog_entries(parse_properties(PROPS))
    assert [e["name"] for e in entries] == ["Oak chair", "Sedan élégante", "Truck", "Corner sofa"]
    assert [classify(e) for e in entries] == ["chairs", "cars", "other", "sofas"]
    assert classify({"name": "Wheelchair", "category": "Miscellaneous"}) == "other"
    assert classify({"name": "Bar stool", "category": "Kitchen"}) == "chairs"


def test_licence_ids():
    assert licence_id("Creative Commons Zero (Public Domain)") == "CC0-1.0"
    assert licence_id("the Creative Commons Attribution 3.0 Unported license") == "CC-BY-3.0"
    assert licence_id("all rights reserved") == "see LICENSE.txt"


@pytest.mark.parametrize("category,expect", [("chairs", ["Test__oakChair"]), ("cars", ["Test__sedan"]),
                                             ("all", ["Test__oakChair", "Test__sedan", "Test__truck", "Test__sofa"])])
def test_import_from_a_deb(tmp_path, category, expect):
    deb = tmp_path / "sweethome3d-furniture_0_all.deb"
    make_deb(deb)
    out = tmp_path / "out"
    m = import_catalogs(str(out), category, str(deb), progress=False)
    assert [o["id"] for o in m["objects"]] == expect
    on_disk = json.load(open(out / "manifest.json"))
    assert on_disk == m
    first = m["objects"][0]
    assert (out / first["mesh"]).is_file() and (out / first["licence_file"]).is_file()
    assert "Creative Commons Attribution 3.0" in (out / first["licence_file"]).read_text()
    if category == "chairs":
        assert first["model_rotation"] == [0, 0, 1, 0, 1, 0, -1, 0, 0]
        assert first["licence"] == "CC-BY-3.0" and first["size_cm"] == [49.1, 61.2, 117.8]
        assert "BLENDSWAP_LICENSE.txt" in (out / first["licence_file"]).read_text()


def test_imported_folder_renders_with_its_rotation(tmp_path):
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.layout import RenderFolder

    deb = tmp_path / "p.deb"
    make_deb(deb)
    import_catalogs(str(tmp_path / "m"), "chairs", str(deb), progress=False)
    render_mesh_dir(str(tmp_path / "m"), str(tmp_path / "r"), RenderSettings(size=16, azimuths=(0.0,), elevations=(0.0,)),
                    progress=False)
    cams = RenderFolder(str(tmp_path / "r" / "Test__oakChair")).cameras
    assert cams["normalization"]["rotation"] == [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    assert cams["catalog"]["class"] == "chairs"


def test_bad_inputs(tmp_path):
    with pytest.raises(UserError, match="category"):
        import_catalogs(str(tmp_path), "boats", None)
    bad = tmp_path / "bad.deb"
    bad.write_bytes(b"not an archive")
    with pytest.raises(UserError, match="Debian package"):
        import_catalogs(str(tmp_path / "o"), "all", str(bad))
    with pytest.raises(UserError, match="not found"):
        import_catalogs(str(tmp_path / "o"), "all", str(tmp_path / "missing.deb"))
