"""Networks, losses, the end-to-end step: shapes, gradients, reference values, learning on a toy scene."""

import numpy as np
import pytest
import torch

from conftest import TINY_MODEL, render_pair, tiny_config
from pc4novis.nvs import losses as L
from pc4novis.nvs.config import model_config_from_dict
from pc4novis.nvs.geometry import coarse_view, coarse_view_multi, relative_transform
from pc4novis.nvs.models import CompletionNet, DepthNet, Discriminator, NVSModel


def test_ssim_matches_skimage():
    from skimage.metrics import structural_similarity

    g = torch.Generator().manual_seed(0)
    for shape, noise in [((3, 40, 37), 0.2), ((3, 64, 64), 0.05), ((1, 20, 25), 0.5)]:
        x = torch.rand(shape, generator=g)
        y = (x + noise * torch.randn(shape, generator=g)).clamp(0, 1)
        ours = float(L.ssim(x[None], y[None]))
        ref = structural_similarity(x.numpy(), y.numpy(), data_range=1.0, channel_axis=0, gaussian_weights=True,
                                    sigma=1.5, use_sample_covariance=False)
        assert abs(ours - ref) < 1e-3, (shape, ours, ref)
    assert float(L.ssim(x[None], x[None])) == pytest.approx(1.0, abs=1e-6)


def test_network_shapes():
    d = DepthNet((8, 8, 16, 16))
    out = d(torch.rand(2, 3, 32, 32))
    assert out["depth"].shape == (2, 1, 32, 32) and out["features"].shape == (2, 16, 2, 2)
    assert (out["depth"] > 1.5).all() and (out["depth"] < 4.5).all()
    with pytest.raises(ValueError, match="multiple of 16"):
        d(torch.rand(1, 3, 30, 30))
    c = CompletionNet((8, 16, 16, 16), depth_features=16, theta_dim=8)
    y = c(torch.rand(2, 3, 32, 32), torch.ones(2, 1, 32, 32), out["features"], torch.eye(4).expand(2, 4, 4))
    assert y.shape == (2, 3, 32, 32) and y.min() >= 0 and y.max() <= 1
    with pytest.raises(ValueError, match="depth features"):
        c(torch.rand(2, 3, 32, 32), torch.ones(2, 1, 32, 32))
    logits, feats = Discriminator((8, 16))(torch.rand(2, 3, 32, 32))
    assert logits.shape == (2, 1, 8, 8) and len(feats) == 2


def _batch(tiny_renders, n=2):
    from pc4novis.nvs.data.dataset import PairDataset

    ds = PairDataset(tiny_renders, mode="same-elevation")
    items = [ds[i] for i in range(n)]
    return {k: torch.stack([it[k] for it in items]) for k in items[0] if torch.is_tensor(items[0][k])}


def test_every_loss_is_finite_and_reaches_its_parameters(tiny_renders, tmp_path):
    from pc4novis.nvs.train import Trainer

    t = Trainer(tiny_config(tiny_renders, tmp_path / "run"), log=lambda m: None)
    b = _batch(tiny_renders)
    g_loss, d_loss, stats = t.losses(b)
    assert all(np.isfinite(v) for v in stats.values()), stats
    t.G.zero_grad(), t.D.zero_grad()
    d_loss.backward(retain_graph=True)
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in t.D.parameters())
    assert all(p.grad is None for p in t.G.parameters())
    t.G.zero_grad(), t.D.zero_grad()
    g_loss.backward()

    def reached(module):
        return sum(p.grad is not None and float(p.grad.abs().sum()) > 0 for p in module.parameters()) / len(list(module.parameters()))

    assert reached(t.G.completion) == 1.0
    assert reached(t.G.depth) == 1.0  # photometric + smoothness, and the IC features
    # each named term on its own
    out = t.G(b["src_rgb"], b["src_mask"], b["K"], b["theta"], b["src_pose"])
    for name, term in {"gen": L.generator_loss(b["tgt_rgb"], out["output"]),
                       "perc": L.feature_loss(t.D(b["tgt_rgb"])[1], t.D(out["output"])[1]),
                       "lsgan_g": L.lsgan_g([t.D(out["output"])[0]]),
                       "bce_g": L.bce_g([t.D(out["output"])[0]])}.items():
        t.G.zero_grad()
        term.backward(retain_graph=True)
        assert torch.isfinite(term) and reached(t.G.completion) == 1.0, name


def test_ablation_switches_change_the_model():
    on = NVSModel(model_config_from_dict(dict(TINY_MODEL)))
    off = NVSModel(model_config_from_dict(dict(TINY_MODEL, ic=False)))
    assert on.completion.theta is not None and off.completion.theta is None
    assert sum(p.numel() for p in off.parameters()) < sum(p.numel() for p in on.parameters())


