"""``pc4novis``: a thin command line over the Python API.

Exit codes: 0 success, 1 bad input (one ``error: ...`` line), 2 bad usage
(argparse), 130 interrupted.
"""

from __future__ import annotations

import argparse
import os
import sys

from pc4novis import shipped
from pc4novis.apps import args as A
from pc4novis.nvs.errors import UserError

EPILOG_RENDER = """example:
  pc4novis render examples/meshes out/renders --size 128 --workers 2
  (one folder per mesh with rgba_NNN.png, depth_NNN.png, cameras.json; see docs/data.md)"""

EPILOG_DATA = """example:
  pc4novis data sweethome3d data/sh3d-chairs --category chairs
  pc4novis render data/sh3d-chairs out/chairs --size 64"""


def _counts(text: str) -> list[int]:
    """'1,2,4' -> [1, 2, 4] (positive integers)."""
    return [A.positive_int(t.strip()) for t in text.split(",") if t.strip()]


def cmd_render(a) -> int:
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir

    if a.size < 8 or a.size > 4096:
        raise UserError(f"--size must be in 8..4096, got {a.size}")
    azimuths = tuple(float(x) for x in (a.azimuth_list or [i * 360.0 / a.azimuths for i in range(a.azimuths)]))
    settings = RenderSettings(size=a.size, azimuths=azimuths, elevations=a.elevations, fov_deg=a.fov,
                              distance=a.distance, up=a.up, front=a.front, samples=a.samples)
    res = render_mesh_dir(a.mesh_dir, a.out_dir, settings, workers=a.workers, overwrite=a.overwrite,
                          limit=a.limit, progress=not a.quiet)
    if res["objects"] == 0 and res["kept"] == 0:
        raise UserError(f"no mesh in {a.mesh_dir} could be rendered ({len(res['skipped'])} skipped)")
    rate = res["views"] / res["seconds"] if res["seconds"] > 0 else 0.0
    print(f"rendered {res['objects']} objects ({res['views']} views, {rate:.1f} views/s), "
          f"kept {res['kept']} already rendered, skipped {len(res['skipped'])} -> {a.out_dir}")
    return 0


def cmd_data_sweethome3d(a) -> int:
    from pc4novis.nvs.data.sweethome3d import import_catalogs

    m = import_catalogs(a.out_dir, a.category, a.deb, progress=not a.quiet)
    counts: dict[str, int] = {}
    for o in m["objects"]:
        counts[o["class"]] = counts.get(o["class"], 0) + 1
    summary = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
    print(f"wrote {len(m['objects'])} models ({summary}) and manifest.json -> {a.out_dir}")
    return 0


def cmd_warp(a) -> int:
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.export import atomic_save_image
    from pc4novis.nvs.visualize import coarse_strip

    f = RenderFolder(a.render_folder)
    s = f.find(a.source_azimuth, a.elevation)
    t = f.find(a.target_azimuth, a.target_elevation if a.target_elevation is not None else a.elevation)
    img, stats = coarse_strip(a.render_folder, s, t)
    atomic_save_image(img, a.output)
    for name, st in stats.items():
        print(f"{name:16s} coverage {st['coverage']:.3f}  L1 vs target {st['l1']:.4f}")
    print(f"wrote {a.output} (source | naive | occlusion removal | + symmetry | target)")
    return 0


def cmd_train(a) -> int:
    from pc4novis.nvs.config import Config, load_config
    from pc4novis.nvs.train import train

    cfg = load_config(a.config) if a.config else Config()
    if a.data:
        cfg.data.root = a.data
    if a.out:
        cfg.train.out_dir = a.out
    for attr, section, key in (("steps", "train", "steps"), ("batch_size", "train", "batch_size"),
                               ("device", "train", "device"), ("seed", "train", "seed"), ("threads", "train", "threads"),
                               ("image_size", "model", "image_size"), ("vgg_weights", "loss", "vgg_weights")):
        v = getattr(a, attr)
        if v is not None:
            setattr(getattr(cfg, section), key, v)
    # Table 1b ablation switches
    for flag, section, key in (("no_ls", "loss", "lsgan"), ("no_pl", "loss", "perceptual"), ("no_sym", "model", "symmetry"),
                               ("no_ic", "model", "ic"), ("no_sl", "loss", "ssim")):
        if getattr(a, flag):
            setattr(getattr(cfg, section), key, False)
    if a.vgg_weights and not os.path.isfile(a.vgg_weights):
        raise UserError(f"VGG weights not found: {a.vgg_weights}")
    res = train(cfg, progress=not a.quiet, log=lambda m: print(m, file=sys.stderr))
    print(f"trained to step {res['steps']} in {res['seconds']:.0f} s -> {cfg.train.out_dir}/model.safetensors")
    return 0


