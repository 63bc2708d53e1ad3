"""``pc4novis``: a thin command line over the Python API. Every subcommand's flags, defaults and help come from the
API's option dataclasses (``apps.args.add_options``); here is what only a shell has: the command table, printing,
exit codes (0 ok, 1 bad input with one ``error: ...`` line, 2 bad usage, 130 interrupted), --open, torchrun ranks.
Only the chosen subcommand's modules are imported (``pc4novis --help`` does not load torch)."""

from __future__ import annotations

import argparse
import os
import sys
from typing import Callable, NamedTuple

from pc4novis.apps import app, args as A
from pc4novis.nvs import config, jobs as NJ
from pc4novis.nvs.data import importers, sources
from pc4novis.nvs.errors import UserError
from pc4novis.recon import jobs as RJ

WEIGHTS = "model .safetensors (default: weights/pc4novis64.safetensors or $PC4NOVIS_WEIGHTS)"
RECON, IMAGE, WRITE = RJ.ReconOptions, RJ.ImageOptions, RJ.WriteOptions
NET = {"weights": WEIGHTS}  # add_common's flags of a command that runs the view-synthesis model
START = "start from these weights (default: the shipped model)"  # a trainer's --weights


class Command(NamedTuple):
    help: str
    options: tuple  # (option dataclass, only fields) or (option dataclass,)
    common: dict  # add_common's keyword arguments
    run: Callable
    outputs: tuple = ()  # (attribute, "file" | "folder"): checked right after parsing, before any work


def opts(a, cls, **given):
    """The option dataclass ``cls`` filled from the parsed arguments."""
    return A.options_from(cls, a, **given)


def log(a):
    return (lambda m: None) if a.quiet else (lambda m: print(m, file=sys.stderr))


def weights_path(a) -> str:
    from pc4novis.nvs.weights import default_weights
    return default_weights(getattr(a, "weights", None))


def load(a):
    from pc4novis.nvs.weights import load_model
    return load_model(weights_path(a), getattr(a, "device", None) or "cpu")[0]


# ---------------------------------------------------------------------------------------------- commands
def run_render(a) -> int | None:
    from pc4novis.nvs.data.batch import render_meshes
    res = render_meshes(opts(a, NJ.RenderOptions), progress=not a.quiet)
    rate = res["views"] / res["seconds"] if res["seconds"] > 0 else 0.0
    print(f"rendered {res['objects']} objects ({res['views']} views, {rate:.1f} views/s), "
          f"kept {res['kept']} already rendered, skipped {len(res['skipped'])} -> {a.out_dir}")


def run_import(a) -> int | None:
    _, spec, run = IMPORTERS[a.command.split()[1]]
    m = run(opts(a, spec), not a.quiet)
    print(f"wrote {len(m['objects'])} models ({sources.class_counts(m)}) and manifest.json -> {a.out_dir}"
          + "".join(f"; dropped {n} {k}" for k, n in m.get("dropped", {}).get("counts", {}).items() if n))


def run_warp(a) -> int | None:
    from pc4novis.nvs.visualize import write_coarse_strip
    for name, st in write_coarse_strip(opts(a, NJ.WarpOptions)).items():
        print(f"{name:16s} coverage {st['coverage']:.3f}  L1 vs target {st['l1']:.4f}")
    print(f"wrote {a.output} (source | naive | occlusion removal | + symmetry | target)")


def run_train(a) -> int | None:
    from pc4novis.nvs.train import train
    cfg = config.Config(**{c.SECTION: opts(a, c) for c in config.SECTIONS})
    res = train(cfg, progress=not a.quiet, log=lambda m: print(m, file=sys.stderr))
    print(f"trained to step {res['steps']} in {res['seconds']:.0f} s -> {cfg.train.out_dir}/model.safetensors")


