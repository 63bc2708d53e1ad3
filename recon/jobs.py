"""What each reconstruction command is asked to do: its option dataclasses, light to import.

Every field is an ``nvs.options.option``: the flags, defaults and help of ``pc4novis reconstruct``,
``synthesize``, ``fuse``, ``mesh`` and ``evaluate-recon`` are made from these (``apps/args.py``), and the
Python API takes the same objects. No torch or Open3D here, so a bad flag fails at once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from pc4novis.nvs import options as O
from pc4novis.nvs.conventions import DEFAULT_FOV_DEG


VIEW_DEPTH = ("auto", "completion", "depth-net", "mean")


@dataclass
class ReconOptions:
    """Options of ``reconstruct`` (and the flags of ``pc4novis reconstruct`` / ``fuse`` / ``synthesize`` /
    ``evaluate-recon`` made from them)."""

    views: int = O.option(18, "azimuths in the orbit per orbit elevation (18: every 20 degrees)", parse=O.int_in(1, 360))
    orbit_elevations: tuple = O.option((), "orbit elevations, e.g. 0,20 (default: the input's)", parse=O.elevations)
    input_azimuth: float | None = O.option(None, "input camera azimuth in the object frame, degrees (the symmetry plane "
                                           "is x = 0 of that frame); default: estimated from the image "
                                           "(symmetry-plane search)", parse=O.angle)
    input_elevation: float | None = O.option(None, "input camera elevation above the object, degrees, or auto: estimated "
                                             "from the image by the elevation prior (weights/elevation64; "
                                             "without it 10); evaluate-recon: the input views' (default 10)",
                                       parse=O.elevation_or_auto, short="--elevation",
                                       metavar="DEG|auto")
    fov: float = O.option(DEFAULT_FOV_DEG, "input camera vertical field of view", parse=O.fov)
    symmetry: bool = O.option(True, "do not mirror the cloud across the symmetry plane", flag="--no-symmetry")
    align: bool = O.option(True, "do not align each view's depth to the cloud so far", flag="--no-align")
    carve: bool = O.option(True, "keep the fused points outside the input's silhouette (by default each input "
                                 "photo's camera carves them: recon.carve)", flag="--no-carve")
    fusion: str = O.option("tsdf", "tsdf: Open3D's TSDF volume averages the views' depths; points: merge + voxel + "
                                   "outlier removal; or any method registered in recon.fusion.FUSION_METHODS",
                           choices=O.registry("pc4novis.recon.fusion:FUSION_METHODS"))
    voxel: float = O.option(0.01, "fusion voxel size in object units (the object spans ~2)", parse=O.voxel)
    max_jump: float = O.option(0.06, cli=False)  # depth discontinuity threshold for reliable pixels
    input_only: bool = O.option(False, cli=False)  # no orbit: the input view's cloud alone (baseline)
    view_depth: str = O.option("auto", "depth of the generated views: completion = the RGB-D completion net's own "
                                       "(same pass as the image), depth-net = the depth network run on the "
                                       "generated image (paper 4.3), mean = the mean of the two; auto = "
                                       "completion when the weights have it",
                               choices=VIEW_DEPTH)


@dataclass
class ImageOptions:
    """How an image file becomes the model's input (``nvs.photo.load_image``)."""

    mask: str | None = O.option(None, "foreground mask image (white = object) for a single input")
    matte: str = O.option("auto", "background removal for images without alpha or --mask: net = the learnt matting "
                                  "network (weights/matte.safetensors), colour = border colours (scikit-image); "
                                  "auto = net when its weights exist", choices=O.registry("pc4novis.nvs.photo.matte:MATTE_METHODS"))
    refine: str = O.option("auto", "refine the automatic mask on the photo's colours: grabcut = OpenCV's GrabCut "
                                   "seeded by the mask (its core object, beyond its ring background); random-walker "
                                   "= scikit-image's random walker in that ring; auto = the random walker on a "
                                   "dark background (a dark cloth), none elsewhere",
                           choices=O.registry("pc4novis.nvs.photo.refine:REFINE_METHODS"))
    fill: float = O.option(0.73, "the object's longer side fills this share of the model's image (as the training "
                                 "renders)", parse=O.fill)
    keep_framing: bool = O.option(False, "keep the photo's framing (inputs already taken with the training camera)")
    box: tuple | None = O.option(None, "x0,y0,x1,y1: the object lies in this box of the photo (pixels); when the "
                                       "automatic mask is wrong", parse=O.box, metavar="X0,Y0,X1,Y1")
    force: bool = O.option(False, "go on when the automatic mask looks doubtful (by default the run stops before "
                                  "the model, leaving mask.png and mask_overlay.png to look at)")


@dataclass
class WriteOptions:
    """What a reconstruction writes besides cloud.ply, the pictures, viewer.html and recon.json."""

    mesh: str | None = O.option(None, "also mesh the cloud with this method (recon.mesh.MESH_METHODS)",
                                choices=O.registry("pc4novis.recon.mesh:MESH_METHODS"))
    format: str = O.option("ply", "mesh file format", choices=("ply", "obj", "glb"))
    octree_depth: int = O.option(8, "Poisson's octree depth (poisson, screened-poisson): 7 is about 3x faster, "
                                    "with 1/5 of the faces and a little less detail", parse=O.int_in(4, 11))
    gif: bool = O.option(False, "also write turntable.gif of the fused cloud")


