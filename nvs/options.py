"""Option values and their checks, and ``option``: a dataclass field that also describes its flag.

The option dataclasses of the API (``ReconOptions``, ``RenderOptions``, ...) are the single source of
every subcommand's flags, defaults and help: ``apps/args.py`` turns their fields into argparse arguments.
A check raises ``argparse.ArgumentTypeError`` (a ``ValueError``) with the rule broken, so a bad value fails at
parse time (exit 2) with one line, before any model or data is loaded.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import re
import types
import typing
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


def non_negative_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}")
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got {v}")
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


# ------------------------------------------------------------------ YAML files loading into the option dataclasses
def _field_value(name: str, value, f, hint):
    """``value`` from a YAML file as field ``f`` takes it: the type strictly, then the flag's own check (``parse``
    on the value's text), so a file and a flag refuse the same values."""
    from .errors import UserError

    origin = typing.get_origin(hint) or hint
    optional = origin is typing.Union or origin is types.UnionType
    if value is None and optional and type(None) in typing.get_args(hint):
        return None
    kinds = [t for t in (typing.get_args(hint) if optional else (hint,)) if t is not type(None)]
    kind = typing.get_origin(kinds[0]) or kinds[0] if len(kinds) == 1 else None
    if kind is bool:
        if not isinstance(value, bool):
            raise UserError(f"config key {name}: expected true/false, got {value!r}")
        return value
    if kind is int and (isinstance(value, bool) or not isinstance(value, int)):
        raise UserError(f"config key {name}: expected an integer, got {value!r}")
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise UserError(f"config key {name}: expected a number, got {value!r}")
        value = float(value)
    if kind is str and not isinstance(value, str):
        raise UserError(f"config key {name}: expected a string, got {value!r}")
    if kind in (tuple, list):
        if not isinstance(value, (list, tuple)):
            raise UserError(f"config key {name}: expected a list, got {value!r}")
        value = kind(value)
    parse, choices = (f.metadata or {}).get("parse"), (f.metadata or {}).get("choices")
    if parse is not None and value != () and value != []:  # an empty list: none (e.g. data.objects)
        text = ",".join(str(v) for v in value) if isinstance(value, (list, tuple)) else str(value)
        try:
            parsed = parse(text)
        except (argparse.ArgumentTypeError, ValueError) as exc:
            raise UserError(f"config key {name}: {exc}")
        value = kind(parsed) if kind in (tuple, list) else parsed
    if choices is not None and value not in choices:
        raise UserError(f"config key {name}: expected one of {', '.join(map(str, choices))}, got {value!r}")
    return value


def values_from_mapping(classes: tuple, mapping, *, cli: bool = False) -> dict:
    """{class: {field: value}} from a config mapping (a YAML file's): each key a field of one of ``classes``, or a
    class's ``SECTION`` holding its fields. A class's ``RETIRED`` {field: (value,)} (switches measured and
    removed, in their off position) are skipped; unknown keys and wrong values are errors naming the key.
    ``cli``: the file of a command line's ``--config``, where arguments (positional) stay on the command line."""
    from .errors import UserError

    if not isinstance(mapping, dict):
        raise UserError(f"config: expected a mapping of option names to values, got {mapping!r}")
    out = {c: {} for c in classes}
    fields_of = {c: {f.name: f for f in dataclasses.fields(c)} for c in classes}
    owner = {name: c for c in classes for name in fields_of[c]}
    sections = {c.SECTION: c for c in classes if getattr(c, "SECTION", None)}

    def put(section, key, value, prefix):  # section: the class a file's section names, else None
        name, cls = prefix + key, section or owner.get(key)
        if cls is not None and getattr(cls, "RETIRED", {}).get(key, ()) == (value,):
            return
        if cls is None or key not in fields_of[cls]:
            known = sorted(fields_of[section]) if section else sorted({*owner, *sections})
            raise UserError(f"unknown config key {name} (known: {', '.join(known)})")
        f = fields_of[cls][key]
        if cli and f.metadata and f.metadata["positional"]:
            raise UserError(f"config key {name}: an argument, given on the command line")
        out[cls][key] = _field_value(name, value, f, typing.get_type_hints(cls)[key])

    for k, v in mapping.items():
        if k in sections and k not in owner:
            if not isinstance(v, dict):
                raise UserError(f"config section {k}: expected a mapping, got {v!r}")
            for k2, v2 in v.items():
                put(sections[k], k2, v2, k + ".")
        else:
            put(None, k, v, "")
    return out


def read_yaml(path: str):
    """A YAML file's content; unreadable or invalid files are one-line errors."""
    import yaml

    from .errors import UserError

    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except OSError as exc:
        raise UserError(f"cannot read config {path}: {exc.strerror}")
    except yaml.YAMLError as exc:
        raise UserError(f"config {path} is not valid YAML: {str(exc).splitlines()[0]}")
