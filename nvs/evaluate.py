"""The paper's evaluation protocol on held-out objects, with baselines and multi-view inputs.

For each source/target pair: L1 (on [0, 1]) and SSIM (Gaussian 11x11,
sigma 1.5, as skimage) of the final view, of the coarse view alone
(composited on white) and of the input image itself, averaged over pairs;
the same three again over the pairs turned at least 120 degrees alone
(``far``: the target shows mostly the side the input did not), there beside the input mirrored left-right
(``mirror_``: the far side a model that only mirrors the input would give).

Protocols:
  same-elevation  all 18 x 17 ordered azimuth pairs at each elevation (or a
                  seeded subset with max_pairs_per_object);
  cross-elevation the same azimuth pairs and target views, with the source
                  elevation drawn (seeded) from the other elevations (paper Table 2).
Multi-view (Table 3): with K inputs, the source at azimuth a is joined by the
views nearest to a + j * 360 / K (same elevation; on the paper's 20 degree
grid, K = 4 takes a + 80/180/280); their predicted clouds are merged
before splatting; the completion network is conditioned on the first source
(its depth features).
"""

from __future__ import annotations


import os

import numpy as np
import torch
from PIL import Image

from .jobs import PROTOCOLS, EvalOptions
from . import losses as L
from .data.dataset import PairDataset, load_split
from .errors import UserError
from .models.completion import split_rgbd
from .geometry import coarse_view_multi, mirror_transform, reflection_matrix, relative_transform
from .weights import load_model


def _pairs_dataset(root, objects, protocol, max_pairs, seed) -> PairDataset:
    if protocol not in PROTOCOLS:
        raise UserError(f"unknown protocol {protocol!r}; choose one of {', '.join(PROTOCOLS)}")
    ds = PairDataset(root, objects, "same-elevation", max_pairs_per_object=max_pairs, seed=seed, cache=True)
    if protocol == "cross-elevation":
        rng = np.random.default_rng(seed)
        new = []
        for k, s, t in ds.index:
            f = ds.folders[k]
            others = sorted(set(f.elevations.tolist()) - {f.elevations[t]})
            if not others:
                raise UserError(f"{f.object_id} has one elevation only; cross-elevation needs several")
            new.append((k, f.find(f.azimuths[s], float(rng.choice(others))), t))
        ds.index = new
    return ds


def _extra_sources(ds: PairDataset, batch: dict, idx: list[int], inputs: int) -> list[list[int]]:
    """View indices of the K-1 extra inputs for each pair of the batch."""
    out = []
    for i in idx:
        k, s, _ = ds.index[i]
        f = ds.folders[k]
        same = np.nonzero(np.isclose(f.elevations, f.elevations[s]))[0]
        chosen = []
        for j in range(1, inputs):
            want = (f.azimuths[s] + j * 360.0 / inputs) % 360.0
            gap = np.abs((f.azimuths[same] - want + 180.0) % 360.0 - 180.0)
            for c in same[np.argsort(gap, kind="stable")]:
                if c != s and c not in chosen:
                    chosen.append(int(c))
                    break
        if len(chosen) < inputs - 1:
            raise UserError(f"{f.object_id}: fewer than {inputs} views at elevation {f.elevations[s]}")
        out.append(chosen)
    return out


def _add_inputs(ds, b, idx, inputs, model, gt_depth, device, imgs, deps, masks, thetas, poses) -> None:
    """Append the ``inputs - 1`` extra input views of each pair (paper Table 3) to the per-input lists."""
    for views in zip(*_extra_sources(ds, b, idx, inputs)):
        ex = [ds._view(ds.folders[ds.index[i][0]], v) for i, v in zip(idx, views)]
        e_rgb = torch.stack([e[0] for e in ex]).to(device)
        e_mask = torch.stack([e[1] for e in ex]).to(device)
        e_depth = torch.stack([e[2] for e in ex]).to(device)
        e_pose = torch.stack([torch.from_numpy(ds.folders[ds.index[i][0]].poses[v]).float()
                              for i, v in zip(idx, views)]).to(device)
        imgs.append(e_rgb)
        masks.append(e_mask)
        deps.append(e_depth if gt_depth else model.depth(e_rgb)["depth"] * e_mask)
        poses.append(e_pose)
        thetas.append(relative_transform(e_pose, b["tgt_pose"]))


