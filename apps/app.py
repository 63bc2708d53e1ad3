"""``pc4novis app``: the web front-end (Gradio), over the same Python API as the CLI.

Upload a photo (or pick a bundled example) -> its mask over the framed photo
-> generated views and turntable -> the fused cloud and mesh in an interactive
3D view (the ``viewer.html`` that ``reconstruct`` writes, shown in an iframe)
-> downloads (PLY, mesh, a zip of the output folder). One reconstruction at a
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
AUX_WEIGHTS = ("matte", "azimuth64")  # shipped helpers, not view-synthesis models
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


def parse_azimuth(text: str) -> float | None:
    t = (text or "").strip().lower()
    if t in ("", "auto"):
        return None
    try:
        v = float(t)
    except ValueError:
        raise UserError(f"input azimuth must be a number of degrees or 'auto', got {text!r}")
    if v != v or abs(v) == float("inf"):
        raise UserError(f"input azimuth must be finite, got {text!r}")
    return v


def parse_elevations(text: str) -> tuple[float, ...]:
    try:
        els = tuple(float(x) for x in (text or "").split(",") if x.strip())
    except ValueError:
        raise UserError(f"orbit elevations must be numbers like 0,20, got {text!r}")
    if any(not -89 <= e <= 89 for e in els):
        raise UserError(f"orbit elevations must be in -89..89 degrees, got {text!r}")
    return els


def mask_overlay(rgb, mask, size: int = 256):
    """The framed photo with the background tinted red and the mask's outline, as a PIL image."""
    import numpy as np
    from PIL import Image
    from scipy.ndimage import binary_erosion

    im = rgb.permute(1, 2, 0).numpy().clip(0, 1)
    m = mask[0].numpy() > 0.5
    tint = np.array([1.0, 0.25, 0.25])
    out = np.where(m[..., None], im, 0.45 * im + 0.55 * tint)
    edge = m & ~binary_erosion(m)
    out[edge] = (0.0, 0.8, 0.2)
    return Image.fromarray(np.round(out * 255).astype(np.uint8)).resize((size, size), Image.NEAREST)


def parse_box(text: str | None) -> tuple[int, int, int, int] | None:
    """The page's box field: empty -> None, else ``nvs.options.box`` with a one-line error."""
    import argparse

    if not text or not text.strip():
        return None
    try:
        return O.box(text.strip())
    except argparse.ArgumentTypeError as exc:
        raise UserError(str(exc))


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

    def run(self, image: str, weights: str, views: int, elevations: str, mesh: str, azimuth: str,
            matte: str = "auto", fusion: str = "tsdf", on_stage=None, on_mask=None, refine: str = "none",
            box: str = "") -> dict:
        """Reconstruct ``image`` into a new run folder; returns {run_id, out, summary, overlay}.
        ``box``: "x0,y0,x1,y1" in the photo's pixels (the box prompt, as ``--box``), or empty."""
        from pc4novis.nvs.photo.load import load_image
        from pc4novis.recon.pipeline import write_input_reconstruction
        from pc4novis.recon.reconstruct import ReconOptions

        stage = on_stage or (lambda name, fraction: None)
        self.check_upload(image)
        box_t = parse_box(box)
        if not 1 <= int(views) <= 360:
            raise UserError(f"views must be in 1..360, got {views}")
        opts = ReconOptions(views=int(views), elevations=parse_elevations(elevations), azimuth=parse_azimuth(azimuth),
                            fusion=fusion)
        with self._lock:
            t0 = time.perf_counter()
            if self.opts.threads:
                import torch

                torch.set_num_threads(self.opts.threads)
            stage("loading the model", 0.0)
            model = self.model(weights)
            stage("reading the image and its mask", 0.05)
            inp = load_image(image, model.cfg.image_size, matte=matte, box=box_t, refine=refine)
            overlay = mask_overlay(inp.rgb, inp.mask)
            if on_mask:
                on_mask(overlay)
            run_id = uuid.uuid4().hex
            out = os.path.join(self.workdir, run_id)
            summary = write_input_reconstruction(model, inp, out, opts, mesh=None if mesh == "none" else mesh,
                                                 fmt="glb", weights=weights, gif=True, on_stage=stage, t0=t0)
            stage("packing the downloads", 0.95)
            zip_path = shutil.make_archive(os.path.join(self.workdir, f"pc4novis-{run_id[:8]}"), "zip", out)
        return {"run_id": run_id, "out": out, "summary": summary, "overlay": overlay, "zip": zip_path,
                "seconds": time.perf_counter() - t0}

    def viewer_path(self, run_id: str) -> str | None:
        p = os.path.join(self.workdir, run_id, "viewer.html")
        return p if RUN_ID.match(run_id) and os.path.isfile(p) else None


