"""Object-level split and the pair loader."""

import pytest
import torch

from conftest import EXAMPLES
from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
from pc4novis.nvs.data.dataset import PairDataset, split_objects, view_pairs
from pc4novis.nvs.data.render import view_grid
from pc4novis.nvs.errors import UserError
from pc4novis.nvs.geometry import backward_warp


def test_split_is_seeded_disjoint_and_80_20():
    ids = [f"obj{i:03d}" for i in range(50)]
    a = split_objects(ids, 0.2, seed=3)
    b = split_objects(list(reversed(ids)), 0.2, seed=3)
    c = split_objects(ids, 0.2, seed=4)
    assert a == b and a["test"] != c["test"]
    assert len(a["test"]) == 10 and len(a["train"]) == 40
    assert not set(a["test"]) & set(a["train"]) and set(a["test"]) | set(a["train"]) == set(ids)
    assert split_objects(["x", "y"], 0.2)["test"] and split_objects(["x", "y"], 0.2)["train"]
    with pytest.raises(UserError):
        split_objects([])


def test_paper_pair_counts():
    az, el = view_grid()
    assert len(az) == 54
    assert len(view_pairs(az, el, "same-elevation")) == 3 * 18 * 17
    assert len(view_pairs(az, el, "cross-elevation")) == 54 * 53 - 3 * 18 * 17
    assert len(view_pairs(az, el, "all")) == 54 * 53


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    out = tmp_path_factory.mktemp("renders")
    render_mesh_dir(EXAMPLES, str(out), RenderSettings(size=48, azimuths=(0.0, 40.0, 80.0), elevations=(0.0, 10.0)),
                    progress=False)
    return str(out)


def test_pair_dataset_items(renders):
    ds = PairDataset(renders, mode="same-elevation")
    assert len(ds) == 2 * 2 * 3 * 2
    it = ds[0]
    for k in ("src_rgb", "tgt_rgb"):
        assert it[k].shape == (3, 48, 48) and it[k].min() >= 0 and it[k].max() <= 1
    for k in ("src_mask", "tgt_mask", "src_depth", "tgt_depth"):
        assert it[k].shape == (1, 48, 48)
    assert it["K"].shape == (3, 3) and it["theta"].shape == (4, 4)
    assert torch.equal(it["src_mask"], (it["src_depth"] > 0).float())
    assert it["src_elevation"] == it["tgt_elevation"]
    # theta maps the source camera frame to the target's
    assert torch.allclose(it["theta"], it["tgt_pose"] @ torch.linalg.inv(it["src_pose"]), atol=1e-5)
    batch = next(iter(torch.utils.data.DataLoader(ds, batch_size=4)))
    assert batch["src_rgb"].shape == (4, 3, 48, 48) and len(batch["object"]) == 4
    sub = PairDataset(renders, mode="all", max_pairs_per_object=5, seed=1)
    assert len(sub) == 10


def test_pair_dataset_geometry_is_consistent(renders):
    """The loader's theta and K warp a target render back onto its source (on a 48 px render)."""
    ds = PairDataset(renders, objects=["Scopia__smart-car"], mode="same-elevation")
    it = ds[0]
    w, valid = backward_warp(it["tgt_rgb"][None], it["src_depth"][None], it["K"], it["theta"][None],
                             it["tgt_mask"][None])
    err = (w[0] - it["src_rgb"]).abs().amax(0)[valid[0, 0] > 0]
    assert valid.sum() > 100 and (err < 0.1).float().mean() > 0.7


def test_pair_dataset_errors(tmp_path):
    with pytest.raises(UserError):
        PairDataset(str(tmp_path / "nope"))
    with pytest.raises(UserError):
        PairDataset(str(tmp_path))


def test_stratified_split_holds_out_each_class_as_its_own_split():
    from pc4novis.nvs.data.dataset import split_objects, stratified_split

    classes = {**{f"chair{i}": "chairs" for i in range(20)}, **{f"car{i}": "cars" for i in range(6)}, "lamp": "other"}
    s = stratified_split(classes, 0.2, seed=3)
    chairs = split_objects([k for k, c in classes.items() if c == "chairs"], 0.2, 3)
    cars = split_objects([k for k, c in classes.items() if c == "cars"], 0.2, 3)
    assert set(chairs["test"]) <= set(s["test"]) and set(cars["test"]) <= set(s["test"])
    assert set(s["train"]) | set(s["test"]) == set(classes) and not set(s["train"]) & set(s["test"])
    # two singleton classes are pooled and still give a test object
    assert len(stratified_split({"a": "x", "b": "y"})["test"]) == 1


def test_split_part_keeps_the_split_order_and_filters_by_class(tmp_path):
    import json

    from pc4novis.nvs.data.dataset import split_part

    classes = {"a1": "chairs", "b2": "cars", "c3": "sofas", "d4": "chairs", "e5": ""}
    (tmp_path / "renders.json").write_text(json.dumps(
        {"objects": [{"object_id": k, "catalog": {"class": c}} for k, c in classes.items()]}))
    (tmp_path / "split.json").write_text(json.dumps({"train": ["x"], "test": ["a1", "b2", "c3", "d4", "e5"]}))
    assert split_part(str(tmp_path)) == ["a1", "b2", "c3", "d4", "e5"]
    assert split_part(str(tmp_path), only=("chairs",)) == ["a1", "d4"]
    assert split_part(str(tmp_path), other_than=("chairs", "cars")) == ["c3", "e5"]
    assert split_part(str(tmp_path), "train") == ["x"]
