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
        self.depth = DepthNet(cfg.depth_channels, cfg.min_depth, cfg.max_depth, cfg.depth_flip_average)
        self.completion = CompletionNet(cfg.completion_channels,
                                        depth_features=self.depth.feature_channels if cfg.ic else 0,
                                        theta_dim=cfg.theta_dim if cfg.ic else 0, rgbd=cfg.rgbd,
                                        min_depth=cfg.min_depth, max_depth=cfg.max_depth)

    def coarse(self, src_rgb, depth, src_mask, K, theta, src_pose):
        mirror = mirror_transform(src_pose, reflection_matrix(device=src_rgb.device)) if self.cfg.symmetry else None
        return coarse_view(src_rgb, depth.detach() * src_mask, K, theta, src_mask, cull=self.cfg.cull, mirror=mirror)

    def forward(self, src_rgb, src_mask, K, theta, src_pose) -> dict:
        d = self.depth(src_rgb)
        cv = self.coarse(src_rgb, d["depth"], src_mask, K, theta, src_pose)
        y = self.completion(cv.image, cv.mask, d["features"] if self.cfg.ic else None, theta if self.cfg.ic else None,
                            cv.depth if self.cfg.rgbd else None)
        rgb, depth, alpha = split_rgbd(y)
        out = {"depth": d["depth"], "features": d["features"], "coarse": cv.image, "coarse_mask": cv.mask,
               "output": rgb}
        if depth is not None:
            out.update(target_depth=depth, target_alpha=alpha)
        return out


def build_discriminator(cfg: ModelConfig) -> Discriminator:
    return Discriminator(cfg.disc_channels)