def cmd_evaluate(a) -> int:
    from pc4novis.nvs.evaluate import evaluate, format_table, format_variants

    objects = None
    if a.objects not in (None, "test"):
        from pc4novis.nvs.data.layout import list_render_folders

        objects = list_render_folders(a.data_dir) if a.objects == "all" else a.objects.split(",")
    rows = []
    for k in a.inputs:
        rows.append(evaluate(a.data_dir, a.weights, a.protocol, k, objects, a.max_pairs, a.batch_size, a.seed,
                             a.device, progress=not a.quiet, sample_png=a.samples if k == a.inputs[0] else None,
                             gt_depth=a.gt_depth))
    print(format_table(rows))
    print(format_variants(rows, "ground-truth" if a.gt_depth else "predicted"))
    if a.record:
        from pc4novis.nvs.weights import record_metrics

        for r in rows:
            record_metrics(a.weights, f"{r['protocol']}, {r['inputs']} input(s), {r['pairs']} pairs"
                                      f"{', ground-truth depth' if a.gt_depth else ''}", r)
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, rows[0] if len(rows) == 1 else {"rows": rows})
    return 0


DEFAULT_WEIGHTS = shipped("weights", "pc4novis64.safetensors")


def _weights_path(a) -> str:
    w = a.weights or os.environ.get("PC4NOVIS_WEIGHTS") or DEFAULT_WEIGHTS
    return w


def _load(a):
    import torch

    from pc4novis.nvs.weights import load_model

    if getattr(a, "threads", None):
        torch.set_num_threads(a.threads)
    model, card = load_model(_weights_path(a), getattr(a, "device", "cpu") or "cpu")
    return model, card


def _recon_options(a):
    from pc4novis.recon.reconstruct import ReconOptions

    # --elevation and --fov are range-checked when parsed (apps/args.py)
    return ReconOptions(views=getattr(a, "views", 18), elevations=tuple(getattr(a, "orbit_elevations", None) or ()),
                        azimuth=a.azimuth_in, elevation=a.elevation, fov=a.fov, symmetry=not a.no_symmetry,
                        align=not getattr(a, "no_align", False), fusion=getattr(a, "fusion", "points"),
                        voxel=getattr(a, "voxel", 0.02), view_depth=getattr(a, "view_depth", "auto"))


def _shard(items: list) -> tuple[list, int, int]:
    """This rank's share of a list under torchrun (every WORLD_SIZE-th item from RANK)."""
    from pc4novis.nvs.train import distributed_env

    rank, world, _ = distributed_env()
    return items[rank::world], rank, world


def cmd_reconstruct(a) -> int:
    import contextlib

    from pc4novis.recon.outputs import output_lock

    with contextlib.ExitStack() as stack:
        if os.environ.get("WORLD_SIZE", "1") == "1":  # torchrun's ranks share OUT; each locks its sub-folders
            stack.enter_context(output_lock(a.output))  # a second run into OUT refuses now, not after the work
        return _reconstruct(a)


def _reconstruct(a) -> int:
    from pc4novis.recon.pipeline import list_images, output_names, write_reconstruction

    images = list_images(a.images)
    opts = _recon_options(a)
    model, _ = _load(a)
    several = len(images) > 1
    names = dict(zip(images, output_names(images)))
    mine, rank, world = _shard(images)
    if several:
        try:
            os.makedirs(a.output, exist_ok=True)
        except OSError as exc:
            raise UserError(f"cannot create {a.output}: {exc.strerror}")
    rows, failed = [], 0
    from tqdm import tqdm

    for img in tqdm(mine, desc=f"reconstruct (rank {rank}/{world})" if world > 1 else "reconstruct",
                    disable=a.quiet or not several, file=sys.stderr):
        out = os.path.join(a.output, names[img]) if several else a.output
        try:
            s = write_reconstruction(model, img, out, opts, mesh=a.mesh, fmt=a.format, weights=_weights_path(a),
                                     mask=a.mask, fill=None if a.keep_framing else a.fill, gif=a.gif,
                                     matte=a.matte)
            for note in [] if a.quiet else s.get("notes", []):
                print(f"note: {note}", file=sys.stderr)
            e = s.get("symmetry_estimate")
            if e and e["source"] != "none" and not a.quiet:
                print(f"note: {os.path.basename(img)}: symmetry plane estimated at input azimuth {e['azimuth']:.0f} "
                      f"(from the {'image prior' if e['source'] == 'prior' else 'predicted cloud'}); "
                      "--input-azimuth sets it", file=sys.stderr)
            rows.append((img, out, s["points"], s["seconds"], s.get("mesh", {}).get("faces", "-"), "ok"))
        except UserError as exc:
            if not several:
                raise
            failed += 1
            print(f"error: {exc}", file=sys.stderr)
            rows.append((img, out, 0, 0.0, "-", "failed"))
    if several:
        print(f"{'image':40s} {'points':>7s} {'faces':>7s} {'s':>6s}  status")
        for img, out, n, sec, faces, st in rows:
            print(f"{os.path.basename(img)[:40]:40s} {n:7d} {str(faces):>7s} {sec:6.2f}  {st} -> {os.path.basename(out)}/")
        print(f"{len(rows) - failed} of {len(rows)} reconstructed -> {a.output}" + (f" (rank {rank} of {world})" if world > 1 else ""))
        return 1 if failed else 0
    if a.open:
        from pc4novis.recon.export import load_cloud
        from pc4novis.recon.preview import show

        if not show(load_cloud(os.path.join(a.output, "cloud.ply"))):
            print("note: no display; --open skipped (see preview.png / turntable.gif)", file=sys.stderr)
    n, sec = rows[0][2], rows[0][3]
    print(f"wrote {a.output}/cloud.ply ({n} points), views.png, preview.png"
          f"{f', mesh.{a.format}' if a.mesh else ''} in {sec:.2f} s")
    return 0


