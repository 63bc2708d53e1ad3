"""Read back what a viewer.html embeds (the JSON block of base64 arrays)."""

from __future__ import annotations

import base64
import json
import re

import numpy as np


def embedded(path) -> dict:
    """{'cloud': points, 'faces': mesh faces (0 without a mesh), 'positions': (N, 3), 'colors': (N, 3) uint8 | None}."""
    text = open(path, encoding="utf-8").read()
    m = re.search(r'<script type="application/json" id="pc4novis-data">(.*?)</script>', text, re.S)
    assert m, "viewer.html has no data block"
    data = json.loads(m.group(1))
    pos = np.frombuffer(base64.b64decode(data["cloud"]["positions"]), np.float32).reshape(-1, 3)
    cols = data["cloud"].get("colors")
    cols = None if cols is None else np.frombuffer(base64.b64decode(cols), np.uint8).reshape(-1, 3)
    faces = 0
    if "mesh" in data:
        faces = len(np.frombuffer(base64.b64decode(data["mesh"]["faces"]), np.uint32)) // 3
    return {"cloud": len(pos), "faces": faces, "positions": pos, "colors": cols, "data": data}
