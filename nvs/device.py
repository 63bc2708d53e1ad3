"""Which torch device a command runs on: ``auto`` (CUDA when there is one, else the CPU), cpu, cuda, cuda:N."""

from __future__ import annotations

import os

import torch

from .errors import UserError


def distributed_env() -> tuple[int, int, int]:
    """(rank, world size, local rank) from torchrun's environment; (0, 1, 0) without it."""
    return int(os.environ.get("RANK", 0)), int(os.environ.get("WORLD_SIZE", 1)), int(os.environ.get("LOCAL_RANK", 0))


def resolve_device(name: str | torch.device | None = "auto", local_rank: int = 0) -> torch.device:
    """The device for ``name``; a clear UserError when CUDA is asked for and absent (not an AssertionError later)."""
    name = str(name or "auto")
    if name == "auto":
        return torch.device(f"cuda:{local_rank}" if torch.cuda.is_available() else "cpu")
    if name == "cpu":
        return torch.device("cpu")
    if name.startswith("cuda"):
        if torch.version.cuda is None:
            raise UserError(f"--device {name}: this torch build has no CUDA support (a CPU build); "
                            "use --device cpu or auto, or install a CUDA build of torch")
        if not torch.cuda.is_available():
            raise UserError(f"--device {name}: no CUDA device is visible (driver or CUDA_VISIBLE_DEVICES?); "
                            "use --device cpu or auto")
        idx = int(name.split(":")[1]) if ":" in name else local_rank
        if idx >= torch.cuda.device_count():
            raise UserError(f"--device {name}: only {torch.cuda.device_count()} CUDA device(s) are visible")
        return torch.device(f"cuda:{idx}")
    raise UserError(f"unknown device {name!r} (auto, cpu, cuda or cuda:N)")
