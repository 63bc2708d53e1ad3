"""Option values and their checks, and ``option``: a dataclass field that also describes its flag.

The option dataclasses of the API (``ReconOptions``, ``RenderOptions``, ...) are the single source of
every subcommand's flags, defaults and help: ``apps/args.py`` turns their fields into argparse arguments.
A check raises ``argparse.ArgumentTypeError`` (a ``ValueError``) with the rule broken, so a bad value fails at
parse time (exit 2) with one line, before any model or data is loaded.
"""

from __future__ import annotations

import argparse
import math
import re
from dataclasses import MISSING, field
from typing import Any, Callable


def option(default: Any = MISSING, help: str = "", *, parse: Callable | None = None, choices: Any = None,
           flag: str | None = None, short: str | None = None, positional: bool = False, nargs: str | None = None,
           metavar: str | None = None, cli: bool = True, action: str | None = None, factory: Callable | None = None):
    """A dataclass field with its command-line flag.

    ``parse``: the flag's value type (a check of this module, or int / str); ``choices``: a collection or a
    callable giving one when the parser is built (a registry: methods registered later are offered too);
    ``flag``: the flag's name (default ``--field-name``; for a bool that defaults to True, the flag that
    turns it off, e.g. ``--no-symmetry``); ``short``: e.g. ``-o``; ``positional``: an argument, not a flag
    (``nargs`` "+" for several); ``cli=False``: API only; ``action="optional-bool"``: ``--x / --no-x``
    with None meaning "as before"; ``factory``: a default_factory (mutable defaults).
    """
    meta = {"help": help, "parse": parse, "choices": choices, "flag": flag, "short": short, "positional": positional,
            "nargs": nargs, "metavar": metavar, "cli": cli, "action": action}
    if factory is not None:
        return field(default_factory=factory, metadata=meta)
    return field(default=default, metadata=meta)


def counts(text: str) -> tuple[int, ...]:
    """'1,2,4' -> (1, 2, 4) (positive integers)."""
    return tuple(positive_int(t.strip()) for t in text.split(",") if t.strip())


def paths(text: str) -> tuple[str, ...]:
    """'a,b' -> ('a', 'b'): comma-separated paths (existence is checked where they are used)."""
    items = tuple(t.strip() for t in text.split(",") if t.strip())
    if not items:
        raise argparse.ArgumentTypeError(f"expected comma-separated paths, got {text!r}")
    return items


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


def elevation_or_auto(text: str):
    """``elevation``, or "auto" (None: estimated from the image)."""
    return None if str(text).strip().lower() == "auto" else elevation(text)
elevations = checked_float_list("an elevation in degrees", lambda v: -89 <= v <= 89, "elevations in -89..89 degrees")
angles = checked_float_list("an angle in degrees", math.isfinite, "finite angles")
fov = checked_float("a field of view in degrees", lambda v: 5 <= v <= 120, "a field of view in 5..120 degrees")
stretch = checked_float("a log stretch", lambda v: 0 <= v <= 1, "a log stretch in 0..1 (0.3: each axis x0.74..x1.35)")
probability = checked_float("a probability", lambda v: 0 <= v <= 1, "a probability in 0..1")
non_negative = checked_float("a number", lambda v: 0 <= v < math.inf, "a finite number >= 0")
positive = checked_float("a number", lambda v: 0 < v < math.inf, "a finite number > 0")
decay = checked_float("a decay", lambda v: 0 <= v < 1, "a decay in 0..1, below 1 (0: off; e.g. 0.999)")
voxel = checked_float("a voxel size", lambda v: 0 < v <= 1, "a voxel size in (0, 1] object units (the object spans 2)")
fill = checked_float("a share of the image", lambda v: 0.2 <= v <= 1, "a share in 0.2..1")


def box(text: str) -> tuple[int, int, int, int]:
    """'x0,y0,x1,y1' -> (x0, y0, x1, y1): a box in the photo's pixels, x0 < x1 and y0 < y1."""
    try:
        b = tuple(int(round(float(t))) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a box x0,y0,x1,y1 in pixels, got {text!r}")
    if len(b) != 4 or b[0] >= b[2] or b[1] >= b[3] or min(b) < 0:
        raise argparse.ArgumentTypeError(f"expected a box x0,y0,x1,y1 with 0 <= x0 < x1 and 0 <= y0 < y1, got {text!r}")
    return b


class registry:
    """Choices read from a registry dict ("module:NAME") only when they are needed (a flag's value checked,
    --help), so parsing imports no heavy library; methods registered at run time are offered too."""

    def __init__(self, spec: str):
        self.spec = spec

    def _dict(self) -> dict:
        import importlib

        module, name = self.spec.split(":")
        return getattr(importlib.import_module(module), name)

    def __contains__(self, value) -> bool:
        return value in self._dict()

    def __iter__(self):
        return iter(list(self._dict()))

    def __len__(self) -> int:
        return len(self._dict())
