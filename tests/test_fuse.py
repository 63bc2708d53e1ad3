"""``fuse`` on par with ``reconstruct`` (issue 59): a turntable's equal turns, per-photo boxes and masks, the
same outputs (mesh, pictures, masks at the photos' resolution) and the same honest stop."""

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest
import torch
from PIL import Image

from conftest import ROOT, render_pair

@pytest.mark.isa  # float thresholds: run again with the narrowest CPU kernels (scripts/test.sh)
@pytest.mark.parametrize("step", [90.0, 45.0])
def test_turntable_turns_find_the_step_and_its_direction_from_true_depth(chair_mesh, step):
    """Renders of the bundled chair at equal turns (true depth): the turntable search finds the step, unknown or
    given, and which way the table turned."""
    from pc4novis.recon.turns import turntable_turns

    az = [30.0 + step * i for i in range(4)]
    v = render_pair(chair_mesh, az, [10.0] * 4, size=64)
    depth = v["depth"] * v["mask"]
    turns, info = turntable_turns(depth, v["mask"], v["K"], 10.0)
    assert abs(abs(info["step"]) - step) <= 3 and info["estimated"], info
    truth = [(a - az[0]) % 360 for a in az]
    assert max(min(abs(t - u) % 360, 360 - abs(t - u) % 360) for t, u in zip(turns, truth)) <= 9, (turns, truth)
    _, given = turntable_turns(depth, v["mask"], v["K"], 10.0, step=step)
    _, backwards = turntable_turns(depth.flip(0), v["mask"].flip(0), v["K"], 10.0, step=step)  # the other order
    assert abs(given["step"]) == step and not given["estimated"] and backwards["step"] == -given["step"]


def test_an_estimated_step_is_the_full_turn_unless_another_is_clearly_cheaper(monkeypatch):
    """``turntable_turns``' rule on a made-up cost table (every pair the same): the full turn (90 for 4 photos)
    costs 12 x f, a 50-degree step 12 x g; the lowest cost wins only under (1 - FULL_TURN_MARGIN) x the full
    turn's; a given step is never overruled."""
    import pc4novis.recon.turns as T

    def table(f, g):
        base = np.ones(360)
        base[[90, 180, 270]] = f
        base[[50, 100, 150, 310, 260, 210]] = g
        return lambda *a, **k: np.broadcast_to(base, (4, 4, 360))

    x = torch.zeros(4, 1, 8, 8)
    monkeypatch.setattr(T, "violation_table", table(0.5, 0.47))  # 50 degrees 6 % cheaper: the full turn stays
    turns, info = T.turntable_turns(x, x, torch.eye(3), 10.0)
    assert info["step"] == 90 and info["full_turn"] and turns == [0.0, 90.0, 180.0, 270.0], info
    monkeypatch.setattr(T, "violation_table", table(0.5, 0.4))  # 20 % cheaper: the lowest cost wins
    turns, info = T.turntable_turns(x, x, torch.eye(3), 10.0)
    assert info["step"] == 50 and not info["full_turn"] and info["cost"] == pytest.approx(12 * 0.4), info
    assert T.turntable_turns(x, x, torch.eye(3), 10.0, full_turn_margin=0.0)[1]["step"] == 50
    monkeypatch.setattr(T, "violation_table", table(0.5, 0.47))
    assert T.turntable_turns(x, x, torch.eye(3), 10.0, step=50)[1]["step"] == 50  # given: taken as it is


def test_an_estimated_step_goes_round_at_most_once(monkeypatch):
    """A made-up cost table where a 171-degree step (4 photos at 0 / 171 / 342 / 153: more than once round, as the
    bundled car was placed) costs a tenth of everything else: estimated, the step stays within 360 / V; given, it
    is taken as it is."""
    import pc4novis.recon.turns as T

    base = np.ones(360)
    base[[90, 180, 270]] = 0.5
    base[[171, 342, 153, 189, 18, 207]] = 0.1  # the 171-degree step's pair differences, both directions
    monkeypatch.setattr(T, "violation_table", lambda *a, **k: np.broadcast_to(base, (4, 4, 360)))
    x = torch.zeros(4, 1, 8, 8)
    turns, info = T.turntable_turns(x, x, torch.eye(3), 10.0)
    assert abs(info["step"]) == 90 and turns in ([0.0, 90.0, 180.0, 270.0], [0.0, 270.0, 180.0, 90.0]), info
    assert abs(T.turntable_turns(x, x, torch.eye(3), 10.0, step=171)[1]["step"]) == 171
    base3 = np.ones(360)
    base3[[150, 210, 300, 60]] = 0.1  # 3 photos at 150-degree steps (0 / 150 / 300): past the start too
    monkeypatch.setattr(T, "violation_table", lambda *a, **k: np.broadcast_to(base3, (3, 3, 360)))
    assert abs(T.turntable_turns(x[:3], x[:3], torch.eye(3), 10.0)[1]["step"]) <= 120


