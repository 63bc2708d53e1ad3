"""Argument types and checks of the ``pc4novis`` command line: bad values fail at parse time (exit 2),
unusable output paths right after it (exit 1), both before any model or data is loaded."""

from __future__ import annotations

import argparse
import math
import re


def checked_float(what: str, ok, rule: str):
    """An argparse type: a float for which ``ok(v)`` holds; else 'expected WHAT' / 'expected RULE'."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        if not ok(v):
            raise argparse.ArgumentTypeError(f"expected {rule}, got {text!r}")
        return v
    return parse


def checked_float_list(what: str, ok, rule: str):
    """Comma-separated floats, each passing ``checked_float``'s test."""
    one = checked_float(what, ok, rule)

    def parse(text: str) -> tuple[float, ...]:
        items = tuple(one(x.strip()) for x in text.split(",") if x.strip())
        if not items:
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}")
        return items
    return parse


def positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}")
    if v <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v}")
    return v


def int_in(lo: int, hi: int):
    def parse(text: str) -> int:
        v = positive_int(text) if lo > 0 else int(text)
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"expected an integer in {lo}..{hi}, got {v}")
        return v
    return parse


def widths(text: str) -> tuple[int, ...]:
    """'192,96' -> (192, 96): positive multiples of 4 (the matting net's GroupNorms have 4 groups)."""
    try:
        ws = tuple(int(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected widths like 192,96, got {text!r}")
    if not ws or any(w <= 0 or w % 4 for w in ws):
        raise argparse.ArgumentTypeError(f"expected positive multiples of 4, got {text!r}")
    return ws


def device(text: str) -> str:
    """auto | cpu | cuda | cuda:N (whether CUDA is there is checked when the model is loaded)."""
    if not re.fullmatch(r"auto|cpu|cuda(:\d+)?", text):
        raise argparse.ArgumentTypeError(f"expected auto, cpu, cuda or cuda:N, got {text!r}")
    return text


finite = checked_float("a number", math.isfinite, "a finite number")
angle = checked_float("an angle in degrees", math.isfinite, "a finite angle")
elevation = checked_float("an elevation in degrees", lambda v: -89 <= v <= 89, "an elevation in -89..89 degrees")
elevations = checked_float_list("an elevation in degrees", lambda v: -89 <= v <= 89, "elevations in -89..89 degrees")
angles = checked_float_list("an angle in degrees", math.isfinite, "finite angles")
fov = checked_float("a field of view in degrees", lambda v: 5 <= v <= 120, "a field of view in 5..120 degrees")
probability = checked_float("a probability", lambda v: 0 <= v <= 1, "a probability in 0..1")
non_negative = checked_float("a number", lambda v: 0 <= v < math.inf, "a finite number >= 0")
positive = checked_float("a number", lambda v: 0 < v < math.inf, "a finite number > 0")
voxel = checked_float("a voxel size", lambda v: 0 < v <= 1, "a voxel size in (0, 1] object units (the object spans 2)")
fill = checked_float("a share of the image", lambda v: 0.2 <= v <= 1, "a share in 0.2..1")


def add_common(p: argparse.ArgumentParser, *, device_flag: bool = True, threads: bool = True,
               device_default: str | None = "auto") -> None:
    """The flags every subcommand that can use them shares: --quiet, --device, --threads."""
    p.add_argument("--quiet", action="store_true", help="no progress bars or notes (errors still show)")
    if device_flag:
        p.add_argument("--device", type=device, default=device_default,
                       help="auto (CUDA when there is one, else the CPU) | cpu | cuda | cuda:N (default "
                            f"{device_default or 'from the config'})")
    if threads:
        p.add_argument("--threads", type=positive_int, default=None, help="torch CPU threads (default: torch's)")
