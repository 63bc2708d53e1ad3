"""Training the matting net (``pc4novis train-matte``) on cut-outs pasted on procedural backgrounds.
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np
import torch
import torch.nn.functional as F

from pc4novis.nvs.data.cutouts import Augment, matte_batch
from pc4novis.nvs.jobs import MatteTrainOptions
from pc4novis.nvs.errors import UserError
from pc4novis.nvs.models.matte import DEFAULT_CHANNELS, FORMAT, WORK_SIZE, MatteNet
from pc4novis.nvs.photo.matte import load_matte_net


def matte_loss(logits: torch.Tensor, alpha: torch.Tensor, weight: torch.Tensor | None = None) -> torch.Tensor:
    """BCE on the coverage (per-pixel ``weight``, normalised to mean 1 per image) + soft IoU loss on the
    mask (the benchmark's measure)."""
    if weight is not None:
        weight = weight / weight.mean((1, 2, 3), keepdim=True)
    bce = F.binary_cross_entropy_with_logits(logits, alpha, weight)
    p, t = logits.sigmoid(), (alpha > 0.5).float()
    inter = (p * t).sum((1, 2, 3))
    union = (p + t - p * t).sum((1, 2, 3))
    return bce + (1 - (inter + 1) / (union + 1)).mean()


# ---------------------------------------------------------------------------------------------- training
def _card_path(path: str) -> str:
    """``path`` relative to the working directory when it lies below it (a shipped card names no
    machine's folders), else absolute."""
    rel = os.path.relpath(os.path.abspath(path))
    return os.path.abspath(path) if rel.startswith("..") else rel


# the options that matte_batch takes (and the card records)
AUGMENTATIONS = tuple(Augment.__dataclass_fields__)
# the options train_matte reads that a resumed run must keep (threads and device may change between sessions)
TRAINING_FIELDS = ("steps", "batch_size", "train_size", "lr", "seed", "channels", "init", "context",
                   "border_colours", "adapters", "backgrounds", *AUGMENTATIONS)


def train_matte(cutouts_npz: str, out: str, o: MatteTrainOptions, progress: bool = True,
                ckpt_every: int = 250) -> dict:
    """Train on cut-outs (``render_cutouts``) pasted on random backgrounds; write ``out`` (.safetensors + .json).

    ``o``: the run's options (``pc4novis train-matte``'s, passed whole; the fields below are its). ``cutouts_npz``
    may be several files joined by commas; ``channels``: U-Net widths per level, finest
    first (default ``DEFAULT_CHANNELS``); ``init``: start from these matte weights (their channels are used;
    giving ``channels`` too is an error). ``context`` (default: as ``init``, else off): the extra context level of
    ``MatteNet``; asked for on a plain ``init``, the net grows it (zero-initialised: same mask at step 0).
    ``border_colours`` (default: as ``init``, else off): the border-colour input channel; grown the same way.
    ``adapters`` (default: as ``init``, else none): ``MatteNet``'s residual adapters' widths; new ones output zero.
    ``enclosed``: the BCE weighs the background inside the object's convex hull ``1 + enclosed`` times
    (``enclosed_background``). ``photo``: the share of photo-like examples (``synth_example``), with
    ``backgrounds``' photographs and textures (``BackgroundBank``; without it studio and plain backgrounds).
    ``decals`` / ``camouflage`` / ``sheet``: the probability of labels inside an object (``add_decals``) / a part
    of it the ground's colour (``camouflage_part``) / a sheet under it (``lay_sheet``); close_up, turn, box_crop:
    synth_example. ``device``: where the net trains (``nvs.device.resolve_device``: auto, cpu, cuda[:N]); the batches
    are made on the CPU either way, and the same step gives the same batch on any device.

    Resumes from ``out``'s checkpoint (``.ckpt.safetensors``: weights, AdamW state, step) after a kill.
    """
    # the run's settings, checked on resume: what shapes the batches and the net (not where, nor how fast)
    run = {"cutouts_npz": cutouts_npz, **{k: getattr(o, k) for k in TRAINING_FIELDS}, "ckpt_every": ckpt_every}
    from pc4novis.nvs.device import resolve_device
    from pc4novis.nvs.export import make_output_folder
    from pc4novis.nvs.loop import Loop, run_settings
    from pc4novis.nvs.weights import save_helper_net

    if o.init and o.channels:
        raise UserError("channels are for a net trained from scratch; with init its channels are used")
    if o.threads:
        torch.set_num_threads(o.threads)
    make_output_folder(out)
    cut, ids = _load_cutouts(cutouts_npz)
    bank = None
    if o.backgrounds:
        from pc4novis.nvs.data.backgrounds import BackgroundBank

        bank = BackgroundBank(o.backgrounds)
    base = out[:-len(".safetensors")] if out.endswith(".safetensors") else out
    torch.manual_seed(o.seed)
    net, channels, context, border, adapters = _matte_net_to_train(o.init, o.channels, o.context, o.border_colours,
                                                                    o.adapters)
    dev = resolve_device(o.device)
    net.to(dev)
    aug = Augment(**{k: getattr(o, k) for k in AUGMENTATIONS})  # on the card too
    opt = torch.optim.AdamW(net.parameters(), lr=o.lr, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, o.lr, total_steps=o.steps, pct_start=0.1)

    def step_fn(step: int) -> dict:
        rng = np.random.default_rng([o.seed, step])  # the batch depends only on the step: resuming is exact
        x, y, w = matte_batch(cut, rng, o.batch_size, o.train_size, aug, border, bank)
        x, y, w = (None if t is None else t.to(dev, non_blocking=True) for t in (x, y, w))
        loss = matte_loss(net(x), y, w)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        return {"loss": loss.item()}

    loop = Loop(o.steps, base + ".ckpt.safetensors", {"net": net}, {"opt": opt}, checkpoint_every=ckpt_every,
                log_every=20, postfix=("loss",), desc="train-matte", progress=progress,
                on_resume=lambda start: _replay(sched, start), settings=run_settings(run))
    loop.resume()
    res = loop.run(step_fn)
    net.eval().cpu()
    card = {"format": FORMAT, "channels": list(channels), "context": context, "border": border,
            "adapters": list(adapters), "work_size": WORK_SIZE, "train_size": o.train_size,
            "cutouts": [_card_path(p) for p in cutouts_npz.split(",")], "init": o.init and _card_path(o.init),
            "images": int(len(cut)), "objects": int(len(set(ids.tolist()))),
            "steps": o.steps, "batch": o.batch_size, "lr": o.lr, "seed": o.seed, **dataclasses.asdict(aug),
            "seconds": round(res["total_seconds"], 1), "backgrounds": _backgrounds_note(o.photo, o.backgrounds, bank)}
    save_helper_net(net, out, card)
    loop.finish()
    return card


def _replay(sched, start: int) -> None:
    """Step the learning-rate schedule to ``start`` on resume."""
    import warnings

    with warnings.catch_warnings():  # replaying the schedule, not skipping an optimiser step
        warnings.simplefilter("ignore", UserWarning)
        for _ in range(start):
            sched.step()


def _backgrounds_note(photo: float, folder: str | None, bank) -> str:
    """The card's words for the training backgrounds."""
    if bank is not None:
        return (f"procedural; photo-like share {photo} with {_card_path(folder)} "
                f"({len(bank.photos)} photos, {len(bank.textures)} textures)")
    return "procedural" + (f"; photo-like share {photo} (studio and plain only)" if photo else "") + "; no photographs"


def _load_cutouts(cutouts_npz: str) -> tuple[np.ndarray, np.ndarray]:
    """(rgba (N, S, S, 4) uint8, object ids (N,)) of one or several cut-out files joined by commas."""
    parts = []
    for path in cutouts_npz.split(","):
        try:
            with np.load(path) as z:
                parts.append((z["rgba"], z["ids"]))
        except (OSError, ValueError, KeyError) as exc:
            raise UserError(f"cannot read cut-outs {path}: {type(exc).__name__}: {str(exc)[:100]}")
    if len({p[0].shape[1:] for p in parts}) > 1:
        raise UserError(f"cut-out files of different sizes: {cutouts_npz}")
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])


