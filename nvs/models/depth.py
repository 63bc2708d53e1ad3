"""Depth network: ResNet-style encoder - decoder with skips, as monodepth2 (no pretrained weights)."""

from __future__ import annotations

import torch
import torch.nn as nn

from .layers import BasicBlock, ConvBlock, UpBlock


def disp_to_depth(sigmoid: torch.Tensor, min_depth: float, max_depth: float) -> torch.Tensor:
    """Map a sigmoid output to depth through disparity (monodepth2): 1/max .. 1/min."""
    lo, hi = 1.0 / max_depth, 1.0 / min_depth
    return 1.0 / (lo + (hi - lo) * sigmoid)


class DepthNet(nn.Module):
    """Predicts per-pixel z-depth from an RGB image.

    Depth lies in (min_depth, max_depth): around the object at camera distance
    3 with radius 1 the scene spans 2..4; the default range 1.5..4.5 leaves a
    margin. The encoder downsamples 4 times (stride 2 each), so H and W must
    be multiples of 16.

    Args:
        channels: encoder widths per scale, e.g. (16, 32, 64, 128).
        flip_average: in eval mode, average the depth with that of the mirrored image (flipped back): a
            left-right flip is exact (the view of the mirrored object), and the average is more accurate
            (held-out within 5 %: chairs .626 -> .637, cars .959 -> .965). The features are the image's own.
        blocks: residual blocks per encoder stage (the first one strides); ``grow`` adds more to a trained net.
    Forward:
        image (B, 3, H, W) -> {"depth": (B, 1, H, W), "features": (B, channels[-1], H/16, W/16)}
    """

    def __init__(self, channels=(16, 32, 64, 128), min_depth: float = 1.5, max_depth: float = 4.5,
                 flip_average: bool = False, blocks: int = 2):
        super().__init__()
        self.flip_average = flip_average
        self.channels = tuple(channels)
        if blocks < 1:
            raise ValueError(f"blocks must be at least 1, got {blocks}")
        self.min_depth, self.max_depth = min_depth, max_depth
        c = self.channels
        self.stem = ConvBlock(3, c[0])
        self.enc = nn.ModuleList()
        cin = c[0]
        for cout in c:
            stage = nn.Sequential(BasicBlock(cin, cout, 2))  # built in this order: the same random init as before
            for _ in range(blocks - 1):
                stage.append(BasicBlock(cout, cout))
            self.enc.append(stage)
            cin = cout
        skips = [c[0]] + list(c[:-1])  # resolutions H, H/2, H/4, H/8
        self.dec = nn.ModuleList()
        cin = c[-1]
        for cs in reversed(skips):
            self.dec.append(UpBlock(cin, cs, cs))
            cin = cs
        self.head = nn.Conv2d(c[0], 1, 3, 1, 1)
        self.feature_channels = c[-1]

    @property
    def blocks(self) -> int:
        """Residual blocks per encoder stage (every stage has the same count)."""
        return len(self.enc[0])

    def grow(self, blocks: int) -> None:
        """Append residual blocks to every encoder stage up to ``blocks`` each, without changing the function.

        A new block's second norm starts at zero (its residual branch adds 0) and the block's input is already a
        ReLU's output, so ``relu(0 + x) = x``: the grown net computes exactly what the trained one did, and
        training can use the extra capacity from there (the zero-init residual of Goyal et al. 2017)."""
        if blocks < self.blocks:
            raise ValueError(f"cannot shrink the depth encoder from {self.blocks} to {blocks} blocks per stage")
        add = blocks - self.blocks
        for stage in self.enc:
            cout = stage[0].c2.out_channels
            for _ in range(add):
                b = BasicBlock(cout, cout).to(stage[0].c2.weight.device)
                nn.init.zeros_(b.n2.weight)
                nn.init.zeros_(b.n2.bias)
                stage.append(b)

    def forward(self, image: torch.Tensor) -> dict:
        if image.ndim != 4 or image.shape[1] != 3:
            raise ValueError(f"image must be (B, 3, H, W), got {tuple(image.shape)}")
        if image.shape[-1] % 16 or image.shape[-2] % 16:
            raise ValueError(f"image size must be a multiple of 16, got {tuple(image.shape[-2:])}")
        if self.flip_average and not self.training:
            both = self._run(torch.cat([image, image.flip(-1)]))
            d, d_flipped = both["depth"].chunk(2)
            f, f_flipped = both["features"].chunk(2)  # the mirrored image's too, for the completion's own average
            return {"depth": (d + d_flipped.flip(-1)) / 2, "features": f, "features_flipped": f_flipped}
        return self._run(image)

    def _run(self, image: torch.Tensor) -> dict:
        x = self.stem(image * 2 - 1)
        skips = [x]
        for e in self.enc:
            x = e(x)
            skips.append(x)
        feats = x
        for d, s in zip(self.dec, reversed(skips[:-1])):
            x = d(x, s)
        depth = disp_to_depth(torch.sigmoid(self.head(x)), self.min_depth, self.max_depth)
        return {"depth": depth, "features": feats}
