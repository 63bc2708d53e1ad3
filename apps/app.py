"""``pc4novis app``: the web front-end (Gradio), over the same Python API as the CLI.

Upload a photo (or pick a bundled example) -> the photo, on which a box can be
dragged round the object, and its mask over it at the photo's resolution (the
cut-out step; a mask image can be uploaded instead) -> generated views and
turntable -> the fused cloud and mesh in an interactive 3D view (the
``viewer.html`` that ``reconstruct`` writes, shown in an iframe) -> downloads
(PLY, mesh, a zip of the output folder). One reconstruction at a
time per worker; the others wait in Gradio's queue. Needs the ``app`` extra
(``pip install -e ".[app]"``).
"""

from __future__ import annotations

import itertools
import os
import re
import shutil
import tempfile
import threading
import time
import uuid
from dataclasses import dataclass
from typing import ClassVar

from pc4novis import shipped
from pc4novis.nvs import options as O
from pc4novis.nvs.errors import UserError

EXAMPLES_DIR = shipped("examples", "images")
WEIGHTS_DIR = shipped("weights")
AUX_WEIGHTS = ("matte", "azimuth64", "elevation64", "u2netp")  # shipped helpers, not view-synthesis models
RUN_ID = re.compile(r"^[0-9a-f]{32}$")


@dataclass
class AppOptions:
    """``pc4novis app``: the web app (upload a photo, turn the cloud and mesh in 3D, download them)."""

    EXAMPLES: ClassVar[str] = 'pc4novis app --port 7860     (then open http://127.0.0.1:7860)'

    host: str = O.option("127.0.0.1", "address to serve on (127.0.0.1: this machine only; 0.0.0.0: the network)")
    port: int = O.option(7860, "", parse=O.positive_int)
    weights: str | None = O.option(None, "default model (else $PC4NOVIS_WEIGHTS, else the shipped default; the page "
                                         "also lists the shipped ones)")
    max_upload_mb: float = O.option(25.0, "uploads over this are refused", parse=O.positive)
    queue_size: int = O.option(16, "requests that may wait beyond the running one", parse=O.positive_int)
    workdir: str | None = O.option(None, "where run folders are kept (default: a temp folder)")
    device: str = O.option("auto", cli=False)  # the shell's common --device / --threads
    threads: int | None = O.option(None, cli=False)


def shipped_weights() -> dict[str, str]:
    """Name -> path of the shipped view-synthesis models (weights/*.safetensors with a card)."""
    out = {}
    for n in sorted(os.listdir(WEIGHTS_DIR)) if os.path.isdir(WEIGHTS_DIR) else []:
        stem = n[:-len(".safetensors")]
        if n.endswith(".safetensors") and stem not in AUX_WEIGHTS and os.path.isfile(os.path.join(WEIGHTS_DIR, stem + ".json")):
            out[stem] = os.path.join(WEIGHTS_DIR, n)
    return out


def example_images() -> list[str]:
    from pc4novis.nvs.photo.read import IMAGE_SUFFIXES

    return [os.path.join(EXAMPLES_DIR, n) for n in sorted(os.listdir(EXAMPLES_DIR)) if n.lower().endswith(IMAGE_SUFFIXES)]


def parse_azimuth(text: str, what: str = "input azimuth") -> float | None:
    t = (text or "").strip().lower()
    if t in ("", "auto"):
        return None
    try:
        v = float(t)
    except ValueError:
        raise UserError(f"{what} must be a number of degrees or 'auto', got {text!r}")
    if v != v or abs(v) == float("inf"):
        raise UserError(f"{what} must be finite, got {text!r}")
    return v


def parse_elevations(text: str) -> tuple[float, ...]:
    try:
        els = tuple(float(x) for x in (text or "").split(",") if x.strip())
    except ValueError:
        raise UserError(f"orbit elevations must be numbers like 0,20, got {text!r}")
    if any(not -89 <= e <= 89 for e in els):
        raise UserError(f"orbit elevations must be in -89..89 degrees, got {text!r}")
    return els


def photo_overlay(photo):
    """The mask over the photo at the photo's working resolution (``recon.preview.photo_mask_pictures``)."""
    from pc4novis.recon.preview import photo_mask_pictures

    return photo_mask_pictures(photo.rgb, photo.mask, photo.original_size)[1]


