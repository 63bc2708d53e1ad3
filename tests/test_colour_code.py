"""The input's colour code for the completion network (model.colour_code)."""

import pytest
import torch

from pc4novis.nvs.config import ModelConfig
from pc4novis.nvs.models import NVSModel
from pc4novis.nvs.models.completion import CompletionNet, colour_code
from pc4novis.nvs.evaluate import rotation_angle_deg
from pc4novis.nvs.train import Trainer
from pc4novis.nvs.weights import grown_state
from conftest import tiny_config


def test_colour_code_reference_values():
    rgb = torch.zeros(1, 3, 2, 2)
    rgb[0, 0] = torch.tensor([[0.2, 0.4], [0.9, 0.9]])  # red: object pixels 0.2 and 0.4, background 0.9
    rgb[0, 1] = 0.5
    mask = torch.tensor([[[[1.0, 1.0], [0.0, 0.0]]]])
    c = colour_code(rgb, mask)
    assert c.shape == (1, 6)
    torch.testing.assert_close(c[0], torch.tensor([0.3, 0.5, 0.0, 0.1, 0.0, 0.0]))


def test_colour_code_empty_mask_and_bad_shapes():
    assert torch.equal(colour_code(torch.rand(2, 3, 4, 4), torch.zeros(2, 1, 4, 4))[:, 3:], torch.zeros(2, 3))
    with pytest.raises(ValueError):
        colour_code(torch.rand(1, 4, 4, 4), torch.ones(1, 1, 4, 4))
    with pytest.raises(ValueError):
        colour_code(torch.rand(1, 3, 4, 4), torch.ones(1, 1, 4, 5))


