"""Shipped weights: ``NAME.safetensors`` + ``NAME.json`` model card.

The card holds the model config needed to rebuild the networks, the data and
training facts, metrics and the file's sha256; loading rebuilds the model
from the card, checks the hash and refuses any mismatch with one clear
message. Nothing is unpickled.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile

import torch
try:
    from safetensors import SafetensorError as _STError
except ImportError:  # older releases
    _STError = Exception
from safetensors.torch import load_file, save_file

from .config import model_config_from_dict, to_dict
from .errors import UserError
from .export import atomic_write_json, publish_mode

CARD_FORMAT = "pc4novis-weights/1"


def _paths(path: str) -> tuple[str, str]:
    base = path[:-len(".safetensors")] if path.endswith(".safetensors") else (path[:-5] if path.endswith(".json") else path)
    return base + ".safetensors", base + ".json"


def sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def save_weights(model, path: str, card: dict) -> tuple[str, str]:
    """Write model.state_dict() and its card atomically. Returns (safetensors path, card path)."""
    st, js = _paths(path)
    d = os.path.dirname(os.path.abspath(st))
    os.makedirs(d, exist_ok=True)
    state = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".safetensors", dir=d)
    os.close(fd)
    try:
        save_file(state, tmp)
        full = {"format": CARD_FORMAT, "model": to_dict(model.cfg), **card, "sha256": sha256(tmp),
                "parameters": int(sum(v.numel() for v in state.values()))}
        fdj, tmpj = tempfile.mkstemp(prefix=".tmp-", suffix=".json", dir=d)
        with os.fdopen(fdj, "w") as f:
            json.dump(full, f, indent=1)
        publish_mode(tmp)
        publish_mode(tmpj)
        os.replace(tmp, st)
        os.replace(tmpj, js)
    finally:
        for t in (tmp,):
            if os.path.exists(t):
                os.remove(t)
    return st, js


def read_card(path: str) -> dict:
    st, js = _paths(path)
    if not os.path.isfile(st):
        raise UserError(f"weights not found: {st}")
    if not os.path.isfile(js):
        raise UserError(f"model card not found next to the weights: {js}")
    try:
        with open(js) as f:
            card = json.load(f)
    except ValueError as exc:
        raise UserError(f"model card {js} is not valid JSON: {exc}")
    if card.get("format") != CARD_FORMAT:
        raise UserError(f"{js} is not a pc4novis model card (format {card.get('format')!r}, expected {CARD_FORMAT})")
    return card


def default_weights(path: str | None = None) -> str:
    """``path``, else $PC4NOVIS_WEIGHTS, else the shipped default model (weights/pc4novis64.safetensors)."""
    from pc4novis import shipped

    return path or os.environ.get("PC4NOVIS_WEIGHTS") or shipped("weights", "pc4novis64.safetensors")


def load_model(path: str, device: str | torch.device = "cpu"):
    """Rebuild the NVSModel described by the card and load its weights (eval mode)."""
    from .models import NVSModel

    st, js = _paths(path)
    card = read_card(path)
    if card.get("sha256") and sha256(st) != card["sha256"]:
        raise UserError(f"weights {st} do not match their model card's sha256 (file changed or corrupt)")
    try:
        cfg = model_config_from_dict(card["model"])
    except KeyError:
        raise UserError(f"model card {js} has no model config")
    from .device import resolve_device

    device = resolve_device(device)
    model = NVSModel(cfg)
    try:
        state = load_file(st, device="cpu")
    except (_STError, OSError, ValueError, RuntimeError) as exc:
        raise UserError(f"cannot read weights {st}: {exc}")
    own = model.state_dict()
    missing = sorted(set(own) - set(state))
    extra = sorted(set(state) - set(own))
    shape = [k for k in own if k in state and own[k].shape != state[k].shape]
    if missing or extra or shape:
        what = (f"{len(missing)} missing" if missing else "") + (f" {len(extra)} unexpected" if extra else "") + \
               (f" {len(shape)} of another shape (e.g. {shape[0]})" if shape else "")
        raise UserError(f"weights {st} do not fit the architecture in their card: {what.strip()} tensors")
    model.load_state_dict(state)
    return model.to(device).eval(), card


SOUP_PARTS = ("depth", "completion", "all")


def average_weights(paths: list[str], out: str, part: str = "completion") -> dict:
    """The uniform average of ``part``'s parameters over several models (a "model soup", Wortsman et al.
    2022); the first model's other tensors are kept. Writes OUT (.safetensors + card) atomically and returns the
    card's new ``training.lineage`` entry.

    Averaging only makes sense for models fine-tuned from one start (the networks then lie in one basin), so the
    models must share the architecture and the held-out objects (``data.test_objects``: an average must not
    have seen what one of them holds out). Why: the default's completion network averaged with one trained
    5000 more steps on the stretched copies beat both on the validation objects' 360-degree F-score (docs/experiment-log.md).
    """
    if part not in SOUP_PARTS:
        raise UserError(f"the part to average must be one of {', '.join(SOUP_PARTS)}; got {part!r}")
    if len(paths) < 2:
        raise UserError("give two or more weights to average")
    models = [load_model(p) for p in paths]  # each checks its file against its card
    first, card = models[0]
    for p, (m, c) in zip(paths[1:], models[1:]):
        if to_dict(m.cfg) != to_dict(first.cfg):  # the configs, not the cards: an older card lacks newer keys
            raise UserError(f"{p} is another architecture than {paths[0]}; only models of one architecture average")
        if (c.get("data") or {}).get("test_objects") != (card.get("data") or {}).get("test_objects"):
            raise UserError(f"{p} holds out other objects than {paths[0]} (data.test_objects); an average of them "
                            f"would have trained on held-out objects")
    states = [m.state_dict() for m, _ in models]
    averaged = {}
    for k, v in states[0].items():
        if (part == "all" or k.startswith(part + ".")) and v.is_floating_point():
            averaged[k] = torch.stack([s[k] for s in states]).mean(0)
    if not averaged:
        raise UserError(f"the models have no {part} network")
    first.load_state_dict({**states[0], **averaged})
    entry = {"stage": "average", "part": part, "tensors": len(averaged),
             # load_model has checked each file against its card's sha256; hash only a card that has none
             "from": [{"path": os.path.abspath(p), "sha256": c.get("sha256") or sha256(_paths(p)[0])}
                      for p, (_, c) in zip(paths, models)]}
    save_weights(first, out, card_after_stage(card, entry))
    return entry


def grown_state(old: dict, new: dict) -> dict:
    """``old`` weights in ``new``'s shapes: where a layer grew (RGB-D completion's extra input and output
    channels), the old weights fill their slice and the new part starts at zero, so the grown network computes
    what the old one did on the old channels."""
    out = {}
    for k, v in new.items():
        w = old.get(k)
        if w is None or w.shape == v.shape:
            out[k] = v if w is None else w
            continue
        if w.dim() != v.dim() or any(a > b for a, b in zip(w.shape, v.shape)):
            raise UserError(f"cannot grow {k} from {tuple(w.shape)} to {tuple(v.shape)}")
        g = torch.zeros_like(v)
        g[tuple(slice(0, n) for n in w.shape)] = w
        out[k] = g
    return out

def card_without_figures(card: dict) -> dict:
    """A start card for weights trained further: what ``save_weights`` writes anew (format, model, hash,
    parameters) and the old figures (they describe other networks: re-evaluate) go."""
    new = {k: v for k, v in card.items() if k not in ("format", "model", "sha256", "parameters", "metrics")}
    new["metrics"] = {}
    return new


def card_after_stage(card: dict, entry: dict) -> dict:
    """The start weights' card (``card_without_figures``) with one more stage in ``training.lineage``
    (``train-depth``, an average)."""
    new = card_without_figures(card)
    training = dict(new.get("training") or {})
    training["lineage"] = list(training.get("lineage") or []) + [entry]
    new["training"] = training
    return new


def record_metrics(path: str, key: str, metrics: dict) -> None:
    """Add one evaluation's figures to the model card (atomically; the weights file is untouched)."""
    _, js = _paths(path)
    card = read_card(path)
    card.setdefault("metrics", {})[key] = {k: (round(v, 5) if isinstance(v, float) else v) for k, v in metrics.items()
                                           if k not in ("weights",)}
    atomic_write_json(js, card)


