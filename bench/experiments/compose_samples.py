"""docs/results/samples.png: the chairs and cars sample sheets of `evaluate --samples` side by side, 3x, labelled."""

import os

from PIL import Image, ImageDraw

R = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "docs", "results")
a = Image.open(os.path.join(R, "samples_chairs.png")).convert("RGB")
b = Image.open(os.path.join(R, "samples_cars.png")).convert("RGB")
W, H = a.width + b.width + 8, max(a.height, b.height) + 14
c = Image.new("RGB", (W, H), (235, 235, 235))
c.paste(a, (0, 14))
c.paste(b, (a.width + 8, 14))
c = c.resize((W * 3, H * 3), Image.NEAREST)
d = ImageDraw.Draw(c)
tile = a.width // 4 * 3
for off in (0, (a.width + 8) * 3):
    for i, label in enumerate(("input", "coarse", "final", "target")):
        d.text((off + i * tile + tile // 2 - 14, 8), label, fill=(30, 30, 30))
c.save(os.path.join(R, "samples.png"))
