"""The photos' turns about the vertical axis, searched on a grid by free space (``fuse`` without poses).

``recon.multiview.prior_turns`` takes each photo's turn from the symmetry prior (known up to 180 degrees) and
chooses only front or back by free space. Where the prior is wrong (objects with no mirror plane, side views it
misreads) no flip can mend it; here every turn on a grid is a candidate (the prior's two kept as candidates too,
exactly), the cost of a set of turns is the summed free-space violation over every ordered pair of photos
(``multiview.free_space_violation``, the same test) plus ``prior_weight`` times each photo's angular distance to
the prior's nearer candidate (in units of 90 degrees: 0 on a prior candidate, 1 at the farthest). The grid's
answer is then refined in 1-degree steps within ``REFINE`` degrees (since 2026-12-18, fifth stop: on 30 fresh
validation sets mean F@2 % .497 -> .503, as many registered; docs/experiment-log.md).

The default of ``fuse`` without poses since 2026-12-18 (fourth stop), at ``SEARCH_WEIGHT``: on 30 validation objects'
4-view sets never used before, the fused cloud's F@2 % .334 -> .350 at the same number of registered sets (docs/experiment-log.md).
"""

from __future__ import annotations


import numpy as np
import torch
import torch.nn.functional as F

from pc4novis.nvs.geometry import invert_pose, pose_from_angles
from pc4novis.nvs.geometry.depth import project, transform_points, unproject

SEARCH_WEIGHT = 0.2  # the prior's pull; 0 (free space alone) and .05 registered as many validation sets, 1 fewer
TOL = 0.05  # scene units a photo's surface may lie in front of another's (``multiview.free_space_violation``'s)
REFINE = 4  # degrees: the grid's answer refined in 1-degree steps this far (R12, docs/experiment-log.md)


def violation_by_turn(depth_i: torch.Tensor, mask_i: torch.Tensor, depth_j: torch.Tensor, mask_j: torch.Tensor,
                      K: torch.Tensor, elevation: float, turns: torch.Tensor, tol: float = TOL, slack: int = 1
                      ) -> torch.Tensor:
    """``free_space_violation`` of photo i by photo j for each turn of j relative to i, batched.

    Both cameras on the viewing circle at ``elevation``, j at azimuth ``turns[k]`` (degrees) from i: the
    violation depends only on that difference. depth, mask (1, H, W); K (3, 3); turns (T,). Returns (T,) in
    [0, 1] (1.0 where none of i is seen by j).
    """
    seen_at = _turned_pixels(depth_i, mask_i, K, elevation, turns, depth_j.shape[-2:])
    return _violation(seen_at, depth_j, mask_j, tol, slack, len(turns))


def _turned_pixels(depth_i: torch.Tensor, mask_i: torch.Tensor, K: torch.Tensor, elevation: float,
                   turns: torch.Tensor, size: tuple[int, int]):
    """Where photo i's object pixels land in a camera turned by each of ``turns`` (the same for every other
    photo: computed once per photo): (flat pixel index (T, N), depth (T, N), seen (T, N)) or None (no pixels)."""
    H, W = size
    P = unproject(depth_i[None], K)[0][mask_i[0] > 0.5]  # (N, 3) in camera i
    if not len(P):
        return None
    pose_i = pose_from_angles(torch.zeros(1), torch.full((1,), float(elevation))).to(P.dtype)
    pose_j = pose_from_angles(turns.to(P.dtype), torch.full((len(turns),), float(elevation))).to(P.dtype)
    rel = pose_j @ invert_pose(pose_i)  # (T, 4, 4): camera i -> camera j
    Q = transform_points(rel, P[None].expand(len(turns), -1, -1))
    uv, z = project(Q, K.to(P.dtype))
    u, v = uv[..., 0].round().long(), uv[..., 1].round().long()
    seen = (u >= 0) & (u < W) & (v >= 0) & (v < H) & (z > 0)
    return v.clamp(0, H - 1) * W + u.clamp(0, W - 1), z, seen


