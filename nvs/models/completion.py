"""Completion network: an hourglass (U-Net) from the coarse view to the final view.

Bottleneck inter-connection (IC): the depth encoder's bottleneck features and
an embedding of theta_{s->t} (an MLP on its rotation and translation, so any
transformation works, cross-elevation included) are concatenated into the
bottleneck.
"""

from __future__ import annotations

import torch
import torch.nn as nn

from .layers import ConvBlock, UpBlock


class ThetaEmbedding(nn.Module):
    """MLP on the flattened 3x4 [R | t] of theta: (B, 4, 4) -> (B, dim)."""

    def __init__(self, dim: int = 64):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(12, dim), nn.ELU(inplace=True), nn.Linear(dim, dim), nn.ELU(inplace=True))

    def forward(self, theta: torch.Tensor) -> torch.Tensor:
        return self.net(theta[:, :3, :4].reshape(-1, 12))


class CompletionNet(nn.Module):
    """Hourglass with skips: (coarse RGB, validity mask[, coarse depth]) -> final RGB in [0, 1][, depth, alpha].

    Args:
        channels: widths per scale (4 downsamplings), e.g. (32, 64, 128, 256).
        depth_features: channels of the depth bottleneck (0 disables IC).
        theta_dim: size of the theta embedding (0 disables it).
        rgbd: RGB-D completion: the coarse view's warped depth is a 5th input, and the net also outputs the
            target view's depth (in [min_depth, max_depth]) and its silhouette (alpha in [0, 1]).
    Forward:
        coarse (B, 3, H, W), mask (B, 1, H, W), features (B, Cd, H/16, W/16) or None,
        theta (B, 4, 4) or None[, coarse_depth (B, 1, H, W), 0 where empty]
        -> (B, 3, H, W); with rgbd (B, 5, H, W): RGB, depth, alpha (``split_rgbd``)
    """

    def __init__(self, channels=(32, 64, 128, 256), depth_features: int = 0, theta_dim: int = 0,
                 rgbd: bool = False, min_depth: float = 1.5, max_depth: float = 4.5):
        super().__init__()
        c = tuple(channels)
        self.channels = c
        self.rgbd = rgbd
        self.min_depth, self.max_depth = min_depth, max_depth
        self.stem = ConvBlock(5 if rgbd else 4, c[0])
        self.down = nn.ModuleList()
        cin = c[0]
        for cout in c:
            self.down.append(nn.Sequential(ConvBlock(cin, cout, 2), ConvBlock(cout, cout)))
            cin = cout
        self.depth_features = depth_features
        self.theta = ThetaEmbedding(theta_dim) if theta_dim else None
        self.fuse = ConvBlock(c[-1] + depth_features + theta_dim, c[-1])
        skips = [c[0]] + list(c[:-1])
        self.up = nn.ModuleList()
        cin = c[-1]
        for cs in reversed(skips):
            self.up.append(UpBlock(cin, cs, cs))
            cin = cs
        self.head = nn.Conv2d(c[0], 5 if rgbd else 3, 3, 1, 1)

    def forward(self, coarse: torch.Tensor, mask: torch.Tensor, features: torch.Tensor | None = None,
                theta: torch.Tensor | None = None, coarse_depth: torch.Tensor | None = None) -> torch.Tensor:
        inputs = [coarse * 2 - 1, mask]
        if self.rgbd:
            if coarse_depth is None:
                raise ValueError("this completion network is RGB-D; pass the coarse view's depth")
            span = self.max_depth - self.min_depth
            inputs.append(((coarse_depth - self.min_depth) / span * 2 - 1) * mask)  # ~[-1, 1] where warped, else 0
        x = self.stem(torch.cat(inputs, 1))
        skips = [x]
        for d in self.down:
            x = d(x)
            skips.append(x)
        parts = [x]
        if self.depth_features:
            if features is None:
                raise ValueError("this completion network was built with depth features (IC); pass them")
            parts.append(features)
        if self.theta is not None:
            if theta is None:
                raise ValueError("this completion network was built with a theta embedding; pass theta")
            e = self.theta(theta)
            parts.append(e[:, :, None, None].expand(-1, -1, x.shape[2], x.shape[3]))
        x = self.fuse(torch.cat(parts, 1))
        for u, s in zip(self.up, reversed(skips[:-1])):
            x = u(x, s)
        y = torch.sigmoid(self.head(x))
        if self.rgbd:  # depth on the same [min, max] scale as the depth network's
            y = torch.cat([y[:, :3], self.min_depth + (self.max_depth - self.min_depth) * y[:, 3:4], y[:, 4:5]], 1)
        return y


def split_rgbd(y: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None, torch.Tensor | None]:
    """(RGB, depth, alpha) of a completion output; depth and alpha are None for an RGB-only net."""
    return (y[:, :3], y[:, 3:4], y[:, 4:5]) if y.shape[1] == 5 else (y, None, None)


class Discriminator(nn.Module):
    """PatchGAN: strided convs; returns patch logits and the intermediate features (for F^D).

    Forward: image (B, 3, H, W) -> (logits (B, 1, H/8, W/8), [features...])
    """

    def __init__(self, channels=(32, 64, 128)):
        super().__init__()
        layers = []
        cin = 3
        for i, cout in enumerate(channels):
            layers.append(nn.Sequential(nn.Conv2d(cin, cout, 4, 2, 1),
                                        nn.GroupNorm(min(8, cout), cout) if i else nn.Identity(),
                                        nn.LeakyReLU(0.2, inplace=True)))
            cin = cout
        self.layers = nn.ModuleList(layers)
        self.out = nn.Conv2d(cin, 1, 3, 1, 1)

    def forward(self, image: torch.Tensor):
        x = image * 2 - 1
        feats = []
        for layer in self.layers:
            x = layer(x)
            feats.append(x)
        return self.out(x), feats
