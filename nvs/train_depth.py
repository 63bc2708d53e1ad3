"""Train only the depth network on the renders' true depth (issue 17: supervised depth, fast).

Why a separate stage: one end-to-end step (depth + completion + discriminator, batch 8) costs about as much CPU
time as a depth-only step on 32 views, and every view of every training object has its true depth. So the depth
network sees four times the views per second here; the completion network is not touched (its inputs, the
coarse views, only get better). The loss is ``losses.true_depth_loss`` (L1 on inverse depth + multi-scale
gradient matching on log depth, over the object) on single views; left-right flips and hue rotations are exact
augmentations of a view and its depth. The learning rate decays on a cosine to a tenth.

The held-out objects stay out: the training objects are the render root's split "train" part minus the start
weights' own ``data.test_objects``. A killed run resumes from OUT.ckpt.safetensors; the result is full model
weights (the completion network copied) with a card that records this stage in ``training.lineage``.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import asdict

import torch

from . import losses as L
from .errors import UserError
from .jobs import DepthTrainOptions


def load_views(parts: list[tuple[str, list[str]]], size: int, progress: bool = True
               ) -> tuple[torch.Tensor, torch.Tensor]:
    """Every view of each (root, objects) part, in that order: rgb (N, 3, size, size) uint8 on white, depth
    (N, 1, size, size) float16 (0 = background; within 0.05 % of the render's float32, far under the 5 % that is
    measured, and 800k views at 64² fit in 24 GiB). Both are allocated once and filled (a list of per-view
    tensors stacked at the end held every view twice: 250k views at 64² did not fit in 24 GiB)."""
    from tqdm import tqdm

    from .data.dataset import load_view
    from .data.layout import RenderFolder

    folders = [(r, RenderFolder(os.path.join(r, oid))) for r, ids in parts for oid in ids]
    n = sum(len(f.azimuths) for _, f in folders)
    if n == 0:
        raise UserError(f"no views of the training objects in {parts[0][0]}")
    rgb = torch.empty(n, 3, size, size, dtype=torch.uint8)
    depth = torch.empty(n, 1, size, size, dtype=torch.float16)
    k = 0
    for r, f in tqdm(folders, desc="load views", disable=not progress):
        for i in range(len(f.azimuths)):
            x, _, d = load_view(f, i, 1.0)
            if x.shape[-2:] != (size, size):
                raise UserError(f"renders in {r} are {x.shape[-1]}x{x.shape[-2]}, the model expects {size}; "
                                f"render with --size {size}")
            rgb[k] = (x * 255 + 0.5).clamp(0, 255).to(torch.uint8)
            depth[k] = d
            k += 1
    return rgb, depth


def depth_batch(rgb_u8: torch.Tensor, depth: torch.Tensor, batch: int, step: int, seed: int, mirror: float,
                hue: float, roll: float = 0.0, union: float = 0.0, elevation: torch.Tensor | None = None
                ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The batch of ``step`` (it depends on the step alone, so a resumed run is the uninterrupted one):
    (rgb (B, 3, H, W) 0..1, depth (B, 1, H, W), mask (B, 1, H, W)). ``roll`` > 0: half the views turned about
    the optical axis by up to that many degrees (``augment.roll_views``). ``union`` > 0: that share of the
    views composited with a random other view of the same ``elevation`` (N,) (``augment.union_views``)."""
    from .data.augment import hue_rotate, roll_views, union_views

    g = torch.Generator().manual_seed(seed * 1_000_003 + step)
    idx = torch.randint(len(rgb_u8), (batch,), generator=g)
    x, d = rgb_u8[idx].float() / 255, depth[idx].float()
    if union > 0:  # (no draws without union: the batches of older runs stay as they were)
        if elevation is None or len(elevation) != len(rgb_u8):
            raise ValueError("union needs each view's elevation")
        # a partner of the same elevation: the r-th view of that elevation, views sorted by elevation
        order = torch.argsort(elevation, stable=True)
        levels, counts = torch.unique(elevation, return_counts=True)
        start = torch.cumsum(counts, 0) - counts
        lvl = torch.searchsorted(levels, elevation[idx])
        partner = order[start[lvl] + (torch.rand(batch, generator=g) * counts[lvl]).long().clamp(max=counts[lvl] - 1)]
        use = (torch.rand(batch, generator=g) < union).view(-1, 1, 1, 1)
        xu, du = union_views(x, d, rgb_u8[partner].float() / 255, depth[partner].float())
        x, d = torch.where(use, xu, x), torch.where(use, du, d)
    flip = (torch.rand(batch, generator=g) < mirror).view(-1, 1, 1, 1)
    x, d = torch.where(flip, x.flip(-1), x), torch.where(flip, d.flip(-1), d)
    angle = (torch.rand(batch, generator=g) * 2 - 1) * hue
    if hue > 0:
        x = hue_rotate(x, angle)
    if roll > 0:  # (no draws without roll: the batches of older runs stay as they were)
        turn = (torch.rand(batch, generator=g) < 0.5) * (torch.rand(batch, generator=g) * 2 - 1) * roll
        x, d = roll_views(x, d, turn)
    return x, d, (d > 0).to(x.dtype)