def _violation(seen_at, depth_j: torch.Tensor, mask_j: torch.Tensor, tol: float, slack: int, T: int) -> torch.Tensor:
    """(T,): the share of i's seen pixels that j's free space contradicts (outside j's mask grown by ``slack``
    pixels, or in front of j's surface by more than ``tol``)."""
    if seen_at is None:
        return torch.ones(T)
    idx, z, seen = seen_at
    near = F.max_pool2d(mask_j[None], 2 * slack + 1, 1, slack)[0, 0] if slack > 0 else mask_j[0]
    # one lookup: a pixel is contradicted below this depth (always outside the grown mask, never in its rim)
    limit = torch.where(mask_j[0] >= 0.5, depth_j[0] - tol, torch.full_like(depth_j[0], -float("inf")))
    limit = torch.where(near < 0.5, torch.full_like(limit, float("inf")), limit)
    bad = z < limit.reshape(-1)[idx]
    n = seen.sum(1)
    out = ((bad & seen).sum(1).float() / n.clamp(min=1)).float()
    return torch.where(n > 0, out, torch.ones_like(out))


def _angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Absolute angular difference in degrees, in [0, 180]."""
    d = np.abs(a - b) % 360.0
    return np.minimum(d, 360.0 - d)


def _pair_cost(table: np.ndarray, i: int, j: int, d: np.ndarray) -> np.ndarray:
    """Both directions' violation of the pair (i, j) when j's turn from i is ``d`` degrees (int array, any shape)."""
    d = d % 360
    return table[i, j][d] + table[j, i][(-d) % 360]


def _pull(turns: np.ndarray, prior: float) -> np.ndarray:
    """Angular distance of ``turns`` to the nearer of the prior's two candidates, in units of 90 degrees."""
    return np.minimum(_angle(turns, prior), _angle(turns, prior + 180.0)) / 90.0


def search_turns(depth: torch.Tensor, masks: torch.Tensor, K: torch.Tensor, elevation: float,
                 prior: list[float] | None = None, prior_weight: float = SEARCH_WEIGHT, step: float = 5.0,
                 slack: int = 1, max_combinations: int = 2_000_000, refine: int | None = None) -> list[float]:
    """Each photo's turn (degrees, the first 0) that minimises the summed free-space violation over every ordered
    pair of photos, plus ``prior_weight`` * (angular distance to the nearer of ``prior[i]`` and ``prior[i]`` + 180)
    / 90 per photo. ``prior``: the symmetry prior's relative azimuths modulo 180 (``prior_turns``' ``d``) or None.
    Candidates: every ``step`` degrees and the prior's two. All combinations when there are at most
    ``max_combinations`` (4 photos: 74^3), else coordinate descent from each photo's best turn against the first.
    Then each turn is refined in 1-degree steps within ``refine`` degrees of its pick (coordinate descent on the
    same cost; 0: off; None: ``REFINE``). depth, masks (V, 1, H, W); K (3, 3).
    """
    refine = REFINE if refine is None else refine
    V = len(depth)
    if V == 1:
        return [0.0]
    grid = np.arange(0.0, 360.0, step)
    cands = [np.array([0.0])] + [
        np.unique(np.concatenate([grid, [prior[i] % 360.0, (prior[i] + 180.0) % 360.0]])) if prior else grid
        for i in range(1, V)]
    table = violation_table(depth, masks, K, elevation, slack)

    def pair(i: int, j: int) -> np.ndarray:  # (len(cands[i]), len(cands[j])) both directions of the pair
        return _pair_cost(table, i, j, np.rint(cands[j][None, :] - cands[i][:, None]).astype(int))

    unary = [np.zeros(1)]  # per photo and candidate: the prior's pull + the pair with the first photo (turn 0)
    for i in range(1, V):
        pull = _pull(cands[i], prior[i]) if prior else 0.0
        unary.append(prior_weight * pull + pair(0, i)[0])
    pairs = {(i, j): pair(i, j) for i in range(1, V) for j in range(i + 1, V)}
    if np.prod([len(c) for c in cands[1:]], dtype=float) <= max_combinations:
        total = np.zeros([len(c) for c in cands[1:]])
        for i in range(1, V):
            shape = [1] * (V - 1)
            shape[i - 1] = -1
            total = total + unary[i].reshape(shape)
        for (i, j), m in pairs.items():
            shape = [1] * (V - 1)
            shape[i - 1], shape[j - 1] = m.shape
            total = total + m.reshape(shape)
        best = np.unravel_index(int(np.argmin(total)), total.shape)
        turns = [0.0] + [float(cands[i][k]) for i, k in enumerate(best, start=1)]
        return _refine(turns, table, prior, prior_weight, refine)
    # many photos: start at each photo's best candidate against the first alone, then coordinate descent
    pick = [0] + [int(np.argmin(unary[i])) for i in range(1, V)]
    for _ in range(10):
        moved = False
        for i in range(1, V):
            c = unary[i].copy()
            for j in range(1, V):
                if j != i:
                    c += pairs[(i, j)][:, pick[j]] if i < j else pairs[(j, i)][pick[j], :]
            k = int(np.argmin(c))
            moved |= k != pick[i]
            pick[i] = k
        if not moved:
            break
    turns = [0.0] + [float(cands[i][pick[i]]) for i in range(1, V)]
    return _refine(turns, table, prior, prior_weight, refine)


