"""The matting network: photo (B, 3, H, W) -> foreground logits (B, 1, H, W).

Its inference (working size, colour evidence, guided filter) is ``nvs.photo.matte``; its training
data ``nvs.data.cutouts`` / ``nvs.data.backgrounds``; its trainer ``nvs.train_matte``.
"""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

FORMAT = "pc4novis-matte/1"


WORK_SIZE = 160


DEFAULT_CHANNELS = (16, 32, 48, 64, 96)


# ---------------------------------------------------------------------------------------------- network
def _block(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, 1, 1), nn.GroupNorm(4, cout), nn.ReLU(inplace=True),
                         nn.Conv2d(cout, cout, 3, 1, 1), nn.GroupNorm(4, cout), nn.ReLU(inplace=True))


class _Adapter(nn.Module):
    """Residual block of width ``w`` on a ``c``-channel feature: f + out(body(f)), ``out`` starting at zero."""

    def __init__(self, c: int, w: int):
        super().__init__()
        self.body = nn.Sequential(nn.Conv2d(c, w, 1), nn.GroupNorm(4, w), nn.ReLU(inplace=True), _block(w, w))
        self.out = nn.Conv2d(w, c, 1)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, f: torch.Tensor) -> torch.Tensor:
        return f + self.out(self.body(f))


class MatteNet(nn.Module):
    """U-Net. image (B, 3, H, W) in 0..1, H and W multiples of ``multiple`` -> logits (B, 1, H, W).

    ``context``: one more level below the bottleneck plus an image-wide
    (global average) feature, added to the bottleneck through a 1x1 conv that
    starts at zero. Why: a large plain object (a lamp shade, a potty) is far
    wider than what the plain U-Net sees; its interior looked like background.
    Starting at zero, a context net initialised from a plain one computes the
    same mask until training changes it (``train_matte(init=..., context=True)``).

    ``border``: a fourth input channel, ``border_channel``: how far each pixel's
    colour is from the background colours seen on the image border (the colour
    method's evidence, nvs.photo.colour.border_colours). Why: the RGB-only net
    lost large plain parts (a green lamp shade, a bed cover) and saw big
    checker squares as objects, where the colour method is right; given the
    distance, the net learns when to trust it (not on noisy backgrounds). Its
    input weights start at zero when grown from a 3-channel net.

    ``adapters``: widths of residual blocks (``_Adapter``) on the coarsest
    features, the first on the bottleneck, the next on the first decoder
    level, and so on. Why: capacity where the feature maps are small (cheap)
    and see the whole object -- the errors left are whole parts of unseen
    objects (a plain table top, the background inside a frame), not edges.
    Their outputs start at zero, so a net grown from one without them
    computes the same mask until training changes it.
    """

    def __init__(self, channels=DEFAULT_CHANNELS, context: bool = False, border: bool = False,
                 adapters=()):
        super().__init__()
        self.channels = tuple(channels)
        self.context = bool(context)
        self.border = bool(border)
        self.adapters = tuple(int(w) for w in adapters)
        if len(self.adapters) > len(self.channels):
            raise ValueError(f"{len(self.adapters)} adapters for {len(self.channels)} levels")
        self.down = nn.ModuleList()
        cin = 3 + self.border
        for c in channels:
            self.down.append(_block(cin, c))
            cin = c
        self.up = nn.ModuleList()
        for c_skip, c in zip(channels[-2::-1], channels[:0:-1]):
            self.up.append(_block(c + c_skip, c_skip))
        self.head = nn.Conv2d(channels[0], 1, 1)
        if self.context:
            c, cc = channels[-1], 2 * channels[-1]
            self.ctx_down = _block(c, cc)
            self.ctx_global = nn.Linear(cc, cc)
            self.ctx_up = _block(cc + c, c)
            self.ctx_out = nn.Conv2d(c, c, 1)
            nn.init.zeros_(self.ctx_out.weight)
            nn.init.zeros_(self.ctx_out.bias)
        self.adapt = nn.ModuleList(_Adapter(c, w) for c, w in zip(channels[::-1], self.adapters))

    @property
    def multiple(self) -> int:
        return 2 ** (len(self.channels) - 1 + self.context)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x (B, 3 + border, H, W): RGB in 0..1 (and ``border_channel`` in -1..1)."""
        f = torch.cat([x[:, :3] * 2 - 1, x[:, 3:]], 1)
        skips = []
        for i, blk in enumerate(self.down):
            if i:
                f = F.max_pool2d(f, 2)
            f = blk(f)
            skips.append(f)
        if self.context:
            g = self.ctx_down(F.max_pool2d(f, 2))
            g = g + self.ctx_global(g.mean((2, 3)))[:, :, None, None]
            g = F.interpolate(g, size=f.shape[-2:], mode="bilinear", align_corners=False)
            f = f + self.ctx_out(self.ctx_up(torch.cat([g, f], 1)))
        if self.adapt:
            f = self.adapt[0](f)
        for i, (blk, s) in enumerate(zip(self.up, skips[-2::-1])):
            f = F.interpolate(f, size=s.shape[-2:], mode="bilinear", align_corners=False)
            f = blk(torch.cat([f, s], 1))
            if i + 1 < len(self.adapt):
                f = self.adapt[i + 1](f)
        return self.head(f)
