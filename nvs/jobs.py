"""What each model-side command is asked to do: its option dataclasses, light to import.

Every field is an ``nvs.options.option``: the flags, defaults and help of ``pc4novis render``, ``warp``,
``evaluate``, ``finetune-depth``, ``train-azimuth`` and ``train-matte`` are made from these (``apps/args.py``),
and the Python API takes the same objects. No torch here, so a bad flag fails at once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from . import options as O
from .conventions import DEFAULT_DISTANCE, DEFAULT_FOV_DEG, PAPER_AZIMUTHS, PAPER_ELEVATIONS
from .errors import UserError


@dataclass
class RenderSettings:
    size: int = 256
    azimuths: tuple = PAPER_AZIMUTHS
    elevations: tuple = PAPER_ELEVATIONS
    fov_deg: float = DEFAULT_FOV_DEG
    distance: float = DEFAULT_DISTANCE
    up: str = "y"
    front: str = "+z"
    threads: int = 0
    samples: int = 1  # 2: 2x2 anti-aliased colour and alpha, about 4x the ray casting
    stretch: float = 0.0  # shape augmentation: each axis scaled by exp(U(-stretch, stretch)) (nvs.data.mesh.stretched)
    copies: int = 0  # with stretch: this many stretched copies of each mesh (ID~s1 ...) instead of the mesh itself
    repaint: bool = False  # the copies also get new random albedos (appearance augmentation, nvs.data.mesh.repainted)


@dataclass
class RenderOptions:
    """``pc4novis render``: every mesh of a folder into render folders (RGBA, depth, cameras.json)."""

    EXAMPLES: ClassVar[str] = ('pc4novis render examples/meshes out/renders --size 128 --workers 2\n'
                               '(one folder per mesh with rgba_NNN.png, depth_NNN.png, cameras.json; see docs/data.md)')

    mesh_dir: str = O.option(help="folder of OBJ/GLB/PLY meshes (recursively), or a 'pc4novis data' folder",
                             positional=True)
    out_dir: str = O.option(help="output folder; one sub-folder per object", positional=True)
    size: int = O.option(256, "image size in pixels (8..4096)", parse=O.positive_int)
    azimuths: int = O.option(18, "number of azimuths evenly over 360 degrees (18: 0, 20, ..., 340)",
                             parse=O.positive_int)
    azimuth_list: tuple | None = O.option(None, "explicit azimuths in degrees, e.g. 0,40", parse=O.angles)
    elevations: tuple = O.option((0.0, 10.0, 20.0), "degrees", parse=O.elevations)
    fov: float = O.option(DEFAULT_FOV_DEG, "vertical field of view in degrees", parse=O.fov)
    distance: float = O.option(DEFAULT_DISTANCE, "camera distance in object units", parse=O.positive)
    up: str = O.option("y", "up axis of meshes without a manifest", choices=("y", "z", "-y"))
    front: str = O.option("+z", "front axis of meshes without a manifest (refined by the detected mirror plane)",
                          choices=("+z", "-z", "+x", "-x"))
    samples: int = O.option(1, "rays per pixel side for colour and alpha (2 = 2x2 anti-aliasing, ~4x slower)",
                            parse=O.positive_int)
    workers: int = O.option(1, "parallel processes", parse=O.positive_int)
    limit: int | None = O.option(None, "render only the first N meshes", parse=O.positive_int)
    overwrite: bool = O.option(False, "re-render objects already rendered")
    stretch: float = O.option(0.0, "shape augmentation for training data: each axis of the canonical mesh scaled "
                                   "by exp(U(-S, S)), seeded by the object and copy (needs --copies)",
                              parse=O.stretch)
    copies: int = O.option(0, "render this many stretched copies of each mesh, named ID~s1 ... ID~sN, instead of "
                              "the mesh itself (needs --stretch or --repaint)", parse=O.int_in(0, 100))
    repaint: bool = O.option(False, "appearance augmentation for training data: each copy's materials get new "
                                    "random colours or procedural textures (needs --copies)")

    def settings(self) -> RenderSettings:
        """The ``RenderSettings`` of these options."""
        if not 8 <= self.size <= 4096:
            raise UserError(f"--size must be in 8..4096, got {self.size}")
        az = self.azimuth_list or tuple(i * 360.0 / self.azimuths for i in range(self.azimuths))
        if (self.stretch > 0 or self.repaint) != (self.copies > 0):
            raise UserError("--copies goes with --stretch and/or --repaint (e.g. --stretch 0.3 --copies 2)")
        return RenderSettings(size=self.size, azimuths=tuple(float(a) for a in az), elevations=self.elevations,
                              fov_deg=self.fov, distance=self.distance, up=self.up, front=self.front,
                              samples=self.samples, stretch=self.stretch, copies=self.copies,
                              repaint=self.repaint)


@dataclass
class WarpOptions:
    """``pc4novis warp``: the coarse views of one rendered view seen from another, from ground-truth depth."""

    EXAMPLES: ClassVar[str] = 'pc4novis warp out/demo/Scopia__smart-car --source-azimuth 0 --target-azimuth 60 -o coarse.png'

    render_folder: str = O.option(help="one object's render folder (with cameras.json)", positional=True)
    source_azimuth: float = O.option(0.0, "", parse=O.angle)
    target_azimuth: float = O.option(60.0, "", parse=O.angle)
    elevation: float = O.option(0.0, "source elevation (and the target's by default)", parse=O.elevation)
    target_elevation: float | None = O.option(None, "", parse=O.elevation)
    output: str = O.option("coarse.png", "", short="-o")


PROTOCOLS = ("same-elevation", "cross-elevation")


@dataclass
class EvalOptions:
    """``pc4novis evaluate``: L1 / SSIM of novel views of held-out objects, with the input-image and coarse-view
    baselines on the same pairs (paper Table 2 / 3)."""

    EXAMPLES: ClassVar[str] = ('pc4novis evaluate data/r64-chairs --weights weights/chairs64-cpu.safetensors --protocol same-elevation --inputs 1,2,4,8 --json eval.json')

    data_dir: str = O.option(help="render folder root (its test split is evaluated)", positional=True)
    weights: str = O.option(help="model .safetensors (with its .json card)")
    protocol: str = O.option("same-elevation", "", choices=PROTOCOLS)
    inputs: tuple = O.option((1,), "input views merged before projecting, e.g. 1,2,4,8 (paper Table 3)",
                             parse=O.counts)
    objects: str = O.option("test", "test (the split's held-out objects), all, or ID,ID,...")
    max_pairs: int | None = O.option(None, "seeded subset of pairs per object", parse=O.positive_int)
    batch_size: int = O.option(32, "", parse=O.positive_int)
    seed: int = O.option(0, "", parse=int)
    json: str | None = O.option(None, "write the metrics here")
    samples: str | None = O.option(None, "PNG of input | coarse | final | target for a few pairs")
    gt_depth: bool = O.option(False, "coarse views from the rendered depth (diagnostic)")
    record: bool = O.option(False, "also write the metrics into the weights' model card")
    device: str = O.option("auto", cli=False)  # the shell's common --device


@dataclass
class FinetuneOptions:
    """``pc4novis finetune-depth``: the depth network fine-tuned on unlabelled turntable photos (paper 4.4)."""

    azimuth_step: float = O.option(help="degrees between consecutive images (negative: clockwise)", parse=O.angle)
    elevation: float = O.option(10.0, "camera elevation of the photos, degrees", parse=O.elevation)
    fov: float = O.option(40.0, "vertical field of view of the photos, degrees", parse=O.fov)
    steps: int = O.option(300, "", parse=O.positive_int)
    batch_size: int = O.option(8, "", parse=O.positive_int)
    lr: float = O.option(1e-4, "", parse=O.positive)
    w_smooth: float = O.option(1e-3, cli=False)
    alpha: float = O.option(0.85, cli=False)
    seed: int = O.option(0, cli=False)
    checkpoint_every: int = O.option(50, cli=False)
    threads: int | None = O.option(None, cli=False)  # the shell's common --threads
    wrap: bool | None = O.option(None, cli=False)  # is the last image next to the first? default: when the steps cover 360


@dataclass
class FinetuneJob:
    """The files of ``pc4novis finetune-depth``: photos in, new weights out."""

    EXAMPLES: ClassVar[str] = ('pc4novis finetune-depth photos/mug --azimuth-step 20 --elevation 15 -o weights/mug.safetensors\n'
                               '(consecutive images DEG apart; one object per sub-folder or the folder itself; optional masks in masks/NAME.png)')

    images_dir: str = O.option(help="consecutive photos DEG apart; one object per sub-folder or the folder itself; "
                                    "optional masks in masks/NAME.png", positional=True)
    output: str = O.option(help="new weights (.safetensors, with its .json card)", short="-o")


@dataclass
class DepthTrainOptions:
    """``pc4novis train-depth``: only the depth network, on the renders' true depth (``nvs.train_depth``)."""

    steps: int = O.option(6000, "", parse=O.positive_int)
    batch_size: int = O.option(32, "views per step", parse=O.positive_int)
    lr: float = O.option(1e-4, "start learning rate (cosine decay to a tenth)", parse=O.positive)
    w_grad: float = O.option(0.5, "weight of the gradient-matching term in the true-depth loss", parse=O.non_negative)
    mirror: float = O.option(0.5, "probability of a left-right flip of a view", parse=O.probability)
    hue: float = O.option(30.0, "largest hue rotation, degrees", parse=O.non_negative)
    roll: float = O.option(0.0, "half the views turned about the optical axis by up to this many degrees (a "
                                "camera roll: their depth stays exact; 0: off)", parse=O.non_negative)
    union: float = O.option(0.0, "share of the views composited by depth with another object's view of the same "
                                 "elevation (the two objects' union: its depth is exact; 0: off)",
                            parse=O.probability)
    max_minutes: float = O.option(0.0, "stop with a checkpoint after this much wall clock (0: no limit); run "
                                       "again to go on", parse=O.non_negative)
    extra_data: tuple = O.option((), "more render roots, comma-separated, e.g. stretched copies (pc4novis render "
                                     "--stretch); only objects whose mesh is in the training objects are used",
                                 parse=O.paths)
    extra_shapes: tuple = O.option((), "render roots of new training shapes, comma-separated, every object used, "
                                       "e.g. procedural furniture (scripts/make_shapes.py)", parse=O.paths)
    sources: tuple = O.option((), "render roots of other mesh sources (pc4novis data SOURCE, rendered), comma-"
                                  "separated: each root's training split (its held-out objects stay out)",
                              parse=O.paths)
    seed: int = O.option(0, "random seed of the batches, flips and hue rotations (a run is reproducible)",
                         parse=O.int_in(0, 2**31 - 1))
    ema: float = O.option(0.0, "keep an exponential moving average of the depth network's weights with this decay "
                               "(e.g. 0.999): OUTPUT holds the average, OUTPUT-raw.safetensors the last step's "
                               "weights (0: off)", parse=O.decay)
    depth_blocks: int = O.option(0, "first grow the depth encoder to this many residual blocks per stage (new blocks "
                                    "start as the identity, so training goes on from the same function; 0: keep)",
                                 parse=O.int_in(0, 8))
    checkpoint_every: int = O.option(250, cli=False)
    log_every: int = O.option(50, cli=False)
    threads: int | None = O.option(None, cli=False)  # the shell's common --threads
    device: str = O.option("auto", cli=False)  # the shell's common --device