def save_helper_net(net: torch.nn.Module, path: str, card: dict) -> str:
    """A helper network (azimuth prior, matting net): state dict + ``card`` (which names its format),
    each written atomically. Returns the .safetensors path."""
    from .export import atomic_path

    st, js = _paths(path)
    with atomic_path(st) as tmp:
        save_file({k: v.detach().cpu().contiguous() for k, v in net.state_dict().items()}, tmp)
    atomic_write_json(js, card)
    return st


def load_helper_net(path: str, fmt: str, build, what: str):
    """(net in eval mode, card) from ``save_helper_net`` files; ``build(card)`` makes the empty network.
    Anything wrong (missing, another format, bad tensors) is one UserError naming ``what``."""
    st, js = _paths(path)
    try:
        with open(js) as f:
            card = json.load(f)
        if card.get("format") != fmt:
            raise ValueError(f"not a {fmt} card")
        net = build(card)
        net.load_state_dict(load_file(st))
    except (OSError, ValueError, KeyError, RuntimeError, TypeError, _STError) as exc:
        raise UserError(f"cannot load {what} weights {path}: {type(exc).__name__}: {str(exc)[:120]}")
    return net.eval(), card


def save_resume_state(path: str, modules: dict, optimizers: dict, step: int, meta: dict | None = None) -> None:
    """Atomically write a resume checkpoint as safetensors: the weights of ``modules`` ({prefix: nn.Module}),
    the per-parameter state of ``optimizers`` ({prefix: Optimizer}, as ``<prefix>.<index>.<name>``), and
    ``step`` plus ``meta`` (JSON) in the file's metadata. Why safetensors: a checkpoint is never unpickled,
    not even our own. Prefixes must differ and none may start another followed by a dot."""
    from .export import atomic_path

    tensors = {f"{prefix}.{k}": v.detach().contiguous() for prefix, m in modules.items()
               for k, v in m.state_dict().items()}
    for prefix, opt in optimizers.items():
        for i, st in opt.state_dict()["state"].items():
            for k, v in st.items():
                tensors[f"{prefix}.{i}.{k}"] = (v if torch.is_tensor(v) else torch.tensor(v)).contiguous()
    metadata = {"step": str(int(step))}
    if meta:
        metadata["meta"] = json.dumps(meta)
    with atomic_path(path) as tmp:
        save_file(tensors, tmp, metadata=metadata)


