"""The web app and viewer.html in a real browser (headless Chromium driven by Playwright).

The example photo goes through the page as a user would: upload, Reconstruct,
the 3D view shows the object and turns under a mouse drag, the PLY downloads
with the point count of recon.json; bad uploads give a message in the page and
the next upload still works. Screenshots go to $PC4NOVIS_SCREENSHOTS when set
(the README's pictures are made so).
"""

import io
import json
import os
import re
import socket
import statistics
import subprocess
import sys
import time
import urllib.request
import zipfile

import pytest

from browser import CHROMIUM_ARGS, canvas_pixels, changed_share, chromium_path, drag, object_share, ply_vertex_count
from conftest import ROOT

EXAMPLE = os.path.join(ROOT, "examples", "images", "armchair.png")
RECON_ARGS = ("--mesh", "tsdf", "--format", "glb", "--gif", "--threads", "2")  # what the page does too


def _screenshot(page, name):
    d = os.environ.get("PC4NOVIS_SCREENSHOTS")
    if d:
        os.makedirs(d, exist_ok=True)
        page.screenshot(path=os.path.join(d, name))


@pytest.fixture(scope="module")
def browser():
    exe = chromium_path()
    sync_playwright = pytest.importorskip("playwright.sync_api").sync_playwright
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        yield b
        b.close()


def _cli_reconstruct(out):
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "pc4novis.apps.cli", "reconstruct", EXAMPLE, "-o", str(out), *RECON_ARGS],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return time.perf_counter() - t


@pytest.fixture(scope="module")
def cli_runs(tmp_path_factory):
    """Three CLI reconstructions of the example (the last one's folder is kept for the viewer test)."""
    d = tmp_path_factory.mktemp("cli")
    times = [_cli_reconstruct(d / f"run{i}") for i in range(3)]
    return {"seconds": times, "out": d / "run2"}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def app_url(tmp_path_factory):
    pytest.importorskip("gradio")
    port = _free_port()
    work = tmp_path_factory.mktemp("app")
    log = open(work / "server.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "pc4novis.apps.cli", "app", "--port", str(port), "--workdir", str(work / "runs"),
                             "--threads", "2", "--max-upload-mb", "5"], cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/"
    try:
        deadline = time.time() + 120
        while True:
            try:
                urllib.request.urlopen(url, timeout=2).read(100)
                break
            except OSError:
                if proc.poll() is not None or time.time() > deadline:
                    log.close()
                    pytest.fail("the app did not start:\n" + (work / "server.log").read_text()[-3000:])
                time.sleep(0.5)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(10)
        log.close()
    assert proc.returncode is not None


def _clear(page):
    """Empty the upload box (a file in it hides the file input) as a user does with its × button."""
    if not page.locator("#upload input[type=file]").count():
        page.click("#upload button[aria-label=Clear]")
        page.wait_for_selector("#upload input[type=file]", state="attached")


STATUS = "#status [data-testid=markdown]"  # the message itself, not the progress overlay beside it


def _request(page) -> int:
    """The request number the status line ends with (0 before the first)."""
    m = re.findall(r"request (\d+)", page.inner_text(STATUS))
    return int(m[-1]) if m else 0


def _status_past(page, n: int, timeout_s=120) -> str:
    """The status once it answers a request after number ``n``."""
    page.wait_for_function("([sel, n]) => { const s = document.querySelector(sel); const m = s && "
                           "s.innerText.match(/request (\\d+)/g); return m && +m[m.length - 1].split(' ')[1] > n; }",
                           arg=[STATUS, n], timeout=timeout_s * 1000)
    return page.inner_text(STATUS).strip()


def _submit(page, path, timeout_s=120):
    """Upload ``path`` (the page cuts it out at once), press Reconstruct; returns (status text, seconds from click
    to status)."""
    _clear(page)
    n = _request(page)
    page.set_input_files("#upload input[type=file]", path)
    page.wait_for_selector("#upload button[aria-label=Clear]")  # the upload has arrived
    _status_past(page, n, timeout_s)  # the cut-out's answer
    n = _request(page)
    t = time.perf_counter()
    page.click("#run")
    status = _status_past(page, n, timeout_s)
    return status, time.perf_counter() - t


