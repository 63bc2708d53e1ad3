"""One source for options: every API default equals its CLI default, and a registered method is offered everywhere."""

import ast
import inspect
import json
import os
from dataclasses import MISSING, fields

import numpy as np
import pytest

from pc4novis.apps import args as A
from pc4novis.apps.cli import COMMANDS, build_parser, main

# the least each subcommand needs to parse
MINIMAL = {"render": ["m", "o"], "warp": ["f"], "train": [], "evaluate": ["d", "--weights", "w"],
           "reconstruct": ["i", "-o", "o"], "synthesize": ["i", "--azimuth", "90", "-o", "o.png"],
           "mesh": ["c", "-o", "m.ply"], "fuse": ["a", "b", "-o", "o"], "evaluate-recon": ["d"],
           "finetune-depth": ["d", "--azimuth-step", "20", "-o", "w"], "train-azimuth": ["d", "-o", "w"],
           "train-matte": ["d", "-o", "w"], "train-depth": ["d", "-o", "w"], "app": [], "data sweethome3d": ["o"],
           "data quaternius": ["o"], "data ycb": ["o"], "data kenney": ["o"], "data flightgear": ["o"], "data redeclipse": ["o"], "data pybullet-shapes": ["o"], "data sweethome3d-default": ["o"]}


def _required(f) -> bool:
    return f.default is MISSING and f.default_factory is MISSING


@pytest.mark.parametrize("name", list(COMMANDS))
def test_every_api_default_is_the_cli_default(name):
    argv = name.split() + MINIMAL[name]
    a = build_parser(argv).parse_args(argv)
    checked = 0
    for spec in COMMANDS[name].options:
        if callable(spec):
            continue
        cls = spec[0]
        for f in fields(cls):
            if _required(f) or not hasattr(a, f.name):
                continue
            api = f.default if f.default is not MISSING else f.default_factory()
            assert getattr(a, f.name) == api, f"{name} {cls.__name__}.{f.name}: CLI {getattr(a, f.name)!r}, API {api!r}"
            checked += 1
        A.options_from(cls, a, **{f.name: "x" for f in fields(cls) if _required(f) and not hasattr(a, f.name)})
    assert checked > 0


def _same(fn, cls, names: tuple, **given):
    """The keyword defaults of ``fn``'s parameters ``names`` equal the option dataclass's fields of the same names."""
    params = inspect.signature(fn).parameters
    o = cls(**given)
    bad = {p: (params[p].default, getattr(o, p)) for p in names if params[p].default != getattr(o, p)}
    assert not bad, f"{fn.__name__}: (function, options) defaults differ: {bad}"


def test_the_functions_behind_the_options_have_their_defaults():
    from pc4novis.nvs.azimuth import train_azimuth
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir
    from pc4novis.nvs.data.sweethome3d import ImportOptions, import_catalogs
    from pc4novis.nvs.jobs import AzimuthTrainOptions, MatteTrainOptions, RenderOptions
    from pc4novis.nvs.photo.load import load_image
    from pc4novis.nvs.train_matte import TRAINING_FIELDS, train_matte
    from pc4novis.recon.evaluate import evaluate_recon
    from pc4novis.recon.jobs import ImageOptions, ReconEvalJob, ReconOptions
    from pc4novis.recon.pipeline import write_reconstruction

    # train_azimuth takes AzimuthTrainOptions whole; each field it reads (TRAINING_FIELDS) is one of the options'
    from pc4novis.nvs import azimuth
    assert inspect.signature(train_azimuth).parameters["o"].annotation in (AzimuthTrainOptions, "AzimuthTrainOptions")
    assert set(azimuth.TRAINING_FIELDS) <= {f.name for f in fields(AzimuthTrainOptions)}
    # train_matte takes MatteTrainOptions whole; each field it reads (TRAINING_FIELDS) is one of the options'
    assert inspect.signature(train_matte).parameters["o"].annotation in (MatteTrainOptions, "MatteTrainOptions")
    assert set(TRAINING_FIELDS) <= {f.name for f in fields(MatteTrainOptions)}
    _same(import_catalogs, ImportOptions, ("category", "deb"), out_dir="o")
    _same(render_mesh_dir, RenderOptions, ("workers", "overwrite", "limit"), mesh_dir="m", out_dir="o")
    assert RenderOptions("m", "o").settings() == RenderSettings()
    _same(evaluate_recon, ReconEvalJob, ("inputs", "objects", "input_azimuths"), data_dir="d")
    _same(evaluate_recon, ReconOptions, ("input_elevation",))
    # write_reconstruction takes ImageOptions and WriteOptions whole: their defaults are the options' own
    assert {"photo", "write"} <= set(inspect.signature(write_reconstruction).parameters)
    _same(load_image, ImageOptions, ("fill", "matte", "mask"))


