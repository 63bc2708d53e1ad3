"""Where is the object's left-right symmetry plane? Estimated from the input's predicted cloud.

The plane is vertical and passes through the object's centre (the origin of
the object frame), so it is fixed by the input camera's azimuth a: with the
camera at ``pose_from_angles(a, elevation)`` the plane is x = 0. For each
candidate a the visible cloud is mirrored across that plane (in the camera
frame, ``mirror_transform``) and scored:

  + share of mirrored points within ``tau`` of the cloud (parts that the
    input sees on both sides, e.g. the front of a car seen at 3/4);
  - share of mirrored points that the input camera would have seen but did
    not: projecting onto background pixels, or in front of the observed
    surface (free-space violations; a mirrored point of a symmetric object
    lies on the object, so it is inside the silhouette and not in front of it).

The score is periodic in 180 degrees (a and a + 180 give the same plane),
so a is returned in [0, 180); front and back stay ambiguous, which does not
matter for the symmetry step.
"""

from __future__ import annotations

import numpy as np
import torch

from nvs.geometry import mirror_transform, pose_from_angles, project, reflection_matrix, transform_points, unproject


@torch.no_grad()
def symmetry_scores(depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, elevation: float = 10.0,
                    azimuths: torch.Tensor | None = None, tau: float = 0.04, margin: float = 0.05,
                    max_points: int = 3000, reliable_source: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
    """Scores (A,) of candidate input azimuths (A,) (default 0, 2, ..., 178 degrees).

    Args:
        depth, mask: (1, H, W) predicted depth and foreground of the input; K (3, 3).
    """
    from scipy.spatial import cKDTree

    from .fusion import reliable_mask

    az = torch.arange(0.0, 180.0, 2.0) if azimuths is None else azimuths.float()
    H, W = depth.shape[-2:]
    fg = (mask[0] > 0.5) & (depth[0] > 0)
    cam = unproject(depth[None], K)[0]
    ok = reliable_mask(depth[None], mask[None])[0, 0] if reliable_source else fg
    P = cam[ok]  # (N, 3) camera frame: the points mirrored
    target = cam[fg]  # what they may match: every foreground point
    if len(P) < 20:
        return az, torch.zeros_like(az)
    g = torch.Generator().manual_seed(0)
    if len(P) > max_points:
        P = P[torch.randperm(len(P), generator=g)[:max_points]]
    T = pose_from_angles(az, torch.full_like(az, float(elevation)))
    S = mirror_transform(T, reflection_matrix())  # (A, 4, 4) camera-frame mirrors
    Q = transform_points(S, P[None].expand(len(az), -1, -1))  # (A, N, 3)
    tree = cKDTree(target.double().numpy())
    d, _ = tree.query(Q.reshape(-1, 3).double().numpy())
    match = torch.from_numpy(d.reshape(len(az), -1) <= tau).float().mean(1)
    uv, z = project(Q, K)
    u, v = uv[..., 0].round().long(), uv[..., 1].round().long()
    inside = (u >= 0) & (u < W) & (v >= 0) & (v < H) & (z > 0)
    uc, vc = u.clamp(0, W - 1), v.clamp(0, H - 1)
    m = mask[0][vc, uc] > 0.5
    dd = depth[0][vc, uc]
    violate = (~inside) | (~m) | (m & (z < dd - margin))
    score = match - violate.float().mean(1)
    return az, score


def estimate_input_azimuth(depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, elevation: float = 10.0,
                           step: float = 2.0) -> dict:
    """The best candidate: {"azimuth": degrees in [0, 180), "score", "margin" over the best plane 20+ degrees away}."""
    az, s = symmetry_scores(depth, mask, K, elevation, torch.arange(0.0, 180.0, step))
    i = int(torch.argmax(s))
    far = ((az - az[i] + 90) % 180 - 90).abs() >= 20
    second = float(s[far].max()) if far.any() else float("-inf")
    return {"azimuth": float(az[i]), "score": float(s[i]), "margin": float(s[i]) - second}


def plane_error(a: float, b: float) -> float:
    """Angle between the symmetry planes of input azimuths a and b (degrees, 0..90)."""
    d = (a - b) % 180.0
    return float(min(d, 180.0 - d))