def test_coarse_view_multi_matches_single_and_densifies(tiny_renders):
    b = _batch(tiny_renders, 1)
    one = coarse_view(b["src_rgb"], b["src_depth"], b["K"][0], b["theta"], b["src_mask"])
    multi = coarse_view_multi(b["src_rgb"][:, None], b["src_depth"][:, None], b["K"][0], b["theta"][:, None],
                              b["src_mask"][:, None])
    assert torch.equal(one.image, multi.image) and torch.equal(one.mask, multi.mask)
    # the target view itself as a second input fills the target
    th_tt = relative_transform(b["tgt_pose"], b["tgt_pose"])
    two = coarse_view_multi(torch.stack([b["src_rgb"], b["tgt_rgb"]], 1), torch.stack([b["src_depth"], b["tgt_depth"]], 1),
                            b["K"][0], torch.stack([b["theta"], th_tt], 1), torch.stack([b["src_mask"], b["tgt_mask"]], 1))
    assert two.mask.sum() > one.mask.sum()
    assert torch.equal(two.mask[0, 0] >= b["tgt_mask"][0, 0], torch.ones_like(two.mask[0, 0], dtype=torch.bool))


def _toy_plane():
    """A fronto-parallel textured plane through the origin (depth 3 from azimuth 0)."""
    from scipy.ndimage import gaussian_filter

    from pc4novis.nvs.data.mesh import Material, MeshData

    rng = np.random.default_rng(0)
    tex = gaussian_filter(rng.random((64, 64, 3)), (1.5, 1.5, 0)).astype(np.float32)
    tex = (tex - tex.min()) / (tex.max() - tex.min())
    v = np.array([[-1.2, -1.2, 0], [1.2, -1.2, 0], [1.2, 1.2, 0], [-1.2, 1.2, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)[f]
    return MeshData(v, f, np.zeros(2, np.int64), [Material(np.ones(3, np.float32), tex)], uv)


def test_depth_learns_from_the_photometric_loss_alone():
    from pc4novis.nvs.geometry import backward_warp

    torch.manual_seed(0)
    azs = [0.0, 8.0, -8.0, 16.0, -16.0]
    v = render_pair(_toy_plane(), azs, [0.0] * 5, size=32)
    src = v["rgb"][:1].expand(4, -1, -1, -1)
    ms = v["mask"][:1].expand(4, -1, -1, -1)
    tgt, mt = v["rgb"][1:], v["mask"][1:]
    theta = relative_transform(v["T"][:1].expand(4, 4, 4), v["T"][1:])
    net = DepthNet((8, 8, 16, 16))
    opt = torch.optim.Adam(net.parameters(), lr=2e-3)
    true = v["depth"][:1]
    fg = (v["mask"][0, 0] > 0)

    def err():
        with torch.no_grad():
            return float((net(src[:1])["depth"][0, 0] - true[0, 0]).abs()[fg].mean())

    e0 = err()
    for _ in range(300):
        d = net(src)["depth"]
        warped, valid = backward_warp(tgt, d, v["K"], theta, mt)
        loss, _ = L.depth_loss(src, warped, tgt, d, ms * valid)
        opt.zero_grad()
        loss.backward()
        opt.step()
    e1 = err()
    print(f"toy plane: mean depth error {e0:.3f} -> {e1:.3f}")
    assert e1 <= 0.5 * e0


def test_depth_flip_average_is_mirror_equivariant_and_off_in_training():
    """Eval mode: depth(flip(x)) == flip(depth(x)) (the average of a pass and its mirror's is symmetric in them);
    training mode (and flip_average=False): one plain pass, the same weights."""
    from pc4novis.nvs.models.depth import DepthNet

    torch.manual_seed(0)
    net = DepthNet((8, 8, 16, 16), flip_average=True).eval()
    x = torch.rand(2, 3, 32, 32)
    with torch.no_grad():
        d, d_mirror = net(x)["depth"], net(x.flip(-1))["depth"]
        plain, plain_mirror = net._run(x)["depth"], net._run(x.flip(-1))["depth"]
        torch.testing.assert_close(d_mirror, d.flip(-1), rtol=1e-5, atol=1e-6)
        torch.testing.assert_close(d, (plain + plain_mirror.flip(-1)) / 2, rtol=1e-5, atol=1e-6)
        assert not torch.allclose(d, plain)  # a random net is not symmetric: the average is not a no-op
        assert torch.equal(net(x)["features"], net._run(x)["features"])
        net.train()
        assert torch.equal(net(x)["depth"], plain)
        net.eval().flip_average = False
        assert torch.equal(net(x)["depth"], plain)


def test_completion_flip_average_is_mirror_equivariant():
    """Eval mode with ``completion_flip_average``: the completion of the mirrored problem (flipped coarse view,
    the depth net's output on the flipped image, F theta F) is the flipped completion, for RGB, depth and alpha;
    off (or in training) one plain pass, which a random net does not make symmetric."""
    from types import SimpleNamespace

    from pc4novis.nvs.geometry import pose_from_angles

    torch.manual_seed(0)
    model = NVSModel(model_config_from_dict({**TINY_MODEL, "rgbd": True, "completion_flip_average": True})).eval()
    x = torch.rand(2, 3, 32, 32)
    cv = SimpleNamespace(image=torch.rand(2, 3, 32, 32), mask=(torch.rand(2, 1, 32, 32) > 0.5).float(),
                         depth=torch.rand(2, 1, 32, 32) + 2)
    flipped = SimpleNamespace(image=cv.image.flip(-1), mask=cv.mask.flip(-1), depth=cv.depth.flip(-1))
    P = pose_from_angles(torch.tensor([0.0, 0.0]), torch.tensor([10.0, 10.0]))
    theta = relative_transform(P, pose_from_angles(torch.tensor([50.0, -120.0]), torch.tensor([10.0, 25.0])))
    F = torch.diag(torch.tensor([-1.0, 1.0, 1.0, 1.0]))
    with torch.no_grad():
        d, d_m = model.depth(x), model.depth(x.flip(-1))
        y, y_m = model.complete(cv, d, theta), model.complete(flipped, d_m, F @ theta @ F)
        torch.testing.assert_close(y_m, y.flip(-1), rtol=1e-5, atol=1e-5)
        assert y.shape[1] == 5
        model.cfg.completion_flip_average = False
        plain, plain_m = model.complete(cv, d, theta), model.complete(flipped, d_m, F @ theta @ F)
        assert not torch.allclose(plain_m, plain.flip(-1), atol=1e-4)  # the average is not a no-op
        torch.testing.assert_close(y, (plain + plain_m.flip(-1)) / 2, rtol=1e-5, atol=1e-6)
        model.cfg.completion_flip_average = True
        model.train()
        assert torch.equal(model.complete(cv, model.depth(x), theta), plain)  # training: no mirrored features


def test_average_weights_averages_one_network_and_refuses_what_does_not_average(tmp_path):
    from safetensors.torch import load_file

    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import average_weights, read_card, save_weights

    cfg = model_config_from_dict({**TINY_MODEL, "image_size": 32})
    paths = []
    for seed, held_out in ((0, ["a"]), (1, ["a"]), (2, ["a"]), (3, ["b"])):
        torch.manual_seed(seed)
        save_weights(NVSModel(cfg), str(tmp_path / f"m{seed}"), {"data": {"test_objects": held_out}, "metrics": {}})
        paths.append(str(tmp_path / f"m{seed}.safetensors"))
    s = [load_file(p) for p in paths]
    out = str(tmp_path / "soup.safetensors")
    entry = average_weights(paths[:3], out, "completion")
    got = load_file(out)
    k_c = next(k for k in got if k.startswith("completion.") and k.endswith("weight"))
    k_d = next(k for k in got if k.startswith("depth.") and k.endswith("weight"))
    torch.testing.assert_close(got[k_c], (s[0][k_c] + s[1][k_c] + s[2][k_c]) / 3)
    assert torch.equal(got[k_d], s[0][k_d])  # the other network is the first model's
    card = read_card(out)
    assert card["training"]["lineage"][-1] == entry and len(entry["from"]) == 3
    assert card["data"]["test_objects"] == ["a"] and card["metrics"] == {}
    average_weights(paths[:2], out, "all")
    torch.testing.assert_close(load_file(out)[k_d], (s[0][k_d] + s[1][k_d]) / 2)
    with pytest.raises(UserError, match="held-out|holds out"):
        average_weights([paths[0], paths[3]], out)
    with pytest.raises(UserError, match="two or more"):
        average_weights(paths[:1], out)
    with pytest.raises(UserError, match="one of"):
        average_weights(paths[:2], out, "matte")
    save_weights(NVSModel(model_config_from_dict({**TINY_MODEL, "image_size": 32, "theta_dim": 16})),
                 str(tmp_path / "other"), {"data": {"test_objects": ["a"]}})
    with pytest.raises(UserError, match="architecture"):
        average_weights([paths[0], str(tmp_path / "other.safetensors")], out)


def test_a_removed_switch_still_loads_when_off_and_is_refused_when_on():
    """Cards and configs written while ``model.colour_code`` existed (off in every shipped model) keep loading."""
    from pc4novis.nvs.config import ModelConfig, model_config_from_dict
    from pc4novis.nvs.errors import UserError

    assert model_config_from_dict({"colour_code": False, "rgbd": True}) == ModelConfig(rgbd=True)
    with pytest.raises(UserError, match="unknown config key model.colour_code"):
        model_config_from_dict({"colour_code": True})
