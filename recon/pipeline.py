"""File-level jobs behind the CLI: image(s) in, output folder out."""

from __future__ import annotations

import json
import os
import sys
import time

import numpy as np
import torch

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.export import atomic_save_image
from pc4novis.nvs.photo.load import InputImage, MaskedError, PhotoMask, load_image
from pc4novis.nvs.photo.read import IMAGE_SUFFIXES
from pc4novis.nvs.photo.refine import DEFAULT_REFINE

from .export import save_cloud, save_mesh
from .jobs import FuseJob, ImageOptions, ReconstructJob, WriteOptions
from .outputs import staged_dir
from .preview import cloud_preview, contact_sheet, to_pil
from .reconstruct import ReconOptions, reconstruct
from .viewer import write_viewer


def list_images(paths: list[str]) -> list[str]:
    """Expand folders into their image files (sorted); files are kept as given."""
    out = []
    for p in paths:
        if os.path.isdir(p):
            found = sorted(os.path.join(p, n) for n in os.listdir(p)
                           if n.lower().endswith(IMAGE_SUFFIXES) and not n.startswith("."))
            if not found:
                raise UserError(f"no images in folder {p}")
            out += found
        else:
            out.append(p)
    if not out:
        raise UserError("no input images")
    return out


def output_names(images: list[str]) -> list[str]:
    """Sub-folder names for several inputs: the file stem, or stem_ext where stems clash (obj.png, obj.jpg ->
    obj_png, obj_jpg), with -2, -3, ... where even those clash (same names in different folders)."""
    stems = [os.path.splitext(os.path.basename(p))[0] for p in images]
    clash = {s for s in stems if stems.count(s) > 1}
    names, seen = [], set()
    for p, s in zip(images, stems):
        base = f"{s}_{os.path.splitext(p)[1].lstrip('.').lower()}" if s in clash else s
        name, k = base, 1
        while name in seen:
            k += 1
            name = f"{base}-{k}"
        seen.add(name)
        names.append(name)
    return names


def write_reconstruction(model, image: str, out_dir: str, opts: ReconOptions, photo: ImageOptions | None = None,
                         write: WriteOptions | None = None, *, weights: str = "", on_stage=None) -> dict:
    """Run ``reconstruct`` on one image file and write OUT_DIR/{cloud.ply, views.png, coarse.png, mask.png,
    mask_overlay.png, model_mask.png, preview.png, viewer.html, recon.json[, mesh.FMT][, turntable.gif]}. Returns
    the summary (timings, points, mesh report). ``photo``: how the file becomes the model's input (mask, box,
    matte, framing, force); ``write``: mesh, format, GIF (both default: the CLI's defaults).

    Without ``photo.force`` a doubtful automatic mask stops the run before the model. Whenever the run fails once
    the photo's mask exists (that stop included), OUT gets only mask.png, mask_overlay.png and a recon.json saying
    why (``write_stopped``), and the error is raised. ``on_stage(name, fraction)``, when given, is called as each
    stage starts (for a progress display)."""
    photo, write = photo or ImageOptions(), write or WriteOptions()
    t0 = time.perf_counter()
    if on_stage:
        on_stage("reading the image and its mask", 0.0)
    try:
        inp = load_image(image, model.cfg.image_size, photo.mask, fill=None if photo.keep_framing else photo.fill,
                         matte=photo.matte, box=photo.box, refine=photo.refine, force=photo.force)
    except MaskedError as exc:
        write_stopped(out_dir, image, exc.photo, str(exc))
        raise
    return write_input_reconstruction(model, inp, out_dir, opts, write, weights=weights, on_stage=on_stage, t0=t0)


def write_stopped(out_dir: str, image: str, photo: PhotoMask, reason: str, notes: list | None = None,
                  manifest: str = "recon.json", suffix: str = "") -> None:
    """OUT/{mask.png, mask_overlay.png, MANIFEST} of a run that stopped (``reason``) once the mask existed: the
    mask at the photo's resolution (reusable as --mask), the mask over the photo, and why; an earlier run's
    other files go (the folder tells this run's story, ``recon.outputs.staged_dir``). ``suffix``: in the masks'
    names (``fuse``: mask_PHOTO.png)."""
    import contextlib

    # a folder we cannot write must not hide the error that stopped the run
    with contextlib.suppress(OSError, UserError), staged_dir(out_dir, manifest) as st:
        write_mask_pictures(st, photo, suffix)
        with open(os.path.join(st, manifest), "w") as f:
            json.dump({"image": os.path.abspath(image), "status": "stopped", "reason": reason,
                       "notes": notes or []}, f, indent=1)


