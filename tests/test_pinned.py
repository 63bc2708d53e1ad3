"""The bundled examples' reconstruct outputs equal the pinned ones (tests/pinned.py).

Identical up to float reduction order (torch's thread count changes the last bits: < 1e-4 measured 3e-5), and up
to a few points of the fused cloud: a fresh install's numerics moved the symmetry prior's azimuth in the 7th digit
(2026-12-17), which adds or drops 3-6 TSDF points of 60 000-87 000 while every other point stays to 1e-4. So
every point must have a pinned twin (position and colour to 1e-4) and the other way round, for all but 1 in 2000;
a refactor that changes an output moves far more.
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
    n, n_ref = len(pts), len(ref["points"])
    assert abs(n - n_ref) <= max(2, n_ref // 2000), f"{name}: {n} points, pinned {n_ref}"
    for a, ca, b, cb, what in ((pts, cols, ref["points"], ref["colors"], "new"),
                               (ref["points"], ref["colors"], pts, cols, "pinned")):
        share = twinned(a, ca, b, cb)
        assert share >= 1 - 1 / 2000, f"{name}: only {share:.5f} of the {what} points have a twin in the other cloud"
    assert close(stable(info), ref_info) == []


def twinned(pts, cols, other, other_cols, tol: float = 1e-4) -> float:
    """Share of ``pts`` (N, 3) with a point of ``other`` within ``tol`` whose colour is within ``tol`` too."""
    from scipy.spatial import cKDTree

    d, i = cKDTree(other).query(pts, distance_upper_bound=tol)
    found = np.isfinite(d)
    ok = np.zeros(len(pts), bool)
    ok[found] = np.abs(cols[found] - other_cols[i[found]]).max(1) < tol
    return float(ok.mean()) if len(pts) else 1.0


def test_twinned_tells_a_moved_cloud_from_a_few_points_more():
    rng = np.random.default_rng(0)
    p, c = rng.random((20000, 3)).astype(np.float32), rng.random((20000, 3)).astype(np.float32)
    assert twinned(p, c, p, c) == 1.0
    more, more_c = np.concatenate([p, rng.random((3, 3))]), np.concatenate([c, rng.random((3, 3))])
    assert twinned(more, more_c, p, c) > 1 - 1 / 2000 and twinned(p, c, more, more_c) == 1.0
    assert twinned(p + 2e-4, c, p, c) == 0.0  # every point moved
    assert twinned(p, c + 2e-4, p, c) == 0.0  # every colour changed