def test_a_registered_fusion_method_runs_through_reconstruct_and_fuse(tiny_weights, input_png, tmp_path, monkeypatch):
    """docs/architecture.md's example: one function plus one registry line, and both commands offer it."""
    import open3d as o3d

    from pc4novis.recon import fusion

    seen = []

    def first_points(f: fusion.FusionInput, voxel: float) -> o3d.geometry.PointCloud:
        seen.append(len(f.images))
        cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(f.points.points[:50]))
        cloud.colors = o3d.utility.Vector3dVector(f.points.colors[:50])
        return cloud

    monkeypatch.setitem(fusion.FUSION_METHODS, "first-points", first_points)
    assert main(["reconstruct", input_png, "-o", str(tmp_path / "r"), "--fusion", "first-points", "--views", "4",
                 "--weights", tiny_weights, "--quiet"]) == 0
    info = json.load(open(tmp_path / "r" / "recon.json"))
    assert info["options"]["fusion"] == "first-points" and info["points"] == 50 and seen == [4]
    (tmp_path / "p.json").write_text(json.dumps([{"azimuth": 40, "elevation": 10}, {"azimuth": 100, "elevation": 10}]))
    assert main(["fuse", input_png, input_png, "-o", str(tmp_path / "f"), "--poses", str(tmp_path / "p.json"),
                 "--fusion", "first-points", "--weights", tiny_weights, "--quiet"]) == 0
    # the first photo's 18-view reconstruction, then the 2 photos + its 12 generated views farther than 30 degrees
    # from both photos (azimuths 40 and 100; recon.multiview.with_generated_views)
    assert seen == [4, 18, 14]
    cloud = o3d.io.read_point_cloud(str(tmp_path / "f" / "cloud.ply"))
    assert len(cloud.points) == 50 and np.isfinite(np.asarray(cloud.points)).all()
    monkeypatch.delitem(fusion.FUSION_METHODS, "first-points")
    with pytest.raises(SystemExit):  # not registered: argparse refuses it (exit 2)
        main(["reconstruct", input_png, "-o", str(tmp_path / "x"), "--fusion", "first-points"])
    assert not os.path.exists(tmp_path / "x")


def test_parsing_imports_no_heavy_library():
    """A bad flag fails before torch or Open3D is imported (the option dataclasses are light; registries lazy)."""
    import subprocess
    import sys

    code = ("import sys\nfrom pc4novis.apps.cli import main\ntry:\n    main(['reconstruct', 'x', '-o', 'y', "
            "'--voxel', '0'])\nexcept SystemExit as e:\n    print(e.code, 'torch' in sys.modules, 'open3d' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.stdout.split() == ["2", "False", "False"], (r.stdout, r.stderr[-300:])


def test_train_depth_takes_its_seed_from_the_command_line():
    from pc4novis.nvs.jobs import DepthTrainOptions

    argv = ["train-depth", "d", "-o", "w", "--seed", "7"]
    assert A.options_from(DepthTrainOptions, build_parser(argv).parse_args(argv)).seed == 7
    with pytest.raises(SystemExit):  # argparse's one-line error, exit 2
        argv = ["train-depth", "d", "-o", "w", "--seed", "-1"]
        build_parser(argv).parse_args(argv)


# ------------------------------------------------------------------ no option renamed on its way (issue 60)
def _option_classes() -> dict:
    """Name -> class of every option dataclass a command is made from."""
    out = {}
    for c in COMMANDS.values():
        for spec in c.options:
            if not callable(spec):
                out[spec[0].__name__] = spec[0]
    return out


def test_every_flag_is_its_field_name():
    """--field-name, or --no-field-name for a switch that is on by default; another spelling only as an alias."""
    bad, seen = [], 0
    for cls in _option_classes().values():
        for f in fields(cls):
            m = f.metadata
            if not m or not m["cli"] or m["positional"]:
                continue
            name = "--" + f.name.replace("_", "-")
            want = "--no-" + name[2:] if f.default is True and m["parse"] is None and not m["action"] else name
            seen += 1
            if (m["flag"] or name) != want:
                bad.append(f"{cls.__name__}.{f.name}: {m['flag']} (want {want})")
    assert seen > 100 and not bad, bad


THEIRS = {"queue", "OneCycleLR"}  # other libraries' functions: gradio's Blocks.queue(max_size=), torch's OneCycleLR(total_steps=)


def renamed_options(source: str, classes: dict) -> list[str]:
    """``f(a=o.b)`` with ``o`` an option object (a parameter annotated with one of ``classes``, or a name assigned
    from one: ``opts(a, C)``, ``C(...)``, ``replace(o, ...)``, ``o or C()``) and ``a != b``: an option renamed."""
    def cls_of(node, bound):
        if isinstance(node, ast.Name) and node.id in bound:
            return bound[node.id]
        if isinstance(node, ast.BoolOp):
            return next((c for v in node.values if (c := cls_of(v, bound))), None)
        if isinstance(node, ast.Call):
            names = [a.id if isinstance(a, ast.Name) else getattr(a, "attr", None) for a in [node.func, *node.args]]
            if isinstance(node.func, ast.Name) and node.func.id == "replace" and node.args:
                return cls_of(node.args[0], bound)
            return next((classes[n] for n in names if n in classes), None)
        return None

    def ann(a):
        return a.annotation and ast.unparse(a.annotation).split("|")[0].strip().split(".")[-1]

    out = []
    for fn in (n for n in ast.walk(ast.parse(source)) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))):
        args = fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs
        bound = {a.arg: classes[ann(a)] for a in args if ann(a) in classes}
        for n in ast.walk(fn):
            if isinstance(n, ast.Assign) and len(n.targets) == 1 and isinstance(n.targets[0], ast.Name):
                if (c := cls_of(n.value, bound)) is not None:
                    bound[n.targets[0].id] = c
        for n in (n for n in ast.walk(fn) if isinstance(n, ast.Call)):
            for kw in n.keywords:
                v = kw.value.values[0] if isinstance(kw.value, ast.BoolOp) else kw.value
                if kw.arg and getattr(n.func, "attr", None) not in THEIRS and isinstance(v, ast.Attribute) and isinstance(v.value, ast.Name) and v.value.id in bound \
                        and v.attr in {f.name for f in fields(bound[v.value.id])} and kw.arg != v.attr:
                    out.append(f"{fn.name}:{n.lineno} {kw.arg}={v.value.id}.{v.attr}")
    return out