def photo_preview(path: str, workdir: str) -> tuple[str, float]:
    """A copy of the uploaded photo the browser can show (HEIC / AVIF / 16-bit become an 8-bit PNG) at the size the
    mask is made at, and that size's scale (1: the photo's own; boxes are read in the preview's pixels)."""
    import numpy as np
    from PIL import Image

    from pc4novis.nvs.photo.read import read_photo

    photo = read_photo(path)
    out = os.path.join(workdir, f"preview-{uuid.uuid4().hex}.png")
    rgb = np.round(np.clip(photo.rgba[..., :3], 0, 1) * 255).astype(np.uint8)
    Image.fromarray(rgb).save(out, compress_level=1)
    return out, photo.scale


def parse_box(text: str | None) -> tuple[int, int, int, int] | None:
    """The page's box field: empty -> None, else ``nvs.options.box`` with a one-line error."""
    import argparse

    if not text or not text.strip():
        return None
    try:
        return O.box(text.strip())
    except argparse.ArgumentTypeError as exc:
        raise UserError(str(exc))


@dataclass
class Prompt:
    """What the user said about the object beyond the photo: a box ("x0,y0,x1,y1" in the preview's pixels, which
    are ``scale`` x the photo's), or a mask file."""

    box: str = ""
    mask: str | None = None
    scale: float = 1.0


class Reconstructor:
    """Models loaded once per weights file; one reconstruction at a time; each run in its own folder."""

    def __init__(self, opts: AppOptions):
        self.opts = opts
        self.workdir = opts.workdir or tempfile.mkdtemp(prefix="pc4novis-app-")
        os.makedirs(self.workdir, exist_ok=True)
        self._models: dict = {}
        self._lock = threading.Lock()

    def model(self, weights: str):
        if weights not in self._models:
            from pc4novis.nvs.weights import load_model

            self._models[weights] = load_model(weights, self.opts.device)[0]
        return self._models[weights]

    def check_upload(self, path: str | None) -> str:
        if not path:
            raise UserError("no image: upload a photo or pick an example")
        if not os.path.isfile(path):
            raise UserError("the upload did not arrive; try again")
        size = os.path.getsize(path)
        if size == 0:
            raise UserError(f"{os.path.basename(path)} is empty (0 bytes)")
        if size > self.opts.max_upload_mb * 2 ** 20:
            raise UserError(f"{os.path.basename(path)} is {size / 2 ** 20:.1f} MB; the limit is "
                            f"{self.opts.max_upload_mb:g} MB")
        return path

    def cutout(self, image: str, weights: str, matte: str = "auto", refine: str = "none",
               prompt: Prompt | None = None):
        """The mask of ``image`` as the reconstruction would use it: (InputImage, overlay at the photo's resolution),
        with the user's ``prompt``. A MaskedError carries the mask of a photo it stopped on."""
        from pc4novis.nvs.photo.load import load_image

        prompt = prompt or Prompt()
        self.check_upload(image)
        box_t = parse_box(prompt.box)
        if box_t is not None and prompt.scale != 1.0:
            box_t = tuple(int(round(v / prompt.scale)) for v in box_t)
        inp = load_image(image, self.model(weights).cfg.image_size, prompt.mask or None, matte=matte, box=box_t,
                         refine=refine)
        return inp, photo_overlay(inp.photo)

    def run(self, image: str, weights: str, views: int, elevations: str, mesh: str, azimuth: str,
            matte: str = "auto", fusion: str = "tsdf", on_stage=None, refine: str = "none",
            prompt: Prompt | None = None) -> dict:
        """Reconstruct ``image`` into a new run folder; returns {run_id, out, summary, overlay}. ``prompt``: the
        user's box (as ``--box``) or mask file (as ``--mask``)."""
        from pc4novis.recon.pipeline import write_input_reconstruction
        from pc4novis.recon.jobs import ReconOptions, WriteOptions

        stage = on_stage or (lambda name, fraction: None)
        self.check_upload(image)
        if not 1 <= int(views) <= 360:
            raise UserError(f"views must be in 1..360, got {views}")
        opts = ReconOptions(views=int(views), orbit_elevations=parse_elevations(elevations),
                            input_azimuth=parse_azimuth(azimuth), fusion=fusion)
        with self._lock:
            t0 = time.perf_counter()
            if self.opts.threads:
                import torch

                torch.set_num_threads(self.opts.threads)
            stage("loading the model", 0.0)
            self.model(weights)
            stage("reading the image and its mask", 0.05)
            inp, overlay = self.cutout(image, weights, matte, refine, prompt)
            run_id = uuid.uuid4().hex
            out = os.path.join(self.workdir, run_id)
            write = WriteOptions(mesh=None if mesh == "none" else mesh, format="glb", gif=True)
            summary = write_input_reconstruction(self.model(weights), inp, out, opts, write, weights=weights,
                                                 on_stage=stage, t0=t0)
            stage("packing the downloads", 0.95)
            zip_path = shutil.make_archive(os.path.join(self.workdir, f"pc4novis-{run_id[:8]}"), "zip", out)
        return {"run_id": run_id, "out": out, "summary": summary, "overlay": overlay, "zip": zip_path,
                "seconds": time.perf_counter() - t0}

    def fuse(self, images: list[str], weights: str, mesh: str, turntable: bool = False, step: str = "",
             on_stage=None) -> dict:
        """Several photos of one object fused into one cloud in a new run folder (``recon.pipeline.write_fusion``,
        as ``pc4novis fuse [--turntable [--azimuth-step DEG]]``); returns what ``run`` returns."""
        from pc4novis.recon.jobs import FuseJob, ImageOptions, ReconOptions, WriteOptions
        from pc4novis.recon.pipeline import write_fusion

        stage = on_stage or (lambda name, fraction: None)
        images = [self.check_upload(p) for p in images or []]
        if len(images) < 2:
            raise UserError("give two or more photos of one object to fuse (one photo: Reconstruct)")
        azimuth_step = parse_azimuth(step or "auto", "the turn between photos")
        with self._lock:
            t0 = time.perf_counter()
            stage("reading the photos, fusing their clouds", 0.05)
            run_id = uuid.uuid4().hex
            out = os.path.join(self.workdir, run_id)
            job = FuseJob(images=images, output=out, turntable=bool(turntable), azimuth_step=azimuth_step)
            write = WriteOptions(mesh=None if mesh == "none" else mesh, format="glb", gif=True)
            summary = write_fusion(lambda: self.model(weights), job, ReconOptions(), ImageOptions(), write=write)
            stage("packing the downloads", 0.95)
            zip_path = shutil.make_archive(os.path.join(self.workdir, f"pc4novis-{run_id[:8]}"), "zip", out)
        return {"run_id": run_id, "out": out, "summary": summary, "overlay": None, "zip": zip_path,
                "seconds": time.perf_counter() - t0}

    def viewer_path(self, run_id: str) -> str | None:
        p = os.path.join(self.workdir, run_id, "viewer.html")
        return p if RUN_ID.match(run_id) and os.path.isfile(p) else None


