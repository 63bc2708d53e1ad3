"""Argparse arguments generated from the API's option dataclasses (``nvs.options.option`` fields); the flags
every subcommand shares (--quiet, --config; --device, --threads, --weights where they apply); ``--config``'s
YAML values as the flags' defaults.

Bad values fail at parse time (exit 2; the checks are ``nvs.options``'), unusable output paths right after
it (exit 1, ``apps.cli.prepare``), both before any model or data is loaded.
"""

from __future__ import annotations

import argparse
from dataclasses import MISSING, fields

from pc4novis.nvs import options as O


def _default(f):
    if f.default is not MISSING:
        return f.default
    if f.default_factory is not MISSING:
        return f.default_factory()
    return MISSING


def _help(text: str, default) -> str:
    shown = not any(default is x for x in (None, MISSING, False, True)) and default not in ("", ()) \
        and "(default" not in text
    value = ",".join(str(v) for v in default) if isinstance(default, tuple) else default
    return f"{text} (default {value})" if shown else text


def add_options(p: argparse.ArgumentParser, cls, only: tuple = (), skip: tuple = ()) -> None:
    """One argument per ``option`` field of the dataclass ``cls`` (``only`` / ``skip``: by field name)."""
    for f in fields(cls):
        m = f.metadata
        if not m or not m["cli"] or f.name in skip or (only and f.name not in only):
            continue
        default = _default(f)
        text = _help(m["help"], default)
        if m["positional"]:
            p.add_argument(f.name, nargs=m["nargs"], help=text, metavar=m["metavar"])
            continue
        names = [m["flag"] or "--" + f.name.replace("_", "-")] + ([m["short"]] if m["short"] else [])
        if m["action"] == "append":
            p.add_argument(*names, dest=f.name, action="append", default=None, metavar=m["metavar"], help=text)
        elif m["action"] == "optional-bool":
            p.add_argument(*names, dest=f.name, action=argparse.BooleanOptionalAction, default=default, help=text)
        elif isinstance(default, bool) and m["parse"] is None:
            p.add_argument(*names, dest=f.name, action="store_false" if default else "store_true", help=text)
        else:
            choices, metavar = m["choices"], m["metavar"]
            if isinstance(choices, O.registry):  # listed in the help only, so parsing imports nothing heavy
                metavar, text = metavar or "METHOD", f"{text}; one of %(choices)s"
            elif choices is not None:
                choices = list(choices)
            p.add_argument(*names, dest=f.name, type=m["parse"], choices=choices,
                           default=None if default is MISSING else default, required=default is MISSING,
                           metavar=metavar, nargs=m["nargs"], help=text)


def options_from(cls, a: argparse.Namespace, **given):
    """An instance of ``cls`` from the parsed arguments its fields made (the API fields: their defaults)."""
    kw = {f.name: getattr(a, f.name) for f in fields(cls) if hasattr(a, f.name)}  # add_common's flags too
    return cls(**{**kw, **given})


def config_path(argv: list[str]) -> str | None:
    """``--config``'s value, read before the command line is parsed (the file's values are the flags' defaults)."""
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--config")
    return pre.parse_known_args(argv)[0].config


def config_defaults(p: argparse.ArgumentParser, path: str, classes: list) -> None:
    """A YAML file's option values (``nvs.options.values_from_mapping``) become ``p``'s defaults: flags given win."""
    values = {k: v for d in O.values_from_mapping(tuple(classes), O.read_yaml(path), cli=True).values()
              for k, v in d.items()}
    p.set_defaults(**values)
    for action in p._actions:  # a required flag the file gives is given
        if action.dest in values:
            action.required = False


def add_common(p: argparse.ArgumentParser, *, device_flag: bool = True, threads: bool = True,
               device_default: str | None = "auto", weights: str | None = None) -> None:
    """The flags every subcommand that can use them shares: --quiet, --config, --device, --threads, --weights."""
    p.add_argument("--quiet", action="store_true", help="no progress bars or notes (errors still show)")
    p.add_argument("--config", metavar="YAML", help="option values from a YAML file: keys are the flags' names "
                   "with _ (train: in sections data / model / loss / train, see configs/); flags given here win")
    if device_flag:
        p.add_argument("--device", type=O.device, default=device_default,
                       help="auto (CUDA when there is one, else the CPU) | cpu | cuda | cuda:N (default "
                            f"{device_default or 'from the config'})")
    if threads:
        p.add_argument("--threads", type=O.positive_int, default=None, help="torch CPU threads (default: torch's)")
    if weights:
        p.add_argument("--weights", default=None, help=weights)
