"""Draw docs/images/architecture.png: the stages of pc4novis, the module of each, the command that runs it.

    python scripts/draw_architecture.py [OUT.png]

The stage list below is checked against the package by tests/test_structure.py (every module named exists), so
the picture cannot drift from the code unnoticed.
"""

from __future__ import annotations

import sys

# (stage, module that holds it, the pc4novis command that runs it), in data-flow order
STAGES = (
    ("photo", "nvs.photo", "(every command)"),
    ("depth", "nvs.models.depth", "synthesize"),
    ("cloud + warp", "nvs.geometry", "warp"),
    ("complete", "nvs.models.completion", "synthesize"),
    ("orbit", "recon.orbit", "reconstruct"),
    ("fuse", "recon.fusion", "reconstruct / fuse"),
    ("mesh", "recon.mesh", "mesh / --mesh"),
    ("export", "recon.export", "reconstruct"),
)
# what serves every stage: (label, where)
SIDE = (
    ("renders (training data)", "nvs.data"),
    ("one training loop", "nvs.loop"),
    ("registries: *_METHODS", "fusion, mesh, photo.matte"),
    ("options -> CLI flags", "nvs.options, apps.args"),
)


def draw(path: str) -> None:
    from PIL import Image, ImageDraw, ImageFont

    box_w, box_h, gap, per_row = 250, 92, 50, 4
    rows = (len(STAGES) + per_row - 1) // per_row
    W = per_row * box_w + (per_row + 1) * gap
    H = 90 + rows * (box_h + 90) + box_h + 110
    img = Image.new("RGB", (W, H), "white")
    d = ImageDraw.Draw(img)
    big, small = ImageFont.load_default(22), ImageFont.load_default(16)
    d.text((gap, 24), "pc4novis: one photo -> a coloured point cloud (data flows one way)", fill="black", font=big)
    centres = {}
    for i, (stage, module, cmd) in enumerate(STAGES):
        r, c = divmod(i, per_row)
        c = c if r % 2 == 0 else per_row - 1 - c  # snake: the second row runs right to left
        x, y = gap + c * (box_w + gap), 80 + r * (box_h + 90)
        d.rounded_rectangle((x, y, x + box_w, y + box_h), 12, outline="#1f4e79", width=3, fill="#eaf2fb")
        d.text((x + 14, y + 10), stage, fill="#1f4e79", font=big)
        d.text((x + 14, y + 42), module, fill="black", font=small)
        d.text((x + 14, y + 64), cmd, fill="#666666", font=small)
        centres[stage] = (x, y)
    for a, b in zip(STAGES, STAGES[1:]):
        (xa, ya), (xb, yb) = centres[a[0]], centres[b[0]]
        if ya == yb:  # same row: side to side
            left = xa < xb
            x0, x1 = (xa + box_w, xb) if left else (xa, xb + box_w)
            _arrow(d, (x0, ya + box_h // 2), (x1, yb + box_h // 2))
        else:  # next row: down
            _arrow(d, (xa + box_w // 2, ya + box_h), (xb + box_w // 2, yb))
    y = 80 + rows * (box_h + 90)
    for i, (label, module) in enumerate(SIDE):
        x = gap + i * (box_w + gap)
        d.rounded_rectangle((x, y, x + box_w, y + box_h - 20), 12, outline="#7f6000", width=2, fill="#fff4d6")
        d.text((x + 14, y + 10), label, fill="#7f6000", font=small)
        d.text((x + 14, y + 38), module, fill="black", font=small)
    d.text((gap, H - 50), "apps.cli / apps.app on top; nothing below imports them (tests/test_imports.py: no cycle)",
           fill="#444444", font=small)
    img.save(path)


def _arrow(d, p0, p1) -> None:
    import math

    d.line((p0, p1), fill="#1f4e79", width=3)
    a = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
    for s in (2.6, -2.6):
        d.line((p1, (p1[0] + 14 * math.cos(a + s), p1[1] + 14 * math.sin(a + s))), fill="#1f4e79", width=3)


if __name__ == "__main__":
    draw(sys.argv[1] if len(sys.argv) > 1 else "docs/images/architecture.png")
