"""Supervised depth (issue 17): the true-depth loss, its config switch, and the depth metrics."""

import pytest
import torch

import os

from conftest import EXAMPLES, tiny_config


def test_true_depth_loss_reference_values():
    from pc4novis.nvs.losses import true_depth_loss

    true = torch.full((1, 1, 16, 16), 3.0)
    mask = torch.zeros_like(true)
    mask[..., 4:12, 4:12] = 1
    loss, st = true_depth_loss(true.clone(), true, mask)
    assert loss.item() == pytest.approx(0.0, abs=1e-7) and st["within5"] == 1.0
    # a constant 2 % error: inverse-depth L1 = |3/3.06 - 1| = 0.0196; a constant log error has no gradient
    loss, st = true_depth_loss(true * 1.02, true, mask)
    assert st["true_l1_inv"] == pytest.approx(1 - 1 / 1.02, rel=1e-4)
    assert st["true_grad"] == pytest.approx(0.0, abs=1e-6) and st["within5"] == 1.0
    # a step inside the object: the gradient term sees it, background pixels never count
    pred = true.clone()
    pred[..., :, 8:] *= 1.1
    pred[..., 0, 0] = 100.0  # background: ignored
    loss, st = true_depth_loss(pred, true, mask)
    assert st["true_grad"] > 0 and st["within5"] == pytest.approx(0.5)
    assert st["true_l1_inv"] == pytest.approx(0.5 * (1 - 1 / 1.1), rel=1e-4)


def test_depth_metrics_reference_values():
    from pc4novis.nvs.evaluate import depth_metrics

    true = torch.tensor([[2.0, 2.0, 4.0, 4.0, 0.0]])
    pred = torch.tensor([[2.02, 2.3, 4.3, 4.0, 9.0]])  # 1 %, 15 %, 7.5 %, 0 %; the last pixel has no depth
    m = depth_metrics(pred, true, torch.ones_like(true))
    assert m["pixels"] == 4 and m["within5"] == 0.5 and m["within10"] == 0.75
    assert m["abs_rel"] == pytest.approx((0.01 + 0.15 + 0.075 + 0) / 4)


def test_depth_metrics_shifted_separates_distance_from_shape():
    from pc4novis.nvs.evaluate import depth_metrics

    true = torch.full((2, 1, 4, 4), 3.0)
    true[:, :, :, 2:] = 3.4  # a step: the object's shape
    mask = torch.ones_like(true)
    mask[:, :, 0] = 0  # 12 object pixels a view
    pred = true.clone()
    pred[0] += 0.3  # view 0: the right shape, 0.3 too far (8.8-10 % off everywhere)
    pred[1, :, :, 2:] = 3.0  # view 1: the right distance of its near half, the step flattened (11.8 % off)
    pred[1, :, 0] = 99.0  # background: ignored
    m = depth_metrics(pred, true, mask)
    assert m["within5"] == pytest.approx(6 / 24)  # only view 1's near half
    # view 0 shifted back exactly; view 1's median error is 0 or 0.4 (6 pixels each): its shift mends one half
    assert m["within5_shifted"] == pytest.approx((12 + 6) / 24)
    one = depth_metrics(pred[0, 0], true[0, 0], mask[0, 0])  # (H, W): one view
    assert one["within5"] == 0.0 and one["within5_shifted"] == 1.0


def test_config_switch_is_checked():
    from pc4novis.nvs.config import config_from_dict
    from pc4novis.nvs.errors import UserError

    assert config_from_dict({}).loss.depth_supervision == "none"  # the paper's self-supervised default
    assert config_from_dict({"loss": {"depth_supervision": "true-depth"}}).loss.depth_supervision == "true-depth"
    with pytest.raises(UserError, match="depth_supervision"):
        config_from_dict({"loss": {"depth_supervision": "lidar"}})


@pytest.mark.parametrize("mode", ["none", "true-depth"])
def test_training_steps_with_either_depth_mode(mode, tiny_renders, tmp_path):
    from pc4novis.nvs.train import Trainer

    cfg = tiny_config(tiny_renders, tmp_path / mode, steps=3)
    cfg.loss.depth_supervision = mode
    t = Trainer(cfg, log=lambda m: None)
    stats = [t.train_step(b) for b, _ in zip(torch.utils.data.DataLoader(t.data, batch_size=2, shuffle=False,
                                                                          collate_fn=__import__("pc4novis.nvs.train").nvs.train._collate), range(3))]
    assert all(torch.isfinite(torch.tensor(s["g"])) for s in stats)
    assert ("within5" in stats[0]) == (mode == "true-depth")


