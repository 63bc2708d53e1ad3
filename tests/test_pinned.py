"""The bundled examples' reconstruct outputs equal the pinned ones (tests/pinned.py), on any x86 CPU.

Torch's CPU kernels give other last bits on another instruction set (AVX-512 / AMX, AVX2, none), and the TSDF turns
those into a few points more or less and a few voxels' points moved (issue 60: an AMD EPYC failed pins made on an
Intel). Measured by ``python tests/pinned.py --isa`` (each case under ``ISA_SETTINGS``; docs/results/pinned_isa.json):
with every kernel's vector code off, 0.2-0.8 % of the points lose their twin at 1e-4, but all but 0.014 % keep one
within 3e-3 (a third of the 0.01 fusion voxel) with a colour within 0.01, the point count moves by <= 2 and
recon.json's numbers by <= 1.3e-4 relative. The tolerances below hold that with room; a refactor that changes an
output moves far more (a shift by half a voxel leaves no point twinned). ``scripts/test.sh`` runs this file again
with the narrowest kernels (``ISA_SECOND_PASS``), so a pin that holds on one CPU only fails in CI.
"""

import json
import math
import os

import numpy as np
import pytest

from pinned import CASES, PINNED, run_case, stable


POS_TOL, COL_TOL = 3e-3, 1e-2  # a twin: this near, this close in colour
TWINNED = 0.999  # share of points with a twin, each way
JSON_REL = 1e-3  # recon.json's numbers, relative; its counts (ints) also within JSON_INT absolute
JSON_INT = 2
pytestmark = pytest.mark.isa


def close(a, b, path="") -> list[str]:
    """Where two JSON values differ (floats to ``JSON_REL``; ints to ``JSON_INT`` or ``JSON_REL``, the larger: the
    points the carve drops moved 30 852 -> 30 848 with the vector kernels off)."""
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return [f"{path}: keys {sorted(set(a) ^ set(b))}"]
        return [d for k in a for d in close(a[k], b[k], f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: length {len(a)} != {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in close(x, y, f"{path}[{i}]")]
    if isinstance(a, float) or isinstance(b, float):
        ok = isinstance(a, (int, float)) and isinstance(b, (int, float)) and math.isclose(a, b, rel_tol=JSON_REL,
                                                                                          abs_tol=JSON_REL)
        return [] if ok else [f"{path}: {a} != {b}"]
    if isinstance(a, int) and isinstance(b, int) and not isinstance(a, bool) and not isinstance(b, bool):
        return [] if abs(a - b) <= max(JSON_INT, JSON_REL * max(abs(a), abs(b))) else [f"{path}: {a} != {b}"]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


def json_drift(a, b) -> float | str:
    """The largest relative change between two JSON values' numbers (ints too), or a string naming the first
    difference that is not a number (a key, a length, a string)."""
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return f"keys {sorted(set(a) ^ set(b))}"
        parts = [json_drift(a[k], b[k]) for k in a]
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"length {len(a)} != {len(b)}"
        parts = [json_drift(x, y) for x, y in zip(a, b)]
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return abs(a - b) / max(abs(a), abs(b), 1e-3)
    else:
        return 0.0 if a == b else f"{a!r} != {b!r}"
    bad = [p for p in parts if isinstance(p, str)]
    return bad[0] if bad else max(parts, default=0.0)


@pytest.mark.parametrize("name,image,extra", CASES, ids=[c[0] for c in CASES])
def test_reconstruct_output_is_pinned(name, image, extra, tmp_path):
    pts, cols, info = run_case(image, extra, str(tmp_path / "out"))
    ref = np.load(os.path.join(PINNED, f"{name}.npz"))
    with open(os.path.join(PINNED, f"{name}.json")) as f:
        ref_info = json.load(f)
    n, n_ref = len(pts), len(ref["points"])
    assert abs(n - n_ref) <= max(5, n_ref // 1000), f"{name}: {n} points, pinned {n_ref}"
    for a, ca, b, cb, what in ((pts, cols, ref["points"], ref["colors"], "new"),
                               (ref["points"], ref["colors"], pts, cols, "pinned")):
        share = twinned(a, ca, b, cb, POS_TOL, COL_TOL)
        assert share >= TWINNED, f"{name}: only {share:.5f} of the {what} points have a twin in the other cloud"
    assert close(stable(info), ref_info) == []


def twinned(pts, cols, other, other_cols, tol: float = 1e-4, col_tol: float | None = None) -> float:
    """Share of ``pts`` (N, 3) with a point of ``other`` within ``tol`` whose colour is within ``col_tol`` (default
    ``tol``) too."""
    from scipy.spatial import cKDTree

    col_tol = tol if col_tol is None else col_tol
    d, i = cKDTree(other).query(pts, distance_upper_bound=tol)
    found = np.isfinite(d)
    ok = np.zeros(len(pts), bool)
    ok[found] = np.abs(cols[found] - other_cols[i[found]]).max(1) < col_tol
    return float(ok.mean()) if len(pts) else 1.0


def test_twinned_tells_a_moved_cloud_from_a_few_points_more():
    rng = np.random.default_rng(0)
    p, c = rng.random((20000, 3)).astype(np.float32), rng.random((20000, 3)).astype(np.float32)
    assert twinned(p, c, p, c, POS_TOL, COL_TOL) == 1.0
    more, more_c = np.concatenate([p, rng.random((3, 3))]), np.concatenate([c, rng.random((3, 3))])
    assert twinned(more, more_c, p, c, POS_TOL, COL_TOL) >= TWINNED and twinned(p, c, more, more_c) == 1.0
    assert twinned(p + 5e-3, c, p, c, POS_TOL, COL_TOL) == 0.0  # every point moved by half a fusion voxel
    assert twinned(p, c + 2e-2, p, c, POS_TOL, COL_TOL) == 0.0  # every colour changed by 5 of 255
    assert close({"a": 1.0, "n": 23}, {"a": 1.0005, "n": 25}) == [] and close({"n": 23}, {"n": 26}) != []
    assert close({"n": 30852}, {"n": 30848}) == [] and close({"n": 30852}, {"n": 30700}) != []


def test_the_test_script_runs_the_second_pass_with_the_measured_setting():
    from pinned import ISA_SECOND_PASS, ROOT

    script = open(os.path.join(ROOT, "scripts", "test.sh")).read()
    env = " ".join(f"{k}={v}" for k, v in ISA_SECOND_PASS.items())
    assert f"{env} exec .venv/bin/python -m pytest -m isa" in script
