"""``pc4novis``: a thin command line over the Python API.

Exit codes: 0 success, 1 bad input (one ``error: ...`` line), 2 bad usage
(argparse), 130 interrupted.
"""

from __future__ import annotations

import argparse
import os
import sys

from nvs.errors import UserError

EPILOG_RENDER = """example:
  pc4novis render examples/meshes out/renders --size 128 --workers 2
  (one folder per mesh with rgba_NNN.png, depth_NNN.png, cameras.json; see docs/data.md)"""

EPILOG_DATA = """example:
  pc4novis data sweethome3d data/sh3d-chairs --category chairs
  pc4novis render data/sh3d-chairs out/chairs --size 64"""


def _int_list(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}")


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}")
    if v <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v}")
    return v


def cmd_render(a) -> int:
    from nvs.data.batch import RenderSettings, render_mesh_dir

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
    from nvs.data.sweethome3d import import_catalogs

    m = import_catalogs(a.out_dir, a.category, a.deb, progress=not a.quiet)
    counts: dict[str, int] = {}
    for o in m["objects"]:
        counts[o["class"]] = counts.get(o["class"], 0) + 1
    summary = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
    print(f"wrote {len(m['objects'])} models ({summary}) and manifest.json -> {a.out_dir}")
    return 0


def cmd_warp(a) -> int:
    from nvs.data.layout import RenderFolder
    from nvs.export import atomic_save_image
    from nvs.visualize import coarse_strip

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
    from nvs.config import Config, load_config
    from nvs.train import train

    cfg = load_config(a.config) if a.config else Config()
    if a.data:
        cfg.data.root = a.data
    if a.out:
        cfg.train.out_dir = a.out
    for attr, section, key in (("steps", "train", "steps"), ("batch_size", "train", "batch_size"),
                               ("device", "train", "device"), ("seed", "train", "seed"),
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
    from nvs.evaluate import evaluate, format_table, format_variants

    objects = None
    if a.objects not in (None, "test"):
        from nvs.data.layout import list_render_folders

        objects = list_render_folders(a.data_dir) if a.objects == "all" else a.objects.split(",")
    rows = []
    for k in a.inputs:
        rows.append(evaluate(a.data_dir, a.weights, a.protocol, k, objects, a.max_pairs, a.batch_size, a.seed,
                             a.device, progress=not a.quiet, sample_png=a.samples if k == a.inputs[0] else None,
                             gt_depth=a.gt_depth))
    print(format_table(rows))
    print(format_variants(rows, "ground-truth" if a.gt_depth else "predicted"))
    if a.record:
        from nvs.weights import record_metrics

        for r in rows:
            record_metrics(a.weights, f"{r['protocol']}, {r['inputs']} input(s), {r['pairs']} pairs"
                                      f"{', ground-truth depth' if a.gt_depth else ''}", r)
    if a.json:
        from nvs.export import atomic_write_json

        atomic_write_json(a.json, rows[0] if len(rows) == 1 else {"rows": rows})
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pc4novis", description="Novel views and 3D point clouds from one image.")
    p.add_argument("--version", action="version", version=f"pc4novis {__import__('nvs').__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    r = sub.add_parser("render", help="render meshes into view folders (RGBA, depth, cameras)",
                       epilog=EPILOG_RENDER, formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("mesh_dir", help="folder of OBJ/GLB/PLY meshes (recursively), or a 'pc4novis data' folder")
    r.add_argument("out_dir", help="output folder; one sub-folder per object")
    r.add_argument("--size", type=_positive_int, default=256, help="image size in pixels (default 256)")
    r.add_argument("--azimuths", type=_positive_int, default=18,
                   help="number of azimuths evenly over 360 degrees (default 18: 0, 20, ..., 340)")
    r.add_argument("--azimuth-list", type=_int_list, default=None, help="explicit azimuths in degrees, e.g. 0,40")
    r.add_argument("--elevations", type=_int_list, default=(0.0, 10.0, 20.0), help="degrees (default 0,10,20)")
    r.add_argument("--fov", type=float, default=40.0, help="vertical field of view in degrees (default 40)")
    r.add_argument("--distance", type=float, default=3.0, help="camera distance in object units (default 3)")
    r.add_argument("--up", default="y", choices=("y", "z", "-y"), help="up axis of meshes without a manifest")
    r.add_argument("--front", default="+z", choices=("+z", "-z", "+x", "-x"),
                   help="front axis of meshes without a manifest (refined by the detected mirror plane)")
    r.add_argument("--samples", type=_positive_int, default=1,
                   help="rays per pixel side for colour and alpha (2 = 2x2 anti-aliasing, ~4x slower; default 1)")
    r.add_argument("--workers", type=_positive_int, default=1, help="parallel processes (default 1)")
    r.add_argument("--limit", type=_positive_int, default=None, help="render only the first N meshes")
    r.add_argument("--overwrite", action="store_true", help="re-render objects already rendered")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_render)

    w = sub.add_parser("warp", help="coarse views from ground-truth depth (naive, culled, + symmetry) as a picture",
                       epilog="example:\n  pc4novis warp out/demo/Scopia__smart-car --source-azimuth 0 "
                              "--target-azimuth 60 -o coarse.png",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    w.add_argument("render_folder", help="one object's render folder (with cameras.json)")
    w.add_argument("--source-azimuth", type=float, default=0.0)
    w.add_argument("--target-azimuth", type=float, default=60.0)
    w.add_argument("--elevation", type=float, default=0.0, help="source elevation (and target's by default)")
    w.add_argument("--target-elevation", type=float, default=None)
    w.add_argument("-o", "--output", default="coarse.png")
    w.set_defaults(func=cmd_warp)

    t = sub.add_parser("train", help="train depth + completion end to end (resumes from OUT/checkpoint.pt)",
                       epilog="example:\n  pc4novis train --config configs/chairs64.yaml\n"
                              "  torchrun --nproc_per_node 2 -m apps.cli train --config configs/chairs64.yaml",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    t.add_argument("--config", default=None, help="YAML with sections data / model / loss / train (see configs/)")
    t.add_argument("--data", default=None, help="render folder root (data.root)")
    t.add_argument("--out", default=None, help="run folder (train.out_dir): checkpoint, log.csv, model.safetensors")
    t.add_argument("--steps", type=_positive_int, default=None)
    t.add_argument("--batch-size", type=_positive_int, default=None)
    t.add_argument("--image-size", type=_positive_int, default=None)
    t.add_argument("--device", default=None, help="auto | cpu | cuda | cuda:N")
    t.add_argument("--seed", type=int, default=None)
    t.add_argument("--vgg-weights", default=None, help="local VGG16 weights (safetensors or state dict) for eq. 8")
    for flag, what in (("--no-ls", "DCGAN loss instead of LSGAN"), ("--no-pl", "no perceptual loss"),
                       ("--no-sym", "no symmetry"), ("--no-ic", "no bottleneck inter-connection"),
                       ("--no-sl", "no SSIM term in the generator loss")):
        t.add_argument(flag, action="store_true", help=f"ablation: {what}")
    t.add_argument("--quiet", action="store_true")
    t.set_defaults(func=cmd_train)

    e = sub.add_parser("evaluate", help="L1 / SSIM on held-out objects, with input and coarse-view baselines",
                       epilog="example:\n  pc4novis evaluate data/r64-chairs --weights weights/chairs64-cpu.safetensors "
                              "--protocol same-elevation --inputs 1,2,4,8 --json eval.json",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    e.add_argument("data_dir", help="render folder root (its test split is evaluated)")
    e.add_argument("--weights", required=True, help="model .safetensors (with its .json card)")
    e.add_argument("--protocol", default="same-elevation", choices=("same-elevation", "cross-elevation"))
    e.add_argument("--inputs", type=lambda t: [int(x) for x in _int_list(t)], default=[1],
                   help="input views merged before projecting, e.g. 1,2,4,8 (paper Table 3)")
    e.add_argument("--objects", default="test", help="test (the split's held-out objects), all, or ID,ID,...")
    e.add_argument("--max-pairs", type=_positive_int, default=None, help="seeded subset of pairs per object")
    e.add_argument("--batch-size", type=_positive_int, default=32)
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--device", default="cpu")
    e.add_argument("--json", default=None, help="write the metrics here")
    e.add_argument("--samples", default=None, help="PNG of input | coarse | final | target for a few pairs")
    e.add_argument("--gt-depth", action="store_true", help="coarse views from the rendered depth (diagnostic)")
    e.add_argument("--record", action="store_true", help="also write the metrics into the weights' model card")
    e.add_argument("--quiet", action="store_true")
    e.set_defaults(func=cmd_evaluate)

    d = sub.add_parser("data", help="obtain training meshes")
    dsub = d.add_subparsers(dest="source", metavar="SOURCE")
    dsub.required = True
    s = dsub.add_parser("sweethome3d", help="Debian's sweethome3d-furniture catalogues (CC0 / CC-BY)",
                        epilog=EPILOG_DATA, formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("out_dir")
    s.add_argument("--category", default="all", choices=("chairs", "cars", "sofas", "all"))
    s.add_argument("--deb", default=None, help="a downloaded sweethome3d-furniture .deb (default: installed "
                                              "package, else 'apt-get download')")
    s.add_argument("--quiet", action="store_true")
    s.set_defaults(func=cmd_data_sweethome3d)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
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