def _outputs(result: dict | None, status: str, overlay=None):
    """The values of the page's output components for a result (or for an error: the mask if there was one, and
    the status)."""
    if result is None:
        return overlay, None, None, "", None, status
    out, s = result["out"], result["summary"]
    files = [os.path.join(out, "cloud.ply")] + ([os.path.join(out, s["mesh"]["file"])] if "mesh" in s else [])
    frame = (f'<iframe id="pc4novis-viewer" src="viewer/{result["run_id"]}" title="3D view" '
             'style="width:100%;height:480px;border:0;border-radius:8px"></iframe>')
    return (result["overlay"], os.path.join(out, "views.png"), os.path.join(out, "turntable.gif"), frame,
            files + [result["zip"]], status)


def user_message(exc: Exception, upload: str | None) -> str:
    """One line for the page: the user's file named by its own name, never a temp path or a class name."""
    if not isinstance(exc, UserError):
        return "internal error: the reconstruction failed (the server's log has the details)"
    text = str(exc)
    if upload:
        text = text.replace(upload, os.path.basename(upload))
    return re.sub(r"(/[^\s/]+)*/(tmp|gradio)[^\s]*/([^\s/]+)", r"\3", text)


# Drag a box on the photo (#photo img): the box field (#box) gets x0,y0,x1,y1 in the image's own pixels (the image
# is shown scaled, "object-fit" inside its frame), then "Cut out" is pressed.
BOX_JS = r"""
() => {
  if (window.pc4novisBox) return;
  window.pc4novisBox = true;
  let start = null, rect = null;
  const shown = (im) => {  // the drawn bitmap's rectangle inside the <img> element (object-fit contain / scale-down)
    const r = im.getBoundingClientRect(), fit = getComputedStyle(im).objectFit;
    let s = Math.min(r.width / im.naturalWidth, r.height / im.naturalHeight);
    if (fit === "scale-down") s = Math.min(s, 1);
    if (fit === "fill" || fit === "" ) s = r.width / im.naturalWidth;
    const w = im.naturalWidth * s, h = im.naturalHeight * s;
    return {left: r.left + (r.width - w) / 2, top: r.top + (r.height - h) / 2, s: s};
  };
  const at = (e, im) => {
    const b = shown(im);
    return [Math.max(0, Math.min(im.naturalWidth, Math.round((e.clientX - b.left) / b.s))),
            Math.max(0, Math.min(im.naturalHeight, Math.round((e.clientY - b.top) / b.s)))];
  };
  document.addEventListener("pointerdown", (e) => {
    const im = document.querySelector("#photo img");
    if (!im || e.target !== im) return;
    e.preventDefault();
    start = {p: at(e, im), x: e.clientX, y: e.clientY, im: im};
    rect = document.createElement("div");
    rect.id = "pc4novis-box";
    rect.style.cssText = "position:fixed;border:2px solid #22dd44;pointer-events:none;z-index:1000";
    document.body.appendChild(rect);
  });
  document.addEventListener("pointermove", (e) => {
    if (!start) return;
    Object.assign(rect.style, {left: Math.min(e.clientX, start.x) + "px", top: Math.min(e.clientY, start.y) + "px",
                               width: Math.abs(e.clientX - start.x) + "px", height: Math.abs(e.clientY - start.y) + "px"});
  });
  document.addEventListener("pointerup", (e) => {
    if (!start) return;
    const a = start.p, b = at(e, start.im);
    start = null;
    rect.remove();
    const box = [Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.max(a[0], b[0]), Math.max(a[1], b[1])];
    if (box[2] - box[0] < 4 || box[3] - box[1] < 4) return;  // a click, not a box
    const field = document.querySelector("#box textarea, #box input");
    field.value = box.join(",");
    field.dispatchEvent(new Event("input", {bubbles: true}));
    setTimeout(() => document.querySelector("#cutout").click(), 50);  // the page cuts the photo out again
  });
}
"""