def train_depth(weights: str, root: str, out: str, opts: DepthTrainOptions, progress: bool = True, log=print) -> dict:
    """Train ``weights``' depth network on the true depth of ``root``'s training renders; write ``out``.

    Returns the card's new ``lineage`` entry (with held-out within-5 % before and after when the root has a
    test split) and the output path."""
    from .device import resolve_device
    from .evaluate import evaluate_depth
    from .export import make_output_folder
    from .loop import Loop, run_settings
    from .weights import card_after_stage, load_model, save_weights

    out = out if out.endswith(".safetensors") else out + ".safetensors"
    base = out[:-len(".safetensors")]
    if opts.threads:
        torch.set_num_threads(opts.threads)
    make_output_folder(out)
    device = resolve_device(opts.device)
    model, card = load_model(weights, device)
    _grow(model, opts.depth_blocks, opts.seed)
    objects, test, rgb, depth, parts = _training_views(root, card, model.cfg.image_size, progress, opts.extra_data,
                                                       opts.extra_shapes, opts.sources)
    elevation = view_elevations(parts) if opts.union > 0 else None  # only the union needs them
    net = model.depth
    opt = torch.optim.Adam(net.parameters(), lr=opts.lr)

    def lr_at(step: int) -> float:  # cosine from lr to lr / 10; a function of the step, so resuming needs no replay
        return opts.lr * (0.1 + 0.45 * (1 + math.cos(math.pi * min(step, opts.steps) / opts.steps)))

    def held_out_within5() -> float | None:
        if not test:
            return None
        model.eval()
        r = evaluate_depth(model, root, test)["all"]["within5"]
        net.train()
        return round(r, 4)

    ema = _ema(net, opts.ema)
    loop = Loop(opts.steps, base + ".ckpt.safetensors", {"depth": net, **({"ema": ema} if ema is not None else {})}, {"opt": opt},
                checkpoint_every=opts.checkpoint_every, save_final=True, log_every=opts.log_every,
                csv=base + ".log.csv", postfix=("within5", "loss"), desc="train-depth", progress=progress,
                max_seconds=opts.max_minutes * 60 or None,
                settings=run_settings(opts, weights=os.path.abspath(weights), root=os.path.abspath(root)))
    if loop.resume():
        log(f"resumed from {loop.checkpoint} at step {loop.step}")
    # the start's figure, kept in the checkpoint so a resumed run still reports it
    before = loop.meta.get("held_out_within5_before") if loop.step else held_out_within5()
    loop.meta["held_out_within5_before"] = before
    net.train()

    def step_fn(step: int) -> dict:
        for group in opt.param_groups:
            group["lr"] = lr_at(step)
        x, d, m = depth_batch(rgb, depth, opts.batch_size, step, opts.seed, opts.mirror, opts.hue,
                              opts.roll, opts.union, elevation)
        loss, stats = L.true_depth_loss(net(x.to(device))["depth"], d.to(device), m.to(device), opts.w_grad)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        if ema is not None:
            ema.update_parameters(net)
        return {"loss": float(loss.detach()), **stats}

    t0 = time.perf_counter()
    res = loop.run(step_fn)
    if not res["finished"]:
        return {"finished": False, "steps": loop.step, "of": opts.steps, "output": None}
    model.eval()
    after = held_out_within5()
    info = {"stage": "train-depth", "from": os.path.abspath(weights), "data": os.path.abspath(root),
            "train_objects": len(objects), "views": len(rgb), "options": asdict(opts),
            "seconds": round(res["total_seconds"], 1), "held_out_within5_before": before,
            "held_out_within5_after": after, "only": "depth network (completion untouched)"}
    if ema is not None:
        _take_average(model, ema, base, card, info, held_out_within5)
    save_weights(model, base, card_after_stage(card, info))
    loop.finish()
    log(f"train-depth: {len(objects)} objects, {len(rgb)} views, {time.perf_counter() - t0:.0f} s this session")
    return {**info, "finished": True, "steps": loop.step, "output": out}