def test_no_option_is_renamed_between_the_cli_and_the_function_that_uses_it():
    classes = _option_classes()
    probe = "def run(o: ReconOptions, a):\n    x = opts(a, ImageOptions)\n    f(src_azimuth=o.input_azimuth, " \
            "mask=x.mask, fov=o.fov)\n    g(fmt=x.matte or 'auto')"
    assert renamed_options(probe, classes) == ["run:3 src_azimuth=o.input_azimuth", "run:4 fmt=x.matte"]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    bad, files = [], 0
    for pkg in ("nvs", "recon", "apps"):
        for d, _, names in os.walk(os.path.join(root, pkg)):
            for name in (n for n in names if n.endswith(".py")):
                files += 1
                path = os.path.join(d, name)
                bad += [f"{os.path.relpath(path, root)} {r}" for r in renamed_options(open(path).read(), classes)]
    assert files > 50 and not bad, bad


# ------------------------------------------------------------------ one configuration system: YAML into the options
def test_a_yaml_file_gives_any_commands_options_and_the_flags_given_win(tmp_path):
    from pc4novis.apps.cli import parse
    from pc4novis.nvs.config import SECTIONS, Config
    from pc4novis.nvs.jobs import DepthTrainOptions

    y = tmp_path / "d.yaml"
    y.write_text("steps: 7\nlr: 0.001\nextra_shapes: [a, b]\n")
    o = A.options_from(DepthTrainOptions, parse(["train-depth", "d", "-o", "w", "--config", str(y), "--steps", "9"]))
    assert (o.steps, o.lr, o.extra_shapes) == (9, 0.001, ("a", "b"))
    y.write_text("output: out/r\nviews: 6\nmesh: poisson\n")  # a required flag, from the file
    a = parse(["reconstruct", "i.png", "--config", str(y)])
    assert (a.output, a.views, a.mesh) == ("out/r", 6, "poisson")
    # train: the same sections as configs/*.yaml, the same flags as any other command's; the old ablation names work
    y.write_text("data: {root: r}\nloss: {perceptual: false}\ntrain: {steps: 5, out_dir: o}\n")
    a = parse(["train", "--config", str(y), "--no-ls", "--steps", "3"])
    cfg = Config(**{c.SECTION: A.options_from(c, a) for c in SECTIONS})
    assert (cfg.data.root, cfg.train.steps, cfg.train.out_dir, cfg.loss.lsgan, cfg.loss.perceptual) == \
        ("r", 3, "o", False, False)


@pytest.mark.parametrize("text,msg", [
    ("steps: -1\n", "config key steps: expected a positive integer"),  # the flag's own check
    ("stepz: 3\n", "unknown config key stepz"),
    ("data_dir: d\n", "config key data_dir: an argument, given on the command line"),
    ("lr: fast\n", "config key lr: expected a number"),
    ("- 1\n", "expected a mapping"),
])
def test_a_bad_yaml_value_is_refused_like_the_flag(tmp_path, text, msg, capsys):
    y = tmp_path / "d.yaml"
    y.write_text(text)
    assert main(["train-depth", "d", "-o", str(tmp_path / "w"), "--config", str(y)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and msg in err[0], err