def _handlers(rec: Reconstructor):
    """The page's actions over ``rec``: (show_photo, cutout, reconstruct, fuse)."""
    import gradio as gr

    from pc4novis.nvs.photo.load import MaskedError

    requests = itertools.count(1)  # in the status line, so an answer is told from the previous one

    def show_photo(upload):
        """A new photo: shown (the box is drawn on it), the box and the mask emptied."""
        if not upload:
            return None, 1.0, "", None
        try:
            preview, scale = photo_preview(rec.check_upload(upload), rec.workdir)
        except Exception:  # the message comes with the cut-out
            return None, 1.0, "", None
        return preview, scale, "", None

    def cutout(upload, weights, matte, refine, box, mask_file, scale):
        """The mask over the photo, before any reconstruction, with what the doubt says."""
        if not upload:  # the upload was cleared: nothing to say
            return gr.skip(), gr.skip()
        n = next(requests)
        try:
            inp, overlay = rec.cutout(upload, weights, matte, refine, Prompt(box, mask_file, float(scale or 1.0)))
        except MaskedError as exc:
            return photo_overlay(exc.photo), f"**error:** {user_message(exc, upload)} (request {n})"
        except Exception as exc:
            return None, f"**error:** {user_message(exc, upload)} (request {n})"
        doubt = (f"\n- the automatic mask {inp.doubt}: drag a box round the object on the photo, or upload a mask"
                 if inp.doubt else "")
        return overlay, f"**mask** ({inp.mask_source}): check it, then Reconstruct (request {n}){doubt}"

    def reconstruct(upload, weights, views, elevations, mesh, azimuth, matte, fusion, refine, box, mask_file, scale,
                    progress=gr.Progress()):
        n = next(requests)
        try:
            r = rec.run(upload, weights, views, elevations, mesh, azimuth, matte, fusion,
                        on_stage=lambda stage, f: progress(f, desc=stage), refine=refine,
                        prompt=Prompt(box, mask_file, float(scale or 1.0)))
        except MaskedError as exc:  # the mask it stopped on is shown
            return _outputs(None, f"**error:** {user_message(exc, upload)} (request {n})", photo_overlay(exc.photo))
        except Exception as exc:  # never a traceback, a temp path or a class name in the page
            return _outputs(None, f"**error:** {user_message(exc, upload)} (request {n})")
        s = r["summary"]
        notes = "".join(f"\n- note: {user_message(UserError(t), upload)}" for t in s.get("notes", []))
        mesh_txt = f", mesh {s['mesh']['faces']} faces" if "mesh" in s else ""
        return _outputs(r, f"**done** in {r['seconds']:.1f} s: {s['points']} points{mesh_txt}; mask "
                           f"{s['mask_source']}; input azimuth {s['input_azimuth']:.0f}° (request {n}){notes}")

    def fuse(photos, weights, mesh, turntable, step, progress=gr.Progress()):
        n = next(requests)
        try:
            r = rec.fuse(photos, weights, mesh, turntable, step, on_stage=lambda stage, f: progress(f, desc=stage))
        except Exception as exc:  # as reconstruct: one line, the user's own file names
            msg = user_message(exc, None)
            for p in photos or []:
                msg = msg.replace(p, os.path.basename(p))
            return _outputs(None, f"**error:** {msg} (request {n})")
        s = r["summary"]
        mesh_txt = f", mesh {s['mesh']['faces']} faces" if "mesh" in s else ""
        how = "equal turns (turntable)" if turntable else "cameras estimated"
        return _outputs(r, f"**done** in {r['seconds']:.1f} s: {len(photos)} photos fused ({how}), {s['points']} "
                           f"points{mesh_txt} (request {n})")

    return show_photo, cutout, reconstruct, fuse