def _add_variant_stats(sums: dict, cv, model, mirrors, views: tuple, K, tgt, tgt_mask) -> None:
    """Fig. 4 rows 3-5: the coarse view from the batch's depth, naive / culled / culled + symmetry, into ``sums``."""
    imgs, deps, thetas, masks = (torch.stack(v, 1) for v in views)
    for name, cull, mir in (("naive", False, None), ("culled", True, None), ("culled+symmetry", True, mirrors)):
        if cull == model.cfg.cull and mir is mirrors:
            v = cv  # the model's own coarse view, built already
        else:
            v = coarse_view_multi(imgs, deps, K, thetas, masks, cull=cull, mirrors=mir)
        img = v.image * v.mask + (1 - v.mask)
        err = (v.image - tgt).abs().mean(1, keepdim=True) * v.mask
        stats = {"l1": L.l1(img, tgt), "ssim": L.ssim(img, tgt),
                 # accuracy where points landed, and the share of the target's object they cover
                 "hit_l1": err.sum((1, 2, 3)) / v.mask.sum((1, 2, 3)).clamp_min(1),
                 "coverage": (v.mask * tgt_mask).sum((1, 2, 3)) / tgt_mask.sum((1, 2, 3)).clamp_min(1)}
        for k2, val in stats.items():
            key = f"variant_{name}_{k2}"
            sums[key] = sums.get(key, 0.0) + float(val.sum())


FAR_DEG = 120.0  # pairs turned at least this far: the target shows mostly what the input did not (the far side)


def rotation_angle_deg(theta: torch.Tensor) -> torch.Tensor:
    """The angle of each transformation's rotation: (B, 4, 4) -> (B,) degrees in [0, 180]."""
    tr = theta[:, 0, 0] + theta[:, 1, 1] + theta[:, 2, 2]
    return torch.rad2deg(torch.acos(((tr - 1) / 2).clamp(-1, 1)))


