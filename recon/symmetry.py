"""Where is the object's left-right symmetry plane? Estimated from the input's predicted cloud.

The plane is vertical and passes through the object's centre (the origin of
the object frame), so it is fixed by the input camera's azimuth a: with the
camera at ``pose_from_angles(a, elevation)`` the plane is x = 0. For each
candidate a the visible cloud is mirrored across that plane (in the camera
frame, ``mirror_transform``) and scored:

  + share of mirrored points that land on the visible surface with the colour
    of their source point (parts that the input sees on both sides, e.g. the
    front of a car seen at 3/4);
  - share of mirrored points that the input camera would have seen but did
    not: projecting onto background pixels, or in front of the observed
    surface (free-space violations; a mirrored point of a symmetric object
    lies on the object, so it is inside the silhouette and not in front of it).

The score is periodic in 180 degrees (a and a + 180 give the same plane),
so a is returned in [0, 180); front and back stay ambiguous, which does not
matter for the symmetry step.
"""

from __future__ import annotations

import os

import torch

from pc4novis import shipped
from pc4novis.nvs.geometry import mirror_transform, pose_from_angles, project, reflection_matrix, transform_points, unproject


@torch.no_grad()
def symmetry_scores(depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, elevation: float = 10.0,
                    azimuths: torch.Tensor | None = None, rgb: torch.Tensor | None = None, tol: float = 0.3,
                    colour_tol: float = 0.1, max_points: int = 4000) -> tuple[torch.Tensor, torch.Tensor]:
    """Scores (A,) of candidate input azimuths (A,) (default 0, 2, ..., 178 degrees).

    score = share of mirrored points that land on the visible surface (inside the
    mask, within ``tol`` of its depth) with the colour of the point they came
    from (within ``colour_tol``; without ``rgb`` any colour) minus the share that
    violate free space (outside the image or the mask, or more than ``tol`` in
    front of the surface). The tolerances are loose because predicted depth is.

    Args:
        depth, mask: (1, H, W) predicted depth and foreground of the input; K (3, 3);
        rgb: (3, H, W) the input image, optional.
    """
    az = torch.arange(0.0, 180.0, 2.0) if azimuths is None else azimuths.float()
    H, W = depth.shape[-2:]
    fg = (mask[0] > 0.5) & (depth[0] > 0)
    P = unproject(depth[None], K)[0][fg]  # (N, 3) camera frame
    C = rgb.permute(1, 2, 0)[fg] if rgb is not None else None
    if len(P) < 20:
        return az, torch.zeros_like(az)
    if len(P) > max_points:
        pick = torch.randperm(len(P), generator=torch.Generator().manual_seed(0))[:max_points]
        P = P[pick]
        C = C[pick] if C is not None else None
    T = pose_from_angles(az, torch.full_like(az, float(elevation)))
    S = mirror_transform(T, reflection_matrix())  # (A, 4, 4) camera-frame mirrors
    Q = transform_points(S, P[None].expand(len(az), -1, -1))  # (A, N, 3)
    uv, z = project(Q, K)
    u, v = uv[..., 0].round().long(), uv[..., 1].round().long()
    inside = (u >= 0) & (u < W) & (v >= 0) & (v < H) & (z > 0)
    uc, vc = u.clamp(0, W - 1), v.clamp(0, H - 1)
    m = mask[0][vc, uc] > 0.5
    dd = depth[0][vc, uc]
    on_surface = inside & m & ((z - dd).abs() < tol)
    if C is not None:
        col = rgb[:, vc, uc].permute(1, 2, 0)  # (A, N, 3)
        on_surface = on_surface & ((col - C[None]).abs().amax(-1) < colour_tol)
    violate = (~inside) | (~m) | (m & (z < dd - tol))
    return az, on_surface.float().mean(1) - violate.float().mean(1)


def estimate_input_azimuth(depth: torch.Tensor, mask: torch.Tensor, K: torch.Tensor, elevation: float = 10.0,
                           step: float = 2.0, rgb: torch.Tensor | None = None, prior: float | None = None,
                           window: float = 0.0) -> dict:
    """The best candidate: {"azimuth": degrees in [0, 180), "score", "margin" over the best plane 20+ degrees
    away, "prior"}. With ``prior`` (an azimuth from ``nvs.azimuth``) only planes within ``window`` of it
    are searched; the default window 0 takes the prior as it is (on held-out renders the cloud's
    refinement made it worse: bench/bench_symmetry.py)."""
    az, s = symmetry_scores(depth, mask, K, elevation, torch.arange(0.0, 180.0, step), rgb=rgb)
    dist = torch.tensor([plane_error(float(a), prior) for a in az]) if prior is not None else None
    if prior is not None and window > 0:
        s = torch.where(dist <= window, s, torch.full_like(s, float("-inf")))
    i = int(torch.argmax(s)) if prior is None or window > 0 else int(torch.argmin(dist))
    far = ((az - az[i] + 90) % 180 - 90).abs() >= 20
    second = float(s[far].max()) if far.any() else float("-inf")
    best = float(az[i]) if prior is None or window > 0 else float(prior % 180.0)
    return {"azimuth": best, "score": float(s[i]), "margin": float(s[i]) - second, "prior": prior}