def run_evaluate(a) -> int | None:
    from pc4novis.nvs.evaluate import evaluate_rows, format_table, format_variants
    rows = evaluate_rows(opts(a, NJ.EvalOptions), progress=not a.quiet)
    print(format_table(rows))
    print(format_variants(rows, "ground-truth" if a.gt_depth else "predicted"))


def run_reconstruct(a) -> int | None:
    from pc4novis.nvs.device import distributed_env
    from pc4novis.recon.pipeline import format_rows, list_images, reconstruct_files

    rank, world, _ = distributed_env()
    images = list_images(a.images)  # folders expanded once
    job = opts(a, RJ.ReconstructJob, images=images)
    rows = reconstruct_files(lambda: load(a), job, opts(a, RECON), opts(a, IMAGE), opts(a, WRITE), weights_path(a),
                             not a.quiet, log(a), (rank, world))
    if len(images) > 1:
        print(format_rows(rows, a.output, rank, world))
        return 0 if all(r["status"] == "ok" for r in rows) else 1
    if a.open:
        from pc4novis.recon.export import load_cloud
        from pc4novis.recon.preview import show

        if not show(load_cloud(os.path.join(a.output, "cloud.ply"))):
            print("note: no display; --open skipped (see preview.png / turntable.gif)", file=sys.stderr)
    print(f"wrote {a.output}/cloud.ply ({rows[0]['points']} points), views.png, preview.png"
          f"{f', mesh.{a.format}' if a.mesh else ''} in {rows[0]['seconds']:.2f} s")


def run_synthesize(a) -> int | None:
    from pc4novis.recon.pipeline import write_novel_view
    im = opts(a, IMAGE)
    r = write_novel_view(load(a), a.image, a.output, a.target_azimuth, a.target_elevation, opts(a, RECON),
                         coarse=a.coarse, mask=im.mask, matte=im.matte, refine=im.refine)
    for note in r["notes"]:
        log(a)(f"note: {note}")
    print(f"wrote {a.output}" + (f" and {a.coarse}" if a.coarse else ""))


def run_mesh(a) -> int | None:
    from pc4novis.recon.mesh import write_mesh
    r = write_mesh(opts(a, RJ.MeshingJob))
    print(f"wrote {a.output}: {r['vertices']} vertices, {r['faces']} faces, {r['components']} component(s), "
          f"mean distance to the cloud {100 * r['surface_to_cloud_mean_rel']:.2f} % of the diagonal; viewer.html")


def run_fuse(a) -> int | None:
    from pc4novis.recon.pipeline import fusion_summary, write_fusion
    info = write_fusion(lambda: load(a), opts(a, RJ.FuseJob), opts(a, RECON), opts(a, IMAGE), log(a), opts(a, WRITE))
    print(fusion_summary(info, a.output))


def run_evaluate_recon(a) -> int | None:
    from pc4novis.recon.evaluate import evaluate_recon_job, format_recon_table
    print(format_recon_table(evaluate_recon_job(load(a), opts(a, RJ.ReconEvalJob),
                                                opts(a, RECON), weights_path(a), progress=not a.quiet)))


def run_finetune(a) -> int | None:
    from pc4novis.nvs.finetune import finetune_depth
    o = opts(a, NJ.FinetuneOptions)
    info = finetune_depth(weights_path(a), a.images_dir, a.output, o, progress=not a.quiet, log=log(a))
    print(f"photometric error on the photos: {info['photometric_before']:.4f} -> {info['photometric_after']:.4f} "
          f"({info['pairs']} pairs); wrote {info['output']}")


def run_train_depth(a) -> int | None:
    from pc4novis.nvs import train_depth as T
    o = opts(a, NJ.DepthTrainOptions)
    print(T.summary(T.train_depth(weights_path(a), a.data_dir, a.output, o, not a.quiet, log(a))))