@dataclass
class ReconstructJob:
    """``pc4novis reconstruct``: image files or folders in, one output folder (a sub-folder per image when several)."""

    EXAMPLES: ClassVar[str] = ("pc4novis reconstruct examples/images/chair.png -o out/chair --mesh poisson\n"
                               "pc4novis reconstruct photos/ -o out/batch     (one folder per image)\n"
                               "torchrun --nproc_per_node 4 -m pc4novis.apps.cli reconstruct photos/ -o out/batch")

    images: list = O.option(help="image file(s) or folder(s); several: one sub-folder of OUTPUT each", positional=True,
                            nargs="+")
    output: str = O.option(help="output folder", short="-o")
    open: bool = O.option(False, "show the cloud in Open3D's viewer (needs a display)")


@dataclass
class SynthesizeJob:
    """``pc4novis synthesize``: one novel view of the object in an image."""

    EXAMPLES: ClassVar[str] = 'pc4novis synthesize chair.png --azimuth 90 -o chair_90.png --coarse coarse_90.png'

    image: str = O.option(help="input image", positional=True)
    target_azimuth: float = O.option(help="turn the camera by this many degrees about the vertical axis",
                                     parse=O.angle, short="--azimuth")
    output: str = O.option(help="the view (PNG)", short="-o")
    target_elevation: float | None = O.option(None, "target elevation (default: the input's)", parse=O.elevation)
    coarse: str | None = O.option(None, "also write the coarse (warped) view here")


@dataclass
class FuseJob(ReconstructJob):
    """``pc4novis fuse``: several real photos of one object fused into one cloud."""

    EXAMPLES: ClassVar[str] = ("pc4novis fuse a.png b.png c.png -o out/multi --poses poses.json\n"
                               "pc4novis fuse t0.jpg t1.jpg t2.jpg t3.jpg -o out/turn --turntable --azimuth-step 90\n"
                               "pc4novis fuse a.png b.png -o out/multi      (poses from the symmetry prior + free space)\n"
                               'poses.json: {"views": [{"image": "a.png", "azimuth": 0, "elevation": 10}, ...]}')

    images: list = O.option(help="two or more photos of one object", positional=True, nargs="+")
    poses: str | None = O.option(None, "JSON with azimuth/elevation or world_to_camera per image (default: "
                                       "estimated: symmetry prior + free space, else FPFH + RANSAC + ICP)")
    turntable: bool = O.option(False, "without --poses: the photos were taken in this order with equal turns "
                                      "between them (a turntable; --azimuth-step, else estimated)")
    azimuth_step: float | None = O.option(None, "with --turntable: the turn between photos, degrees (its direction "
                                                "is estimated)", parse=O.angle)
    box: list | None = O.option(None, "x0,y0,x1,y1: the object's box in a photo (pixels); once per photo, in their "
                                      "order (0,0,0,0: none)", action="append", metavar="X0,Y0,X1,Y1")
    mask: list | None = O.option(None, "a photo's mask file (white = object); once per photo, in their order "
                                       "(none: automatic)", action="append")
    min_fitness: float | None = O.option(None, "refuse registrations below this fitness (default: 0.3; with "
                                               "--turntable 0.15)", parse=O.probability)


@dataclass
class ReconEvalJob:
    """``pc4novis evaluate-recon``: Chamfer / F-score of reconstructions of held-out rendered objects."""

    EXAMPLES: ClassVar[str] = ('pc4novis evaluate-recon data/r64-chairs --meshes data/sh3d-chairs --inputs 1,2,4,8 --json recon_eval.json')

    data_dir: str = O.option(help="render folder root (its test split is evaluated)", positional=True)
    meshes: str | None = O.option(None, "folder of the source meshes (default: the paths in cameras.json)")
    inputs: tuple = O.option((1, 2, 4, 8), "real input views per row", parse=O.counts)
    objects: str = O.option("test", "test, all, or ID,ID,...")
    input_azimuths: tuple = O.option((40.0, 160.0, 280.0), "azimuths of the input views per object", parse=O.angles)
    json: str | None = O.option(None, "write the results here")


@dataclass
class MeshingJob:
    """``pc4novis mesh``: a point cloud (PLY) meshed and written as PLY / OBJ / GLB, with viewer.html beside it."""

    EXAMPLES: ClassVar[str] = 'pc4novis mesh out/chair/cloud.ply -o out/chair/mesh.glb --method poisson'

    cloud: str = O.option(help="point cloud (PLY, with normals for the Poisson methods)", positional=True)
    output: str = O.option(help="mesh file: .ply, .obj or .glb", short="-o")
    method: str = O.option("poisson", "", choices=O.registry("pc4novis.recon.mesh:MESH_METHODS"))
    octree_depth: int = O.option(8, "Poisson's octree depth (poisson, screened-poisson): 7 is about 3x faster, "
                                    "with 1/5 of the faces and a little less detail", parse=O.int_in(4, 11))