def cmd_synthesize(a) -> int:
    from pc4novis.recon.pipeline import write_novel_view

    opts = _recon_options(a)
    model, _ = _load(a)
    r = write_novel_view(model, a.image, a.output, a.azimuth, a.target_elevation, opts, coarse=a.coarse,
                         mask=a.mask, matte=a.matte)
    for note in r["notes"]:
        print(f"note: {note}", file=sys.stderr)
    print(f"wrote {a.output}" + (f" and {a.coarse}" if a.coarse else ""))
    return 0


def cmd_mesh(a) -> int:
    import numpy as np

    from pc4novis.recon.export import load_cloud, save_mesh
    from pc4novis.recon.mesh import mesh_cloud, mesh_report

    from pc4novis.recon.viewer import write_viewer

    cloud = load_cloud(a.cloud)
    m = mesh_cloud(cloud, a.method)
    save_mesh(m, a.output)
    r = mesh_report(m, cloud)
    page = os.path.join(os.path.dirname(os.path.abspath(a.output)), "viewer.html")
    write_viewer(page, np.asarray(cloud.points), np.asarray(cloud.colors) if cloud.has_colors() else None, m,
                 title=f"pc4novis: {os.path.basename(a.output)}", show="mesh",
                 info=f"{os.path.basename(a.cloud)}: {len(cloud.points)} points; "
                      f"{os.path.basename(a.output)}: {r['faces']} faces")
    print(f"wrote {a.output}: {r['vertices']} vertices, {r['faces']} faces, {r['components']} component(s), "
          f"mean distance to the cloud {100 * r['surface_to_cloud_mean_rel']:.2f} % of the diagonal; viewer.html")
    return 0


def cmd_fuse(a) -> int:
    from pc4novis.recon.multiview import read_poses
    from pc4novis.recon.outputs import output_lock

    if len(a.images) < 2:
        raise UserError("fuse needs at least two images (use reconstruct for one)")
    poses = read_poses(a.poses, a.images) if a.poses else None
    opts = _recon_options(a)
    with output_lock(a.output):  # a second run into OUT refuses now, not after the work
        return _fuse(a, poses, opts)


def _fuse(a, poses, opts) -> int:
    import json

    import numpy as np
    import torch

    from pc4novis.nvs.photo.load import load_image
    from pc4novis.recon.export import save_cloud
    from pc4novis.recon.multiview import fuse_images
    from pc4novis.recon.outputs import staged_dir
    from pc4novis.recon.preview import cloud_preview
    from pc4novis.recon.viewer import write_viewer

    model, _ = _load(a)
    inps = [load_image(p, model.cfg.image_size, matte=a.matte) for p in a.images]
    for note in [] if a.quiet else (n for i in inps for n in i.notes):
        print(f"note: {note}", file=sys.stderr)
    cloud, info = fuse_images(model, torch.stack([i.rgb for i in inps]), torch.stack([i.mask for i in inps]),
                              poses, opts, a.min_fitness, [os.path.basename(p) for p in a.images])
    if len(cloud.points) < 10:
        raise UserError(f"the fused cloud has only {len(cloud.points)} points")
    with staged_dir(a.output, "fuse.json") as st:
        save_cloud(cloud, os.path.join(st, "cloud.ply"))
        cloud_preview(np.asarray(cloud.points), np.asarray(cloud.colors)).save(os.path.join(st, "preview.png"))
        write_viewer(os.path.join(st, "viewer.html"), np.asarray(cloud.points), np.asarray(cloud.colors),
                     title="pc4novis: fused views", info=f"{len(a.images)} views fused: {len(cloud.points)} points")
        with open(os.path.join(st, "fuse.json"), "w") as f:
            json.dump({"images": [os.path.abspath(p) for p in a.images], **info}, f, indent=1)
    for v in info["views"]:
        print(f"{v['image']:32s} fitness {v['fitness']:.3f}" + (" (reference)" if v.get("reference") else ""))
    print(f"wrote {a.output}/cloud.ply ({len(cloud.points)} points), preview.png, viewer.html, fuse.json")
    return 0


def cmd_evaluate_recon(a) -> int:
    from pc4novis.recon.evaluate import evaluate_recon, format_recon_table

    opts = _recon_options(a)
    model, _ = _load(a)
    res = evaluate_recon(model, a.data_dir, a.meshes, tuple(int(k) for k in a.inputs), a.objects,
                         tuple(a.input_azimuths), a.elevation, opts, progress=not a.quiet)
    res["weights"] = _weights_path(a)
    print(format_recon_table(res))
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, res)
    return 0