def test_an_unknown_elevation_is_searched_for_the_step(monkeypatch):
    """Made-up tables that depend on the elevation: at the estimate (10) a 50-degree step is cheapest, at 30 the
    full turn is cheaper than anything at 10; searched, the step is the full turn found at 30; not searched, 50."""
    import pc4novis.recon.turns as T

    def table(x, x2, K, elevation, slack=1):
        base = np.ones(360)
        if elevation == 30.0:
            base[[90, 180, 270]] = 0.2
        else:
            base[[50, 100, 150, 310, 260, 210]] = 0.4
        return np.broadcast_to(base, (4, 4, 360))

    monkeypatch.setattr(T, "violation_table", table)
    x = torch.zeros(4, 1, 8, 8)
    _, info = T.turntable_turns(x, x, torch.eye(3), 10.0, search_elevations=[0.0, 10.0, 30.0, 60.0])
    assert abs(info["step"]) == 90 and info["step_elevation"] == 30.0, info
    _, info = T.turntable_turns(x, x, torch.eye(3), 10.0)
    assert info["step"] == 50 and "step_elevation" not in info, info


def test_the_violation_table_equals_the_pairwise_violation(chair_mesh):
    """The table's once-per-photo turned pixels (fast path) against ``violation_by_turn`` pair by pair."""
    from pc4novis.recon.turns import violation_by_turn, violation_table

    v = render_pair(chair_mesh, [30.0, 120.0, 210.0], [25.0] * 3, size=64)
    table = violation_table(v["depth"], v["mask"], v["K"], 25.0)
    degs = torch.arange(360, dtype=torch.float32)
    for i, j in [(0, 1), (1, 0), (2, 0), (1, 2)]:
        ref = violation_by_turn(v["depth"][i], v["mask"][i], v["depth"][j], v["mask"][j], v["K"], 25.0, degs)
        assert np.array_equal(table[i, j], ref.numpy()), (i, j)
    assert 0 < table[0, 1].min() < table[0, 1].max() <= 1


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=600)


def test_fuse_writes_what_reconstruct_writes(tiny_weights, input_png, tmp_path):
    """--mesh, --gif, per-photo --box: mesh.ply, views.png, preview.png, turntable.gif, viewer.html, and each
    photo's mask at its resolution; a --box given for only one of two photos is a one-line error."""
    (tmp_path / "p.json").write_text(json.dumps([{"azimuth": 40, "elevation": 10}, {"azimuth": 130, "elevation": 10}]))
    out = tmp_path / "f"
    W, H = Image.open(input_png).size
    r = _cli("fuse", input_png, input_png, "-o", str(out), "--poses", str(tmp_path / "p.json"), "--weights",
             tiny_weights, "--mesh", "tsdf", "--gif", "--box", f"0,0,{W},{H}", "--box", "0,0,0,0")
    assert r.returncode == 0, r.stderr
    names = set(os.listdir(out))
    stem = os.path.splitext(os.path.basename(input_png))[0]
    assert {"cloud.ply", "mesh.ply", "views.png", "preview.png", "turntable.gif", "viewer.html", "fuse.json"} <= names
    assert r.stdout.count("cloud.ply") == 1 and "mesh.ply" in r.stdout, r.stdout  # each file named once
    masks = sorted(n for n in names if n.startswith("mask"))
    assert len(masks) == 4 and all(Image.open(out / n).size == (W, H) for n in masks), masks  # two photos' pairs
    info = json.load(open(out / "fuse.json"))
    assert info["mesh"]["faces"] > 0 and set(info["files"]) == names and len(info["mask_sources"]) == 2
    assert masks == [f"mask_{stem}_png-2.png", f"mask_{stem}_png.png", f"mask_overlay_{stem}_png-2.png",
                     f"mask_overlay_{stem}_png.png"]
    r = _cli("fuse", input_png, input_png, "-o", str(tmp_path / "g"), "--weights", tiny_weights, "--box", "1,1,20,20")
    assert r.returncode == 1 and "once per photo" in r.stderr and "Traceback" not in r.stderr


def test_fuse_stops_on_a_doubtful_photo_and_leaves_its_mask(tiny_weights, input_png, tmp_path):
    from test_stop import two_objects

    photo = two_objects(tmp_path / "two.png")
    out = tmp_path / "f"
    r = _cli("fuse", input_png, photo, "-o", str(out), "--weights", tiny_weights, "--turntable")
    assert r.returncode == 1 and "--force" in r.stderr, r.stderr
    assert sorted(os.listdir(out)) == ["fuse.json", "mask_overlay_two.png", "mask_two.png"]
    assert json.load(open(out / "fuse.json"))["status"] == "stopped"