def write_mask_pictures(folder: str, photo: PhotoMask, suffix: str = "") -> None:
    """FOLDER/mask{suffix}.png (the photo's resolution) and mask_overlay{suffix}.png of a photo's mask."""
    from .preview import photo_mask_pictures

    mask_png, overlay = photo_mask_pictures(photo.rgb, photo.mask, photo.original_size)
    mask_png.save(os.path.join(folder, f"mask{suffix}.png"))
    overlay.save(os.path.join(folder, f"mask_overlay{suffix}.png"), compress_level=1)


def write_input_reconstruction(model, inp: InputImage, out_dir: str, opts: ReconOptions,
                               write: WriteOptions | None = None, *, weights: str = "", on_stage=None,
                               t0: float | None = None) -> dict:
    """``write_reconstruction`` of an image already read by ``load_image`` (the web app shows its mask first)."""
    try:
        return _write_input_reconstruction(model, inp, out_dir, opts, write or WriteOptions(), weights, on_stage, t0)
    except Exception as exc:
        if inp.photo is not None:  # what the user needs to see why: the mask on the photo
            write_stopped(out_dir, inp.path, inp.photo, str(exc) if isinstance(exc, UserError) else
                          f"internal error: {type(exc).__name__}", inp.notes)
        raise


def _write_input_reconstruction(model, inp: InputImage, out_dir: str, opts: ReconOptions, write: WriteOptions,
                                weights, on_stage, t0) -> dict:
    mesh, fmt = write.mesh, write.format
    stage = on_stage or (lambda name, fraction: None)
    image = inp.path
    t0 = time.perf_counter() if t0 is None else t0
    stage("generating the views and fusing the cloud", 0.15)
    r = reconstruct(model, inp.rgb, inp.mask, opts)
    stage("writing the cloud and pictures", 0.6)
    pts, cols = np.asarray(r.cloud.points), np.asarray(r.cloud.colors)
    if len(pts) < 10:
        raise UserError(f"{image}: the reconstruction has only {len(pts)} points (is the object visible? see "
                        "mask_overlay.png)")
    summary = {"image": os.path.abspath(image), "weights": weights, "points": int(len(pts)),
               "views": int(len(r.orbit.images)), "options": {k: (list(v) if isinstance(v, tuple) else v)
                                                              for k, v in opts.__dict__.items()},
               "alignment": r.alignment, "carved": r.carved, "input_azimuth": r.azimuth,
               "symmetry_estimate": r.symmetry_estimate, "input_elevation": r.elevation,
               "elevation_estimate": r.elevation_estimate,
               "input_frame": inp.frame, "mask_source": inp.mask_source, "mask_doubt": inp.doubt,
               "photo_size": list(inp.original_size),
               "notes": inp.notes + ([r.symmetry_estimate["note"]] if (r.symmetry_estimate or {}).get("note") else []),
               "frame": "object frame of docs/camera.md (y up, input camera at "
                        f"azimuth {r.azimuth:g}, elevation {r.elevation:g}, distance 3)"}
    with staged_dir(out_dir, "recon.json") as st:
        save_cloud(r.cloud, os.path.join(st, "cloud.ply"))
        labels = [f"{'input' if i == 0 else ''} {a:.0f}/{e:.0f}".strip() for i, (a, e) in
                  enumerate(zip(r.orbit.azimuths.tolist(), r.orbit.elevations.tolist()))]
        # the mask beside the input, so a wrong mask is seen at once
        shown = torch.cat([r.orbit.images[:1], inp.mask.expand(3, -1, -1)[None], r.orbit.images[1:]])
        contact_sheet(shown, labels[:1] + ["mask"] + labels[1:]).save(os.path.join(st, "views.png"))
        contact_sheet(r.orbit.coarse, labels).save(os.path.join(st, "coarse.png"))
        to_pil(inp.mask.expand(3, -1, -1)).save(os.path.join(st, "model_mask.png"))  # what the model saw
        if inp.photo is not None:
            write_mask_pictures(st, inp.photo)
        cloud_preview(pts, cols).save(os.path.join(st, "preview.png"))
        if write.gif:
            from .preview import turntable_gif

            stage("rendering the turntable", 0.7)
            turntable_gif(pts, cols, os.path.join(st, "turntable.gif"))
        m = None
        if mesh:
            from .mesh import mesh_cloud, mesh_report, uses_octree  # trimesh, PyMeshLab: only for a mesh (issue 59)

            stage(f"meshing ({mesh})", 0.85)
            tm = time.perf_counter()
            m = mesh_cloud(r.cloud, mesh, octree_depth=write.octree_depth, fusion=r.fusion, voxel=opts.voxel)
            save_mesh(m, os.path.join(st, f"mesh.{fmt}"))
            summary["mesh"] = {"method": mesh, "file": f"mesh.{fmt}",
                               **({"octree_depth": write.octree_depth} if uses_octree(mesh) else {}),
                               "seconds": round(time.perf_counter() - tm, 3),
                               **mesh_report(m, r.cloud)}
        write_viewer(os.path.join(st, "viewer.html"), pts, cols, m, title=f"pc4novis: {os.path.basename(image)}",
                     info=f"{os.path.basename(image)}: {len(pts)} points" + (f", {len(m.faces)} faces" if m else ""))
        summary["timings"] = {k: round(v, 4) for k, v in r.timings.items()}
        summary["seconds"] = round(time.perf_counter() - t0, 3)
        with open(os.path.join(st, "recon.json"), "w") as f:
            json.dump(summary, f, indent=1)
    return summary