_PRIOR = {}
DEFAULT_PRIOR = shipped("weights", "azimuth64.safetensors")
DEFAULT_ELEVATION_PRIOR = shipped("weights", "elevation64.safetensors")
FALLBACK_ELEVATION = 10.0  # without the elevation prior: the training renders' middle elevation


def resolve_elevation(rgb: torch.Tensor, mask: torch.Tensor, path: str | None = None) -> dict:
    """The input camera's elevation when the user gave none: {"elevation", "source": "prior" | "default",
    "confidence"}: the elevation prior (``nvs.azimuth``, ``target="elevation"``) where its weights exist and
    match the resolution, else ``FALLBACK_ELEVATION``. rgb (3, S, S) on white, mask (1, S, S)."""
    from pc4novis.nvs.azimuth import predict_elevation

    got = _prior_net(path or DEFAULT_ELEVATION_PRIOR, rgb.shape[-1])
    if got is None or got[1].get("target") != "elevation":
        return {"elevation": FALLBACK_ELEVATION, "source": "default"}
    net, card = got
    el, conf = predict_elevation(net, rgb * mask + (1 - mask), mask if card.get("framed") else None)
    return {"elevation": round(el, 2), "source": "prior", "confidence": round(conf, 3)}


def prior_azimuth(rgb: torch.Tensor, path: str | None = None, mask: torch.Tensor | None = None) -> float | None:
    """The image-based azimuth prior (``nvs.azimuth``) from the shipped ``weights/azimuth64.safetensors``
    (or ``path``); None when no such weights exist or the resolution differs."""
    from pc4novis.nvs.azimuth import predict_azimuth

    got = _prior_net(path or DEFAULT_PRIOR, rgb.shape[-1])
    if got is None:
        return None
    net, card = got
    if mask is None:
        mask = ((1.0 - rgb).amax(0, keepdim=True) > 0.02).float()
    return predict_azimuth(net, rgb, mask if card.get("framed") else None)[0]


def _prior_net(path: str, size: int):
    """The azimuth net of ``path`` and its card, loaded once; None when the file is missing or the net was
    trained at another resolution."""
    from pc4novis.nvs.azimuth import load_azimuth_net

    if path not in _PRIOR:
        _PRIOR[path] = load_azimuth_net(path) if os.path.isfile(path) else None
    if _PRIOR[path] is None or _PRIOR[path][1].get("image_size") != size:
        return None
    return _PRIOR[path]


def plane_error(a: float, b: float) -> float:
    """Angle between the symmetry planes of input azimuths a and b (degrees, 0..90)."""
    d = (a - b) % 180.0
    return float(min(d, 180.0 - d))


@torch.no_grad()
def resolve_azimuth(model, rgb: torch.Tensor, mask: torch.Tensor, elevation: float, fov: float,
                    symmetry: bool = True) -> dict:
    """The input azimuth when the user gave none: {"azimuth", "source": "prior" | "cloud" | "none", ...}.

    The image prior when its weights exist (no depth pass needed); else the plane
    search over the input's predicted cloud; 0 when symmetry is off (the plane is unused).
    """
    from pc4novis.nvs.geometry import Camera

    if not symmetry:
        return {"azimuth": 0.0, "source": "none"}
    img = rgb * mask + (1 - mask)
    prior = prior_azimuth(img, mask=mask)
    if prior is not None:
        return {"azimuth": float(prior % 180.0), "source": "prior"}
    S = rgb.shape[-1]
    dev = next(model.parameters()).device
    d = model.depth(img[None].to(dev))["depth"][0].cpu() * mask
    out = {**estimate_input_azimuth(d, mask, Camera.from_fov(fov, S).K[0], elevation, rgb=img), "source": "cloud"}
    if not os.path.isfile(DEFAULT_PRIOR):
        out["note"] = (f"the symmetry-plane prior's weights are missing ({DEFAULT_PRIOR}): the plane was searched "
                       "in the predicted cloud instead (slower, less reliable); reinstall pc4novis")
    return out