def _check_canvas(page, frame, name):
    """The 3D view shows the object (>= 2 % of its pixels) and a drag turns it (pixels change)."""
    frame.wait_for_function("() => window.pc4novisViewer && window.pc4novisViewer.ready", timeout=30000)
    before = canvas_pixels(frame)
    assert object_share(before) >= 0.02, f"the 3D view shows almost nothing ({object_share(before):.3%})"
    _screenshot(page, name)
    box = frame.locator("#view canvas").bounding_box()
    drag(page, box)
    page.wait_for_timeout(300)
    after = canvas_pixels(frame)
    assert object_share(after) >= 0.02
    assert changed_share(before, after) >= 0.01, "a mouse drag did not turn the view"
    frame.select_option("#show", "mesh")
    page.wait_for_timeout(200)
    mesh = canvas_pixels(frame)
    assert object_share(mesh) >= 0.02 and changed_share(after, mesh) >= 0.01, "the mesh toggle shows no mesh"
    frame.select_option("#show", "cloud")


def test_viewer_html_from_file_url(browser, cli_runs):
    out = cli_runs["out"]
    page = browser.new_page(viewport={"width": 800, "height": 600})
    page.goto((out / "viewer.html").as_uri())
    info = page.wait_for_function("() => window.pc4novisViewer && window.pc4novisViewer.ready && "
                                  "window.pc4novisViewer", timeout=30000).json_value()
    rj = json.load(open(out / "recon.json"))
    assert info["points"] == rj["points"] and info["meshFaces"] == rj["mesh"]["faces"]
    _check_canvas(page, page.main_frame, "viewer.png")
    page.close()


def test_app_upload_view_download_and_bad_uploads(browser, app_url, cli_runs, tmp_path, capsys):
    page = browser.new_page(viewport={"width": 1280, "height": 1000})
    page.goto(app_url)
    page.wait_for_selector("#run")
    times = []
    for i in range(3):
        status, sec = _submit(page, EXAMPLE)
        assert status.startswith("done"), status
        times.append(sec)
    frame = page.frame_locator("#pc4novis-viewer").locator("body")  # wait for the iframe to exist
    frame.wait_for(state="attached")
    viewer = next(f for f in page.frames if f.url.rstrip("/").split("/")[-2:-1] == ["viewer"])
    _check_canvas(page, viewer, "app.png")

    links = page.eval_on_selector_all("#downloads a", "els => els.map(e => e.href)")
    ply = next(h for h in links if h.endswith("cloud.ply"))
    zp = next(h for h in links if h.endswith(".zip"))
    assert any(h.endswith("mesh.glb") for h in links)
    with zipfile.ZipFile(io.BytesIO(page.request.get(zp).body())) as z:
        rj = json.loads(z.read("recon.json"))
        assert {"cloud.ply", "views.png", "viewer.html", "mesh.glb", "turntable.gif"} <= set(z.namelist())
    assert ply_vertex_count(page.request.get(ply).body()) == rj["points"]
    assert re.search(rf"{rj['points']} points", status)

    # bad uploads: one message in the page within 5 s each, and the page still works afterwards
    (tmp_path / "empty.png").write_bytes(b"")
    (tmp_path / "text.png").write_text("this is not an image\n")
    from malformed import _huge_png_header

    (tmp_path / "huge.png").write_bytes(_huge_png_header(30000, 30000))
    for name, expect in (("empty.png", "empty"), ("text.png", "cannot read"), ("huge.png", "pixels")):
        status, sec = _submit(page, str(tmp_path / name), timeout_s=5)
        assert status.startswith("error:") and expect in status and name in status, status
        assert "Traceback" not in page.content() and "/gradio/" not in status
        assert sec <= 5
    # over the size limit (the fixture's --max-upload-mb 5): refused at upload, a message in the page
    (tmp_path / "big.png").write_bytes(os.urandom(6 * 2 ** 20))
    _clear(page)
    page.set_input_files("#upload input[type=file]", str(tmp_path / "big.png"))
    page.wait_for_function("() => /exceed the maximum allowed size/.test(document.body.innerText)", timeout=5000)
    page.locator("#upload input[type=file]").wait_for(state="attached")
    status, _ = _submit(page, EXAMPLE)
    assert status.startswith("done"), status
    # a bundled example, picked instead of uploaded
    _clear(page)
    n = _request(page)
    page.locator("#examples").get_by_text("car.png", exact=True).click()
    page.wait_for_selector("#upload button[aria-label=Clear]")
    _status_past(page, n)
    n = _request(page)
    page.click("#run")
    status = _status_past(page, n)
    assert status.startswith("done"), status
    page.close()

    cli, app = statistics.median(cli_runs["seconds"]), statistics.median(times)
    with capsys.disabled():
        print(f"\n[app timing] page to result: median {app:.2f} s of {[round(t, 2) for t in times]}; "
              f"CLI reconstruct: median {cli:.2f} s of {[round(t, 2) for t in cli_runs['seconds']]}; "
              f"ratio {app / cli:.2f} (bar <= 2)")
    assert app <= 2 * cli