def violation_table(depth: torch.Tensor, masks: torch.Tensor, K: torch.Tensor, elevation: float, slack: int = 1
                    ) -> np.ndarray:
    """(V, V, 360): the free-space violation of photo i by photo j when j's azimuth is i's + d degrees (each
    photo's pixels turned once for all the others: the turn is the same whoever looks)."""
    V = len(depth)
    degs = torch.arange(360, dtype=torch.float32)
    table = np.zeros((V, V, 360))
    for i in range(V):
        seen_at = _turned_pixels(depth[i], masks[i], K, elevation, degs, depth.shape[-2:])
        for j in range(V):
            if j != i:
                table[i, j] = _violation(seen_at, depth[j], masks[j], TOL, slack, 360).numpy()
    return table


# an estimated step is the full turn (360 / V: the photos went round once) unless another step's cost is lower than
# (1 - this) x the full turn's. Chosen on validation renders at exact steps (bench/experiments/turntable_step.py,
# 0-0.4 tried; docs/experiment-log.md): sets right, full turns 4 x 90 / 8 x 45 .65 / .60 -> .73 / .82, partial arcs
# unchanged within .01; confirmed on 50 other objects (.67 / .58 -> .79 / .81, arcs within .02)
FULL_TURN_MARGIN = 0.1
# Estimated steps go round at most once (V x step <= 360; before: every step to 180, so 4 photos could be placed
# at 0 / 189 / 18 / 207): sets found right on validation renders (same script, at FULL_TURN_MARGIN), full turns
# 4 x 90 / 8 x 45 .73 / .82 -> .89 / .96, arcs 4 x 45 / 3 x 45 / 3 x 90 .29 / .20 / .60 -> .50 / .42 / .64
# Where the photos' elevation is estimated, the step is searched at each of these elevations (the lowest cost
# wins; the photos are still placed at the estimate, which free space gets worse: 16.5 deg mean error against the
# prior's 9.4): 4 x 90 sets at true elevations 0-60 found right .71 / .81 -> .81 / .89 (two halves of the
# validation objects; bench/experiments/turntable_elevation.py)
STEP_ELEVATIONS = [float(e) for e in range(0, 61, 5)]


