"""Typed configs (dataclasses) with strict YAML / dict loading.

A config file is YAML with up to four sections (data, model, loss, train);
unknown keys and wrong types are errors that name the key.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field
from typing import ClassVar

from . import options as O
from .errors import UserError


@dataclass
class ModelConfig:
    image_size: int = 64
    depth_channels: tuple = (16, 32, 64, 128)
    depth_blocks: int = 2  # residual blocks per depth-encoder stage (``train-depth --depth-blocks`` grows them)
    completion_channels: tuple = (32, 64, 128, 192)
    disc_channels: tuple = (32, 64, 128)
    theta_dim: int = 64
    min_depth: float = 1.5
    max_depth: float = 4.5
    ic: bool = True  # bottleneck inter-connection: depth features + theta embedding (Table 1b "IC")
    symmetry: bool = True  # mirror the cloud across x = 0 (Table 1b "Sym")
    cull: bool = True  # occlusion removal by normals
    rgbd: bool = False  # RGB-D completion: coarse depth in, target depth + silhouette out (not in the paper)
    # at inference (eval mode) the depth is averaged with that of the left-right mirrored image, flipped back
    # (exact: the mirror image is the view of the mirrored object); not in the paper; training is unchanged
    depth_flip_average: bool = True
    # the same for each generated view (eval mode, with depth_flip_average): the completion of the mirrored
    # problem (flipped coarse view, the mirrored image's features, F theta F), flipped back and averaged
    completion_flip_average: bool = True


@dataclass
class LossConfig:
    w_adv: float = 1.0  # w1
    w_gen: float = 100.0  # w2
    w_perc: float = 100.0  # w3
    w_depth: float = 1.0
    w_smooth: float = 1e-3  # w_d
    alpha: float = 0.85
    lsgan: bool = True  # "LS": LSGAN, else DCGAN (BCE)
    perceptual: bool = True  # "PL"
    ssim: bool = True  # "SL": the [1 - SSIM] term of eq. 7
    vgg_weights: str = ""  # local VGG16 weights for the VGG half of eq. 8 (none can be downloaded)
    # Depth labels: "none" = the paper's self-supervised depth only (eq. 11, weight w_depth); "true-depth" adds
    # a loss on the renders' true depth (L1 on inverse depth + multi-scale gradient matching on log depth).
    # Both can be combined: w_depth > 0 keeps the photometric term.
    depth_supervision: str = "none"
    w_true_depth: float = 10.0
    w_depth_grad: float = 0.5  # the gradient term's weight inside the true-depth loss
    # RGB-D completion (model.rgbd): the target view's true depth and silhouette supervise its depth and alpha
    w_target_depth: float = 100.0
    w_alpha: float = 10.0


@dataclass
class DataConfig:
    root: str = ""
    pair_mode: str = "same-elevation"
    test_fraction: float = 0.2
    split_seed: int = 0
    objects: list = field(default_factory=list)  # train objects; empty = the split's train part
    background: float = 1.0
    num_workers: int = 0
    mirror: float = 0.0  # probability of mirroring a training pair (exact geometry, nvs.data.augment)
    hue: float = 0.0  # max hue rotation in degrees, both views alike
    # more render roots (e.g. `pc4novis render --stretch S --copies N`): their folders made from the training
    # objects' meshes join the pairs; copies of held-out meshes stay out (nvs.data.dataset.copies_in)
    extra_roots: list = field(default_factory=list)
    # render roots of new shapes (e.g. scripts/make_shapes.py's procedural furniture): every object joins the
    # pairs; a root holding an object of the training root's split is refused (nvs.data.dataset.new_shapes_in)
    extra_shapes: list = field(default_factory=list)


@dataclass
class TrainConfig:
    out_dir: str = "runs/default"
    steps: int = 1000
    batch_size: int = 8
    lr: float = 2e-4
    lr_disc: float = 2e-4
    beta1: float = 0.5
    seed: int = 0
    log_every: int = 10
    checkpoint_every: int = 100
    device: str = "auto"
    threads: int = 0  # torch CPU threads (0 = default)
    init_weights: str = ""  # start the generator from these safetensors weights (fine-tuning); ignored on resume
    max_minutes: float = 0.0  # stop (with a checkpoint) after this much wall clock; 0 = no limit. Run again to go on
    # train the completion network (and the discriminator) only: the depth network is kept as it is and runs as at
    # inference (eval mode, flip average), so the coarse views are those `reconstruct` makes
    freeze_depth: bool = False


@dataclass
class Config:
    data: DataConfig = field(default_factory=DataConfig)
    model: ModelConfig = field(default_factory=ModelConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    train: TrainConfig = field(default_factory=TrainConfig)


def _coerce(name: str, value, typ):
    origin = typing.get_origin(typ) or typ
    if typ is bool or origin is bool:
        if isinstance(value, bool):
            return value
        raise UserError(f"config key {name}: expected true/false, got {value!r}")
    if origin is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        raise UserError(f"config key {name}: expected an integer, got {value!r}")
    if origin is float:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
        raise UserError(f"config key {name}: expected a number, got {value!r}")
    if origin is str:
        if isinstance(value, str):
            return value
        raise UserError(f"config key {name}: expected a string, got {value!r}")
    if origin in (tuple, list):
        if isinstance(value, (list, tuple)):
            return origin(value)
        raise UserError(f"config key {name}: expected a list, got {value!r}")
    return value


# switches measured and removed (docs/experiment-log.md): older cards and configs that hold them off still load
RETIRED = {"model.colour_code": (False,)}


def _fill(obj, values: dict, prefix: str):
    if not isinstance(values, dict):
        raise UserError(f"config section {prefix.rstrip('.') or 'top'}: expected a mapping, got {values!r}")
    hints = typing.get_type_hints(type(obj))
    names = {f.name for f in dataclasses.fields(obj)}
    for k, v in values.items():
        if RETIRED.get(prefix + k, ()) == (v,):  # a measured and removed switch, in its off position: as before
            continue
        if k not in names:
            raise UserError(f"unknown config key {prefix}{k} (known: {', '.join(sorted(names))})")
        cur = getattr(obj, k)
        if dataclasses.is_dataclass(cur):
            _fill(cur, v, f"{prefix}{k}.")
        else:
            setattr(obj, k, _coerce(prefix + k, v, hints[k]))
    return obj


DEPTH_SUPERVISION = ("none", "true-depth")


def config_from_dict(d: dict) -> Config:
    cfg = _fill(Config(), d or {}, "")
    if cfg.loss.depth_supervision not in DEPTH_SUPERVISION:
        raise UserError(f"config key loss.depth_supervision: expected one of {', '.join(DEPTH_SUPERVISION)}, "
                        f"got {cfg.loss.depth_supervision!r}")
    return cfg


def load_config(path: str) -> Config:
    import yaml

    try:
        with open(path) as f:
            d = yaml.safe_load(f)
    except OSError as exc:
        raise UserError(f"cannot read config {path}: {exc.strerror}")
    except yaml.YAMLError as exc:
        raise UserError(f"config {path} is not valid YAML: {str(exc).splitlines()[0]}")
    return config_from_dict(d or {})


def to_dict(cfg) -> dict:
    return dataclasses.asdict(cfg)


def model_config_from_dict(d: dict) -> ModelConfig:
    return _fill(ModelConfig(), d, "model.")


# (flag's field, config section, key) of the ablation switches of paper Table 1b: each turns a part off
ABLATIONS = (("no_ls", "loss", "lsgan"), ("no_pl", "loss", "perceptual"), ("no_sym", "model", "symmetry"),
             ("no_ic", "model", "ic"), ("no_sl", "loss", "ssim"))


@dataclass
class TrainOverrides:
    """``pc4novis train``: a YAML config (or the defaults) with these changes; None keeps the config's value."""

    EXAMPLES: ClassVar[str] = ('pc4novis train --config configs/chairs64.yaml\n'
                               'torchrun --nproc_per_node 2 -m pc4novis.apps.cli train --config configs/chairs64.yaml')

    config: str | None = O.option(None, "YAML with sections data / model / loss / train (see configs/)")
    data: str | None = O.option(None, "render folder root (data.root)")
    out: str | None = O.option(None, "run folder (train.out_dir): checkpoint, log.csv, model.safetensors")
    steps: int | None = O.option(None, "", parse=O.positive_int)
    batch_size: int | None = O.option(None, "", parse=O.positive_int)
    image_size: int | None = O.option(None, "", parse=O.positive_int)
    seed: int | None = O.option(None, "", parse=int)
    vgg_weights: str | None = O.option(None, "local VGG16 weights (safetensors or state dict) for eq. 8")
    no_ls: bool = O.option(False, "ablation: DCGAN loss instead of LSGAN")
    no_pl: bool = O.option(False, "ablation: no perceptual loss")
    no_sym: bool = O.option(False, "ablation: no symmetry")
    no_ic: bool = O.option(False, "ablation: no bottleneck inter-connection")
    no_sl: bool = O.option(False, "ablation: no SSIM term in the generator loss")
    device: str | None = O.option(None, cli=False)  # --device / --threads: the shell's common flags
    threads: int | None = O.option(None, cli=False)

    def configure(self) -> Config:
        """The run's config: the file's (or the defaults), then every override that is set."""
        import os

        cfg = load_config(self.config) if self.config else Config()
        for value, section, key in ((self.data, "data", "root"), (self.out, "train", "out_dir"),
                                    (self.steps, "train", "steps"), (self.batch_size, "train", "batch_size"),
                                    (self.device, "train", "device"), (self.seed, "train", "seed"),
                                    (self.threads, "train", "threads"), (self.image_size, "model", "image_size"),
                                    (self.vgg_weights, "loss", "vgg_weights")):
            if value is not None and value != "":
                setattr(getattr(cfg, section), key, value)
        for name, section, key in ABLATIONS:
            if getattr(self, name):
                setattr(getattr(cfg, section), key, False)
        if self.vgg_weights and not os.path.isfile(self.vgg_weights):
            raise UserError(f"VGG weights not found: {self.vgg_weights}")
        return cfg