def _overlay(page):
    """The mask-over-photo image the page shows, as an (H, W, 3) array."""
    import numpy as np
    from PIL import Image

    src = page.get_attribute("#overlay img", "src")
    return np.asarray(Image.open(io.BytesIO(page.request.get(src).body())).convert("RGB"), np.float32) / 255


def _photo_point(page, x, y):
    """Page coordinates of pixel (x, y) of the photo shown in #photo (scaled inside its frame)."""
    return page.evaluate("""([x, y]) => { const im = document.querySelector('#photo img');
        const r = im.getBoundingClientRect(), fit = getComputedStyle(im).objectFit;
        let s = Math.min(r.width / im.naturalWidth, r.height / im.naturalHeight);
        if (fit === 'scale-down') s = Math.min(s, 1);
        return [r.left + (r.width - im.naturalWidth * s) / 2 + x * s, r.top + (r.height - im.naturalHeight * s) / 2 + y * s]; }""",
                         [x, y])


def test_app_box_dragged_on_the_photo_changes_the_mask_and_the_result(browser, app_url, tmp_path):
    """Two armchairs in one photo: the cut-out step shows the mask over the photo (both chairs, and the doubt);
    a box dragged with the mouse round the left one makes the mask that chair alone, and the reconstruction uses it."""
    from test_stop import two_objects

    image = two_objects(tmp_path / "two.png")  # 400 x 240: chairs at x 25-175 and 225-375, y 45-195
    page = browser.new_page(viewport={"width": 1280, "height": 1000})
    page.goto(app_url)
    page.wait_for_selector("#run")
    n = _request(page)
    page.set_input_files("#upload input[type=file]", image)
    status = _status_past(page, n)
    assert status.startswith("mask") and "pieces" in status, status  # cut out on upload, the doubt said
    page.wait_for_selector("#photo img")
    import numpy as np
    from PIL import Image

    rgb = np.asarray(Image.open(image).convert("RGB"), np.float32) / 255
    chair = np.abs(rgb - rgb[5, 5]).max(-1) > 0.1  # the chairs' pixels (the wall is one colour)
    right = np.zeros_like(chair)
    right[:, 200:] = True
    right &= chair

    def kept(overlay, where):  # the share of ``where`` the mask keeps (shown as the photo itself)
        return float((np.abs(overlay - rgb).max(-1) < 0.03)[where].mean())

    whole = _overlay(page)
    assert whole.shape[:2] == (240, 400)  # the photo's own resolution
    assert kept(whole, right) > 0.8, "the automatic mask should hold the right chair too"
    status = _press_run(page)
    assert status.startswith("done"), status
    points_all = int(re.search(r"(\d+) points", status).group(1))

    (ax, ay), (bx, by) = _photo_point(page, 12, 30), _photo_point(page, 190, 210)
    n = _request(page)
    page.mouse.move(ax, ay)
    page.mouse.down()
    page.mouse.move((ax + bx) / 2, (ay + by) / 2, steps=4)
    page.mouse.move(bx, by, steps=4)
    page.mouse.up()
    status = _status_past(page, n)
    box = [int(v) for v in page.input_value("#box textarea, #box input").split(",")]
    assert abs(box[0] - 12) <= 3 and abs(box[1] - 30) <= 3 and abs(box[2] - 190) <= 3 and abs(box[3] - 210) <= 3, box
    boxed = _overlay(page)
    assert status.startswith("mask") and "+box" in status, status
    assert kept(boxed, right) < 0.05, "the box should leave the right chair out"
    assert kept(boxed, chair & ~right) > 0.8, "the box should keep the left chair"
    status = _press_run(page)
    assert status.startswith("done") and "+box" in status, status
    assert int(re.search(r"(\d+) points", status).group(1)) != points_all
    _screenshot(page, "app_box.png")
    page.close()


def _press_run(page) -> str:
    """Press Reconstruct on what the page holds; the status it answers with."""
    n = _request(page)
    page.click("#run")
    return _status_past(page, n)