def _outputs(result: dict | None, status: str):
    """The values of the page's output components for a result (or for an error: status only)."""
    if result is None:
        return None, None, None, "", None, status
    out, s = result["out"], result["summary"]
    files = [os.path.join(out, "cloud.ply")] + ([os.path.join(out, s["mesh"]["file"])] if "mesh" in s else [])
    frame = (f'<iframe id="pc4novis-viewer" src="viewer/{result["run_id"]}" title="3D view" '
             'style="width:100%;height:480px;border:0;border-radius:8px"></iframe>')
    return (result["overlay"], os.path.join(out, "views.png"), os.path.join(out, "turntable.gif"), frame,
            files + [result["zip"]], status)


def build_app(opts: AppOptions):
    """The Gradio Blocks of the page, and the Reconstructor behind it."""
    os.environ.setdefault("GRADIO_ANALYTICS_ENABLED", "False")
    import gradio as gr

    from pc4novis.nvs.photo.matte import MATTE_METHODS
    from pc4novis.nvs.photo.refine import DEFAULT_REFINE, REFINE_METHODS
    from pc4novis.recon.fusion import FUSION_METHODS
    from pc4novis.recon.mesh import MESH_METHODS

    rec = Reconstructor(opts)
    models = shipped_weights()
    default = opts.weights or os.environ.get("PC4NOVIS_WEIGHTS") or models.get("pc4novis64") or next(iter(models.values()), "")
    choices = [(n, p) for n, p in models.items()]
    if default and default not in models.values():
        choices.insert(0, (os.path.basename(default), default))

    requests = itertools.count(1)

    def reconstruct(upload, weights, views, elevations, mesh, azimuth, matte, fusion, refine, box,
                    progress=gr.Progress()):
        n = next(requests)  # in the status line, so a result is told from the previous one
        name = os.path.basename(upload) if upload else ""
        try:
            r = rec.run(upload, weights, views, elevations, mesh, azimuth, matte, fusion,
                        on_stage=lambda stage, f: progress(f, desc=stage), refine=refine, box=box)
        except UserError as exc:  # name the user's file, not Gradio's temp copy
            return _outputs(None, f"**error:** {str(exc).replace(upload or '', name)} (request {n})")
        except Exception as exc:  # never a traceback in the page
            return _outputs(None, f"**error:** internal error ({type(exc).__name__}: {exc}) (request {n})")
        s = r["summary"]
        notes = "".join(f"\n- note: {t.replace(upload, name)}" for t in s.get("notes", []))
        mesh_txt = f", mesh {s['mesh']['faces']} faces" if "mesh" in s else ""
        return _outputs(r, f"**done** in {r['seconds']:.1f} s: {s['points']} points{mesh_txt}; input azimuth "
                           f"{s['input_azimuth']:.0f}° (request {n}){notes}")

    with gr.Blocks(title="pc4novis") as demo:
        gr.Markdown("# pc4novis\nOne photo of an object → views all around it → a coloured 3D point cloud and mesh.")
        with gr.Row():
            with gr.Column(scale=1):
                upload = gr.File(label="photo (PNG, JPEG, WebP, …)", file_types=["image"], type="filepath",
                                 elem_id="upload")
                gr.Examples(examples=[[p] for p in example_images()], inputs=[upload], label="bundled examples",
                            elem_id="examples")
                with gr.Accordion("options", open=False):
                    weights = gr.Dropdown(choices=choices, value=default, label="weights", elem_id="weights")
                    views = gr.Slider(4, 72, value=18, step=1, label="views per orbit elevation")
                    elevations = gr.Textbox(value="", label="orbit elevations (degrees, e.g. 0,20; empty: the input's)")
                    mesh = gr.Dropdown(choices=["none", *MESH_METHODS], value="poisson", label="mesh")
                    azimuth = gr.Textbox(value="auto", label="input azimuth (degrees, or auto)")
                    matte = gr.Dropdown(choices=list(MATTE_METHODS), value="auto", label="background removal")
                    fusion = gr.Dropdown(choices=list(FUSION_METHODS), value="tsdf", label="fusion")
                    refine = gr.Dropdown(choices=list(REFINE_METHODS), value=DEFAULT_REFINE, label="mask refinement")
                    box = gr.Textbox(value="", label="object box x0,y0,x1,y1 (photo pixels; when the mask is wrong)",
                                     elem_id="box")
                go = gr.Button("Reconstruct", variant="primary", elem_id="run")
                status = gr.Markdown(elem_id="status")
                overlay = gr.Image(label="mask over the framed photo (red: background)", type="pil",
                                   interactive=False, elem_id="overlay")
            with gr.Column(scale=2):
                viewer = gr.HTML(elem_id="viewer")
                with gr.Row():
                    sheet = gr.Image(label="generated views", interactive=False, elem_id="views")
                    turntable = gr.Image(label="turntable", interactive=False, elem_id="turntable")
                files = gr.File(label="downloads", file_count="multiple", interactive=False, elem_id="downloads")
        go.click(reconstruct, [upload, weights, views, elevations, mesh, azimuth, matte, fusion, refine, box],
                 [overlay, sheet, turntable, viewer, files, status], concurrency_limit=1)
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
                              footer_links=[], allowed_paths=[rec.workdir])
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
