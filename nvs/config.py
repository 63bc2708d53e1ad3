"""``pc4novis train``'s config: four option dataclasses (data, model, loss, train), the same kind as every other
command's (``nvs.options``): each field is a flag of ``train`` and a key of its section in a YAML file
(``--config configs/chairs64.yaml``; flags given win). Unknown keys and wrong values are errors naming the key.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import ClassVar

from . import options as O


@dataclass
class ModelConfig:
    SECTION: ClassVar[str] = "model"
    # switches measured and removed (docs/experiment-log.md): older cards and configs that hold them off still load
    RETIRED: ClassVar[dict] = {"colour_code": (False,)}

    image_size: int = O.option(64, "image side in pixels (the renders' --size)", parse=O.positive_int)
    depth_channels: tuple = O.option((16, 32, 64, 128), "depth encoder widths", parse=O.counts)
    depth_blocks: int = O.option(2, "residual blocks per depth-encoder stage", parse=O.positive_int)
    completion_channels: tuple = O.option((32, 64, 128, 192), "completion hourglass widths", parse=O.counts)
    disc_channels: tuple = O.option((32, 64, 128), "discriminator widths", parse=O.counts)
    theta_dim: int = O.option(64, "size of the transformation's embedding", parse=O.positive_int)
    min_depth: float = O.option(1.5, "nearest depth the depth net predicts", parse=O.positive)
    max_depth: float = O.option(4.5, "farthest depth the depth net predicts", parse=O.positive)
    ic: bool = O.option(True, "ablation: no bottleneck inter-connection (depth features + theta; paper Table 1b "
                              "IC)", flag="--no-ic")
    symmetry: bool = O.option(True, "ablation: no left-right mirror of the cloud (Table 1b Sym)",
                              flag="--no-symmetry", short="--no-sym")
    cull: bool = O.option(True, "no occlusion removal by normals", flag="--no-cull")
    rgbd: bool = O.option(False, "RGB-D completion: coarse depth in, target depth + silhouette out (not in the "
                                 "paper)")
    # eval mode only (training is unchanged): exact, since the mirror image is the view of the mirrored object
    depth_flip_average: bool = O.option(True, "no averaging of the depth with the mirrored image's at inference",
                                        flag="--no-depth-flip-average")
    completion_flip_average: bool = O.option(True, "no averaging of each generated view with its mirrored "
                                                   "problem's at inference", flag="--no-completion-flip-average")


DEPTH_SUPERVISION = ("none", "true-depth")


@dataclass
class LossConfig:
    SECTION: ClassVar[str] = "loss"

    w_adv: float = O.option(1.0, "adversarial weight (paper w1)", parse=O.non_negative)
    w_gen: float = O.option(100.0, "SSIM + L1 weight (w2)", parse=O.non_negative)
    w_perc: float = O.option(100.0, "perceptual weight (w3)", parse=O.non_negative)
    w_depth: float = O.option(1.0, "photometric depth weight (eq. 11)", parse=O.non_negative)
    w_smooth: float = O.option(1e-3, "depth smoothness weight (w_d)", parse=O.non_negative)
    alpha: float = O.option(0.85, "SSIM share of the photometric loss", parse=O.probability)
    lsgan: bool = O.option(True, "ablation: DCGAN (BCE) loss instead of LSGAN (Table 1b LS)", flag="--no-lsgan",
                           short="--no-ls")
    perceptual: bool = O.option(True, "ablation: no perceptual loss (Table 1b PL)", flag="--no-perceptual",
                                short="--no-pl")
    ssim: bool = O.option(True, "ablation: no [1 - SSIM] term in the generator loss (Table 1b SL)",
                          short="--no-sl", flag="--no-ssim")
    vgg_weights: str = O.option("", "local VGG16 weights (safetensors or state dict) for the VGG half of eq. 8 "
                                    "(none can be downloaded)")
    # none: the paper's self-supervised depth only; true-depth adds L1 on inverse depth + gradient matching on
    # log depth from the renders (w_depth > 0 keeps the photometric term too)
    depth_supervision: str = O.option("none", "depth labels", choices=DEPTH_SUPERVISION)
    w_true_depth: float = O.option(10.0, "true-depth loss weight", parse=O.non_negative)
    w_depth_grad: float = O.option(0.5, "gradient term's weight inside the true-depth loss", parse=O.non_negative)
    w_target_depth: float = O.option(100.0, "RGB-D: target depth weight", parse=O.non_negative)
    w_alpha: float = O.option(10.0, "RGB-D: target silhouette weight", parse=O.non_negative)


@dataclass
class DataConfig:
    SECTION: ClassVar[str] = "data"

    root: str = O.option("", "render folder root", short="--data")
    pair_mode: str = O.option("same-elevation", "which view pairs train",
                              choices=("same-elevation", "cross-elevation", "all"))
    test_fraction: float = O.option(0.2, "share of objects held out", parse=O.probability)
    split_seed: int = O.option(0, "seed of the held-out split", parse=int)
    objects: tuple = O.option((), "train objects, comma-separated (default: the split's train part)",
                              parse=O.paths)
    background: float = O.option(1.0, "grey level behind the renders", parse=O.probability)
    num_workers: int = O.option(0, "data loader processes", parse=O.non_negative_int)
    mirror: float = O.option(0.0, "probability of mirroring a pair (exact geometry)", parse=O.probability)
    hue: float = O.option(0.0, "max hue rotation in degrees, both views alike", parse=O.non_negative)
    # their folders made from the training objects' meshes join the pairs; copies of held-out meshes stay out
    extra_roots: tuple = O.option((), "more render roots (e.g. render --stretch S --copies N), comma-separated",
                                  parse=O.paths)
    # a root holding an object of the training root's split is refused (nvs.data.dataset.new_shapes_in)
    extra_shapes: tuple = O.option((), "render roots of new shapes, every object used, comma-separated",
                                   parse=O.paths)
    # each keeps its own seeded held-out part out (nvs.data.dataset.source_training_in)
    sources: tuple = O.option((), "render roots of other mesh sources (pc4novis data SOURCE, rendered), comma-"
                                  "separated: each root's training split (its held-out objects stay out)",
                              parse=O.paths)


@dataclass
class TrainConfig:
    SECTION: ClassVar[str] = "train"
    EXAMPLES: ClassVar[str] = ('pc4novis train --config configs/chairs64.yaml --steps 2000\n'
                               'torchrun --nproc_per_node 2 -m pc4novis.apps.cli train --config configs/chairs64.yaml')

    out_dir: str = O.option("runs/default", "run folder: checkpoint, log.csv, model.safetensors", short="-o")
    steps: int = O.option(1000, "", parse=O.positive_int)
    batch_size: int = O.option(8, "", parse=O.positive_int)
    lr: float = O.option(2e-4, "generator learning rate", parse=O.positive)
    lr_disc: float = O.option(2e-4, "discriminator learning rate", parse=O.positive)
    beta1: float = O.option(0.5, "Adam beta1", parse=O.probability)
    seed: int = O.option(0, "", parse=int)
    log_every: int = O.option(10, "steps between log rows", parse=O.positive_int)
    checkpoint_every: int = O.option(100, "steps between checkpoints", parse=O.positive_int)
    device: str = O.option("auto", "auto (CUDA when there is one, else the CPU) | cpu | cuda | cuda:N",
                           parse=O.device)
    threads: int = O.option(0, "torch CPU threads (0: torch's default)", parse=O.non_negative_int)
    init_weights: str = O.option("", "start the generator from these weights (fine-tuning); ignored on resume")
    max_minutes: float = O.option(0.0, "stop with a checkpoint after this much wall clock (0: no limit); run "
                                       "again to go on", parse=O.non_negative)
    # the depth network then runs as at inference (eval mode, flip average): the coarse views reconstruct makes
    freeze_depth: bool = O.option(False, "train the completion network (and discriminator) only")


SECTIONS = (DataConfig, ModelConfig, LossConfig, TrainConfig)


@dataclass
class Config:
    data: DataConfig = field(default_factory=DataConfig)
    model: ModelConfig = field(default_factory=ModelConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    train: TrainConfig = field(default_factory=TrainConfig)


def config_from_dict(d: dict) -> Config:
    """A run's config from a mapping with sections data / model / loss / train (a YAML file's, a checkpoint's)."""
    values = O.values_from_mapping(SECTIONS, d or {})
    return Config(**{c.SECTION: c(**values[c]) for c in SECTIONS})


def load_config(path: str) -> Config:
    return config_from_dict(O.read_yaml(path))


def to_dict(cfg) -> dict:
    return dataclasses.asdict(cfg)


def model_config_from_dict(d: dict) -> ModelConfig:
    return ModelConfig(**O.values_from_mapping((ModelConfig,), {"model": d})[ModelConfig])