def write_novel_view(model, image: str, out: str, azimuth: float, elevation: float | None, opts: ReconOptions,
                     *, coarse: str | None = None, mask: str | None = None, matte: str = "auto",
                     refine: str = DEFAULT_REFINE) -> dict:
    """One novel view: the camera turned by ``azimuth`` degrees about the vertical axis from the input's,
    at ``elevation`` (default the input's). Writes OUT (and the coarse view if asked)."""
    from pc4novis.nvs.geometry import Camera

    inp = load_image(image, model.cfg.image_size, mask, matte=matte, refine=refine)
    if opts.input_elevation is None:
        from dataclasses import replace

        from .symmetry import resolve_elevation

        opts = replace(opts, input_elevation=resolve_elevation(inp.rgb, inp.mask)["elevation"])
    el = opts.input_elevation if elevation is None else elevation
    if not -89 <= el <= 89:
        raise UserError(f"--elevation must be in -89..89, got {el}")
    if opts.input_azimuth is None:
        from dataclasses import replace

        from .symmetry import resolve_azimuth

        opts = replace(opts, input_azimuth=resolve_azimuth(model, inp.rgb, inp.mask, opts.input_elevation, opts.fov,
                                                     opts.symmetry)["azimuth"])
    S = model.cfg.image_size
    src = Camera.from_fov(opts.fov, S, [opts.input_azimuth], [opts.input_elevation])
    theta = src.relative_to(Camera.from_fov(opts.fov, S, [opts.input_azimuth + azimuth], [el]))
    K, Ts = src.K[0], src.pose
    sym = model.cfg.symmetry
    model.cfg.symmetry = sym and opts.symmetry
    try:
        with torch.no_grad():
            o = model(inp.rgb[None], inp.mask[None], K, theta, Ts)
    finally:
        model.cfg.symmetry = sym
    atomic_save_image(to_pil(o["output"][0]), out)
    if coarse:
        cm = o["coarse_mask"][0]
        atomic_save_image(to_pil(o["coarse"][0] * cm + (1 - cm)), coarse)
    return {"output": out, "coarse": coarse, "notes": inp.notes}


def reconstruct_files(load_model, job: ReconstructJob, opts: ReconOptions, image: ImageOptions, write: WriteOptions,
                      weights: str, progress: bool = True, log=None, shard=(0, 1)) -> list[dict]:
    """``write_reconstruction`` for every image of ``job`` (this rank's share ``shard`` = (rank, world) under
    torchrun): one folder per image when several. ``load_model()`` gives the model, called once the inputs and the
    output lock are checked. A failed image of several is logged and reported, not raised.
    Returns one row per image: {image, out, points, seconds, faces, status, summary}."""
    import contextlib

    from .outputs import output_lock

    images = list_images(job.images)
    log = log or (lambda message: None)
    with contextlib.ExitStack() as stack:
        if shard[1] == 1:  # torchrun's ranks share OUT; each locks its sub-folders
            stack.enter_context(output_lock(job.output))  # a second run into OUT refuses now, not after the work
        return _reconstruct_each(load_model(), images, job, opts, image, write, weights, progress, log, shard)


