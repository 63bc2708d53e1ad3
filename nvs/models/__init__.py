"""The paper's networks and the end-to-end model."""

from .completion import CompletionNet, Discriminator, ThetaEmbedding
from .depth import DepthNet, disp_to_depth
from .nvs_model import NVSModel

__all__ = ["CompletionNet", "DepthNet", "Discriminator", "NVSModel", "ThetaEmbedding", "disp_to_depth"]