def cmd_finetune_depth(a) -> int:
    from pc4novis.nvs.finetune import FinetuneOptions, finetune_depth

    out = a.output if a.output.endswith(".safetensors") else a.output + ".safetensors"
    if not 0 < abs(a.azimuth_step) <= 180:
        raise UserError(f"--azimuth-step must be in (0, 180] degrees (negative: clockwise), got {a.azimuth_step}")
    opts = FinetuneOptions(azimuth_step=a.azimuth_step, elevation=a.elevation, fov=a.fov, steps=a.steps,
                           batch_size=a.batch_size, lr=a.lr, threads=a.threads or 0)
    info = finetune_depth(_weights_path(a), a.images_dir, out, opts, progress=not a.quiet,
                          log=lambda m: print(m, file=sys.stderr))
    print(f"photometric error on the photos: {info['photometric_before']:.4f} -> {info['photometric_after']:.4f} "
          f"({info['pairs']} pairs); wrote {out}")
    return 0


def cmd_train_matte(a) -> int:
    from pc4novis.nvs.data.dataset import load_split
    from pc4novis.nvs.data.cutouts import render_cutouts
    from pc4novis.nvs.train_matte import train_matte

    if a.channels and a.init:
        raise UserError("--channels is for a net trained from scratch; with --init its channels are used")
    out = a.output if a.output.endswith(".safetensors") else a.output + ".safetensors"
    cut = a.cutouts or out[:-len(".safetensors")] + ".cutouts.npz"
    if not all(os.path.isfile(c) for c in cut.split(",")):
        exclude = set()
        for root in a.exclude_test or []:
            exclude |= set(load_split(root)["test"])
        if "," in cut:
            raise UserError(f"cut-out files not found: {cut}")
        info = render_cutouts(a.mesh_dir, cut, size=a.size, views=a.views, exclude=exclude, limit=a.limit,
                              seed=a.render_seed, progress=not a.quiet)
        for w in info["skipped"]:
            print(f"warning: skipped {w}", file=sys.stderr)
        print(f"rendered {info['cutouts']} cut-outs of {info['objects']} objects ({len(exclude)} excluded) -> {cut}",
              file=sys.stderr)
    if a.render_only:
        return 0
    card = train_matte(cut, out, steps=a.steps, batch=a.batch_size, size=a.train_size, threads=a.threads or 0,
                       progress=not a.quiet, lr=a.lr, init=a.init, clutter=a.clutter, context=a.context,
                       border=a.border_colours, seed=a.seed, wire=a.wire, holes=a.holes,
                       enclosed=a.enclosed_weight, stretch=a.stretch, adapters=a.adapters, channels=a.channels)
    print(f"wrote {out} ({card['steps']} steps on {card['images']} cut-outs of {card['objects']} objects, "
          f"{card['seconds']:.0f} s)")
    return 0


def cmd_train_azimuth(a) -> int:
    from pc4novis.nvs.azimuth import train_azimuth

    card = train_azimuth(a.data_dir, a.output, steps=a.steps, threads=a.threads or 0, progress=not a.quiet,
                         frame=a.framed, augment=not a.no_augment, cutouts=a.cutouts)
    print(f"trained on {card['views']} views of {card['train_objects']} objects in {card['seconds']:.0f} s -> {a.output}")
    return 0


