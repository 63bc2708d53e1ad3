"""A small CNN that tells where the symmetry plane is from the image alone (a prior for recon.symmetry).

Why: the plane search over the predicted cloud needs accurate depth; at 64 px
our depth is rough and the search alone finds the plane for about a third of
held-out renders. The renders carry the answer for free: each view's azimuth
in the object frame, whose symmetry plane is x = 0. The network classifies
the input azimuth modulo 180 degrees (the plane of azimuth a and a + 180 is
the same) into ``bins`` classes; a left-right flip of the image is the view
of the mirrored object from azimuth -a, so flips are exact augmentation.
The estimate is the circular mean (angles doubled) of the top classes.

With ``target="elevation"`` the same network tells the camera's elevation above the object (classes of
``ELEVATION_STEP`` degrees from 0, the estimate the mean over the classes): what ``reconstruct`` assumes for a
photo when ``--input-elevation`` is not given (``recon.reconstruct.resolve_elevation``), so a photo from above
is not taken for a view from the side. Trained on renders at elevations 0-60 (``pc4novis render --elevations
0,15,30,45,60``).

Trained by ``pc4novis train-azimuth RENDER_ROOT -o weights/azimuth64.safetensors``
on the training split only; shipped as safetensors with a JSON card.
"""

from __future__ import annotations


import math
import os
import sys

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from .errors import UserError
from .jobs import AzimuthTrainOptions

FORMAT = "pc4novis-azimuth/1"
ELEVATION_STEP = 10.0  # degrees per class of an elevation net


class AzimuthNet(nn.Module):
    """image (B, 3, S, S) in 0..1 -> logits (B, bins) over azimuth mod ``period`` (bin k = k * period / bins
    degrees; period 180: the symmetry plane)."""

    def __init__(self, bins: int = 9, channels=(16, 32, 64, 128), period: float = 180.0):
        super().__init__()
        self.bins, self.period = bins, float(period)
        layers, cin = [], 3
        for c in channels:
            layers += [nn.Conv2d(cin, c, 3, 2, 1), nn.GroupNorm(4, c), nn.ReLU(inplace=True),
                       nn.Conv2d(c, c, 3, 1, 1), nn.GroupNorm(4, c), nn.ReLU(inplace=True)]
            cin = c
        self.features = nn.Sequential(*layers)
        self.head = nn.Linear(cin * 4, bins)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        f = self.features(x * 2 - 1)
        f = F.adaptive_avg_pool2d(f, 2).flatten(1)
        return self.head(f)


def logits_to_azimuth(logits: torch.Tensor, period: float = 180.0) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, bins) -> (azimuth mod ``period`` in degrees (B,), confidence = resultant length (B,))."""
    p = logits.softmax(-1)
    bins = logits.shape[-1]
    ang = torch.arange(bins, dtype=p.dtype) * (2 * math.pi / bins)  # angles times 360 / period
    c, s = (p * ang.cos()).sum(-1), (p * ang.sin()).sum(-1)
    az = (torch.atan2(s, c) * (period / (2 * math.pi))) % period
    return az, torch.sqrt(c * c + s * s)


def framed(rgb: torch.Tensor, mask: torch.Tensor, fill: float = 0.73) -> torch.Tensor:
    """The object re-framed as every photo is (``nvs.photo.frame.frame_object``), so the prior does not
    depend on how large the object appears: (3, S, S), (1, S, S) -> (3, S, S)."""
    from pc4novis.nvs.photo.frame import frame_object

    m = mask[0].numpy() > 0.5
    if m.sum() < 4:
        return rgb
    img, _, _ = frame_object(rgb.permute(1, 2, 0).numpy(), m, rgb.shape[-1], fill)
    return img


def photo_augment(x: torch.Tensor, g: torch.Generator, zoom=(0.8, 1.3), shift: float = 0.06,
                  blur: float = 0.7) -> torch.Tensor:
    """Photo-like variation of renders on white (B, 3, S, S): zoom about the centre, shift, blur.

    Why: photos are framed by ``frame_object`` (resampled from the photo's
    resolution, object filling 0.73), renders are native 64 px ray casts;
    a prior that saw only the latter loses a quarter of its accuracy on the
    former. None of these changes the azimuth."""
    B = x.shape[0]
    z = torch.empty(B).uniform_(*zoom, generator=g)
    t = torch.empty(B, 2).uniform_(-shift, shift, generator=g)
    A = torch.zeros(B, 2, 3)
    A[:, 0, 0], A[:, 1, 1] = 1 / z, 1 / z
    A[:, :, 2] = t
    grid = F.affine_grid(A, list(x.shape), align_corners=False)
    x = F.grid_sample(x - 1, grid, mode="bilinear", padding_mode="zeros", align_corners=False) + 1
    if blur > 0:
        s = torch.empty(B).uniform_(0, blur, generator=g).clamp_min(1e-3)
        k = torch.arange(-2, 3, dtype=x.dtype)
        w = torch.exp(-k[None] ** 2 / (2 * s[:, None] ** 2))
        w = w / w.sum(1, keepdim=True)  # (B, 5)
        C = x.shape[1]
        xp = F.pad(x.reshape(1, B * C, *x.shape[-2:]), (2, 2, 2, 2), mode="replicate")
        wk = w.repeat_interleave(C, 0)
        xp = F.conv2d(xp, wk[:, None, None, :], groups=B * C)
        xp = F.conv2d(xp, wk[:, None, :, None], groups=B * C)
        x = xp.reshape(x.shape)
    return x.clamp(0, 1)


def _channels(width: int) -> tuple[int, ...]:
    return tuple(width * c for c in (16, 32, 64, 128))


def _label(az: np.ndarray, bins: int, period: float = 180.0) -> np.ndarray:
    return np.round((az % period) / (period / bins)).astype(np.int64) % bins


def _elevation_label(el: np.ndarray, bins: int) -> np.ndarray:
    return np.clip(np.round(el / ELEVATION_STEP), 0, bins - 1).astype(np.int64)


def logits_to_elevation(logits: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, bins) -> (elevation in degrees (B,): the mean over the classes' elevations, the top class's probability)."""
    p = logits.softmax(-1)
    centres = torch.arange(logits.shape[-1], dtype=p.dtype) * ELEVATION_STEP
    return (p * centres).sum(-1), p.max(-1).values