def run_train_matte(a) -> int | None:
    from pc4novis.nvs.train_matte import train_matte_job
    c = train_matte_job(opts(a, NJ.MatteTrainOptions), progress=not a.quiet, log=log(a))
    if c:
        print(f"wrote {c['output']} ({c['steps']} steps, {c['images']} cut-outs, {c['objects']} objects, {c['seconds']:.0f} s)")


def run_train_azimuth(a) -> int | None:
    from pc4novis.nvs.azimuth import train_azimuth
    c = train_azimuth(opts(a, NJ.AzimuthTrainOptions), progress=not a.quiet)
    print(f"trained on {c['views']} views of {c['train_objects']} objects in {c['seconds']:.0f} s -> {a.output}")


def run_app(a) -> None:
    app.serve(opts(a, app.AppOptions))


IMPORTERS = importers.importers()  # pc4novis data SOURCE: (help, options, run)
CPU, NO_NET = {"device_flag": False}, {"device_flag": False, "threads": False}  # trainers on the CPU; no network
OUT_FILE, OUT_DIR = (("output", "file"),), (("output", "folder"),)
# name: (help, option dataclasses (spec, only fields), add_common's flags, run, outputs); epilog: the first's EXAMPLES
COMMANDS = {
    "render": Command("render meshes into view folders (RGBA, depth, cameras)", ((NJ.RenderOptions,),),
                      NO_NET, run_render, (("out_dir", "folder"),)),
    "warp": Command("coarse views from ground-truth depth (naive, culled, + symmetry) as a picture",
                    ((NJ.WarpOptions,),), CPU, run_warp, OUT_FILE),
    "train": Command("train depth + completion end to end (resumes from OUT/checkpoint.safetensors)",
                     tuple((c,) for c in config.SECTIONS), NO_NET, run_train, (("out_dir", "folder"),)),
    "evaluate": Command("L1 / SSIM on held-out objects, with input and coarse-view baselines",
                        ((NJ.EvalOptions,),), {}, run_evaluate, (("json", "file"), ("samples", "file"))),
    "reconstruct": Command("one image -> 360-degree views -> fused point cloud (+ mesh)",
                           ((RJ.ReconstructJob,), (RECON,), (IMAGE,), (WRITE,)),
                           NET, run_reconstruct, OUT_DIR),
    "synthesize": Command("one novel view of the object in an image",
                          ((RJ.SynthesizeJob,),
                           (RECON, ("input_azimuth", "input_elevation", "fov", "symmetry", "view_depth")),
                           (IMAGE, ("mask", "matte"))), NET, run_synthesize, (("output", "file"), ("coarse", "file"))),
    "mesh": Command("mesh a point cloud (PLY) and write PLY / OBJ / GLB", ((RJ.MeshingJob,),),
                    NO_NET, run_mesh, OUT_FILE),
    "fuse": Command("several real photos of one object -> one cloud",
                    ((RJ.FuseJob,),
                     (RECON, ("input_azimuth", "input_elevation", "fov", "symmetry", "view_depth", "voxel", "fusion", "carve")),
                     (IMAGE, ("matte", "refine", "force")), (WRITE,)), NET, run_fuse, OUT_DIR),
    "evaluate-recon": Command("Chamfer / F-score of reconstructions of held-out rendered objects",
                              ((RJ.ReconEvalJob,),  # the input azimuths are the renders'
                               (RECON, ("input_elevation", "fov", "symmetry", "align", "view_depth", "voxel", "fusion", "carve")),
                               (IMAGE, ("matte",))),
                              NET, run_evaluate_recon, (("json", "file"),)),
    "finetune-depth": Command("fine-tune only the depth network on unlabelled turntable photos",
                              ((NJ.FinetuneJob,), (NJ.FinetuneOptions,)),
                              {**CPU, "weights": START}, run_finetune, OUT_FILE),
    "train-depth": Command("train only the depth network on the renders' true depth", ((NJ.DepthTrainJob,),
                           (NJ.DepthTrainOptions,)), {"weights": START}, run_train_depth, OUT_FILE),
    "train-azimuth": Command("train the symmetry-plane prior (azimuth mod 180 from the image)",
                             ((NJ.AzimuthTrainOptions,),), CPU, run_train_azimuth, OUT_FILE),
    "train-matte": Command("train the background-removal network on renders pasted on random backgrounds",
                           ((NJ.MatteTrainOptions,),), {}, run_train_matte, OUT_FILE),
    "app": Command("the web app: upload a photo, turn the cloud and mesh in 3D, download them",
                   ((app.AppOptions,),), {}, run_app, (("workdir", "folder"),)),
    **{f"data {n}": Command(h, ((spec,),), NO_NET, run_import, (("out_dir", "folder"),))
       for n, (h, spec, _) in IMPORTERS.items()},
}