def load_resume_state(path: str, modules: dict, optimizers: dict) -> tuple[int, dict]:
    """Restore what ``save_resume_state`` wrote into ``modules`` and ``optimizers``; returns (step, meta).
    Anything wrong is one UserError (delete the file to start over)."""
    from safetensors import safe_open

    try:
        with safe_open(path, "pt") as f:
            metadata = f.metadata()
            step, meta = int(metadata["step"]), json.loads(metadata.get("meta", "{}"))
            tensors = {k: f.get_tensor(k) for k in f.keys()}
        for prefix, m in modules.items():
            m.load_state_dict({k[len(prefix) + 1:]: v for k, v in tensors.items() if k.startswith(prefix + ".")})
        for prefix, opt in optimizers.items():
            sd = opt.state_dict()
            state: dict = {}
            for k, v in tensors.items():
                if k.startswith(prefix + "."):
                    i, name = k[len(prefix) + 1:].split(".", 1)
                    state.setdefault(int(i), {})[name] = v
            sd["state"] = state
            opt.load_state_dict(sd)
    except (OSError, ValueError, KeyError, RuntimeError, TypeError, _STError) as exc:
        raise UserError(f"cannot resume from {path}: {type(exc).__name__}: {str(exc)[:100]} (delete it to start over)")
    return step, meta
