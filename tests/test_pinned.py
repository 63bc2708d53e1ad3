"""The bundled examples' reconstruct outputs equal the pinned ones (tests/pinned.py).

Identical up to float reduction order (torch's thread count changes the last bits: < 1e-4 measured 3e-5).
"""

import json
import math
import os

import numpy as np
import pytest

from pinned import CASES, PINNED, run_case, stable


def close(a, b, path="") -> list[str]:
    """Where two JSON values differ (floats to 1e-4 relative)."""
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return [f"{path}: keys {sorted(set(a) ^ set(b))}"]
        return [d for k in a for d in close(a[k], b[k], f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: length {len(a)} != {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in close(x, y, f"{path}[{i}]")]
    if isinstance(a, float) or isinstance(b, float):
        ok = isinstance(a, (int, float)) and isinstance(b, (int, float)) and math.isclose(a, b, rel_tol=1e-4, abs_tol=1e-4)
        return [] if ok else [f"{path}: {a} != {b}"]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


@pytest.mark.parametrize("name,image,extra", CASES, ids=[c[0] for c in CASES])
def test_reconstruct_output_is_pinned(name, image, extra, tmp_path):
    pts, cols, info = run_case(image, extra, str(tmp_path / "out"))
    ref = np.load(os.path.join(PINNED, f"{name}.npz"))
    with open(os.path.join(PINNED, f"{name}.json")) as f:
        ref_info = json.load(f)
    assert len(pts) == len(ref["points"]), f"{name}: {len(pts)} points, pinned {len(ref['points'])}"
    assert np.abs(pts - ref["points"]).max() < 1e-4
    assert np.abs(cols - ref["colors"]).max() < 1e-4
    assert close(stable(info), ref_info) == []