def _options(choices, default):
    """The options accordion's components, by name."""
    import gradio as gr

    from pc4novis.nvs.photo.matte import MATTE_METHODS
    from pc4novis.nvs.photo.refine import DEFAULT_REFINE, REFINE_METHODS
    from pc4novis.recon.fusion import FUSION_METHODS
    from pc4novis.recon.mesh import MESH_METHODS

    with gr.Accordion("options", open=False):
        return {"weights": gr.Dropdown(choices=choices, value=default, label="weights", elem_id="weights"),
                "views": gr.Slider(4, 72, value=18, step=1, label="views per orbit elevation"),
                "elevations": gr.Textbox(value="", label="orbit elevations (degrees, e.g. 0,20; empty: the input's)"),
                "mesh": gr.Dropdown(choices=["none", *MESH_METHODS], value="tsdf", label="mesh"),
                "azimuth": gr.Textbox(value="auto", label="input azimuth (degrees, or auto)"),
                "matte": gr.Dropdown(choices=list(MATTE_METHODS), value="auto", label="background removal"),
                "fusion": gr.Dropdown(choices=list(FUSION_METHODS), value="tsdf", label="fusion"),
                "refine": gr.Dropdown(choices=list(REFINE_METHODS), value=DEFAULT_REFINE, label="mask refinement")}