def test_true_depth_supervision_teaches_the_depth_network(tiny_renders):
    """A few Adam steps on the true-depth loss alone bring a random depth network's output towards the renders."""
    from pc4novis.nvs.config import model_config_from_dict
    from pc4novis.nvs.data.dataset import PairDataset
    from pc4novis.nvs.losses import true_depth_loss
    from pc4novis.nvs.models import NVSModel

    from conftest import TINY_MODEL

    torch.manual_seed(0)
    model = NVSModel(model_config_from_dict(dict(TINY_MODEL)))
    ds = PairDataset(tiny_renders)
    items = [ds[i] for i in range(0, len(ds), max(1, len(ds) // 16))][:16]
    rgb = torch.stack([it["src_rgb"] for it in items])
    mask = torch.stack([it["src_mask"] for it in items])
    true = torch.stack([it["src_depth"] for it in items])
    opt = torch.optim.Adam(model.depth.parameters(), lr=3e-3)
    first = None
    for _ in range(60):
        loss, st = true_depth_loss(model.depth(rgb)["depth"], true, mask)
        first = first if first is not None else (loss.item(), st["within5"])
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert loss.item() < 0.5 * first[0] and st["within5"] > first[1]


def _tiny(rgbd: bool, seed: int = 0):
    from pc4novis.nvs.config import model_config_from_dict
    from pc4novis.nvs.models import NVSModel

    from conftest import TINY_MODEL

    torch.manual_seed(seed)
    return NVSModel(model_config_from_dict({**TINY_MODEL, "rgbd": rgbd}))


def _batch(n=2, S=32):
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles, relative_transform

    mask = torch.zeros(n, 1, S, S)
    mask[..., 8:24, 10:22] = 1
    rgb = torch.rand(n, 3, S, S) * mask + (1 - mask)
    src = pose_from_angles(torch.zeros(n), torch.full((n,), 10.0))
    tgt = pose_from_angles(torch.full((n,), 60.0), torch.full((n,), 10.0))
    return rgb, mask, intrinsics_from_fov(40.0, S, S), relative_transform(src, tgt), src


def test_rgbd_completion_outputs_depth_and_silhouette():
    m = _tiny(True).eval()
    with torch.no_grad():
        out = m(*_batch())
    assert out["output"].shape == (2, 3, 32, 32)
    assert out["target_depth"].shape == (2, 1, 32, 32) and out["target_alpha"].shape == (2, 1, 32, 32)
    assert (out["target_depth"] >= m.cfg.min_depth).all() and (out["target_depth"] <= m.cfg.max_depth).all()
    assert ((out["target_alpha"] >= 0) & (out["target_alpha"] <= 1)).all()


def test_rgbd_net_grown_from_an_rgb_net_computes_the_same_image():
    from pc4novis.nvs.weights import grown_state

    old, new = _tiny(False).eval(), _tiny(True, seed=1).eval()
    new.load_state_dict(grown_state(old.state_dict(), new.state_dict()))
    b = _batch()
    with torch.no_grad():
        a, c = old(*b), new(*b)
    assert torch.allclose(a["output"], c["output"], atol=1e-6)
    assert torch.allclose(c["target_depth"], torch.full_like(c["target_depth"], 3.0))  # new head starts at zero


def test_rgbd_training_steps(tiny_renders, tmp_path):
    from pc4novis.nvs.train import Trainer, _collate

    cfg = tiny_config(tiny_renders, tmp_path, steps=2)
    cfg.model.rgbd = True
    t = Trainer(cfg, log=lambda m: None)
    loader = torch.utils.data.DataLoader(t.data, batch_size=2, collate_fn=_collate)
    stats = [t.train_step(b) for b, _ in zip(loader, range(2))]
    assert all(k in stats[0] for k in ("target_within5", "alpha_bce")) and all(s["g"] == s["g"] for s in stats)


def test_freeze_depth_trains_the_completion_only_with_the_inference_depth(tiny_renders, tmp_path):
    """train.freeze_depth: the depth weights stay bit for bit, the completion's move, the depth net runs in eval
    mode (its flip average, as in reconstruct) and the optimiser holds no depth parameter."""
    from pc4novis.nvs.train import Trainer

    cfg = tiny_config(tiny_renders, tmp_path, steps=3, freeze_depth=True)
    cfg.model.rgbd = True
    t = Trainer(cfg, log=lambda m: None)
    d0 = {k: v.clone() for k, v in t.G.depth.state_dict().items()}
    c0 = {k: v.clone() for k, v in t.G.completion.state_dict().items()}
    assert not t.G.depth.training and t.G.completion.training
    held = {id(p) for g in t.opt_g.param_groups for p in g["params"]}
    assert held and not held & {id(p) for p in t.G.depth.parameters()}
    t.fit(progress=False)
    assert all(torch.equal(d0[k], v) for k, v in t.G.depth.state_dict().items())
    assert any(not torch.equal(c0[k], v) for k, v in t.G.completion.state_dict().items())
    cfg2 = tiny_config(tiny_renders, tmp_path / "b", steps=3)
    cfg2.model.rgbd = True
    t2 = Trainer(cfg2, log=lambda m: None)
    t2.fit(progress=False)
    assert any(not torch.equal(d0[k], v) for k, v in t2.G.depth.state_dict().items())  # off: the depth net learns


def test_extra_roots_add_copies_of_training_objects_only(tiny_renders, tmp_path):
    """data.extra_roots: the copies of the training meshes join the pairs, those of held-out meshes stay out;
    a root of another size or with no copy of a training object is a one-line error."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train import Trainer

    extra = tmp_path / "stretched"
    render_mesh_dir(EXAMPLES, str(extra), RenderSettings(size=32, azimuths=(0.0, 180.0), elevations=(0.0,),
                                                         stretch=0.3, copies=2), progress=False)
    split = load_split(tiny_renders)
    cfg = tiny_config(tiny_renders, tmp_path / "t", steps=1, batch_size=4)
    cfg.data.extra_roots = [str(extra)]
    t = Trainer(cfg, log=lambda m: None)
    ids = [f.object_id for f in t.data.folders]
    assert split["test"] and ids[:len(split["train"])] == split["train"]
    assert sorted(ids[len(split["train"]):]) == sorted(f"{o}~s{k}" for o in split["train"] for k in (1, 2))
    plain = Trainer(tiny_config(tiny_renders, tmp_path / "p", steps=1), log=lambda m: None)
    assert len(t.data) == len(plain.data) + 2 * 2 * len(split["train"])  # 2 copies x 2 ordered pairs
    assert t.fit(progress=False)["finished"]
    big = tmp_path / "big"
    render_mesh_dir(EXAMPLES, str(big), RenderSettings(size=40, azimuths=(0.0, 180.0), elevations=(0.0,),
                                                       stretch=0.3, copies=1), progress=False)
    for root, msg in ((big, "several sizes"), (tmp_path / "t", "no objects")):
        cfg.data.extra_roots = [str(root)]
        with pytest.raises(UserError, match=msg):
            Trainer(cfg, log=lambda m: None)


def test_reconstruct_takes_view_depth_from_an_rgbd_completion(input_png):
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.nvs.errors import UserError
    from pc4novis.recon.reconstruct import ReconOptions, reconstruct

    inp = load_image(input_png, 32)
    rgbd = _tiny(True).eval()
    r = reconstruct(rgbd, inp.rgb, inp.mask, ReconOptions(views=4, input_azimuth=40.0))
    assert r.orbit.depths is not None and r.orbit.depths.shape == r.orbit.masks.shape
    assert ((r.depths[1:] > 0) <= (r.orbit.masks[1:] > 0)).all()  # depth only inside each view's silhouette
    r2 = reconstruct(rgbd, inp.rgb, inp.mask, ReconOptions(views=4, input_azimuth=40.0, view_depth="depth-net"))
    assert not torch.equal(r.depths, r2.depths)  # the two paths give other depth
    # mean: the two estimates averaged (unaligned, to compare them pixel by pixel)
    raw = {vd: reconstruct(rgbd, inp.rgb, inp.mask, ReconOptions(views=4, input_azimuth=40.0, view_depth=vd, align=False))
           for vd in ("completion", "depth-net", "mean")}
    assert torch.allclose(raw["mean"].depths, (raw["completion"].depths + raw["depth-net"].depths) / 2, atol=1e-6)
    assert not torch.allclose(raw["mean"].depths, raw["completion"].depths)
    with pytest.raises(UserError, match="RGB-D"):
        reconstruct(_tiny(False).eval(), inp.rgb, inp.mask, ReconOptions(views=4, input_azimuth=40.0, view_depth="completion"))
    with pytest.raises(UserError, match="'mean' needs an RGB-D"):
        reconstruct(_tiny(False).eval(), inp.rgb, inp.mask, ReconOptions(views=4, input_azimuth=40.0, view_depth="mean"))


def _depth_opts(**kw):
    from pc4novis.nvs.jobs import DepthTrainOptions

    return DepthTrainOptions(**{"steps": 4, "batch_size": 4, "lr": 3e-3, "checkpoint_every": 1, "log_every": 1,
                                "threads": 1, "device": "cpu", **kw})


def test_train_depth_touches_only_the_depth_network_and_resumes_exactly(tiny_renders, tiny_weights, tmp_path):
    """train-depth: completion weights copied bit for bit, a stopped run resumed gives the one-run weights, the
    held-out objects stay out, the card records the stage and drops the old figures, the checkpoint goes."""
    from safetensors.torch import load_file

    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.train_depth import train_depth
    from pc4novis.nvs.weights import read_card

    a = train_depth(tiny_weights, tiny_renders, str(tmp_path / "a"), _depth_opts(), progress=False, log=lambda m: None)
    assert a["finished"] and a["output"].endswith("a.safetensors")
    assert not (tmp_path / "a.ckpt.safetensors").exists()
    split = load_split(tiny_renders)
    assert a["train_objects"] == len(split["train"]) and a["views"] == 12 * len(split["train"])
    w0, wa = load_file(tiny_weights), load_file(str(tmp_path / "a.safetensors"))
    assert set(w0) == set(wa)
    assert all(torch.equal(w0[k], wa[k]) for k in w0 if not k.startswith("depth."))
    assert any(not torch.equal(w0[k], wa[k]) for k in w0 if k.startswith("depth."))
    card = read_card(str(tmp_path / "a.safetensors"))
    entry = card["training"]["lineage"][-1]
    assert entry["stage"] == "train-depth" and entry["options"]["steps"] == 4 and card["metrics"] == {}
    assert entry["held_out_within5_before"] is not None and entry["held_out_within5_after"] is not None
    msgs = []
    # a run stopped by its wall-clock limit leaves its checkpoint and no weights; the rerun goes on
    c1 = train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"), _depth_opts(max_minutes=1e-6), progress=False,
                     log=msgs.append)
    assert not c1["finished"] and (tmp_path / "c.ckpt.safetensors").exists() and not (tmp_path / "c.safetensors").exists()
    c2 = train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"), _depth_opts(), progress=False, log=msgs.append)
    assert c2["finished"] and any("resumed" in m for m in msgs)
    assert c2["held_out_within5_before"] == entry["held_out_within5_before"]  # kept through the resume
    wc = load_file(str(tmp_path / "c.safetensors"))
    assert all(torch.equal(wa[k], wc[k]) for k in wa)


def test_train_depth_ema_averages_the_steps_and_resumes_exactly(tiny_renders, tiny_weights, tmp_path):
    """--ema: OUTPUT-raw is the plain run's last step, OUTPUT the average (decay 0.5 over 2 steps: the mean of
    step 1's and step 2's weights, buffers included), the card says which; a stopped run resumes the average."""
    from safetensors.torch import load_file

    from pc4novis.nvs.train_depth import summary, train_depth
    from pc4novis.nvs.weights import read_card

    quiet = {"progress": False, "log": lambda m: None}
    w1 = load_file(train_depth(tiny_weights, tiny_renders, str(tmp_path / "one"), _depth_opts(steps=1), **quiet)["output"])
    w2 = load_file(train_depth(tiny_weights, tiny_renders, str(tmp_path / "two"), _depth_opts(steps=2), **quiet)["output"])
    r = train_depth(tiny_weights, tiny_renders, str(tmp_path / "e"), _depth_opts(steps=2, ema=0.5), **quiet)
    raw, avg = load_file(str(tmp_path / "e-raw.safetensors")), load_file(r["output"])
    depth = [k for k in w2 if k.startswith("depth.") and w2[k].is_floating_point()]
    assert all(torch.equal(raw[k], w2[k]) for k in w2)  # the average does not change the training
    assert all(torch.allclose(avg[k], (w1[k] + w2[k]) / 2, atol=1e-6) for k in depth)
    assert any(not torch.allclose(avg[k], w2[k]) for k in depth)
    assert all(torch.equal(avg[k], w2[k]) for k in w2 if not k.startswith("depth."))
    entry = read_card(r["output"])["training"]["lineage"][-1]
    assert entry["options"]["ema"] == 0.5 and "average" in entry["weights"]
    assert entry["held_out_within5_after_raw"] is not None
    assert read_card(str(tmp_path / "e-raw.safetensors"))["training"]["lineage"][-1]["weights"] == "last step"
    assert "e-raw.safetensors" in summary(r) and "moving average" in summary(r)
    c1 = train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"), _depth_opts(steps=2, ema=0.5, max_minutes=1e-6),
                     **quiet)
    assert not c1["finished"]
    c2 = train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"), _depth_opts(steps=2, ema=0.5), **quiet)
    wc = load_file(c2["output"])
    assert all(torch.equal(avg[k], wc[k]) for k in avg)


def test_train_depth_lowers_the_true_depth_error(tiny_renders, tiny_weights, tmp_path):
    """30 steps: the training views' depth loss falls well below the start's (the start is a flat plane)."""
    import csv

    from pc4novis.nvs.train_depth import train_depth

    train_depth(tiny_weights, tiny_renders, str(tmp_path / "d"), _depth_opts(steps=30, checkpoint_every=100),
                progress=False, log=lambda m: None)
    rows = list(csv.DictReader(open(tmp_path / "d.log.csv")))
    first = sum(float(r["true_l1_inv"]) for r in rows[:3]) / 3
    last = sum(float(r["true_l1_inv"]) for r in rows[-3:]) / 3
    assert last < 0.6 * first, (first, last)


def test_train_depth_cli_errors(tiny_renders, tiny_weights, tmp_path):
    import subprocess
    import sys

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", "train-depth", *args, "--quiet"],
                              capture_output=True, text=True, timeout=300)

    r = cli(str(tmp_path / "nowhere"), "-o", str(tmp_path / "x.safetensors"), "--weights", tiny_weights)
    assert r.returncode == 1 and r.stderr.startswith("error:") and "Traceback" not in r.stderr
    r = cli(tiny_renders, "-o", str(tmp_path / "y"), "--steps", "0", "--weights", tiny_weights)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    r = cli(tiny_renders, "-o", str(tmp_path / "z"), "--steps", "2", "--batch-size", "2", "--weights", tiny_weights,
            "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stdout and (tmp_path / "z.safetensors").exists() and (tmp_path / "z.json").exists()


def test_training_from_train_depth_weights_keeps_the_lineage(tiny_renders, tiny_weights, tmp_path):
    """train-depth then end-to-end training from its weights: the final card lists both stages in order."""
    from pc4novis.nvs.train import Trainer
    from pc4novis.nvs.train_depth import train_depth
    from pc4novis.nvs.weights import read_card

    d = train_depth(tiny_weights, tiny_renders, str(tmp_path / "depth"), _depth_opts(steps=2), progress=False,
                    log=lambda m: None)
    cfg = tiny_config(tiny_renders, tmp_path / "joint", steps=2)
    cfg.model.image_size = 32
    cfg.train.init_weights = d["output"]
    Trainer(cfg, log=lambda m: None).fit(progress=False)
    stages = read_card(str(tmp_path / "joint" / "model.safetensors"))["training"]["lineage"]
    assert [s["stage"] for s in stages] == ["train-depth", "train"]
    assert stages[1]["steps"] == 2 and stages[1]["init_weights"] == d["output"]


def test_train_depth_extra_data_takes_copies_of_training_objects_only(tiny_renders, tiny_weights, tmp_path):
    """--extra-data: stretched copies of the training objects join the views; a copy of a held-out object stays
    out; a root with no copy of a training object is an error."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train_depth import train_depth
    from pc4novis.nvs.weights import read_card

    extra = tmp_path / "stretched"
    render_mesh_dir(EXAMPLES, str(extra), RenderSettings(size=32, azimuths=(0.0, 180.0), elevations=(0.0,),
                                                         stretch=0.3, copies=2), progress=False)
    split = load_split(tiny_renders)
    test = set(split["test"]) | set(read_card(tiny_weights).get("data", {}).get("test_objects") or [])
    train = [o for o in split["train"] if o not in test]
    r = train_depth(tiny_weights, tiny_renders, str(tmp_path / "e"), _depth_opts(steps=1, extra_data=(str(extra),)),
                    progress=False, log=lambda m: None)
    assert train and test  # the exclusion below is exercised
    assert r["train_objects"] == 3 * len(train) and r["views"] == 12 * len(train) + 2 * 2 * len(train)
    only_test = tmp_path / "only_test"
    only_test.mkdir()
    for o in os.listdir(extra):
        if o.split("~s")[0] in test:
            os.symlink(extra / o, only_test / o)
    with pytest.raises(UserError, match="no objects"):
        train_depth(tiny_weights, tiny_renders, str(tmp_path / "f"), _depth_opts(steps=1, extra_data=(str(only_test),)),
                    progress=False, log=lambda m: None)


def test_load_views_fills_every_view_in_order_and_checks_the_size(tiny_renders, tmp_path):
    """load_views allocates once: the same tensors as loading view by view (the reference), parts in order, the
    depth as float16 within 0.05 % of the render's; renders of another size are a one-line error naming --size."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.dataset import load_split, load_view
    from pc4novis.nvs.data.layout import RenderFolder, list_render_folders
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train_depth import load_views

    ids = load_split(tiny_renders)["train"][:2]
    rgb, depth = load_views([(tiny_renders, ids[1:]), (tiny_renders, ids[:1])], 32)
    ref = [load_view(RenderFolder(os.path.join(tiny_renders, o)), i, 1.0)
           for o in ids[1:] + ids[:1] for i in range(len(RenderFolder(os.path.join(tiny_renders, o)).azimuths))]
    assert rgb.dtype == torch.uint8 and rgb.shape == (len(ref), 3, 32, 32) and depth.shape == (len(ref), 1, 32, 32)
    assert torch.equal(rgb, torch.stack([(x * 255 + 0.5).clamp(0, 255).to(torch.uint8) for x, _, _ in ref]))
    d_ref = torch.stack([d for _, _, d in ref])
    assert depth.dtype == torch.float16 and torch.equal(depth > 0, d_ref > 0)
    assert ((depth.float() - d_ref).abs() <= 5e-4 * d_ref).all()
    other = tmp_path / "r24"
    render_mesh_dir(EXAMPLES, str(other), RenderSettings(size=24, azimuths=(0.0,), elevations=(0.0,)), progress=False)
    with pytest.raises(UserError, match="render with --size 32"):
        load_views([(tiny_renders, ids[:1]), (str(other), list_render_folders(str(other))[:1])], 32)


def test_depth_batch_roll_turns_half_the_views_and_leaves_older_batches_alone():
    """--roll 0 draws nothing more (a run without it gets the batches it always got); --roll > 0 turns about half
    the views, each one's depth values taken from its own view (nearest sampling: exact values)."""
    from pc4novis.nvs.train_depth import depth_batch

    g = torch.Generator().manual_seed(3)
    depth = torch.zeros(40, 1, 32, 32)
    depth[:, :, 8:24, 12:20] = 2 + torch.rand(40, 1, 16, 8, generator=g)  # an upright bar: a turn shows
    rgb = ((1 - (depth > 0).float()) * 255).expand(40, 3, 32, 32).to(torch.uint8).contiguous()
    x0, d0, m0 = depth_batch(rgb, depth, 16, step=5, seed=1, mirror=0.5, hue=0.0)
    x1, d1, m1 = depth_batch(rgb, depth, 16, step=5, seed=1, mirror=0.5, hue=0.0, roll=0.0)
    assert torch.equal(d0, d1) and torch.equal(x0, x1)
    x2, d2, m2 = depth_batch(rgb, depth, 16, step=5, seed=1, mirror=0.5, hue=0.0, roll=40.0)
    turned = [(m2[i] != m0[i]).any().item() for i in range(16)]
    assert 3 <= sum(turned) <= 13, f"{sum(turned)} of 16 views turned"
    for i in range(16):
        vals = set(d0[i][d0[i] > 0].tolist())
        assert set(d2[i][d2[i] > 0].tolist()) <= vals
    assert torch.equal(m2, (d2 > 0).float())


def test_depth_batch_union_composites_views_of_one_elevation_only():
    """--union 0 draws nothing more; --union 1 composites every view with a partner of its own elevation (the
    only cameras whose union is exact): a pixel's depth is the nearer of the two, and no partner of another
    elevation ever shows."""
    from pc4novis.nvs.train_depth import depth_batch

    n, g = 48, torch.Generator().manual_seed(4)
    elevation = torch.tensor([0.0, 10.0, 20.0]).repeat(n // 3)
    depth = torch.zeros(n, 1, 16, 16)
    for i in range(n):  # view i: a bar at its own place and depth; the elevation's band of depths apart
        c = int(torch.randint(0, 12, (1,), generator=g))
        depth[i, :, 2:14, c:c + 4] = 1 + elevation[i] / 10 + 0.01 * i
    rgb = ((1 - (depth > 0).float()) * 255).expand(n, 3, 16, 16).to(torch.uint8).contiguous()
    x0, d0, _ = depth_batch(rgb, depth, 24, step=7, seed=2, mirror=0.0, hue=0.0)
    x1, d1, _ = depth_batch(rgb, depth, 24, step=7, seed=2, mirror=0.0, hue=0.0, union=0.0, elevation=elevation)
    assert torch.equal(d0, d1) and torch.equal(x0, x1)
    x2, d2, m2 = depth_batch(rgb, depth, 24, step=7, seed=2, mirror=0.0, hue=0.0, union=1.0, elevation=elevation)
    grown = 0
    for i in range(24):
        band = torch.floor(d0[i][d0[i] > 0][0])  # this view's elevation band
        assert (torch.floor(d2[i][d2[i] > 0]) == band).all(), "a partner of another elevation"
        assert (d2[i][d0[i] > 0] <= d0[i][d0[i] > 0]).all()  # nearer of the two wherever the view had a surface
        grown += int(m2[i].sum() > (d0[i] > 0).sum())
    assert grown >= 12, f"only {grown} of 24 views gained a partner's pixels"
    with pytest.raises(ValueError, match="elevation"):
        depth_batch(rgb, depth, 4, step=0, seed=0, mirror=0.0, hue=0.0, union=0.5)


def test_train_depth_with_union_runs_and_records_it(tiny_renders, tiny_weights, tmp_path):
    """--union reaches the batches through the views' elevations read from each render folder: a run finishes and
    its card records the share."""
    from pc4novis.nvs.data.layout import list_render_folders
    from pc4novis.nvs.train_depth import train_depth, view_elevations

    ids = [os.path.basename(p) for p in list_render_folders(tiny_renders)][:2]
    elev = view_elevations([(tiny_renders, ids)])
    assert len(set(elev.tolist())) == 2 and len(elev) == 24  # the tiny renders: 6 azimuths x 2 elevations each
    r = train_depth(tiny_weights, tiny_renders, str(tmp_path / "u"), _depth_opts(steps=2, union=0.5),
                    progress=False, log=lambda m: None)
    assert r["finished"] and r["options"]["union"] == 0.5


def test_train_depth_extra_shapes_takes_every_new_object_and_refuses_the_split_s_own(tiny_renders, tiny_weights,
                                                                                    tmp_path):
    """--extra-shapes: every object of a root of new shapes joins the views; a root holding objects of the
    training root's split (which could hold a held-out object) is refused with a one-line error."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.procedural import write_furniture
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train_depth import train_depth

    write_furniture(str(tmp_path / "shapes"), 2, seed=3, progress=False)
    shapes = tmp_path / "r_shapes"
    render_mesh_dir(str(tmp_path / "shapes"), str(shapes), RenderSettings(size=32, azimuths=(0.0, 90.0, 180.0),
                                                                          elevations=(0.0,)), progress=False)
    base = train_depth(tiny_weights, tiny_renders, str(tmp_path / "a"), _depth_opts(steps=1), progress=False,
                       log=lambda m: None)
    r = train_depth(tiny_weights, tiny_renders, str(tmp_path / "b"), _depth_opts(steps=1, extra_shapes=(str(shapes),)),
                    progress=False, log=lambda m: None)
    assert r["train_objects"] == base["train_objects"] + 2 and r["views"] == base["views"] + 2 * 3
    with pytest.raises(UserError, match="split"):
        train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"), _depth_opts(steps=1, extra_shapes=(tiny_renders,)),
                    progress=False, log=lambda m: None)


def test_train_extra_shapes_add_every_new_object_to_the_pairs(tiny_renders, tmp_path):
    """data.extra_shapes: every object of a root of new shapes joins the completion network's pairs (after the
    training root's); the training root itself (its split's objects) is refused with a one-line error."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.data.procedural import write_furniture
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train import Trainer

    write_furniture(str(tmp_path / "shapes"), 2, seed=3, progress=False)
    shapes = tmp_path / "r_shapes"
    render_mesh_dir(str(tmp_path / "shapes"), str(shapes), RenderSettings(size=32, azimuths=(0.0, 90.0, 180.0),
                                                                          elevations=(0.0,)), progress=False)
    split = load_split(tiny_renders)
    cfg = tiny_config(tiny_renders, tmp_path / "t", steps=1, batch_size=4)
    cfg.data.extra_shapes = [str(shapes)]
    t = Trainer(cfg, log=lambda m: None)
    ids = [f.object_id for f in t.data.folders]
    assert ids[:len(split["train"])] == split["train"] and len(ids) == len(split["train"]) + 2
    assert all(i.startswith("proc-") for i in ids[len(split["train"]):])
    plain = Trainer(tiny_config(tiny_renders, tmp_path / "p", steps=1), log=lambda m: None)
    assert len(t.data) == len(plain.data) + 2 * 3 * 2  # 2 shapes x 3 views x 2 others, same elevation
    assert t.fit(progress=False)["finished"]
    cfg.data.extra_shapes = [tiny_renders]
    with pytest.raises(UserError, match="split"):
        Trainer(cfg, log=lambda m: None)


def test_train_sources_add_only_the_other_source_s_training_split(tiny_renders, tmp_path):
    """data.sources: a root of another mesh source adds its own split's training objects to the completion
    network's pairs and keeps its held-out ones out; a root without render folders is a one-line error."""
    import shutil

    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train import Trainer

    other = tmp_path / "other"
    shutil.copytree(tiny_renders, other, ignore=shutil.ignore_patterns("split.json"))
    split, other_split = load_split(tiny_renders), load_split(str(other))
    cfg = tiny_config(tiny_renders, tmp_path / "t", steps=1, batch_size=4)
    cfg.data.sources = [str(other)]
    t = Trainer(cfg, log=lambda m: None)
    parts = [(f.object_id, os.path.dirname(f.path.rstrip("/"))) for f in t.data.folders]
    from_other = [o for o, r in parts if r == str(other)]
    assert from_other == other_split["train"] and not set(from_other) & set(other_split["test"])
    assert len(parts) == len(split["train"]) + len(other_split["train"])
    assert t.fit(progress=False)["finished"]
    cfg.data.sources = [str(tmp_path / "empty")]
    with pytest.raises(UserError, match="no render folders"):
        Trainer(cfg, log=lambda m: None)


def test_depth_net_grown_by_blocks_computes_the_same_and_then_learns():
    """DepthNet.grow: new identity blocks leave depth and features bit for bit; after a step they have changed
    (the zero-initialised norm gets a gradient), and a net cannot shrink."""
    from pc4novis.nvs.models.depth import DepthNet

    torch.manual_seed(0)
    net = DepthNet((8, 8, 16, 16), blocks=2)
    for p in net.parameters():  # trained-looking weights, not the init (norm scales away from 1)
        p.data.add_(0.1 * torch.randn_like(p))
    x = torch.rand(2, 3, 32, 32)
    net.eval()
    with torch.no_grad():
        a = net(x)
    net.grow(3)
    assert [len(s) for s in net.enc] == [3, 3, 3, 3] and net.blocks == 3
    with torch.no_grad():
        b = net(x)
    assert torch.equal(a["depth"], b["depth"]) and torch.equal(a["features"], b["features"])
    new = net.enc[1][2]
    before = new.n2.weight.detach().clone()
    net.train()
    opt = torch.optim.SGD(net.parameters(), lr=0.1)
    net(x)["depth"].mean().backward()
    opt.step()
    assert not torch.equal(new.n2.weight, before)
    with pytest.raises(ValueError, match="shrink"):
        net.grow(2)


def test_train_depth_depth_blocks_grows_the_net_and_the_card_says_so(tiny_renders, tiny_weights, tmp_path):
    """--depth-blocks: the output's card builds the grown net (load_model checks every tensor), the completion
    network is copied, and a start with more blocks than asked is a one-line error."""
    from safetensors.torch import load_file

    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.train_depth import train_depth
    from pc4novis.nvs.weights import load_model

    quiet = {"progress": False, "log": lambda m: None}
    r = train_depth(tiny_weights, tiny_renders, str(tmp_path / "g"), _depth_opts(steps=1, depth_blocks=3), **quiet)
    model, card = load_model(r["output"])
    assert card["model"]["depth_blocks"] == 3 and all(len(s) == 3 for s in model.depth.enc)
    w0, wg = load_file(tiny_weights), load_file(r["output"])
    assert all(torch.equal(w0[k], wg[k]) for k in w0 if not k.startswith("depth."))
    assert set(wg) - set(w0) and all(k.startswith("depth.enc.") and ".2." in k for k in set(wg) - set(w0))
    with pytest.raises(UserError, match="cannot shrink"):
        train_depth(r["output"], tiny_renders, str(tmp_path / "s"), _depth_opts(steps=1, depth_blocks=2), **quiet)
    # a grown run stopped and resumed gives the one-run weights (the growth is redone before the resume)
    one = load_file(train_depth(tiny_weights, tiny_renders, str(tmp_path / "o"), _depth_opts(steps=2, depth_blocks=3),
                                **quiet)["output"])
    c1 = train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"),
                     _depth_opts(steps=2, depth_blocks=3, max_minutes=1e-6), **quiet)
    assert not c1["finished"]
    c2 = train_depth(tiny_weights, tiny_renders, str(tmp_path / "c"), _depth_opts(steps=2, depth_blocks=3), **quiet)
    assert c2["finished"] and all(torch.equal(one[k], v) for k, v in load_file(c2["output"]).items())