def _inputs(b=2, s=32):
    torch.manual_seed(0)
    return (torch.rand(b, 3, s, s), (torch.rand(b, 1, s, s) > 0.5).float(), torch.randn(b, 8, s // 16, s // 16),
            torch.eye(4).expand(b, 4, 4), torch.rand(b, 1, s, s) + 2)


def test_net_without_colour_grows_into_one_with_the_same_output():
    old = CompletionNet((8, 8, 16, 16), depth_features=8, theta_dim=8, rgbd=True)
    new = CompletionNet((8, 8, 16, 16), depth_features=8, theta_dim=8, rgbd=True, colour=True)
    new.load_state_dict(grown_state(old.state_dict(), new.state_dict()))
    old.eval(), new.eval()
    coarse, mask, feats, theta, depth = _inputs()
    col = torch.rand(2, 6)
    torch.testing.assert_close(new(coarse, mask, feats, theta, depth, col), old(coarse, mask, feats, theta, depth))
    with pytest.raises(ValueError, match="colour code"):
        new(coarse, mask, feats, theta, depth)


def test_output_follows_the_colour_code():
    torch.manual_seed(1)
    net = CompletionNet((8, 8, 16, 16), depth_features=8, theta_dim=8, rgbd=True, colour=True).eval()
    coarse, mask, feats, theta, depth = _inputs()
    a = net(coarse, mask, feats, theta, depth, torch.zeros(2, 6))
    b = net(coarse, mask, feats, theta, depth, torch.ones(2, 6))
    assert (a - b).abs().max() > 1e-3


def test_model_forward_and_flip_average_with_colour_code():
    cfg = ModelConfig(image_size=32, depth_channels=(8, 8, 16, 16), completion_channels=(8, 8, 16, 16), rgbd=True,
                      colour_code=True)
    model = NVSModel(cfg).eval()
    rgb, mask = torch.rand(1, 3, 32, 32), torch.ones(1, 1, 32, 32)
    K = torch.tensor([[40.0, 0, 16], [0, 40.0, 16], [0, 0, 1]])
    pose = torch.eye(4)[None].clone()
    pose[0, 2, 3] = 3.0
    out = model(rgb, mask, K, torch.eye(4)[None], pose)
    assert out["output"].shape == (1, 3, 32, 32) and torch.isfinite(out["output"]).all()
    d = model.depth(rgb)  # eval mode: with the mirrored image's features, so complete() takes the flip path
    assert "features_flipped" in d
    cv = model.coarse(rgb, d["depth"], mask, K, torch.eye(4)[None], pose)
    with pytest.raises(ValueError, match="colour code"):
        model.complete(cv, d, torch.eye(4)[None])
    y = model.complete(cv, d, torch.eye(4)[None], colour_code(rgb, mask))
    torch.testing.assert_close(y[:, :3], out["output"])


def test_rotation_angle_reference_values():
    def rot_y(deg):
        a = torch.deg2rad(torch.tensor(deg))
        T = torch.eye(4)
        T[0, 0], T[0, 2], T[2, 0], T[2, 2] = torch.cos(a), torch.sin(a), -torch.sin(a), torch.cos(a)
        T[:3, 3] = torch.tensor([0.5, -1.0, 2.0])  # the translation plays no part
        return T
    got = rotation_angle_deg(torch.stack([torch.eye(4), rot_y(20.0), rot_y(-120.0), rot_y(180.0)]))
    torch.testing.assert_close(got, torch.tensor([0.0, 20.0, 120.0, 180.0]), atol=1e-3, rtol=0)


def test_training_grows_a_model_into_one_with_the_colour_code(tiny_renders, tmp_path):
    plain = tmp_path / "plain"
    Trainer(tiny_config(tiny_renders, plain, steps=1), log=lambda m: None).fit(progress=False)
    cfg = tiny_config(tiny_renders, tmp_path / "colour", steps=2, init_weights=str(plain / "model.safetensors"))
    cfg.model.colour_code = True
    t = Trainer(cfg, log=lambda m: None)
    w = t.G.completion.fuse[0].weight
    assert w.shape[1] == 16 + 16 + 8 + 6 and torch.equal(w[:, -6:], torch.zeros_like(w[:, -6:]))
    t.fit(progress=False)
    from pc4novis.nvs.weights import load_model
    model, _ = load_model(str(tmp_path / "colour" / "model.safetensors"))
    assert model.cfg.colour_code and model.completion.fuse[0].weight[:, -6:].abs().sum() > 0  # it learnt to use them
    back = tiny_config(tiny_renders, tmp_path / "back", steps=1, init_weights=str(tmp_path / "colour" / "model.safetensors"))
    with pytest.raises(Exception, match="colour"):
        Trainer(back, log=lambda m: None)


def test_a_plain_model_averages_with_one_that_takes_colours(tmp_path):
    from pc4novis.nvs.weights import average_weights, load_model, save_weights

    torch.manual_seed(2)
    small = dict(image_size=32, depth_channels=(8, 8, 16, 16), completion_channels=(8, 8, 16, 16), rgbd=True)
    plain = NVSModel(ModelConfig(**small))
    colour = NVSModel(ModelConfig(**small, colour_code=True))
    colour.load_state_dict(grown_state(plain.state_dict(), colour.state_dict()))
    with torch.no_grad():
        for p in colour.completion.parameters():
            p.add_(0.1)
    card = {"data": {"test_objects": ["a"]}, "training": {}, "metrics": {}}
    save_weights(plain, str(tmp_path / "plain"), card)
    save_weights(colour, str(tmp_path / "colour"), card)
    average_weights([str(tmp_path / "plain.safetensors"), str(tmp_path / "colour.safetensors")],
                    str(tmp_path / "soup"))
    soup, c = load_model(str(tmp_path / "soup.safetensors"))
    assert soup.cfg.colour_code and c["model"]["colour_code"]
    w0, w1 = plain.completion.fuse[0].weight, colour.completion.fuse[0].weight
    ws = soup.completion.fuse[0].weight
    torch.testing.assert_close(ws[:, -6:], w1[:, -6:] / 2)  # the plain model's colour weights are zero
    torch.testing.assert_close(ws[:, :-6], (w0 + w1[:, :-6]) / 2)
    torch.testing.assert_close(soup.depth.head.weight, plain.depth.head.weight)  # the first model's depth net


def test_a_card_written_before_a_config_key_existed_still_averages(tmp_path):
    import json

    from pc4novis.nvs.weights import average_weights, save_weights

    small = dict(image_size=32, depth_channels=(8, 8, 16, 16), completion_channels=(8, 8, 16, 16), rgbd=True)
    card = {"data": {"test_objects": ["a"]}, "training": {}, "metrics": {}}
    for name, seed in (("old", 3), ("new", 4)):
        torch.manual_seed(seed)
        save_weights(NVSModel(ModelConfig(**small)), str(tmp_path / name), card)
    old = tmp_path / "old.json"
    c = json.loads(old.read_text())
    del c["model"]["colour_code"]  # as the shipped cards written before 2026-12-19
    old.write_text(json.dumps(c))
    average_weights([str(old.with_suffix(".safetensors")), str(tmp_path / "new.safetensors")], str(tmp_path / "soup"))
    assert (tmp_path / "soup.safetensors").is_file()