def _grow(model, blocks: int, seed: int = 0) -> None:
    """``DepthNet.grow`` to ``blocks`` per stage (0 or the count it has: unchanged; fewer: a UserError); the config
    follows, so the weights' card describes the grown net. The new blocks' random convolutions are drawn from
    ``seed`` (a run is reproducible); done before a resume, so the checkpoint's net fits."""
    from dataclasses import replace

    if blocks and blocks != model.cfg.depth_blocks:
        if blocks < model.cfg.depth_blocks:
            raise UserError(f"--depth-blocks {blocks}: the start weights already have {model.cfg.depth_blocks} "
                            "blocks per stage (a net cannot shrink)")
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed)
            model.depth.grow(blocks)
        model.cfg = replace(model.cfg, depth_blocks=blocks)


def _ema(net: torch.nn.Module, decay: float):
    """An exponential moving average of ``net``'s weights and buffers (torch's ``AveragedModel``; its first update
    copies the net), or None for decay 0. Checkpointed with the run, so a resumed run averages the same."""
    if not decay:
        return None
    from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn

    return AveragedModel(net, multi_avg_fn=get_ema_multi_avg_fn(decay), use_buffers=True)


def _take_average(model, ema, base: str, card: dict, info: dict, held_out_within5) -> None:
    """Write the last step's weights to BASE-raw (so the two can be compared), then put the average into the
    model's depth network; ``info`` gains both figures."""
    from .weights import card_after_stage, save_weights

    raw, _ = save_weights(model, base + "-raw", card_after_stage(card, {**info, "weights": "last step"}))
    model.depth.load_state_dict(ema.module.state_dict())
    model.eval()
    info.update(held_out_within5_after=held_out_within5(), held_out_within5_after_raw=info["held_out_within5_after"],
                weights=f"exponential moving average, decay {info['options']['ema']}", raw_output=raw)


def _training_views(root: str, card: dict, size: int, progress: bool, extra: tuple = (), shapes: tuple = (),
                    sources: tuple = ()):
    """(training objects, held-out objects present, rgb, depth, parts): the split's train part minus the start
    weights' own test objects, every view loaded, then the ``extra`` roots' objects rendered from those same
    meshes (``base_object_id``: a stretched copy of a held-out object stays out), then every object of the
    ``shapes`` roots (new shapes, e.g. procedural furniture; an id of this root's split there is an error), then the
    training split of each ``sources`` root (other mesh sources, ``source_training_in``); the renders must be
    ``size`` px.
    ``parts``: the (root, objects) the views came from, in their order (``view_elevations``)."""
    from .data.dataset import copies_in, load_split, new_shapes_in, source_training_in

    if not os.path.isdir(root):
        raise UserError(f"render folder not found: {root}")
    split = load_split(root)
    held_out = set(card.get("data", {}).get("test_objects") or []) | set(split["test"])
    objects = [o for o in split["train"] if o not in held_out]
    parts = [(root, objects), *copies_in(extra, objects), *new_shapes_in(shapes, split, card),
             *source_training_in(sources)]
    rgb, depth = load_views(parts, size, progress)
    test = [o for o in split["test"] if os.path.isdir(os.path.join(root, o))]
    return [o for _, ids in parts for o in ids], test, rgb, depth, parts


def view_elevations(parts: list[tuple[str, list[str]]]) -> torch.Tensor:
    """Each view's camera elevation (N,) float32 degrees, in ``load_views``' order."""
    from .data.layout import RenderFolder

    return torch.tensor([e for r, ids in parts for oid in ids
                         for e in RenderFolder(os.path.join(r, oid)).elevations], dtype=torch.float32)


def summary(info: dict) -> str:
    """One line for the shell about a ``train_depth`` run."""
    if not info["finished"]:
        return f"stopped at step {info['steps']} of {info['of']} (--max-minutes); run the same command again to go on"
    before, after = info["held_out_within5_before"], info["held_out_within5_after"]
    fig = f"; held-out depth within 5 %: {before} -> {after}" if after is not None else ""
    if "raw_output" in info:  # --ema: the figure above is the average's
        fig += f" (the moving average; the last step {info['held_out_within5_after_raw']}: {info['raw_output']})"
    return f"trained the depth network {info['steps']} steps on {info['views']} views{fig}; wrote {info['output']}"
