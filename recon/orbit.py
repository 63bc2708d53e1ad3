"""Orbit generation: N novel views around the object's vertical axis from one image (paper 4.3)."""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from pc4novis.nvs.models.completion import split_rgbd

from pc4novis.nvs.geometry import (DEFAULT_FOV_DEG, Camera, coarse_view, mirror_transform,
                          reflection_matrix, relative_transform)


@dataclass
class Orbit:
    """Views around the object; view 0 is the input itself.

    images: (N, 3, H, W) 0..1 on white; masks: (N, 1, H, W) {0, 1};
    coarse, coarse_masks: the coarse views the completion network saw
    (the input's own in view 0); poses: (N, 4, 4) world-to-camera;
    azimuths, elevations: (N,) degrees; K: (3, 3); generated: (N,) bool;
    depths: with an RGB-D completion net, each view's depth from the same pass as its image (view 0: the
    depth network's), and masks are its silhouettes; else None.
    """

    images: torch.Tensor
    masks: torch.Tensor
    coarse: torch.Tensor
    coarse_masks: torch.Tensor
    poses: torch.Tensor
    azimuths: torch.Tensor
    elevations: torch.Tensor
    K: torch.Tensor
    generated: torch.Tensor
    depths: torch.Tensor | None = None  # (N, 1, H, W) per-view depth from an RGB-D completion net (0 off the object)


def orbit_angles(views: int, elevations: tuple[float, ...], src_azimuth: float, src_elevation: float):
    """(azimuths, elevations) of the orbit: ``views`` azimuths evenly from the input's, per elevation;
    the input (src azimuth, src elevation) first."""
    az, el = [src_azimuth], [src_elevation]
    for e in elevations:
        for k in range(views):
            a = src_azimuth + k * 360.0 / views
            if k == 0 and abs(e - src_elevation) < 1e-6:
                continue
            az.append(a % 360.0)
            el.append(float(e))
    return torch.tensor(az), torch.tensor(el)


def generated_mask(image: torch.Tensor, coarse_mask: torch.Tensor, threshold: float = 0.06) -> torch.Tensor:
    """Foreground of a generated view (B, 1, H, W): pixels unlike the white background, plus the
    closed coarse mask (white parts of the object), then a 3x3 opening to drop specks."""
    colour = ((1.0 - image).amax(1, keepdim=True) > threshold).float()
    closed = -F.max_pool2d(-F.max_pool2d(coarse_mask, 3, 1, 1), 3, 1, 1)
    fg = torch.maximum(colour, closed)
    opened = F.max_pool2d(-F.max_pool2d(-fg, 3, 1, 1), 3, 1, 1)
    return opened


@torch.no_grad()
def generate_orbit(model, rgb: torch.Tensor, mask: torch.Tensor, *, views: int = 18,
                   orbit_elevations: tuple[float, ...] | None = None, input_azimuth: float = 0.0,
                   input_elevation: float = 10.0, fov: float = DEFAULT_FOV_DEG, batch_size: int = 36,
                   symmetry: bool = True) -> Orbit:
    """Synthesise the orbit of one input.

    Args:
        model: a trained ``NVSModel`` (eval mode).
        rgb: (3, S, S) input on white; mask: (1, S, S).
        views: azimuths per elevation (18 = every 20 degrees).
        orbit_elevations: orbit elevations in degrees (default: the input's).
        input_azimuth, input_elevation: the input camera's angles in the object frame
            (the symmetry plane is x = 0 of that frame); fov: its vertical field of view, degrees.
        Names as ``recon.jobs.ReconOptions``' fields, which ``reconstruct`` passes by name.
        symmetry: use the mirrored cloud in the coarse views.
    """
    if rgb.ndim != 3 or rgb.shape[0] != 3 or mask.shape[-2:] != rgb.shape[-2:]:
        raise ValueError(f"rgb must be (3, H, W) and mask (1, H, W), got {tuple(rgb.shape)}, {tuple(mask.shape)}")
    dev = next(model.parameters()).device
    S = rgb.shape[-1]
    az, el = orbit_angles(views, tuple(orbit_elevations) if orbit_elevations else (input_elevation,), input_azimuth,
                          input_elevation)
    cams = Camera.from_fov(fov, S, az, el, device=dev)  # view 0 is the input's camera
    K, poses = cams.K[0], cams.pose
    src, m = rgb[None].to(dev), mask[None].to(dev)
    d = model.depth(src)
    depth = d["depth"] * m
    use_sym = symmetry and model.cfg.symmetry
    outs, coarse, cmask = [src.cpu()], [src.cpu()], [m.cpu()]
    tdepth, talpha = [depth.cpu()], [m.cpu()]  # RGB-D completion: each view's depth and silhouette
    for i in range(1, len(az), batch_size):
        T = poses[i:i + batch_size]
        n = T.shape[0]
        Ts = poses[:1].expand(n, 4, 4)
        theta = relative_transform(Ts, T)
        mirror = mirror_transform(Ts, reflection_matrix(device=dev)) if use_sym else None
        cv = coarse_view(src.expand(n, -1, -1, -1), depth.expand(n, -1, -1, -1), K, theta, m.expand(n, -1, -1, -1),
                         cull=model.cfg.cull, mirror=mirror)
        dn = {k: v.expand(n, *v.shape[1:]) for k, v in d.items() if k.startswith("features")}
        rgb_t, depth_t, alpha_t = split_rgbd(model.complete(cv, dn, theta))
        outs.append(rgb_t.clamp(0, 1).cpu())
        if depth_t is not None:
            tdepth.append(depth_t.cpu())
            talpha.append(alpha_t.cpu())
        coarse.append((cv.image * cv.mask + (1 - cv.mask)).cpu())
        cmask.append(cv.mask.cpu())
    images = torch.cat(outs)
    coarse_masks = torch.cat(cmask)
    rgbd = len(tdepth) == len(outs)
    masks = (torch.cat(talpha) > 0.5).float() if rgbd else generated_mask(images, coarse_masks)
    masks[0] = m[0].cpu()
    generated = torch.ones(len(az), dtype=torch.bool)
    generated[0] = False
    images = images * masks + (1 - masks)
    return Orbit(images=images, masks=masks, coarse=torch.cat(coarse), coarse_masks=coarse_masks, poses=poses.cpu(),
                 azimuths=az, elevations=el, K=K.cpu(), generated=generated,
                 depths=torch.cat(tdepth) * masks if rgbd else None)