# the options train_azimuth reads that a resumed run must keep
TRAINING_FIELDS = ("data_dir", "steps", "batch_size", "lr", "seed", "bins", "framed", "augment", "cutouts", "width",
                   "target")


def train_azimuth(o: AzimuthTrainOptions, progress: bool = True) -> dict:
    """Train on the split's training objects of ``o.data_dir`` (all views); write ``o.output`` (.safetensors +
    .json). ``o.target``: "azimuth" (the symmetry plane: azimuth mod 180) or "elevation" (``ELEVATION_STEP``
    classes).

    ``o.cutouts``: also the RGBA cut-outs of ``nvs.data.cutouts.render_cutouts`` (higher resolution, with their
    azimuths), each framed exactly as a photo is (``frame_object``, fill 0.73); half of every batch
    comes from them. Their objects must be training objects too (render_cutouts' ``exclude``).
    """
    run = {k: getattr(o, k) for k in TRAINING_FIELDS}  # the run's settings, checked on resume
    from .export import make_output_folder
    from .loop import Loop, run_settings
    from .weights import save_helper_net

    make_output_folder(o.output)  # torch's threads: the caller's (the CLI's --threads)
    target, batch = o.target, o.batch_size
    if target not in ("azimuth", "elevation"):
        raise UserError(f"--target must be azimuth or elevation, not {target!r}")
    if o.cutouts and target == "elevation":
        raise UserError("--cutouts carry azimuths only; an elevation net trains on renders")
    X, A, n_render, n_objects = _training_views(o.data_dir, o.framed, o.cutouts, progress, target)
    torch.manual_seed(o.seed)
    if target == "elevation":
        bins = o.bins or int(round(A.max() / ELEVATION_STEP)) + 1
        labels = lambda a: _elevation_label(a, bins)  # noqa: E731 - a left-right flip keeps the elevation
    else:
        bins = o.bins or round(180 / 20)  # one class per 20 degrees
        labels = lambda a: _label(a, bins)  # noqa: E731
    net = AzimuthNet(bins, _channels(o.width))
    opt = torch.optim.AdamW(net.parameters(), lr=o.lr, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, o.lr, total_steps=o.steps)

    def replay(start: int) -> None:
        for _ in range(start):
            sched.step()

    def step_fn(step: int) -> dict:
        g = torch.Generator().manual_seed(o.seed * 1_000_003 + step)  # the batch depends only on the step
        idx = torch.randint(n_render, (batch,), generator=g)
        if len(X) > n_render:  # half the batch from the photo-framed cut-outs
            idx[batch // 2:] = n_render + torch.randint(len(X) - n_render, (batch - batch // 2,), generator=g)
        x, a = X[idx], A[idx.numpy()]
        flip = torch.rand(batch, generator=g) < 0.5
        x = torch.where(flip.view(-1, 1, 1, 1), x.flip(-1), x)
        a = a if target == "elevation" else np.where(flip.numpy(), -a, a)
        # colour jitter: the plane does not depend on the object's colours
        x = (x * (0.8 + 0.4 * torch.rand(batch, 3, 1, 1, generator=g))).clamp(0, 1)
        if o.augment:
            x = photo_augment(x, g)
        loss = F.cross_entropy(net(x), torch.from_numpy(labels(a)), label_smoothing=0.05)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        return {"loss": loss.item()}

    base = o.output[:-len(".safetensors")] if o.output.endswith(".safetensors") else o.output
    loop = Loop(o.steps, base + ".ckpt.safetensors", {"net": net}, {"opt": opt}, checkpoint_every=250, log_every=50,
                postfix=("loss",), desc="train-azimuth", progress=progress, on_resume=replay,
                settings=run_settings(run))
    loop.resume()
    res = loop.run(step_fn)
    net.eval()
    card = {"format": FORMAT, "target": target, "bins": bins, "period": 180.0, "width": o.width,
            "image_size": X.shape[-1], "data": os.path.abspath(o.data_dir), "train_objects": n_objects,
            "views": n_render, "cutouts": os.path.abspath(o.cutouts) if o.cutouts else None,
            "cutout_views": len(X) - n_render, "steps": o.steps, "batch": batch, "lr": o.lr, "seed": o.seed,
            "seconds": round(res["total_seconds"], 1), "framed": o.framed,
            "augment": "zoom 0.8-1.3, shift 6 %, blur sigma 0-0.7" if o.augment else None}
    save_helper_net(net, o.output, card)
    loop.finish()
    return card


def _training_views(root: str, frame: bool, cutouts: str | None, progress: bool, target: str = "azimuth"):
    """(images (N, 3, S, S), azimuths or elevations (N,), how many are renders, training objects): every view of
    the split's training objects, then the cut-outs framed as photos are."""
    from tqdm import tqdm

    from .data.dataset import load_split, load_view
    from .data.layout import RenderFolder

    split = load_split(root)
    imgs, labels = [], []
    for oid in tqdm(split["train"], desc="load renders", disable=not progress, file=sys.stderr):
        f = RenderFolder(os.path.join(root, oid))
        for i in range(len(f.azimuths)):
            rgb, mask, _ = load_view(f, i)
            imgs.append(framed(rgb, mask) if frame else rgb)
            labels.append(float(f.elevations[i] if target == "elevation" else f.azimuths[i]))
    if not imgs:
        raise UserError(f"no training views in {root}")
    X, A = torch.stack(imgs), np.asarray(labels)
    n_render = len(X)
    if cutouts:
        from pc4novis.nvs.photo.frame import frame_object

        try:
            with np.load(cutouts) as z:
                cut, caz = z["rgba"], z["azimuths"]
        except (OSError, ValueError, KeyError) as exc:
            raise UserError(f"cannot read cut-outs with azimuths {cutouts}: {type(exc).__name__}: {str(exc)[:100]}")
        framed_cut = []
        for c in tqdm(cut, desc="frame cut-outs", disable=not progress, file=sys.stderr):
            a = c[..., 3:].astype(np.float32) / 255
            rgb = c[..., :3].astype(np.float32) / 255 * a + (1 - a)
            framed_cut.append(frame_object(rgb, a[..., 0] > 0.5, X.shape[-1])[0])
        X = torch.cat([X, torch.stack(framed_cut)])
        A = np.concatenate([A, caz.astype(np.float64)])
    return X, A, n_render, len(split["train"])


def load_azimuth_net(path: str) -> tuple[AzimuthNet, dict]:
    from .weights import load_helper_net

    return load_helper_net(path, FORMAT, lambda card: AzimuthNet(int(card["bins"]), _channels(int(card.get("width", 1))),
                                                                  period=float(card.get("period", 180.0))),
                           "azimuth")


@torch.no_grad()
def predict_azimuth(net: AzimuthNet, rgb: torch.Tensor, mask: torch.Tensor | None = None) -> tuple[float, float]:
    """rgb (3, S, S) on white [, mask (1, S, S): re-frame first, for nets trained framed]
    -> (azimuth mod the net's period (180) in degrees, confidence 0..1)."""
    az, conf = logits_to_azimuth(net(_framed_input(rgb, mask)[None]), net.period)
    return float(az[0]), float(conf[0])


@torch.no_grad()
def predict_elevation(net: AzimuthNet, rgb: torch.Tensor, mask: torch.Tensor | None = None) -> tuple[float, float]:
    """An elevation net's (``target="elevation"``) estimate: rgb (3, S, S) on white [, mask (1, S, S): re-framed
    first] -> (elevation in degrees, the top class's probability)."""
    el, conf = logits_to_elevation(net(_framed_input(rgb, mask)[None]))
    return float(el[0]), float(conf[0])


def _framed_input(rgb: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
    return framed(rgb, mask) if mask is not None else rgb