def _matte_net_to_train(init, channels, context, border, adapters) -> tuple:
    """(net, channels, context, border, adapters): a new net, or ``init``'s grown by what is asked for
    (new parts start at zero: the same mask at step 0)."""
    if not init:
        channels = tuple(channels or DEFAULT_CHANNELS)
        context, border, adapters = bool(context), bool(border), tuple(adapters or ())
        return MatteNet(channels, context, border, adapters), channels, context, border, adapters
    plain, init_card = load_matte_net(init)
    channels = tuple(init_card["channels"])
    context = bool(init_card.get("context", False)) if context is None else bool(context)
    had_border = bool(init_card.get("border", False))
    border = had_border if border is None else bool(border)
    if had_border and not border:
        raise UserError(f"cannot grow {init} into a net with border=False")
    had = tuple(init_card.get("adapters", ()))
    adapters = had if adapters is None else tuple(int(w) for w in adapters)
    if adapters[:len(had)] != had:
        raise UserError(f"cannot grow {init} (adapters {list(had)}) into a net with adapters {list(adapters)}")
    net = MatteNet(channels, context, border, adapters)
    sd = plain.state_dict()
    if border and not had_border:  # the new input channel starts at zero: the same logits at step 0
        w = sd["down.0.0.weight"]
        sd["down.0.0.weight"] = torch.cat([w, torch.zeros_like(w[:, :1])], 1)
    missing, unexpected = net.load_state_dict(sd, strict=False)
    if unexpected or any(not k.startswith(("ctx_", "adapt.")) for k in missing):
        raise UserError(f"cannot grow {init} into a net with context={context}")
    net.train()
    return net, channels, context, border, adapters


def train_matte_job(o: MatteTrainOptions, progress: bool = True, log=None) -> dict | None:
    """Render the cut-outs unless cached, then ``train_matte`` (None with ``render_only``); returns its card."""
    from pc4novis.nvs.data.cutouts import render_cutouts
    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.export import make_output_folder

    log = log or (lambda message: None)
    if o.channels and o.init:
        raise UserError("--channels is for a net trained from scratch; with --init its channels are used")
    out = o.output if o.output.endswith(".safetensors") else o.output + ".safetensors"
    cut = o.cutouts or out[:-len(".safetensors")] + ".cutouts.npz"
    if not all(os.path.isfile(c) for c in cut.split(",")):
        if "," in cut:
            raise UserError(f"cut-out files not found: {cut}")
        make_output_folder(cut)  # before the render (minutes), not at its end
        exclude = set().union(*(set(load_split(root)["test"]) for root in o.exclude_test or []))
        info = render_cutouts(o.mesh_dir, cut, size=o.size, views=o.views, exclude=exclude, limit=o.limit,
                              render_seed=o.render_seed, progress=progress)
        for w in info["skipped"]:
            log(f"warning: skipped {w}")
        log(f"rendered {info['cutouts']} cut-outs of {info['objects']} objects ({len(exclude)} excluded) -> {cut}")
    if o.render_only:
        return None
    card = train_matte(cut, out, o, progress=progress)
    return {**card, "output": out}
