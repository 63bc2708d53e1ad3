"""Fine-tune only the depth network on unlabelled turntable photos (paper 4.4).

Consecutive images of a folder are ``azimuth_step`` degrees apart around the
object's vertical axis, at one elevation, with the training camera (fov,
distance 3). Each consecutive pair, both ways, gives a backward-warping
photometric loss (eq. 11, with the auto-mask and edge-aware smoothness); the
completion network is not touched. Checkpoints are atomic and a killed run
resumes where it stopped; the result is written as new safetensors weights
with a card that records the fine-tuning.
"""

from __future__ import annotations

import os
from dataclasses import asdict

import torch

from .jobs import FinetuneOptions
from . import losses as L
from pc4novis.nvs.photo.read import IMAGE_SUFFIXES
from .errors import UserError
from .export import make_output_folder
from .geometry import Camera, backward_warp
from .loop import Loop, run_settings
from .weights import card_without_figures, load_model, save_weights


def _sequences(root: str) -> list[list[str]]:
    """Image sequences: the root's images, or one sequence per sub-folder (one object each)."""
    def images(d):
        return sorted(os.path.join(d, n) for n in os.listdir(d)
                      if n.lower().endswith(IMAGE_SUFFIXES) and not n.startswith(".") and os.path.isfile(os.path.join(d, n)))

    if not os.path.isdir(root):
        raise UserError(f"image folder not found: {root}")
    seqs = [images(root)] if images(root) else []
    for n in sorted(os.listdir(root)):
        d = os.path.join(root, n)
        if os.path.isdir(d) and n not in ("masks",) and not n.startswith("."):
            s = images(d)
            if s:
                seqs.append(s)
    seqs = [s for s in seqs if len(s) >= 2]
    if not seqs:
        raise UserError(f"no turntable sequence (2+ images) in {root}")
    return seqs


def _mask_for(path: str) -> str | None:
    """``masks/NAME.png`` beside the image, if there is one."""
    d, n = os.path.split(path)
    for cand in (os.path.join(d, "masks", n), os.path.join(d, "masks", os.path.splitext(n)[0] + ".png")):
        if os.path.isfile(cand):
            return cand
    return None


def load_turntables(root: str, size: int, opts: FinetuneOptions, fill: float = 0.73):
    """Images (N, 3, S, S), masks (N, 1, S, S), and (i, j, azimuth_i, azimuth_j) pairs of consecutive views.

    Each sequence is framed as one (``nvs.photo.load.load_sequence``) so the object keeps its scale."""
    from pc4novis.nvs.photo.load import load_sequence

    rgbs, masks, pairs = [], [], []
    for seq in _sequences(root):
        base = len(rgbs)
        for inp in load_sequence(seq, size, [_mask_for(p) for p in seq], fill):
            rgbs.append(inp.rgb)
            masks.append(inp.mask)
        n = len(seq)
        wrap = opts.wrap if opts.wrap is not None else abs(n * opts.azimuth_step - 360.0) < 1e-6
        for k in range(n - 1 + int(wrap and n > 2)):
            i, j = base + k, base + (k + 1) % n
            a_i, a_j = k * opts.azimuth_step, (k + 1) * opts.azimuth_step
            pairs += [(i, j, a_i, a_j), (j, i, a_j, a_i)]
    return torch.stack(rgbs), torch.stack(masks), pairs


def _warp_pairs(model, rgbs, masks, idx, opts: FinetuneOptions):
    """For pairs ``idx`` [(i, j, a_i, a_j)]: source images, masks, predicted depth, and the target
    backward-warped into each source with its validity."""
    S = rgbs.shape[-1]
    s = torch.tensor([p[0] for p in idx])
    t = torch.tensor([p[1] for p in idx])
    el = torch.full((len(idx),), opts.elevation)
    src = Camera.from_fov(opts.fov, S, torch.tensor([p[2] for p in idx]), el)
    theta = src.relative_to(Camera.from_fov(opts.fov, S, torch.tensor([p[3] for p in idx]), el))
    d = model.depth(rgbs[s])["depth"]
    warped, valid = backward_warp(rgbs[t], d, src.K[0], theta, masks[t])
    return rgbs[s], masks[s], rgbs[t], d, warped, valid


