"""U²-Net-p, a general salient-object segmenter (Qin et al., "U²-Net: Going deeper with nested U-structure for
salient object detection", Pattern Recognition 2020; the small "p" variant, 1.1 M parameters).

The architecture as the authors' ``u2net.py`` defines it, with every conv + batch norm folded into one conv (as in
the ONNX file its weights come from: ``weights/u2netp.json`` names the file, its package and sha256;
``scripts/convert_u2netp.py`` made ``weights/u2netp.safetensors`` from it once). Input: (B, 3, H, W) normalised
with ImageNet's mean / std after dividing by the image's maximum (as trained); output: the fused saliency
logit (B, 1, H, W). Any H, W works (max pooling rounds up; the decoder resizes to each skip's size); the net was
trained at 320².
"""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

MEAN = (0.485, 0.456, 0.406)
STD = (0.229, 0.224, 0.225)
SIZE = 320  # the training resolution


def _up(x: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
    return F.interpolate(x, size=like.shape[2:], mode="bilinear", align_corners=False)


def _pool(x: torch.Tensor) -> torch.Tensor:
    return F.max_pool2d(x, 2, 2, ceil_mode=True)


class _Conv(nn.Module):
    """3×3 conv (batch norm folded in) + ReLU, dilated by ``d``."""

    def __init__(self, cin: int, cout: int, d: int = 1):
        super().__init__()
        self.conv = nn.Conv2d(cin, cout, 3, padding=d, dilation=d)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.relu(self.conv(x), inplace=True)


class RSU(nn.Module):
    """Residual U-block of ``depth`` levels (RSU-7 .. RSU-4); ``dilated``: RSU-4F, no pooling, dilations 1-8."""

    def __init__(self, depth: int, cin: int, mid: int, cout: int, dilated: bool = False):
        super().__init__()
        self.depth, self.dilated = depth, dilated
        self.inp = _Conv(cin, cout)
        rates = [1, 2, 4, 8] if dilated else [1] * (depth - 1) + [2]
        self.down = nn.ModuleList([_Conv(cout if i == 0 else mid, mid, rates[i]) for i in range(depth)])
        self.dec = nn.ModuleList([_Conv(2 * mid, cout if i == 0 else mid, rates[i]) for i in range(depth - 1)])

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        hin = self.inp(x)
        skips, h = [], hin
        for i, conv in enumerate(self.down):
            h = conv(h)
            skips.append(h)
            if not self.dilated and i < self.depth - 2:  # pool after every level but the last two
                h = _pool(h)
        h = skips[-1]
        for i in range(self.depth - 2, -1, -1):
            skip = skips[i]
            h = self.dec[i](torch.cat([h if self.dilated or h.shape[2:] == skip.shape[2:] else _up(h, skip), skip], 1))
        return h + hin


class U2NetP(nn.Module):
    """(B, 3, H, W) normalised image -> (B, 1, H, W) saliency logit (the fused side outputs)."""

    def __init__(self):
        super().__init__()
        self.enc = nn.ModuleList([RSU(7, 3, 16, 64), RSU(6, 64, 16, 64), RSU(5, 64, 16, 64), RSU(4, 64, 16, 64),
                                  RSU(4, 64, 16, 64, dilated=True), RSU(4, 64, 16, 64, dilated=True)])
        self.dec = nn.ModuleList([RSU(7, 128, 16, 64), RSU(6, 128, 16, 64), RSU(5, 128, 16, 64), RSU(4, 128, 16, 64),
                                  RSU(4, 128, 16, 64, dilated=True)])
        self.side = nn.ModuleList([nn.Conv2d(64, 1, 3, padding=1) for _ in range(6)])
        self.out = nn.Conv2d(6, 1, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        skips, h = [], x
        for i, stage in enumerate(self.enc):
            h = stage(h if i == 0 else _pool(h))
            skips.append(h)
        feats = [skips[5]]  # decoder outputs, deepest first: hx6, hx5d, ..., hx1d
        for i in range(4, -1, -1):
            feats.append(self.dec[i](torch.cat([_up(feats[-1], skips[i]), skips[i]], 1)))
        full = feats[-1]
        sides = [self.side[i](feats[5 - i]) for i in range(6)]  # side i+1 on hx(i+1)d
        sides = [s if s.shape[2:] == full.shape[2:] else _up(s, full) for s in sides]
        return self.out(torch.cat(sides, 1))