def turntable_turns(depth: torch.Tensor, masks: torch.Tensor, K: torch.Tensor, elevation: float,
                    step: float | None = None, prior: list[float] | None = None, prior_weight: float = SEARCH_WEIGHT,
                    slack: int = 1, full_turn_margin: float = FULL_TURN_MARGIN,
                    search_elevations: list[float] | None = None) -> tuple[list[float], dict]:
    """Turns of photos taken in order on a turntable: photo i at i x ``step`` degrees from the first, one direction.

    ``step`` known (its magnitude; the direction is chosen), or None: every whole degree in 5..360 / V and 360 / V
    itself, the steps with which V photos go round at most once (a turntable is not turned past where it began;
    on validation renders this lifted every kind of set, see above). The cost of each is ``search_turns``' -- the
    summed free-space violation of every ordered pair, plus the prior's pull -- over these few candidates instead
    of every combination of free turns, which a set of a few photos can fit wrongly; the pick is the lowest, but the
    full turn (the way people use a turntable) unless the lowest is under (1 - ``full_turn_margin``) x its cost.
    ``search_elevations``: the cameras' elevation is not known -- the step is the one picked at whichever of these
    elevations gives the lowest cost (``STEP_ELEVATIONS``; the turns are about the vertical axis whatever the
    elevation, and the caller's ``elevation`` stays the one the photos are placed at). Returns (turns, {"step":
    signed degrees, "cost", "estimated", "full_turn": whether the full turn was taken over a lower cost[,
    "step_elevation": the elevation the step was found at]}). depth, masks (V, 1, H, W); K (3, 3).
    """
    V = len(depth)
    if V == 1:
        return [0.0], {"step": 0.0, "cost": 0.0, "estimated": step is None}
    steps = [abs(float(step))] if step else sorted(set(np.arange(5.0, 360.0 / V + 1e-9).tolist()) | {360.0 / V})
    picks = {e: _pick_step(violation_table(depth, masks, K, e, slack), V, steps, step is None, prior, prior_weight,
                           full_turn_margin) for e in (search_elevations or [elevation])}
    el = min(picks, key=lambda e: picks[e][1])  # the elevation whose step costs least (the first of equal)
    best, cost, held = picks[el]
    turns = np.array([best * i for i in range(V)]) % 360.0
    info = {"step": best, "cost": round(cost, 4), "estimated": step is None, "full_turn": held}
    if search_elevations:
        info["step_elevation"] = float(el)
    return [float(t) for t in turns], info


def describe_step(info: dict, V: int) -> str:
    """One line of ``turntable_turns``' info: the step, given or estimated (and at which elevation), each photo's turn."""
    how = "given" if not info.get("estimated") else "estimated" + (
        f" at {info['step_elevation']:g} deg elevation" if "step_elevation" in info else "")
    turns = " / ".join(f"{(i * info['step']) % 360:g}" for i in range(V))
    return f"turntable step {info['step']:g} deg ({how}): the photos at {turns} deg"


def _pick_step(table: np.ndarray, V: int, steps: list[float], estimated: bool, prior: list[float] | None,
               prior_weight: float, full_turn_margin: float) -> tuple[float, float, bool]:
    """``turntable_turns``' signed step on one violation table: (step, its cost, whether the full turn was held)."""
    costs = {}
    for st in steps:
        for sign in (1.0, -1.0):
            turns = np.array([sign * st * i for i in range(V)]) % 360.0
            cost = sum(_pair_cost(table, i, j, np.rint(turns[j] - turns[i]).astype(int))
                       for i in range(V) for j in range(i + 1, V))
            if prior:
                cost += prior_weight * sum(_pull(np.array([turns[i]]), prior[i])[0] for i in range(1, V))
            costs[sign * st] = float(cost)
    best = min(costs, key=costs.get)  # the first of equal costs, as before
    full = min((360.0 / V, -360.0 / V), key=lambda s: costs.get(s, np.inf))
    held = False
    if estimated and full != best and costs[best] >= (1 - full_turn_margin) * costs[full]:
        best, held = full, True
    return best, costs[best], held


def _refine(turns: list[float], table: np.ndarray, prior: list[float] | None, prior_weight: float,
            reach: int) -> list[float]:
    """Coordinate descent of each turn (but the first) in 1-degree steps within ``reach`` of where it starts, on
    ``search_turns``' cost (``table``: the violation of i by j per degree of j's turn from i)."""
    V = len(turns)
    if reach <= 0 or V < 2:
        return turns
    start = list(turns)
    for _ in range(10):
        moved = False
        for i in range(1, V):
            c = start[i] + np.arange(-reach, reach + 1, dtype=float)
            cost = prior_weight * _pull(c, prior[i]) if prior else np.zeros(len(c))
            for j in range(V):
                if j != i:
                    cost = cost + _pair_cost(table, i, j, np.rint(turns[j] - c).astype(int))
            k = int(np.argmin(cost))
            if c[k] != turns[i] and cost[k] < cost[np.argmin(np.abs(c - turns[i]))] - 1e-12:
                turns[i], moved = float(c[k]), True
        if not moved:
            break
    return [t % 360.0 for t in turns]