def _reconstruct_each(model, images, job, opts, image, write, weights, progress, log, shard) -> list[dict]:
    from tqdm import tqdm

    several = len(images) > 1
    names = dict(zip(images, output_names(images)))
    rank, world = shard
    if several:
        try:
            os.makedirs(job.output, exist_ok=True)
        except OSError as exc:
            raise UserError(f"cannot create {job.output}: {exc.strerror}")
    rows = []
    desc = f"reconstruct (rank {rank}/{world})" if world > 1 else "reconstruct"
    t0 = time.perf_counter()

    def stage(name: str, fraction: float) -> None:  # one image: its stages on stderr, as they start
        log(f"[{time.perf_counter() - t0:5.1f} s] {name}")

    for img in tqdm(images[rank::world], desc=desc, disable=not (progress and several), file=sys.stderr):
        out = os.path.join(job.output, names[img]) if several else job.output
        try:
            s = write_reconstruction(model, img, out, opts, image, write, weights=weights,
                                     on_stage=stage if progress and not several else None)
            for note in s.get("notes", []):
                log(f"note: {note}")
            e = s.get("symmetry_estimate")
            if e and e["source"] != "none":
                log(f"note: {os.path.basename(img)}: symmetry plane estimated at input azimuth {e['azimuth']:.0f} "
                    f"(from the {'image prior' if e['source'] == 'prior' else 'predicted cloud'}); "
                    "--input-azimuth sets it")
            rows.append({"image": img, "out": out, "points": s["points"], "seconds": s["seconds"],
                         "faces": s.get("mesh", {}).get("faces", "-"), "status": "ok", "summary": s})
        except UserError as exc:
            if not several:
                raise
            log(f"error: {exc}")
            rows.append({"image": img, "out": out, "points": 0, "seconds": 0.0, "faces": "-", "status": "failed"})
    return rows


def write_fusion(load_model, job: FuseJob, opts: ReconOptions, image: ImageOptions, log=None,
                 write: WriteOptions | None = None) -> dict:
    """Read ``job``'s photos (each with its ``job.box`` / ``job.mask``, in order), fuse them
    (``recon.multiview.fuse_images``; their poses from ``job.poses``, a turntable's equal turns, or registered) and
    write OUT/{cloud.ply, views.png, preview.png, viewer.html, mask_PHOTO.png, mask_overlay_PHOTO.png, fuse.json
    [, mesh.FMT][, turntable.gif]}. A doubtful mask stops the run before the model (``image.force`` goes on),
    leaving that photo's mask pictures. ``load_model()`` gives the model, called once the inputs and the output
    lock are checked. Returns fuse.json's content and the point count."""
    from .multiview import read_poses
    from .outputs import output_lock

    if len(job.images) < 2:
        raise UserError("fuse needs at least two images (use reconstruct for one)")
    for what, given in (("--box", job.box), ("--mask", job.mask)):
        if given and len(given) != len(job.images):
            raise UserError(f"{what} is given {len(given)} times for {len(job.images)} photos: give it once per "
                            "photo, in their order (--box 0,0,0,0 / --mask none for a photo that needs none)")
    poses = read_poses(job.poses, job.images) if job.poses else None
    log = log or (lambda message: None)
    if poses is None and not job.turntable:  # registration can pass its fitness check with a wrong camera
        log("note: the photos' cameras are estimated by registering their clouds; check preview.png, and give "
            "--poses when you know them, or --turntable for photos taken in order with equal turns")
    with output_lock(job.output):  # a second run into OUT refuses now, not after the work
        return _fuse_files(load_model(), job, poses, opts, image, write or WriteOptions(), log)


def _photo_box(job: FuseJob, i: int):
    from pc4novis.nvs.options import box as parse_box

    text = job.box[i] if job.box else None
    if not text or text.strip() in ("", "0,0,0,0"):
        return None
    try:
        return parse_box(text)
    except Exception as exc:  # argparse's type error: one line
        raise UserError(f"--box {text!r}: {exc}")


def _fuse_inputs(model, job: FuseJob, image: ImageOptions, names: list[str]) -> list[InputImage]:
    """Each photo's input (its box and mask), or a stop that leaves its mask pictures in OUT."""
    inps = []
    for i, p in enumerate(job.images):
        mask = job.mask[i] if job.mask and job.mask[i] not in ("", "none") else None
        try:
            inps.append(load_image(p, model.cfg.image_size, mask, matte=image.matte, box=_photo_box(job, i),
                                   refine=image.refine, force=image.force, suffix=f"_{names[i]}"))
        except MaskedError as exc:
            write_stopped(job.output, p, exc.photo, str(exc), manifest="fuse.json", suffix=f"_{names[i]}")
            raise
    return inps