def cmd_app(a) -> int:
    from pc4novis.apps.app import AppOptions, serve

    import importlib.util

    if importlib.util.find_spec("gradio") is None:
        raise UserError("the web app needs the app extra: pip install -e \".[app]\" (Gradio)")
    if a.weights and not os.path.isfile(a.weights):
        raise UserError(f"weights not found: {a.weights}")
    serve(AppOptions(host=a.host, port=a.port, weights=a.weights, max_upload_mb=a.max_upload_mb,
                     queue_size=a.queue_size, workdir=a.workdir, device=a.device, threads=a.threads))
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pc4novis", description="Novel views and 3D point clouds from one image.")
    p.add_argument("--version", action="version", version=f"pc4novis {__import__('pc4novis.nvs').nvs.__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    r = sub.add_parser("render", help="render meshes into view folders (RGBA, depth, cameras)",
                       epilog=EPILOG_RENDER, formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("mesh_dir", help="folder of OBJ/GLB/PLY meshes (recursively), or a 'pc4novis data' folder")
    r.add_argument("out_dir", help="output folder; one sub-folder per object")
    r.add_argument("--size", type=A.positive_int, default=256, help="image size in pixels (default 256)")
    r.add_argument("--azimuths", type=A.positive_int, default=18,
                   help="number of azimuths evenly over 360 degrees (default 18: 0, 20, ..., 340)")
    r.add_argument("--azimuth-list", type=A.angles, default=None, help="explicit azimuths in degrees, e.g. 0,40")
    r.add_argument("--elevations", type=A.elevations, default=(0.0, 10.0, 20.0), help="degrees (default 0,10,20)")
    r.add_argument("--fov", type=A.fov, default=40.0, help="vertical field of view in degrees (default 40)")
    r.add_argument("--distance", type=A.positive, default=3.0, help="camera distance in object units (default 3)")
    r.add_argument("--up", default="y", choices=("y", "z", "-y"), help="up axis of meshes without a manifest")
    r.add_argument("--front", default="+z", choices=("+z", "-z", "+x", "-x"),
                   help="front axis of meshes without a manifest (refined by the detected mirror plane)")
    r.add_argument("--samples", type=A.positive_int, default=1,
                   help="rays per pixel side for colour and alpha (2 = 2x2 anti-aliasing, ~4x slower; default 1)")
    r.add_argument("--workers", type=A.positive_int, default=1, help="parallel processes (default 1)")
    r.add_argument("--limit", type=A.positive_int, default=None, help="render only the first N meshes")
    r.add_argument("--overwrite", action="store_true", help="re-render objects already rendered")
    A.add_common(r, device_flag=False, threads=False)
    r.set_defaults(func=cmd_render)

    w = sub.add_parser("warp", help="coarse views from ground-truth depth (naive, culled, + symmetry) as a picture",
                       epilog="example:\n  pc4novis warp out/demo/Scopia__smart-car --source-azimuth 0 "
                              "--target-azimuth 60 -o coarse.png",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    w.add_argument("render_folder", help="one object's render folder (with cameras.json)")
    w.add_argument("--source-azimuth", type=A.angle, default=0.0)
    w.add_argument("--target-azimuth", type=A.angle, default=60.0)
    w.add_argument("--elevation", type=A.elevation, default=0.0, help="source elevation (and target's by default)")
    w.add_argument("--target-elevation", type=A.elevation, default=None)
    w.add_argument("-o", "--output", default="coarse.png")
    A.add_common(w, device_flag=False)
    w.set_defaults(func=cmd_warp)

    t = sub.add_parser("train", help="train depth + completion end to end (resumes from OUT/checkpoint.safetensors)",
                       epilog="example:\n  pc4novis train --config configs/chairs64.yaml\n"
                              "  torchrun --nproc_per_node 2 -m pc4novis.apps.cli train --config configs/chairs64.yaml",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    t.add_argument("--config", default=None, help="YAML with sections data / model / loss / train (see configs/)")
    t.add_argument("--data", default=None, help="render folder root (data.root)")
    t.add_argument("--out", default=None, help="run folder (train.out_dir): checkpoint, log.csv, model.safetensors")
    t.add_argument("--steps", type=A.positive_int, default=None)
    t.add_argument("--batch-size", type=A.positive_int, default=None)
    t.add_argument("--image-size", type=A.positive_int, default=None)
    t.add_argument("--seed", type=int, default=None)
    t.add_argument("--vgg-weights", default=None, help="local VGG16 weights (safetensors or state dict) for eq. 8")
    for flag, what in (("--no-ls", "DCGAN loss instead of LSGAN"), ("--no-pl", "no perceptual loss"),
                       ("--no-sym", "no symmetry"), ("--no-ic", "no bottleneck inter-connection"),
                       ("--no-sl", "no SSIM term in the generator loss")):
        t.add_argument(flag, action="store_true", help=f"ablation: {what}")
    A.add_common(t, device_default=None)
    t.set_defaults(func=cmd_train)

    e = sub.add_parser("evaluate", help="L1 / SSIM on held-out objects, with input and coarse-view baselines",
                       epilog="example:\n  pc4novis evaluate data/r64-chairs --weights weights/chairs64-cpu.safetensors "
                              "--protocol same-elevation --inputs 1,2,4,8 --json eval.json",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    e.add_argument("data_dir", help="render folder root (its test split is evaluated)")
    e.add_argument("--weights", required=True, help="model .safetensors (with its .json card)")
    e.add_argument("--protocol", default="same-elevation", choices=("same-elevation", "cross-elevation"))
    e.add_argument("--inputs", type=_counts, default=[1],
                   help="input views merged before projecting, e.g. 1,2,4,8 (paper Table 3)")
    e.add_argument("--objects", default="test", help="test (the split's held-out objects), all, or ID,ID,...")
    e.add_argument("--max-pairs", type=A.positive_int, default=None, help="seeded subset of pairs per object")
    e.add_argument("--batch-size", type=A.positive_int, default=32)
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--json", default=None, help="write the metrics here")
    e.add_argument("--samples", default=None, help="PNG of input | coarse | final | target for a few pairs")
    e.add_argument("--gt-depth", action="store_true", help="coarse views from the rendered depth (diagnostic)")
    e.add_argument("--record", action="store_true", help="also write the metrics into the weights' model card")
    A.add_common(e)
    e.set_defaults(func=cmd_evaluate)

    def common(q, azimuth_flag="--azimuth"):
        q.add_argument("--weights", default=None, help="model .safetensors (default: weights/pc4novis64.safetensors "
                                                       "or $PC4NOVIS_WEIGHTS)")
        if azimuth_flag:
            q.add_argument(azimuth_flag, dest="azimuth_in", type=A.angle, default=None,
                           help="input camera azimuth in the object frame, degrees (the symmetry plane is x = 0 of "
                                "that frame); default: estimated from the image (symmetry-plane search)")
        else:
            q.set_defaults(azimuth_in=None)
        q.add_argument("--elevation", type=A.elevation, default=10.0,
                       help="input camera elevation, degrees (default 10; evaluate-recon: the input views' elevation)")
        q.add_argument("--fov", type=A.fov, default=40.0, help="input camera vertical field of view (default 40)")
        q.add_argument("--no-symmetry", action="store_true", help="do not mirror the cloud across the symmetry plane")
        q.add_argument("--matte", default="auto", choices=("auto", "net", "colour"),
                       help="background removal for images without alpha or --mask: net = the learnt matting "
                            "network (weights/matte.safetensors), colour = border colours (scikit-image); "
                            "auto (default) = net when its weights exist")
        q.add_argument("--view-depth", default="auto", choices=("auto", "completion", "depth-net"),
                       help="depth of the generated views: completion = the RGB-D completion net's own (same pass "
                            "as the image), depth-net = the depth network run on the generated image (paper 4.3); "
                            "auto (default) = completion when the weights have it")
        A.add_common(q)

    rc = sub.add_parser("reconstruct", help="one image -> 360-degree views -> fused point cloud (+ mesh)",
                        epilog="examples:\n  pc4novis reconstruct examples/images/chair.png -o out/chair --mesh poisson\n"
                               "  pc4novis reconstruct photos/ -o out/batch     (one folder per image)\n"
                               "  torchrun --nproc_per_node 4 -m pc4novis.apps.cli reconstruct photos/ -o out/batch",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    rc.add_argument("images", nargs="+", help="image file(s) or folder(s)")
    rc.add_argument("-o", "--output", required=True, help="output folder (one sub-folder per image when several)")
    rc.add_argument("--views", type=A.int_in(1, 360), default=18, help="azimuths in the orbit (default 18: every 20 degrees)")
    rc.add_argument("--orbit-elevations", type=A.elevations, default=None,
                    help="orbit elevations, e.g. 0,20 (default: the input's)")
    rc.add_argument("--mesh", default=None, choices=("poisson", "screened-poisson", "ball-pivoting"))
    rc.add_argument("--format", default="ply", choices=("ply", "obj", "glb"), help="mesh file format (default ply)")
    rc.add_argument("--fusion", default="points", choices=("points", "tsdf"),
                    help="points: merge + voxel + outlier removal (default); tsdf: Open3D ScalableTSDFVolume")
    rc.add_argument("--voxel", type=A.voxel, default=0.02, help="fusion voxel size in object units (default 0.02)")
    rc.add_argument("--no-align", action="store_true", help="do not align each view's depth to the cloud so far")
    rc.add_argument("--mask", default=None, help="foreground mask image (white = object) for a single input")
    rc.add_argument("--fill", type=A.fill, default=0.73,
                    help="the object's longer side fills this share of the model's image (default 0.73, as the renders)")
    rc.add_argument("--keep-framing", action="store_true",
                    help="keep the photo's framing (inputs already taken with the training camera)")
    rc.add_argument("--gif", action="store_true", help="also write turntable.gif of the fused cloud")
    rc.add_argument("--open", action="store_true", help="show the cloud in Open3D's viewer (needs a display)")
    common(rc, "--input-azimuth")
    rc.set_defaults(func=cmd_reconstruct)

    sy = sub.add_parser("synthesize", help="one novel view of the object in an image",
                        epilog="example:\n  pc4novis synthesize chair.png --azimuth 90 -o chair_90.png --coarse coarse_90.png",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    sy.add_argument("image")
    sy.add_argument("--azimuth", type=A.angle, required=True, help="turn the camera by this many degrees about the vertical axis")
    sy.add_argument("--target-elevation", type=A.elevation, default=None, help="target elevation (default: the input's)")
    sy.add_argument("-o", "--output", required=True)
    sy.add_argument("--coarse", default=None, help="also write the coarse (warped) view here")
    sy.add_argument("--mask", default=None)
    common(sy, "--input-azimuth")
    sy.set_defaults(func=cmd_synthesize)

    me = sub.add_parser("mesh", help="mesh a point cloud (PLY) and write PLY / OBJ / GLB",
                        epilog="example:\n  pc4novis mesh out/chair/cloud.ply -o out/chair/mesh.glb --method poisson",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    me.add_argument("cloud")
    me.add_argument("-o", "--output", required=True, help="mesh file: .ply, .obj or .glb")
    me.add_argument("--method", default="poisson", choices=("poisson", "screened-poisson", "ball-pivoting"))
    A.add_common(me, device_flag=False, threads=False)
    me.set_defaults(func=cmd_mesh)

    fu = sub.add_parser("fuse", help="several real photos of one object -> one cloud",
                        epilog="examples:\n  pc4novis fuse a.png b.png c.png -o out/multi --poses poses.json\n"
                               "  pc4novis fuse a.png b.png -o out/multi      (poses by FPFH + RANSAC + coloured ICP)\n"
                               'poses.json: {"views": [{"image": "a.png", "azimuth": 0, "elevation": 10}, ...]}',
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    fu.add_argument("images", nargs="+")
    fu.add_argument("-o", "--output", required=True)
    fu.add_argument("--poses", default=None, help="JSON with azimuth/elevation or world_to_camera per image")
    fu.add_argument("--min-fitness", type=A.probability, default=0.3, help="refuse registrations below this fitness")
    fu.add_argument("--voxel", type=A.voxel, default=0.02, help="fusion voxel size in object units (default 0.02)")
    common(fu, "--input-azimuth")
    fu.set_defaults(func=cmd_fuse)

    er = sub.add_parser("evaluate-recon", help="Chamfer / F-score of reconstructions of held-out rendered objects",
                        epilog="example:\n  pc4novis evaluate-recon data/r64-chairs --meshes data/sh3d-chairs "
                               "--inputs 1,2,4,8 --json recon_eval.json",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    er.add_argument("data_dir", help="render folder root (its test split is evaluated)")
    er.add_argument("--meshes", default=None, help="folder of the source meshes (default: the paths in cameras.json)")
    er.add_argument("--inputs", type=_counts, default=(1, 2, 4, 8), help="real input views per row (default 1,2,4,8)")
    er.add_argument("--objects", default="test", help="test, all, or ID,ID,...")
    er.add_argument("--input-azimuths", type=A.angles, default=(40.0, 160.0, 280.0),
                    help="azimuths of the input views per object (default 40,160,280)")
    er.add_argument("--json", default=None)
    common(er, None)  # the input azimuths are the renders' own
    er.set_defaults(func=cmd_evaluate_recon)

    ft = sub.add_parser("finetune-depth", help="fine-tune only the depth network on unlabelled turntable photos",
                        epilog="example:\n  pc4novis finetune-depth photos/mug --azimuth-step 20 --elevation 15 "
                               "-o weights/mug.safetensors\n(consecutive images DEG apart; one object per sub-folder "
                               "or the folder itself; optional masks in masks/NAME.png)",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    ft.add_argument("images_dir")
    ft.add_argument("--azimuth-step", type=A.angle, required=True, help="degrees between consecutive images")
    ft.add_argument("--elevation", type=A.elevation, default=10.0)
    ft.add_argument("--fov", type=A.fov, default=40.0)
    ft.add_argument("--steps", type=A.positive_int, default=300)
    ft.add_argument("--batch-size", type=A.positive_int, default=8)
    ft.add_argument("--lr", type=A.positive, default=1e-4)
    ft.add_argument("--weights", default=None, help="start from these weights (default: the shipped model)")
    ft.add_argument("-o", "--output", required=True, help="new weights (.safetensors, with its .json card)")
    A.add_common(ft, device_flag=False)  # the fine-tuning loop runs on the CPU
    ft.set_defaults(func=cmd_finetune_depth)

    ta = sub.add_parser("train-azimuth", help="train the symmetry-plane prior (azimuth mod 180 from the image)",
                        epilog="example:\n  pc4novis train-azimuth data/r64-all -o weights/azimuth64.safetensors",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    ta.add_argument("data_dir", help="render folder root (its training split is used)")
    ta.add_argument("-o", "--output", required=True)
    ta.add_argument("--steps", type=A.positive_int, default=4000)
    ta.add_argument("--framed", action="store_true",
                    help="train (and predict) on renders re-framed like photos (fill 0.73)")
    ta.add_argument("--cutouts", default=None,
                    help="also train on these RGBA cut-outs framed like photos (.npz of train-matte / render_cutouts)")
    ta.add_argument("--no-augment", action="store_true",
                    help="no zoom / shift / blur augmentation (the photo-like variation; on by default)")
    A.add_common(ta, device_flag=False)  # CPU training
    ta.set_defaults(func=cmd_train_azimuth)

    tm = sub.add_parser("train-matte", help="train the background-removal network on renders pasted on random "
                                            "backgrounds",
                        epilog="example:\n  pc4novis train-matte data/sh3d-all --exclude-test data/r64-all "
                               "-o weights/matte.safetensors\n(cut-outs are rendered once and cached next to "
                               "the output as NAME.cutouts.npz; training resumes after a kill)",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    tm.add_argument("mesh_dir", help="folder of meshes (a pc4novis data folder, ShapeNet, any OBJ/GLB/PLY files)")
    tm.add_argument("-o", "--output", required=True)
    tm.add_argument("--exclude-test", action="append", default=None, metavar="RENDER_ROOT",
                    help="leave out the test split's objects of this render root (repeatable)")
    tm.add_argument("--cutouts", default=None,
                    help="cut-out cache (.npz, or several joined by commas; default next to the output)")
    tm.add_argument("--init", default=None, help="start from these matte weights (fine-tuning)")
    tm.add_argument("--lr", type=A.positive, default=2e-3)
    tm.add_argument("--context", action=argparse.BooleanOptionalAction, default=None,
                    help="the extra context level (deeper + image-wide feature; default: as --init, else off); "
                         "--context on a plain --init grows it")
    tm.add_argument("--border-colours", action=argparse.BooleanOptionalAction, default=None,
                    help="a fourth input: distance to the colours on the image border (default: as --init, else "
                         "off); on a 3-input --init it grows the channel")
    tm.add_argument("--channels", type=A.widths, default=None, metavar="C,C,...",
                    help="U-Net channels per level, finest first, for a net trained from scratch (default "
                         "16,32,48,64,96; with --init the init's channels are used)")
    tm.add_argument("--adapters", type=A.widths, default=None, metavar="W[,W...]",
                    help="widths of residual blocks on the coarsest levels, bottleneck first (e.g. 192,96; "
                         "default: as --init, else none); more than --init has grows them")
    tm.add_argument("--clutter", type=A.probability, default=0.0,
                    help="probability of other, non-foreground objects in a training background (default 0)")
    tm.add_argument("--wire", type=A.probability, default=0.0,
                    help="probability that a training object is a synthetic wire frame (default 0)")
    tm.add_argument("--holes", type=A.probability, default=0.0,
                    help="probability that a training cut-out has holes or a grille punched in it (default 0)")
    tm.add_argument("--stretch", type=A.probability, default=0.0,
                    help="probability that a training cut-out's aspect ratio is changed, up to 1.5x (default 0)")
    tm.add_argument("--enclosed-weight", type=A.non_negative, default=0.0, metavar="W",
                    help="weigh the background inside the object's convex hull (between legs, inside frames) "
                         "1+W times in the loss (default 0)")
    tm.add_argument("--size", type=A.positive_int, default=160, help="cut-out render size (default 160)")
    tm.add_argument("--views", type=A.positive_int, default=6, help="random views per object (default 6)")
    tm.add_argument("--limit", type=A.positive_int, default=None, help="only the first N meshes")
    tm.add_argument("--render-seed", type=int, default=0, help="seed of the cut-outs' random views")
    tm.add_argument("--render-only", action="store_true", help="only render the cut-outs")
    tm.add_argument("--seed", type=int, default=0,
                    help="training seed (the batches depend on it and the step: give another one when fine-tuning)")
    tm.add_argument("--steps", type=A.positive_int, default=4000)
    tm.add_argument("--batch-size", type=A.positive_int, default=10)
    tm.add_argument("--train-size", type=A.positive_int, default=128, help="training image side (default 128)")
    A.add_common(tm, device_flag=False)  # the batches are made and trained on the CPU
    tm.set_defaults(func=cmd_train_matte)

    ap = sub.add_parser("app", help="the web app: upload a photo, turn the cloud and mesh in 3D, download them",
                        epilog="example:\n  pc4novis app --port 7860     (then open http://127.0.0.1:7860)",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--host", default="127.0.0.1", help="address to serve on (default 127.0.0.1: this machine only)")
    ap.add_argument("--port", type=A.positive_int, default=7860)
    ap.add_argument("--weights", default=None, help="default model (the page also lists the shipped ones)")
    ap.add_argument("--max-upload-mb", type=A.positive,
                    default=25.0, help="uploads over this are refused (default 25)")
    ap.add_argument("--queue-size", type=A.positive_int, default=16, help="requests that may wait (default 16)")
    ap.add_argument("--workdir", default=None, help="where run folders are kept (default: a temp folder)")
    A.add_common(ap)
    ap.set_defaults(func=cmd_app)

    d = sub.add_parser("data", help="obtain training meshes")
    dsub = d.add_subparsers(dest="source", metavar="SOURCE")
    dsub.required = True
    s = dsub.add_parser("sweethome3d", help="Debian's sweethome3d-furniture catalogues (CC0 / CC-BY)",
                        epilog=EPILOG_DATA, formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("out_dir")
    s.add_argument("--category", default="all", choices=("chairs", "cars", "sofas", "all"))
    s.add_argument("--deb", default=None, help="a downloaded sweethome3d-furniture .deb (default: installed "
                                              "package, else 'apt-get download')")
    A.add_common(s, device_flag=False, threads=False)
    s.set_defaults(func=cmd_data_sweethome3d)
    return p


# output paths each subcommand writes: checked right after parsing, before any work
OUTPUTS = {"render": (("out_dir", "folder"),), "warp": (("output", "file"),), "train": (("out", "folder"),),
           "evaluate": (("json", "file"), ("samples", "file")), "reconstruct": (("output", "folder"),),
           "synthesize": (("output", "file"), ("coarse", "file")), "mesh": (("output", "file"),),
           "fuse": (("output", "folder"),), "evaluate-recon": (("json", "file"),),
           "finetune-depth": (("output", "file"),), "train-azimuth": (("output", "file"),),
           "train-matte": (("output", "file"),), "app": (("workdir", "folder"),), "data": (("out_dir", "folder"),)}


def prepare(a) -> None:
    """Fail before any work: unusable output paths, CUDA asked for and absent; then torch's threads."""
    from pc4novis.recon.outputs import check_writable_file, check_writable_folder

    for attr, kind in OUTPUTS.get(a.command, ()):
        path = getattr(a, attr, None)
        if path:
            (check_writable_folder if kind == "folder" else check_writable_file)(path)
    if getattr(a, "device", None) is not None or getattr(a, "threads", None):
        import torch

        from pc4novis.nvs.device import resolve_device

        if getattr(a, "device", None) is not None:
            a.device = str(resolve_device(a.device))
        if getattr(a, "threads", None):
            torch.set_num_threads(a.threads)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        prepare(args)
        return int(args.func(args) or 0)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # no tracebacks for users; PC4NOVIS_DEBUG=1 shows one
        if os.environ.get("PC4NOVIS_DEBUG"):
            raise
        print(f"error: {type(exc).__name__}: {exc} (set PC4NOVIS_DEBUG=1 for details)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
