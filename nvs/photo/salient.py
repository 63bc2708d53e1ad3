"""The salient-object stage of background removal: U²-Net-p (``nvs.models.salient``), trained by its authors on
10 553 real photos (DUTS-TR), where our own matting net only ever saw renders.

``salient_probability`` squashes the photo to the net's 320² (as it was trained: the aspect is not kept), runs it
and resizes the probability back to the photo. The weights ship as ``weights/u2netp.safetensors``; their card
(``weights/u2netp.json``) names the PyPI wheel and the ONNX file they were converted from, with both files' sha256,
and loading refuses a file whose sha256 is not the card's.
"""

from __future__ import annotations

import json
import os

import numpy as np
import torch
import torch.nn.functional as F

from pc4novis import shipped
from pc4novis.nvs.errors import UserError

DEFAULT_SALIENT = shipped("weights", "u2netp.safetensors")
FORMAT = "pc4novis-salient/1"
# the net's input side: 256 where it trained at 320 -- 0.6x the time, and the default's masks as good on the
# validation sets (real val photos .9233 vs .9225 mean IoU, stamps .9003 vs .8999; docs/experiment-log.md)
WORK_SIZE = 256
_NETS: dict = {}


def salient_weights_path() -> str:
    """The salient net's weights: $PC4NOVIS_SALIENT, else ``DEFAULT_SALIENT``."""
    return os.environ.get("PC4NOVIS_SALIENT") or DEFAULT_SALIENT


def load_salient_net(path: str | None = None):
    """(U2NetP in eval mode, card), loaded once per path; a missing file, another format or a sha256 that is not
    the card's is one UserError."""
    from safetensors.torch import load_file

    from pc4novis.nvs.models.salient import U2NetP
    from pc4novis.nvs.weights import sha256

    path = path or salient_weights_path()
    if path not in _NETS:
        card_path = path[:-len(".safetensors")] + ".json" if path.endswith(".safetensors") else path + ".json"
        try:
            with open(card_path) as f:
                card = json.load(f)
            if card.get("format") != FORMAT:
                raise ValueError(f"not a {FORMAT} card")
            if sha256(path) != card.get("sha256"):
                raise ValueError("the file's sha256 is not its card's")
            net = U2NetP()
            net.load_state_dict(load_file(path))
        except (OSError, ValueError, KeyError, RuntimeError) as exc:
            raise UserError(f"cannot load the salient-object net {path}: {str(exc)[:160]}") from None
        # channels-last convolutions: faster on the CPU (bench/bench_mask_time.py)
        _NETS[path] = (net.eval().to(memory_format=torch.channels_last), card)
    return _NETS[path]


@torch.no_grad()
def salient_probability(rgb: np.ndarray, path: str | None = None, size: int = WORK_SIZE) -> np.ndarray:
    """rgb (H, W, 3) float 0..1 -> the salient object's probability (H, W) float32, 0..1.

    The photo is resized (area when shrinking, bilinear otherwise) to the net's square input ``size`` x ``size``
    (squashed, as in training), divided by its maximum and normalised as in training; the probability is resized
    back (bilinear)."""
    from pc4novis.nvs.models.salient import MEAN, STD

    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"rgb must be (H, W, 3), got {rgb.shape}")
    net, _ = load_salient_net(path)
    H, W = rgb.shape[:2]
    x = torch.from_numpy(np.ascontiguousarray(rgb, dtype=np.float32)).permute(2, 0, 1).contiguous()[None]
    shrink = H * W > size * size
    x = F.interpolate(x, size=(size, size), mode="area" if shrink else "bilinear",
                      **({} if shrink else {"align_corners": False}))
    x = x / x.max().clamp_min(1e-6)
    x = (x - torch.tensor(MEAN).view(1, 3, 1, 1)) / torch.tensor(STD).view(1, 3, 1, 1)
    p = net(x.contiguous(memory_format=torch.channels_last)).sigmoid()
    return F.interpolate(p, size=(H, W), mode="bilinear", align_corners=False)[0, 0].numpy()