def fusion_summary(info: dict, output: str) -> str:
    """``pc4novis fuse``'s report: the turntable's step (it decides where every photo sits), each photo's fitness,
    the files written."""
    from .turns import describe_step

    lines = [describe_step(info["turntable"], len(info["views"]))] if info.get("turntable") else []
    lines += [f"{v['image']:32s} fitness {v['fitness']:.3f}" + (" (reference)" if v.get("reference") else "")
              for v in info["views"]]
    rest = sorted(f for f in info["files"] if f != "cloud.ply")
    return "\n".join(lines + [f"wrote {output}/cloud.ply ({info['points']} points), {', '.join(rest)}"])


def _fuse_files(model, job: FuseJob, poses, opts: ReconOptions, image: ImageOptions, write: WriteOptions,
                log) -> dict:
    from .multiview import fuse_images

    names = output_names(job.images)
    inps = _fuse_inputs(model, job, image, names)
    for note in (n for i in inps for n in i.notes):
        log(f"note: {note}")
    t0 = time.perf_counter()
    views: dict = {}
    cloud, info = fuse_images(model, torch.stack([i.rgb for i in inps]), torch.stack([i.mask for i in inps]),
                              poses, opts, job.min_fitness, [os.path.basename(p) for p in job.images],
                              turntable=(job.azimuth_step or 0.0) if job.turntable else None, views_out=views)
    if len(cloud.points) < 10:
        hint = f" after the photos' silhouettes carved {info['carved']} (are the poses right? --no-carve keeps them)" \
            if info.get("carved") else ""
        raise UserError(f"the fused cloud has only {len(cloud.points)} points{hint}")
    pts, cols = np.asarray(cloud.points), np.asarray(cloud.colors)
    info = {"images": [os.path.abspath(p) for p in job.images], **info,
            "mask_sources": [i.mask_source for i in inps], "mask_doubts": [i.doubt for i in inps]}
    with staged_dir(job.output, "fuse.json") as st:
        save_cloud(cloud, os.path.join(st, "cloud.ply"))
        for inp, name in zip(inps, names):
            write_mask_pictures(st, inp.photo, f"_{name}")
        shown = torch.cat([torch.stack([i.rgb * i.mask + (1 - i.mask) for i in inps]),
                           torch.stack([i.mask.expand(3, -1, -1) for i in inps])])
        contact_sheet(shown, names + [f"mask {n}" for n in names], cols=len(inps)).save(os.path.join(st, "views.png"))
        cloud_preview(pts, cols).save(os.path.join(st, "preview.png"))
        if write.gif:
            from .preview import turntable_gif

            turntable_gif(pts, cols, os.path.join(st, "turntable.gif"))
        m = None
        if write.mesh:
            from .mesh import mesh_cloud, mesh_report

            m = mesh_cloud(cloud, write.mesh, octree_depth=write.octree_depth, fusion=views.get("fusion"),
                           voxel=opts.voxel)
            save_mesh(m, os.path.join(st, f"mesh.{write.format}"))
            info["mesh"] = {"method": write.mesh, "file": f"mesh.{write.format}", **mesh_report(m, cloud)}
        write_viewer(os.path.join(st, "viewer.html"), pts, cols, m, title="pc4novis: fused views",
                     info=f"{len(job.images)} views fused: {len(pts)} points" + (f", {len(m.faces)} faces" if m else ""))
        info["seconds"] = round(time.perf_counter() - t0, 3)
        with open(os.path.join(st, "fuse.json"), "w") as f:
            json.dump(info, f, indent=1)
    with open(os.path.join(job.output, "fuse.json")) as f:  # with the files it lists
        return {**json.load(f), "points": int(len(pts))}


def format_rows(rows: list[dict], output: str, rank: int = 0, world: int = 1) -> str:
    """``reconstruct_files``' rows as a table, and a last line with how many were reconstructed."""
    lines = [f"{'image':40s} {'points':>7s} {'faces':>7s} {'s':>6s}  status"]
    lines += [f"{os.path.basename(r['image'])[:40]:40s} {r['points']:7d} {str(r['faces']):>7s} {r['seconds']:6.2f}  "
              f"{r['status']} -> {os.path.basename(r['out'])}/" for r in rows]
    ok = sum(r["status"] == "ok" for r in rows)
    return "\n".join(lines + [f"{ok} of {len(rows)} reconstructed -> {output}"
                              + (f" (rank {rank} of {world})" if world > 1 else "")])
