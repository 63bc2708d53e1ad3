"""The end-to-end model: depth -> point cloud -> coarse view -> completion."""

from __future__ import annotations

import torch.nn as nn

from ..config import ModelConfig
from ..geometry import coarse_view, mirror_transform, reflection_matrix
from .completion import CompletionNet, Discriminator, split_rgbd
from .depth import DepthNet


class NVSModel(nn.Module):
    """Generator of the paper: depth network + geometry + completion network.

    Forward:
        src_rgb (B, 3, H, W), src_mask (B, 1, H, W), K (3, 3)|(B, 3, 3),
        theta (B, 4, 4), src_pose (B, 4, 4) (for the symmetry plane)
        -> {"depth", "features", "coarse", "coarse_mask", "output"}
        (+ "target_depth", "target_alpha" when ``cfg.rgbd``: the completion net's depth and silhouette)
    """

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        self.depth = DepthNet(cfg.depth_channels, cfg.min_depth, cfg.max_depth, cfg.depth_flip_average,
                              cfg.depth_blocks)
        self.completion = CompletionNet(cfg.completion_channels,
                                        depth_features=self.depth.feature_channels if cfg.ic else 0,
                                        theta_dim=cfg.theta_dim if cfg.ic else 0, rgbd=cfg.rgbd,
                                        min_depth=cfg.min_depth, max_depth=cfg.max_depth)

    def coarse(self, src_rgb, depth, src_mask, K, theta, src_pose):
        mirror = mirror_transform(src_pose, reflection_matrix(device=src_rgb.device)) if self.cfg.symmetry else None
        return coarse_view(src_rgb, depth.detach() * src_mask, K, theta, src_mask, cull=self.cfg.cull, mirror=mirror)

    def complete(self, cv, d: dict, theta):
        """The completion net's output (B, 3|5, H, W) for the coarse view ``cv`` (``geometry.coarse_view``'s), the
        depth net's output ``d`` and theta (B, 4, 4); averaged with the mirrored problem's, flipped back, when
        ``cfg.completion_flip_average`` and the depth net gave the mirrored image's features (eval mode)."""
        ic, rgbd = self.cfg.ic, self.cfg.rgbd
        y = self.completion(cv.image, cv.mask, d["features"] if ic else None, theta if ic else None,
                            cv.depth if rgbd else None)
        if not (self.cfg.completion_flip_average and "features_flipped" in d):
            return y
        F = reflection_matrix(dtype=theta.dtype, device=theta.device)  # x -> -x: the image flip in camera coordinates
        y_m = self.completion(cv.image.flip(-1), cv.mask.flip(-1), d["features_flipped"] if ic else None,
                              F @ theta @ F if ic else None, cv.depth.flip(-1) if rgbd else None)
        return (y + y_m.flip(-1)) / 2

    def forward(self, src_rgb, src_mask, K, theta, src_pose) -> dict:
        d = self.depth(src_rgb)
        cv = self.coarse(src_rgb, d["depth"], src_mask, K, theta, src_pose)
        rgb, depth, alpha = split_rgbd(self.complete(cv, d, theta))
        out = {"depth": d["depth"], "features": d["features"], "coarse": cv.image, "coarse_mask": cv.mask,
               "output": rgb}
        if depth is not None:
            out.update(target_depth=depth, target_alpha=alpha)
        return out


def build_discriminator(cfg: ModelConfig) -> Discriminator:
    return Discriminator(cfg.disc_channels)