@torch.no_grad()
def evaluate(root: str, weights: str, protocol: str = "same-elevation", inputs: int = 1, objects=None,
             max_pairs_per_object: int | None = None, batch_size: int = 32, seed: int = 0, device: str = "cpu",
             progress: bool = True, sample_png: str | None = None, gt_depth: bool = False) -> dict:
    """Run the protocol; returns the metrics dict (see module doc).

    gt_depth: build coarse views from the rendered depth instead of the
    predicted one (separates depth errors from completion errors).
    """
    model, card = load_model(weights, device)
    if objects is None:
        objects = load_split(root)["test"]
    ds = _pairs_dataset(root, objects, protocol, max_pairs_per_object, seed)
    if ds.image_size != (model.cfg.image_size, model.cfg.image_size):
        raise UserError(f"renders are {ds.image_size[0]}px, the model expects {model.cfg.image_size}px")
    if inputs < 1 or 360 % inputs:
        raise UserError(f"--inputs must divide 360 (1, 2, 4, 8, ...), got {inputs}")
    metrics = ("l1", "ssim", "coarse_l1", "coarse_ssim", "input_l1", "input_ssim", "mirror_l1", "mirror_ssim")
    sums = {k: 0.0 for m in metrics for k in (m, "far_" + m)}
    n = n_far = 0
    order = list(range(len(ds)))
    from tqdm import tqdm

    samples = []
    for start in tqdm(range(0, len(order), batch_size), desc=f"evaluate {protocol} x{inputs}", disable=not progress):
        idx = order[start:start + batch_size]
        items = [ds[i] for i in idx]
        b = {k: torch.stack([it[k] for it in items]).to(device) for k in items[0] if torch.is_tensor(items[0][k])}
        src, tgt, ms = b["src_rgb"], b["tgt_rgb"], b["src_mask"]
        d = model.depth(src)
        d0 = b["src_depth"] if gt_depth else d["depth"] * ms
        imgs, deps, masks, thetas, poses = [src], [d0], [ms], [b["theta"]], [b["src_pose"]]
        if inputs > 1:
            _add_inputs(ds, b, idx, inputs, model, gt_depth, device, imgs, deps, masks, thetas, poses)
        mirrors = None
        if model.cfg.symmetry:
            M = reflection_matrix(device=device)
            mirrors = torch.stack([mirror_transform(p, M) for p in poses], 1)
        cv = coarse_view_multi(torch.stack(imgs, 1), torch.stack(deps, 1), b["K"][0], torch.stack(thetas, 1),
                               torch.stack(masks, 1), cull=model.cfg.cull, mirrors=mirrors)
        out = split_rgbd(model.complete(cv, d, b["theta"]))[0]
        coarse = cv.image * cv.mask + (1 - cv.mask)
        far = rotation_angle_deg(b["theta"]) >= FAR_DEG
        # the mirror baseline: the input flipped left-right, the view turned 180 degrees of a left-right
        # symmetric object up to its front / back (what a far side made of the input alone would reach)
        for key, img in (("", out), ("coarse_", coarse), ("input_", src), ("mirror_", src.flip(-1))):
            l1, ssim = L.l1(img, tgt), L.ssim(img, tgt)
            sums[key + "l1"] += float(l1.sum())
            sums[key + "ssim"] += float(ssim.sum())
            sums[f"far_{key}l1"] += float(l1[far].sum())
            sums[f"far_{key}ssim"] += float(ssim[far].sum())
        n_far += int(far.sum())
        _add_variant_stats(sums, cv, model, mirrors, (imgs, deps, thetas, masks), b["K"][0], tgt, b["tgt_mask"])
        n += len(idx)
        if sample_png and len(samples) < 6:
            for j in range(0, len(idx), max(1, len(idx) // 2)):
                if len(samples) < 6:
                    samples.append(torch.cat([src[j], coarse[j], out[j], tgt[j]], 2))
    if n == 0:
        raise UserError("no pairs to evaluate")
    res = {k: v / n for k, v in sums.items() if not k.startswith(("variant_", "far_"))}
    res["far"] = {"pairs": n_far, "min_angle_deg": FAR_DEG,
                  **{k[4:]: v / n_far for k, v in sums.items() if k.startswith("far_") and n_far}}
    res["coarse_variants"] = {name: {k: sums[f"variant_{name}_{k}"] / n for k in ("l1", "ssim", "hit_l1", "coverage")}
                              for name in ("naive", "culled", "culled+symmetry")}
    res.update({"pairs": n, "objects": len(ds.folders), "protocol": protocol, "inputs": inputs,
                "depth": "ground-truth" if gt_depth else "predicted",
                "weights": weights, "steps": card.get("training", {}).get("steps")})
    if sample_png and samples:
        from .export import atomic_save_image

        sheet = torch.cat(samples, 1).clamp(0, 1).permute(1, 2, 0).cpu().numpy()
        atomic_save_image(Image.fromarray(np.round(sheet * 255).astype(np.uint8)), sample_png)
    return res


def format_variants(rows: list[dict], depth: str = "predicted") -> str:
    lines = [f"coarse views from {depth} depth (paper Fig. 4 rows 3-5); hit L1 = error where points landed:",
             f"{'in':>3s} {'variant':16s} {'L1':>7s} {'SSIM':>7s} {'hit L1':>7s} {'coverage':>8s}"]
    for r in rows:
        for name, v in r["coarse_variants"].items():
            lines.append(f"{r['inputs']:3d} {name:16s} {v['l1']:7.4f} {v['ssim']:7.4f} {v['hit_l1']:7.4f} {v['coverage']:8.3f}")
    return "\n".join(lines)


def format_table(rows: list[dict]) -> str:
    head = f"{'protocol':16s} {'in':>3s} {'pairs':>6s} | {'input L1':>8s} {'SSIM':>6s} | {'coarse L1':>9s} {'SSIM':>6s} | {'final L1':>8s} {'SSIM':>6s}"
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(f"{r['protocol']:16s} {r['inputs']:3d} {r['pairs']:6d} | {r['input_l1']:8.4f} {r['input_ssim']:6.4f} | "
                     f"{r['coarse_l1']:9.4f} {r['coarse_ssim']:6.4f} | {r['l1']:8.4f} {r['ssim']:6.4f}")
        f = r.get("far", {})
        if f.get("pairs"):  # the far side alone: where the coarse view is nearly empty
            lines.append(f"{'  turned >=' + format(f['min_angle_deg'], '.0f') + ' deg':16s} {'':3s} {f['pairs']:6d} | "
                         f"{f['input_l1']:8.4f} {f['input_ssim']:6.4f} | {f['coarse_l1']:9.4f} {f['coarse_ssim']:6.4f} | "
                         f"{f['l1']:8.4f} {f['ssim']:6.4f} | mirrored input {f['mirror_l1']:.4f} {f['mirror_ssim']:.4f}")
    return "\n".join(lines)


def depth_metrics(pred: torch.Tensor, true: torch.Tensor, mask: torch.Tensor) -> dict:
    """Metric depth errors over object pixels, no rescaling (the training camera fixes the scale).

    Args:
        pred, true: (..., H, W) z-depth; mask: where the object is (true depth > 0 is required too).
    Returns:
        {"within5", "within10": share of pixels with |pred / true - 1| below 5 % / 10 %,
         "abs_rel": mean |pred - true| / true, "pixels",
         "within5_shifted": within5 after each view's depth is shifted by its median error over its object
         pixels (views: the leading dimension of a (V, ..., H, W) input; one view for (H, W)) -- the error of
         the object's shape alone, without that of its distance}.
    """
    m = (mask > 0.5) & (true > 0)
    p, t = pred[m].double(), true[m].double()
    rel = (p - t).abs() / t
    return {"within5": float((rel < 0.05).double().mean()), "within10": float((rel < 0.10).double().mean()),
            "abs_rel": float(rel.mean()), "pixels": int(m.sum()), "within5_shifted": _within5_shifted(pred, true, m)}


def _within5_shifted(pred: torch.Tensor, true: torch.Tensor, m: torch.Tensor) -> float:
    V = pred.shape[0] if pred.dim() > 2 else 1
    P, T, M = pred.reshape(V, -1).double(), true.expand_as(pred).reshape(V, -1).double(), m.expand_as(pred).reshape(V, -1)
    err = torch.where(M, T - P, torch.full_like(P, float("nan")))
    shift = torch.nan_to_num(err.nanmedian(dim=1).values)[:, None]  # a view without object pixels: no shift
    rel = ((P + shift - T).abs() / T.clamp_min(1e-12))[M]
    return float((rel < 0.05).double().mean()) if rel.numel() else float("nan")


@torch.no_grad()
def evaluate_depth(model, data_dir: str, objects: list[str] | None = None, elevations=(0.0, 10.0, 20.0),
                   batch_size: int = 54) -> dict:
    """``depth_metrics`` of the depth network on every view (at ``elevations``) of the held-out objects.

    Returns {"all": metrics over every pixel, "objects": {id: metrics}, "views": n}.
    """
    from .data.dataset import load_split, load_view
    from .data.layout import RenderFolder

    objects = objects or load_split(data_dir)["test"]
    dev = next(model.parameters()).device
    preds, trues, masks, per = [], [], [], {}
    for oid in objects:
        f = RenderFolder(os.path.join(data_dir, oid))
        idx = [i for i, e in enumerate(f.elevations) if any(abs(e - x) < 1e-6 for x in elevations)]
        views = [load_view(f, i, 1.0) for i in idx]
        rgb = torch.stack([v[0] for v in views])
        mask = torch.stack([v[1] for v in views])
        true = torch.stack([v[2] for v in views])
        pred = torch.cat([model.depth(rgb[i:i + batch_size].to(dev))["depth"].cpu()
                          for i in range(0, len(rgb), batch_size)])
        per[oid] = depth_metrics(pred, true, mask)
        preds.append(pred), trues.append(true), masks.append(mask)
    return {"all": depth_metrics(torch.cat(preds), torch.cat(trues), torch.cat(masks)), "objects": per,
            "views": int(sum(len(p) for p in preds))}


def evaluate_rows(o: EvalOptions, progress: bool = True) -> list[dict]:
    """``evaluate`` for every input count of ``o``; metrics also to ``o.json`` and the model card when asked."""
    from .data.layout import list_render_folders
    from .export import atomic_write_json
    from .weights import record_metrics

    objects = None
    if o.objects != "test":
        objects = list_render_folders(o.data_dir) if o.objects == "all" else o.objects.split(",")
    rows = [evaluate(o.data_dir, o.weights, o.protocol, k, objects, o.max_pairs, o.batch_size, o.seed, o.device,
                     progress=progress, sample_png=o.samples if k == o.inputs[0] else None, gt_depth=o.gt_depth)
            for k in o.inputs]
    if o.record:
        for r in rows:
            record_metrics(o.weights, f"{r['protocol']}, {r['inputs']} input(s), {r['pairs']} pairs"
                                      f"{', ground-truth depth' if o.gt_depth else ''}", r)
    if o.json:
        atomic_write_json(o.json, rows[0] if len(rows) == 1 else {"rows": rows})
    return rows