def photometric_eval(model, rgbs, masks, pairs, opts: FinetuneOptions) -> float:
    """Mean photometric error (eq. 11's term, on the object, where the warp is valid) over the pairs."""
    errs, weights = [], []
    with torch.no_grad():
        for k in range(0, len(pairs), 32):
            src, src_mask, _, _, warped, valid = _warp_pairs(model, rgbs, masks, pairs[k:k + 32], opts)
            m = src_mask * valid
            pe = L.photometric_error(src, warped, opts.alpha)
            errs.append(float((pe * m).sum()))
            weights.append(float(m.sum()))
    return sum(errs) / max(sum(weights), 1.0)


def finetune_depth(weights: str, images_dir: str, out: str, opts: FinetuneOptions, progress: bool = True,
                   log=print) -> dict:
    """Fine-tune ``weights``' depth network on the turntables under ``images_dir``; write ``out`` (.safetensors;
    the suffix is added when missing). Returns the photometric error before / after and the pair count."""
    out = out if out.endswith(".safetensors") else out + ".safetensors"
    if not 0 < abs(opts.azimuth_step) <= 180:
        raise UserError(f"--azimuth-step must be in (0, 180] degrees (negative: clockwise), got {opts.azimuth_step}")

    if opts.threads:
        torch.set_num_threads(opts.threads)
    if opts.steps < 1:
        raise UserError("--steps must be at least 1")
    make_output_folder(out)
    model, card = load_model(weights)
    S = model.cfg.image_size
    rgbs, masks, pairs = load_turntables(images_dir, S, opts)
    model.train()
    params = list(model.depth.parameters())
    opt = torch.optim.Adam(params, lr=opts.lr)
    base = out[:-len(".safetensors")] if out.endswith(".safetensors") else out
    loop = Loop(opts.steps, base + ".finetune.safetensors", {"depth": model.depth}, {"opt": opt},
                checkpoint_every=opts.checkpoint_every, save_final=True, log_every=1, postfix=("photometric",),
                desc="finetune-depth", progress=progress,
                settings=run_settings(opts, weights=os.path.abspath(weights), images=os.path.abspath(images_dir)))
    if loop.resume():
        log(f"resumed fine-tuning from {loop.checkpoint} at step {loop.step}")
    before = photometric_eval(model.eval(), rgbs, masks, pairs, opts)
    model.depth.train()

    def step_fn(step: int) -> dict:
        g = torch.Generator().manual_seed(opts.seed * 1_000_003 + step)
        idx = [pairs[i] for i in torch.randint(len(pairs), (opts.batch_size,), generator=g).tolist()]
        src, src_mask, tgt, d, warped, valid = _warp_pairs(model, rgbs, masks, idx, opts)
        loss, stats = L.depth_loss(src, warped, tgt, d, src_mask * valid, opts.w_smooth, opts.alpha)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        return {"photometric": float(stats["photometric"])}

    res = loop.run(step_fn)
    model.eval()
    after = photometric_eval(model, rgbs, masks, pairs, opts)
    info = {"from": os.path.abspath(weights), "images": os.path.abspath(images_dir), "pairs": len(pairs),
            "options": asdict(opts), "photometric_before": before, "photometric_after": after,
            "seconds": round(res["seconds"], 1), "only": "depth network (completion untouched)"}
    new_card = card_without_figures(card)  # its figures described the depth network before fine-tuning
    new_card["finetune"] = list(new_card.get("finetune") or []) + [info]
    save_weights(model, base, new_card)
    loop.finish()
    return {**info, "output": out}