@dataclass
class DepthTrainJob:
    """The files of ``pc4novis train-depth``: start weights + renders in, new weights out."""

    EXAMPLES: ClassVar[str] = ('pc4novis train-depth data/r64-all -o runs/depth/pc4novis64.safetensors --steps 6000\n'
                               '(the depth network of --weights trained on the true depth of the training split; '
                               'the completion network is copied; resumes after a kill)')

    data_dir: str = O.option(help="render folder root (its training split is used)", positional=True)
    output: str = O.option(help="new weights (.safetensors, with its .json card)", short="-o")


@dataclass
class AzimuthTrainOptions:
    """``pc4novis train-azimuth``: the symmetry-plane prior (azimuth mod 180 from the image), or the elevation."""

    EXAMPLES: ClassVar[str] = ('pc4novis train-azimuth data/r64-all -o weights/azimuth64.safetensors\n'
                               'pc4novis train-azimuth data/r64-elev --target elevation --framed '
                               '-o weights/elevation64.safetensors')

    data_dir: str = O.option(help="render folder root (its training split is used)", positional=True)
    output: str = O.option(help="weights (.safetensors, with its .json card)", short="-o")
    steps: int = O.option(4000, "", parse=O.positive_int)
    batch_size: int = O.option(64, "", parse=O.positive_int)
    lr: float = O.option(2e-3, "peak learning rate (one-cycle schedule)", parse=O.positive)
    seed: int = O.option(0, "random seed of the batches (a run is reproducible)", parse=O.non_negative_int)
    framed: bool = O.option(False, "train (and predict) on renders re-framed like photos (fill 0.73)")
    cutouts: str | None = O.option(None, "also train on these RGBA cut-outs framed like photos (.npz of train-matte "
                                         "/ render_cutouts)")
    augment: bool = O.option(True, "no zoom / shift / blur augmentation (the photo-like variation)",
                             flag="--no-augment")
    bins: int | None = O.option(None, "classes over the period (default: one per 20 degrees)", parse=O.positive_int)
    width: int = O.option(1, "channel multiplier of the net (1: 16-32-64-128 channels)", parse=O.positive_int)
    target: str = O.option("azimuth", "what the net tells from the image: azimuth (mod 180), or elevation (the "
                                      "camera's, classes of 10 degrees from 0; renders at several elevations)",
                           choices=("azimuth", "elevation"))


