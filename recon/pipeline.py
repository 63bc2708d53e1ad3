"""File-level jobs behind the CLI: image(s) in, output folder out."""

from __future__ import annotations

import json
import os
import time

import numpy as np
import torch

from pc4novis.nvs.errors import UserError
from pc4novis.nvs.export import atomic_save_image

from .export import save_cloud, save_mesh
from pc4novis.nvs.photo.read import IMAGE_SUFFIXES
from pc4novis.nvs.photo.load import InputImage, load_image
from .mesh import mesh_cloud, mesh_report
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


def write_reconstruction(model, image: str, out_dir: str, opts: ReconOptions, *, mesh: str | None = None,
                         fmt: str = "ply", weights: str = "", mask: str | None = None, fill: float | None = 0.73,
                         gif: bool = False, matte: str = "auto", on_stage=None) -> dict:
    """Run ``reconstruct`` on one image file and write OUT_DIR/{cloud.ply, views.png, coarse.png, mask.png,
    preview.png, viewer.html, recon.json[, mesh.FMT][, turntable.gif]}. Returns the summary (timings, points, mesh report).

    ``on_stage(name, fraction)``, when given, is called as each stage starts (for a progress display)."""
    t0 = time.perf_counter()
    if on_stage:
        on_stage("reading the image and its mask", 0.0)
    inp = load_image(image, model.cfg.image_size, mask, fill=fill, matte=matte)
    return write_input_reconstruction(model, inp, out_dir, opts, mesh=mesh, fmt=fmt, weights=weights, gif=gif,
                                      on_stage=on_stage, t0=t0)


def write_input_reconstruction(model, inp: InputImage, out_dir: str, opts: ReconOptions, *, mesh: str | None = None,
                               fmt: str = "ply", weights: str = "", gif: bool = False, on_stage=None,
                               t0: float | None = None) -> dict:
    """``write_reconstruction`` of an image already read by ``load_image`` (the web app shows its mask first)."""
    stage = on_stage or (lambda name, fraction: None)
    image = inp.path
    t0 = time.perf_counter() if t0 is None else t0
    stage("generating the views and fusing the cloud", 0.15)
    r = reconstruct(model, inp.rgb, inp.mask, opts)
    stage("writing the cloud and pictures", 0.6)
    pts, cols = np.asarray(r.cloud.points), np.asarray(r.cloud.colors)
    if len(pts) < 10:
        raise UserError(f"{image}: the reconstruction has only {len(pts)} points (is the object visible?)")
    summary = {"image": os.path.abspath(image), "weights": weights, "points": int(len(pts)),
               "views": int(len(r.orbit.images)), "options": {k: (list(v) if isinstance(v, tuple) else v)
                                                              for k, v in opts.__dict__.items()},
               "alignment": r.alignment, "input_azimuth": r.azimuth, "symmetry_estimate": r.symmetry_estimate,
               "input_frame": inp.frame, "mask_source": inp.mask_source,
               "notes": inp.notes + ([r.symmetry_estimate["note"]] if (r.symmetry_estimate or {}).get("note") else []),
               "frame": "object frame of docs/camera.md (y up, input camera at "
                        f"azimuth {r.azimuth:g}, elevation {opts.elevation:g}, distance 3)"}
    with staged_dir(out_dir, "recon.json") as st:
        save_cloud(r.cloud, os.path.join(st, "cloud.ply"))
        labels = [f"{'input' if i == 0 else ''} {a:.0f}/{e:.0f}".strip() for i, (a, e) in
                  enumerate(zip(r.orbit.azimuths.tolist(), r.orbit.elevations.tolist()))]
        contact_sheet(r.orbit.images, labels).save(os.path.join(st, "views.png"))
        contact_sheet(r.orbit.coarse, labels).save(os.path.join(st, "coarse.png"))
        to_pil(inp.mask.expand(3, -1, -1)).save(os.path.join(st, "mask.png"))
        cloud_preview(pts, cols).save(os.path.join(st, "preview.png"))
        if gif:
            from .preview import turntable_gif

            stage("rendering the turntable", 0.7)
            turntable_gif(pts, cols, os.path.join(st, "turntable.gif"))
        m = None
        if mesh:
            stage(f"meshing ({mesh})", 0.85)
            tm = time.perf_counter()
            m = mesh_cloud(r.cloud, mesh)
            save_mesh(m, os.path.join(st, f"mesh.{fmt}"))
            summary["mesh"] = {"method": mesh, "file": f"mesh.{fmt}", "seconds": round(time.perf_counter() - tm, 3),
                               **mesh_report(m, r.cloud)}
        write_viewer(os.path.join(st, "viewer.html"), pts, cols, m, title=f"pc4novis: {os.path.basename(image)}",
                     info=f"{os.path.basename(image)}: {len(pts)} points" + (f", {len(m.faces)} faces" if m else ""))
        summary["timings"] = {k: round(v, 4) for k, v in r.timings.items()}
        summary["seconds"] = round(time.perf_counter() - t0, 3)
        with open(os.path.join(st, "recon.json"), "w") as f:
            json.dump(summary, f, indent=1)
    return summary


def write_novel_view(model, image: str, out: str, azimuth: float, elevation: float | None, opts: ReconOptions,
                     *, coarse: str | None = None, mask: str | None = None, matte: str = "auto") -> dict:
    """One novel view: the camera turned by ``azimuth`` degrees about the vertical axis from the input's,
    at ``elevation`` (default the input's). Writes OUT (and the coarse view if asked)."""
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles, relative_transform

    el = opts.elevation if elevation is None else elevation
    if not -89 <= el <= 89:
        raise UserError(f"--elevation must be in -89..89, got {el}")
    inp = load_image(image, model.cfg.image_size, mask, matte=matte)
    if opts.azimuth is None:
        from dataclasses import replace

        from .symmetry import resolve_azimuth

        opts = replace(opts, azimuth=resolve_azimuth(model, inp.rgb, inp.mask, opts.elevation, opts.fov,
                                                     opts.symmetry)["azimuth"])
    S = model.cfg.image_size
    K = intrinsics_from_fov(opts.fov, S, S)
    Ts = pose_from_angles(torch.tensor([opts.azimuth]), torch.tensor([opts.elevation]))
    Tt = pose_from_angles(torch.tensor([opts.azimuth + azimuth]), torch.tensor([el]))
    theta = relative_transform(Ts, Tt)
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