def test_the_web_app_fuses_several_photos_into_one_cloud(chair_mesh, tmp_path):
    """The app's "Fuse photos": four turntable renders of the bundled chair (90 degrees apart, cut out) give one
    cloud, its viewer and downloads, as ``pc4novis fuse --turntable``; one photo or a bad turn is a one-line error."""
    from pc4novis.apps.app import AppOptions, Reconstructor
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import default_weights

    v = render_pair(chair_mesh, [30.0, 120.0, 210.0, 300.0], [10.0] * 4, size=128)
    paths = []
    for i in range(4):
        rgba = torch.cat([v["rgb"][i] * v["mask"][i] + (1 - v["mask"][i]), v["mask"][i]]).permute(1, 2, 0).numpy()
        paths.append(str(tmp_path / f"turn{i}.png"))
        Image.fromarray((rgba * 255).round().astype(np.uint8)).save(paths[-1])
    rec = Reconstructor(AppOptions(workdir=str(tmp_path / "work")))
    stages = []
    r = rec.fuse(paths, default_weights(), "none", turntable=True, step="90", on_stage=lambda s, f: stages.append(s))
    s = r["summary"]
    assert s["points"] > 1000 and len(s["views"]) == 4 and s["turntable"]["step"] in (90.0, -90.0), s
    assert {"cloud.ply", "viewer.html", "turntable.gif", "views.png"} <= set(os.listdir(r["out"]))
    assert os.path.isfile(r["zip"]) and rec.viewer_path(r["run_id"]) and stages
    with pytest.raises(UserError, match="two or more photos"):
        rec.fuse(paths[:1], default_weights(), "none")
    with pytest.raises(UserError, match="the turn between photos must be"):
        rec.fuse(paths, default_weights(), "none", turntable=True, step="ninety")


SKULL = os.path.join(ROOT, "bench", "real_turntable", "skull")  # four real photos round a skull (LICENSES there)


def _fuse_skull(out, *extra):
    truth = json.load(open(os.path.join(SKULL, "colmap_turns.json")))["views"]
    r = _cli("fuse", *[os.path.join(SKULL, v["image"]) for v in truth], "-o", str(out), "--turntable", "--force",
             "--threads", "2", *extra)
    return r, out, [v["turn"] for v in truth]


@pytest.fixture(scope="module")
def skull_fused(tmp_path_factory):
    """``fuse --turntable`` of the real skull photos without poses or step, with the shipped model, as a user runs
    it (--force: the mask's doubt is a false alarm on two of the photos, the skull's stand)."""
    return _fuse_skull(tmp_path_factory.mktemp("skull"))


@pytest.fixture(scope="module")
def skull_fused_with_step(tmp_path_factory):
    """The same with the turn between photos given: 93 degrees, the mean of COLMAP's turns."""
    return _fuse_skull(tmp_path_factory.mktemp("skull_step"), "--azimuth-step", "93")


@pytest.mark.isa  # the photos' fitness against a margin over the limit: run with the narrowest kernels too
def test_four_real_photos_round_an_object_with_their_step_fuse_into_one_registered_cloud(skull_fused_with_step):
    """Every photo registers well above the turntable's own limit (``TURNTABLE_MIN_FITNESS`` .15): lowest .27 with
    the depth network of six sources (2026-12-25, sixth session), .31 before it."""
    r, out, _ = skull_fused_with_step
    assert r.returncode == 0, r.stderr
    info = json.load(open(out / "fuse.json"))
    assert len(info["views"]) == 4 and all(v["fitness"] >= 0.2 for v in info["views"]), info["views"]
    assert (out / "cloud.ply").stat().st_size > 0 and info["turntable"]["step"] in (93.0, -93.0)
    assert re.search(r"turntable step -?93 deg \(given\): the photos at 0 / ", r.stdout), r.stdout
    named = set(re.findall(r"mask\w*\.png", r.stderr))  # the notes name the files fuse wrote, not reconstruct's
    assert named and all((out / n).is_file() for n in named), (named, r.stderr)


def test_real_photos_without_their_step_are_registered_right_or_refused(skull_fused):
    """Never a cloud at a wrong turn with exit 0: either the estimated step puts every photo within 20 degrees of
    COLMAP's turn, or fuse stops with one line that says which flags would help."""
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    from bench_real_turntable import turn_errors

    r, out, true_turns = skull_fused
    if r.returncode == 0:
        step = json.load(open(out / "fuse.json"))["turntable"]["step"]
        assert max(turn_errors(abs(step), true_turns)) <= 20, step
    else:
        lines = [l for l in r.stderr.splitlines() if l.startswith("error: ")]
        assert r.returncode == 1 and len(lines) == 1 and "--azimuth-step" in lines[0], r.stderr


@pytest.mark.isa  # the step search's costs and the fitness limit: run with the narrowest kernels too
def test_real_photos_without_their_step_fuse_at_colmaps_turns(skull_fused):
    """Issue 59's bar: four real photos round an object, no poses, no step: one registered cloud, every photo
    within 20 degrees of COLMAP's turn (refused until the turntable's own fitness limit, .27 < .3; before that,
    fused at a wrong 152-degree step)."""
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    from bench_real_turntable import turn_errors

    r, out, true_turns = skull_fused
    assert r.returncode == 0, r.stderr
    step = json.load(open(out / "fuse.json"))["turntable"]["step"]
    assert max(turn_errors(abs(step), true_turns)) <= 20, step
