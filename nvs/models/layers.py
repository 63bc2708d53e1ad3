"""Small building blocks shared by the networks."""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F


def norm(ch: int) -> nn.Module:
    # GroupNorm: independent of batch size (batch 1 at inference, small per-rank batches under DDP).
    return nn.GroupNorm(min(8, ch), ch)


class ConvBlock(nn.Sequential):
    """3x3 conv -> GroupNorm -> activation."""

    def __init__(self, cin: int, cout: int, stride: int = 1, act: str = "elu"):
        super().__init__(nn.Conv2d(cin, cout, 3, stride, 1, bias=False), norm(cout),
                         nn.ELU(inplace=True) if act == "elu" else nn.LeakyReLU(0.2, inplace=True))


class BasicBlock(nn.Module):
    """ResNet basic block (two 3x3 convs + identity / 1x1 projection shortcut)."""

    def __init__(self, cin: int, cout: int, stride: int = 1):
        super().__init__()
        self.c1 = nn.Conv2d(cin, cout, 3, stride, 1, bias=False)
        self.n1 = norm(cout)
        self.c2 = nn.Conv2d(cout, cout, 3, 1, 1, bias=False)
        self.n2 = norm(cout)
        self.short = None
        if stride != 1 or cin != cout:
            self.short = nn.Sequential(nn.Conv2d(cin, cout, 1, stride, bias=False), norm(cout))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = F.relu(self.n1(self.c1(x)), inplace=True)
        y = self.n2(self.c2(y))
        return F.relu(y + (x if self.short is None else self.short(x)), inplace=True)


class UpBlock(nn.Module):
    """Nearest 2x upsampling, concat the skip, two conv blocks."""

    def __init__(self, cin: int, cskip: int, cout: int):
        super().__init__()
        self.a = ConvBlock(cin + cskip, cout)
        self.b = ConvBlock(cout, cout)

    def forward(self, x: torch.Tensor, skip: torch.Tensor | None) -> torch.Tensor:
        x = F.interpolate(x, scale_factor=2, mode="nearest")
        if skip is not None:
            x = torch.cat([x, skip], 1)
        return self.b(self.a(x))