@dataclass
class MatteTrainOptions:
    """``pc4novis train-matte``: the background-removal net trained on renders pasted on random backgrounds.
    Cut-outs are rendered once and cached next to the output as NAME.cutouts.npz; training resumes after a kill."""

    EXAMPLES: ClassVar[str] = ('pc4novis train-matte data/sh3d-all --exclude-test data/r64-all -o weights/matte.safetensors\n'
                               '(cut-outs are rendered once and cached next to the output as NAME.cutouts.npz; training resumes after a kill)')

    mesh_dir: str = O.option(help="folder of meshes (a pc4novis data folder, ShapeNet, any OBJ/GLB/PLY files)",
                             positional=True)
    output: str = O.option(help="weights (.safetensors, with its .json card)", short="-o")
    exclude_test: list | None = O.option(None, "leave out the test split's objects of this render root (repeatable)",
                                         nargs=None, metavar="RENDER_ROOT", action="append")
    cutouts: str | None = O.option(None, "cut-out cache (.npz, or several joined by commas; default next to the "
                                         "output)")
    init: str | None = O.option(None, "start from these matte weights (fine-tuning)")
    lr: float = O.option(2e-3, "", parse=O.positive)
    context: bool | None = O.option(None, "the extra context level (deeper + image-wide feature; default: as "
                                          "--init, else off); --context on a plain --init grows it",
                                    action="optional-bool")
    border_colours: bool | None = O.option(None, "a fourth input: distance to the colours on the image border "
                                                 "(default: as --init, else off); on a 3-input --init it grows the "
                                                 "channel", action="optional-bool")
    channels: tuple | None = O.option(None, "U-Net channels per level, finest first, for a net trained from scratch "
                                            "(default 16,32,48,64,96; with --init the init's channels are used)",
                                      parse=O.widths, metavar="C,C,...")
    adapters: tuple | None = O.option(None, "widths of residual blocks on the coarsest levels, bottleneck first "
                                            "(e.g. 192,96; default: as --init, else none); more than --init has "
                                            "grows them", parse=O.widths, metavar="W[,W...]")
    clutter: float = O.option(0.0, "probability of other, non-foreground objects in a training background",
                              parse=O.probability)
    wire: float = O.option(0.0, "probability that a training object is a synthetic wire frame", parse=O.probability)
    holes: float = O.option(0.0, "probability that a training cut-out has holes or a grille punched in it",
                            parse=O.probability)
    stretch: float = O.option(0.0, "probability that a training cut-out's aspect ratio is changed, up to 1.5x",
                              parse=O.probability)
    photo: float = O.option(0.0, "probability that a training example looks like a photo: a photographic, textured, "
                                 "studio or object-coloured background, lit object, cast shadow, camera noise",
                            parse=O.probability)
    decals: float = O.option(0.0, "probability that a training object gets labels, prints or a display inside "
                                  "it (a photograph's crop or a flat colour; still object)", parse=O.probability)
    camouflage: float = O.option(0.0, "probability that a part of a training object (or all of it) takes the colour "
                                      "of the ground beneath it, with its own shading (white on white, chrome on "
                                      "grey)", parse=O.probability)
    sheet: float = O.option(0.0, "probability that a training object stands on a sheet of paper, card or a mat "
                                 "(background) reaching under and round it", parse=O.probability)
    close_up: float = O.option(0.0, "probability that a training object fills the frame (1-1.6 times the image) "
                                    "and leaves it on one side or more", parse=O.probability)
    turn: float = O.option(0.0, "probability that a training object is turned in the image plane by a random angle "
                                "(a tool lying at any angle; the renders are upright)", parse=O.probability)
    box_crop: float = O.option(0.0, "probability that a training example is what --box shows the net: the object "
                                    "large, the view cut to its box (a little slack and a tenth's margin), other "
                                    "objects in it background", parse=O.probability)
    backgrounds: str | None = O.option(None, "folder of background photos/ and textures/ for --photo "
                                             "(scripts/fetch_backgrounds.py); without it studio and plain ones only")
    enclosed: float = O.option(0.0, "weigh the background inside the object's convex hull (between legs, "
                                    "inside frames) 1+W times in the loss", parse=O.non_negative, metavar="W")
    size: int = O.option(160, "cut-out render size", parse=O.positive_int)
    views: int = O.option(6, "random views per object", parse=O.positive_int)
    limit: int | None = O.option(None, "only the first N meshes", parse=O.positive_int)
    render_seed: int = O.option(0, "seed of the cut-outs' random views", parse=int)
    render_only: bool = O.option(False, "only render the cut-outs")
    seed: int = O.option(0, "training seed (the batches depend on it and the step: give another one when "
                            "fine-tuning)", parse=int)
    steps: int = O.option(4000, "", parse=O.positive_int)
    batch_size: int = O.option(10, "", parse=O.positive_int)
    train_size: int = O.option(128, "training image side", parse=O.positive_int)
    threads: int | None = O.option(None, cli=False)  # the shell's common --threads
    device: str = O.option("auto", cli=False)  # the shell's common --device