def build_app(opts: AppOptions):
    """The Gradio Blocks of the page, and the Reconstructor behind it."""
    os.environ.setdefault("GRADIO_ANALYTICS_ENABLED", "False")
    import gradio as gr

    rec = Reconstructor(opts)
    models = shipped_weights()
    default = opts.weights or os.environ.get("PC4NOVIS_WEIGHTS") or models.get("pc4novis64") or next(iter(models.values()), "")
    choices = [(n, p) for n, p in models.items()]
    if default and default not in models.values():
        choices.insert(0, (os.path.basename(default), default))
    show_photo, cutout, reconstruct, fuse = _handlers(rec)
    with gr.Blocks(title="pc4novis") as demo:
        gr.Markdown("# pc4novis\nOne photo of an object → views all around it → a coloured 3D point cloud and mesh.")
        scale = gr.State(1.0)
        with gr.Row():
            with gr.Column(scale=1):
                upload = gr.File(label="photo (PNG, JPEG, HEIC, AVIF, WebP, …)", file_types=["image"],
                                 type="filepath", elem_id="upload")
                gr.Examples(examples=[[p] for p in example_images()], inputs=[upload], label="bundled examples",
                            elem_id="examples")
                photo = gr.Image(label="the photo: drag a box round the object when the mask is wrong",
                                 type="filepath", interactive=False, buttons=[], elem_id="photo")
                box = gr.Textbox(value="", label="object box x0,y0,x1,y1 (photo pixels; drag on the photo or type, "
                                                 "Enter)", elem_id="box")
                mask_file = gr.File(label="or a mask image (white = object, the photo's size)", file_types=["image"],
                                    type="filepath", height=90, elem_id="mask_upload")
                o = _options(choices, default)
                with gr.Row():
                    cut = gr.Button("Cut out", elem_id="cutout")
                    go = gr.Button("Reconstruct", variant="primary", elem_id="run")
                with gr.Accordion("several photos of one object (fuse)", open=False):
                    photos = gr.File(label="two or more photos, in the order taken", file_count="multiple",
                                     file_types=["image"], type="filepath", elem_id="photos")
                    with gr.Row():
                        table = gr.Checkbox(label="turntable: equal turns between them", elem_id="turntable_order")
                        step = gr.Textbox(value="auto", label="turn between photos (degrees, or auto)",
                                          elem_id="step")
                    fuse_btn = gr.Button("Fuse photos", elem_id="fuse")
                status = gr.Markdown(elem_id="status")
                overlay = gr.Image(label="the mask over the photo (dark red: background)", type="pil",
                                   interactive=False, elem_id="overlay")
            with gr.Column(scale=2):
                viewer = gr.HTML(elem_id="viewer")
                with gr.Row():
                    sheet = gr.Image(label="generated views", interactive=False, elem_id="views")
                    turntable = gr.Image(label="turntable", interactive=False, elem_id="turntable")
                files = gr.File(label="downloads", file_count="multiple", interactive=False, elem_id="downloads")
        cut_in = [upload, o["weights"], o["matte"], o["refine"], box, mask_file, scale]
        one_bar = {"show_progress_on": [status], "concurrency_limit": 1}  # one progress bar, on the status
        upload.change(show_photo, [upload], [photo, scale, box, mask_file], show_progress="hidden").then(
            cutout, cut_in, [overlay, status], **one_bar)
        for trigger in (cut.click, box.submit, mask_file.upload):
            trigger(cutout, cut_in, [overlay, status], **one_bar)
        go.click(reconstruct, [upload, *(o[k] for k in ("weights", "views", "elevations", "mesh", "azimuth", "matte",
                                                         "fusion", "refine")), box, mask_file, scale],
                 [overlay, sheet, turntable, viewer, files, status], **one_bar)
        fuse_btn.click(fuse, [photos, o["weights"], o["mesh"], table, step],
                       [overlay, sheet, turntable, viewer, files, status], **one_bar)
    demo.queue(max_size=opts.queue_size, default_concurrency_limit=1)
    return demo, rec


def make_server(opts: AppOptions):
    """A FastAPI app: the Gradio page at / and each run's viewer.html at /viewer/RUN_ID."""
    import gradio as gr
    from fastapi import FastAPI, HTTPException
    from fastapi.responses import FileResponse

    demo, rec = build_app(opts)
    app = FastAPI()

    @app.get("/viewer/{run_id}")
    def viewer(run_id: str):
        p = rec.viewer_path(run_id)
        if p is None:
            raise HTTPException(404, "no such run")
        return FileResponse(p, media_type="text/html")

    theme = gr.themes.Default(font=["system-ui", "sans-serif"], font_mono=["ui-monospace", "monospace"])  # no web fonts
    app = gr.mount_gradio_app(app, demo, path="/", max_file_size=f"{opts.max_upload_mb:g}mb", theme=theme,
                              footer_links=[], allowed_paths=[rec.workdir], js=BOX_JS)
    return app, rec


def serve(opts: AppOptions) -> None:
    """Run the app until interrupted."""
    import importlib.util

    if importlib.util.find_spec("gradio") is None:
        raise UserError("the web app needs the app extra: pip install -e \".[app]\" (Gradio)")
    if opts.weights and not os.path.isfile(opts.weights):
        raise UserError(f"weights not found: {opts.weights}")
    import uvicorn

    app, rec = make_server(opts)
    print(f"pc4novis app on http://{opts.host}:{opts.port} (runs kept in {rec.workdir})", flush=True)
    uvicorn.run(app, host=opts.host, port=opts.port, log_level="warning")
