"""viewer.html: what it embeds, read back exactly; self-contained (nothing fetched)."""

import re

import numpy as np
import trimesh

from viewer_data import embedded


def test_viewer_page_embeds_the_cloud_and_mesh_exactly(tmp_path):
    from pc4novis.recon.viewer import write_viewer

    rng = np.random.default_rng(0)
    pts = rng.normal(size=(500, 3))
    cols = rng.uniform(size=(500, 3))
    mesh = trimesh.creation.icosphere(1)
    mesh.visual.vertex_colors = np.tile([[200, 10, 30, 255]], (len(mesh.vertices), 1)).astype(np.uint8)
    write_viewer(str(tmp_path / "viewer.html"), pts, cols, mesh, title="a <b>title</b>", info="x</script>y")
    page = embedded(tmp_path / "viewer.html")
    np.testing.assert_array_equal(page["positions"], pts.astype(np.float32))
    np.testing.assert_array_equal(page["colors"], np.round(cols * 255).astype(np.uint8))
    assert page["faces"] == len(mesh.faces) == 80
    assert page["data"]["info"] == "x</script>y"  # escaped inside the JSON block, intact when parsed
    text = (tmp_path / "viewer.html").read_text()
    assert "<title>a &lt;b&gt;title&lt;/b&gt;</title>" in text
    # self-contained: no external script, style, image or font, so it works from file:// and offline
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", text)
    assert "three.js" in text and "OrbitControls" not in text.split("<script>")[0]


def test_viewer_subsamples_huge_clouds_but_says_so(tmp_path, monkeypatch):
    import pc4novis.recon.viewer as v

    monkeypatch.setattr(v, "MAX_VIEWER_POINTS", 100)
    pts = np.arange(3000, dtype=float).reshape(1000, 3)
    v.write_viewer(str(tmp_path / "viewer.html"), pts, None)
    page = embedded(tmp_path / "viewer.html")
    assert page["cloud"] == 100 and page["colors"] is None and page["faces"] == 0
    assert "showing 100 of 1000" in page["data"]["info"]
    assert set(map(tuple, page["positions"])) <= set(map(tuple, pts.astype(np.float32)))


def test_viewer_bundle_is_the_vendored_three_build():
    from pc4novis import shipped

    head = open(shipped("vendor", "viewer", "viewer.bundle.js")).read()[:200]
    assert "three.js" in head and "MIT" in open(shipped("vendor", "viewer", "THREE_LICENSE")).read()