def fill_parser(p: argparse.ArgumentParser, name: str) -> None:
    """A subcommand's arguments, from its option dataclasses."""
    c = COMMANDS[name]
    examples = next(spec[0].EXAMPLES for spec in c.options if hasattr(spec[0], "EXAMPLES"))
    p.epilog = "example:\n  " + examples.replace("\n", "\n  ")
    for spec in c.options:
        A.add_options(p, *spec)
    A.add_common(p, **c.common)
    p.set_defaults(func=c.run, command=name)


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The parser; only the subcommand named in ``argv`` gets its arguments (all of them when None)."""
    p = argparse.ArgumentParser(prog="pc4novis", description="Novel views and 3D point clouds from one image.")
    p.add_argument("--version", action="version", version=f"pc4novis {__import__('pc4novis.nvs').nvs.__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)
    p.commands = {}  # name -> its parser, for --config's defaults
    data, words = None, [w for w in argv if not w.startswith("-")][:2] if argv is not None else None
    for name, c in COMMANDS.items():
        group, _, leaf = name.rpartition(" ")  # "data sweethome3d": a subcommand of "data"
        if group and data is None:
            data = sub.add_parser(group, help="obtain training meshes").add_subparsers(dest="source", metavar="SOURCE",
                                                                                      required=True)
        q = (data if group else sub).add_parser(leaf, help=c.help, formatter_class=argparse.RawDescriptionHelpFormatter)
        if words is None or (words and words[:len(name.split())] == name.split()):
            fill_parser(q, name)
            p.commands[name] = q
    return p


def prepare(a) -> None:
    """Fail before any work: unusable output paths, CUDA asked for and absent; then torch's threads."""
    from pc4novis.recon.outputs import check_writable_file, check_writable_folder

    for attr, kind in COMMANDS[a.command].outputs:
        path = getattr(a, attr, None)
        if path:
            (check_writable_folder if kind == "folder" else check_writable_file)(path)
    if getattr(a, "device", None) is not None:
        from pc4novis.nvs.device import resolve_device
        a.device = str(resolve_device(a.device))
    if getattr(a, "threads", None):
        import torch
        torch.set_num_threads(a.threads)


def parse(argv: list[str]) -> argparse.Namespace:
    """The parsed command line; a ``--config`` file's values become the flags' defaults, so flags given win."""
    parser, path = build_parser(argv), A.config_path(argv)
    for name, sub in parser.commands.items() if path else ():
        A.config_defaults(sub, path, [spec[0] for spec in COMMANDS[name].options])
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    try:
        args = parse(argv)
        prepare(args)
        return int(args.func(args) or 0)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader left (``pc4novis evaluate … | head``): stop quietly, as Unix tools do
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the interpreter's own flush at exit cannot raise again
        return 141  # 128 + SIGPIPE
    except Exception as exc:  # no tracebacks for users; PC4NOVIS_DEBUG=1 shows one
        if os.environ.get("PC4NOVIS_DEBUG"):
            raise
        print(f"error: {type(exc).__name__}: {exc} (set PC4NOVIS_DEBUG=1 for details)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
