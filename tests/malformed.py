"""A corpus of malformed and unusual input images, built on the fly (kept small: nothing large is stored)."""

from __future__ import annotations

import io
import os
import struct
import zlib

import numpy as np
from PIL import Image


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def _huge_png_header(w: int, h: int) -> bytes:
    """A PNG that claims w x h pixels (IHDR only, a tiny IDAT): a decompression-bomb header."""
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + _png_chunk(b"IDAT", zlib.compress(b"\x00" * 10)) + \
        _png_chunk(b"IEND", b"")


def _object(size=64, bg=(255, 255, 255), rgba=False) -> Image.Image:
    """A red disc with a blue bar on a background: something with a clear foreground."""
    a = np.zeros((size, size, 4), np.uint8)
    a[...] = (*bg, 0 if rgba else 255)
    yy, xx = np.mgrid[:size, :size]
    disc = (yy - size / 2) ** 2 + (xx - size / 2) ** 2 < (size / 3) ** 2
    a[disc] = (200, 40, 30, 255)
    a[(abs(yy - size / 2) < size / 12) & disc] = (30, 40, 200, 255)
    return Image.fromarray(a, "RGBA") if rgba else Image.fromarray(a[..., :3], "RGB")


def _bytes(im: Image.Image, fmt: str, **kw) -> bytes:
    b = io.BytesIO()
    im.save(b, format=fmt, **kw)
    return b.getvalue()


def build_corpus(d: str) -> dict[str, str]:
    """Write the corpus into folder d. Returns {case name: path}."""
    cases: dict[str, bytes | None] = {}
    good_png = _bytes(_object(), "PNG")
    good_jpg = _bytes(_object(), "JPEG", quality=90)
    cases["zero_bytes.png"] = b""
    cases["truncated.png"] = good_png[: len(good_png) // 2]
    cases["truncated.jpg"] = good_jpg[: len(good_jpg) // 3]
    cases["header_only.png"] = good_png[:33]
    cases["text_as.png"] = b"this is not an image\n" * 10
    cases["html_as.jpg"] = b"<html><body>404 not found</body></html>"
    cases["random_bytes.webp"] = np.random.default_rng(0).integers(0, 256, 5000, dtype=np.uint8).tobytes()
    cases["bad_crc.png"] = good_png[:40] + bytes([good_png[40] ^ 0xFF]) + good_png[41:]
    cases["svg.png"] = b'<svg xmlns="http://www.w3.org/2000/svg" width="64" height="64"><circle r="20"/></svg>'
    cases["pdf.png"] = b"%PDF-1.4\n%\xe2\xe3\xcf\xd3\n1 0 obj\n<<>>\nendobj\n"
    cases["one_pixel.png"] = _bytes(Image.new("RGB", (1, 1), "red"), "PNG")
    cases["seven_px.png"] = _bytes(Image.new("RGB", (7, 7), "red"), "PNG")
    cases["huge_header_20000.png"] = _huge_png_header(20000, 20000)
    cases["wide_header.png"] = _huge_png_header(100000, 8)
    cases["all_white.png"] = _bytes(Image.new("RGB", (64, 64), "white"), "PNG")
    cases["all_black.png"] = _bytes(Image.new("RGB", (64, 64), "black"), "PNG")
    cases["all_transparent.png"] = _bytes(Image.new("RGBA", (64, 64), (10, 20, 30, 0)), "PNG")
    cases["one_foreground_pixel.png"] = _bytes(Image.fromarray(
        np.pad(np.zeros((1, 1, 4), np.uint8) + 255, ((31, 32), (31, 32), (0, 0)))), "PNG")
    f = np.full((64, 64), np.nan, np.float32)
    cases["nan_float.tif"] = _bytes(Image.fromarray(f, "F"), "TIFF")
    g16 = (np.asarray(_object().convert("L"), np.float64) * 257).astype(np.uint16)
    cases["gray16.png"] = _bytes(Image.fromarray(g16), "PNG")  # valid
    cases["gray8.png"] = _bytes(_object().convert("L"), "PNG")  # valid
    cases["palette_transparent.png"] = _bytes(_object(rgba=True).convert("P"), "PNG")  # valid
    cases["rgba_cutout.png"] = _bytes(_object(rgba=True), "PNG")  # valid
    cases["la.png"] = _bytes(_object(rgba=True).convert("LA"), "PNG")  # valid
    cases["cmyk.jpg"] = _bytes(_object().convert("CMYK"), "JPEG")  # valid
    cases["photo.webp"] = _bytes(_object(bg=(240, 240, 235)), "WEBP")  # valid
    cases["photo.bmp"] = _bytes(_object(bg=(30, 120, 60)), "BMP")  # valid: coloured background
    cases["photo.tiff"] = _bytes(_object(), "TIFF")  # valid
    cases["png_named.jpg"] = good_png  # valid: the content decides
    frames = [_object(), _object(bg=(0, 0, 0))]
    b = io.BytesIO()
    frames[0].save(b, format="GIF", save_all=True, append_images=frames[1:], duration=100, loop=0)
    cases["animated.gif"] = b.getvalue()  # valid: the first frame
    ex = _object().transpose(Image.Transpose.ROTATE_90)
    exif = Image.Exif()
    exif[0x0112] = 8  # orientation: rotate 90 CW to view
    cases["exif_rotated.jpg"] = _bytes(ex, "JPEG", exif=exif.tobytes())  # valid
    cases["trailing_garbage.jpg"] = good_jpg + b"\x00garbage" * 100  # valid
    cases["full_frame_object.png"] = _bytes(Image.fromarray(
        np.random.default_rng(1).integers(0, 255, (64, 64, 3), dtype=np.uint8)), "PNG")  # noise, no background
    paths = {}
    for name, data in cases.items():
        p = os.path.join(d, name)
        with open(p, "wb") as fh:
            fh.write(data)
        paths[name] = p
    os.mkdir(os.path.join(d, "a_folder.png"))
    paths["a_folder.png"] = os.path.join(d, "a_folder.png")
    os.symlink(os.path.join(d, "nowhere.png"), os.path.join(d, "dangling_link.png"))
    paths["dangling_link.png"] = os.path.join(d, "dangling_link.png")
    paths["missing.png"] = os.path.join(d, "missing.png")
    return paths
