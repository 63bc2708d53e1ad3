"""Source/target view pairs from render folders, with an object-level split."""

from __future__ import annotations

import json
import os

import numpy as np
import torch
from torch.utils.data import Dataset

from ..errors import UserError
from ..geometry.camera import relative_transform
from .layout import RenderFolder, base_object_id, list_render_folders

PAIR_MODES = ("same-elevation", "cross-elevation", "all")


def load_view(f: RenderFolder, i: int, background: float = 1.0) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """One view as tensors: rgb (3, H, W) composited on ``background``, mask (1, H, W) = depth > 0, depth (1, H, W)."""
    rgba = f.rgba(i)
    a = rgba[..., 3:4]
    rgb = rgba[..., :3] * a + background * (1 - a)
    depth = f.depth(i)
    return (torch.from_numpy(np.ascontiguousarray(rgb.transpose(2, 0, 1))),
            torch.from_numpy((depth > 0).astype(np.float32))[None],
            torch.from_numpy(depth)[None])


def split_objects(object_ids: list[str], test_fraction: float = 0.2, seed: int = 0) -> dict[str, list[str]]:
    """Seeded object-level split (the paper's 80/20): {"train": [...], "test": [...]}.

    Depends only on the set of ids and the seed, not on their order.
    """
    ids = sorted(set(object_ids))
    if not ids:
        raise UserError("no objects to split")
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(ids))
    n_test = int(round(test_fraction * len(ids)))
    if len(ids) > 1:
        n_test = min(max(n_test, 1 if test_fraction > 0 else 0), len(ids) - 1)
    test = sorted(ids[i] for i in order[:n_test])
    train = sorted(ids[i] for i in order[n_test:])
    return {"train": train, "test": test, "seed": seed, "test_fraction": test_fraction}


def object_classes(root: str, ids: list[str]) -> dict[str, str]:
    """Object id -> class ("chairs", "cars", ...) from ``root/renders.json`` (catalog.class); "" if unknown."""
    classes = {i: "" for i in ids}
    try:
        with open(os.path.join(root, "renders.json")) as f:
            for o in json.load(f).get("objects", []):
                if o.get("object_id") in classes:
                    classes[o["object_id"]] = (o.get("catalog") or {}).get("class", "") or ""
    except (OSError, ValueError, AttributeError):
        pass
    return classes


def split_part(root: str, part: str = "test", only: tuple = (), other_than: tuple = ()) -> list[str]:
    """``load_split(root)[part]`` (in its order) kept to the classes ``only`` (all when empty) minus ``other_than``,
    e.g. ``split_part("data/r64-all", other_than=("chairs", "cars"))``: the validation objects of the benches."""
    ids = load_split(root)[part]
    classes = object_classes(root, ids)
    return [o for o in ids if (not only or classes[o] in only) and classes[o] not in other_than]


def load_split(root: str, test_fraction: float = 0.2, seed: int = 0) -> dict:
    """The split of a render root: ``root/split.json`` if present, else computed.

    Stratified by class: each class is split on its own with the same seed, so
    a mixed root (chairs + cars + other furniture) holds out exactly the
    objects that the single-class roots hold out, and no model fine-tuned
    from one sees the other's test objects.
    """
    path = os.path.join(root, "split.json")
    if os.path.isfile(path):
        with open(path) as f:
            return json.load(f)
    ids = list_render_folders(root)
    if not ids:
        raise UserError(f"no render folders in {root}")
    classes = object_classes(root, ids)
    if all(base_object_id(i) == i for i in ids):
        return stratified_split(classes, test_fraction, seed)
    # stretched copies (``pc4novis render --copies``) of one mesh go to the same side: split the meshes
    first: dict[str, str] = {}
    for i in ids:
        first.setdefault(base_object_id(i), i)
    split = stratified_split({b: classes[i] for b, i in first.items()}, test_fraction, seed)
    for part in ("train", "test"):
        meshes = set(split[part])
        split[part] = [i for i in ids if base_object_id(i) in meshes]
    return split


def stratified_split(classes: dict[str, str], test_fraction: float = 0.2, seed: int = 0) -> dict:
    """``split_objects`` per class (object id -> class), singleton classes pooled; the union of the parts."""
    groups: dict[str, list[str]] = {}
    for i, c in classes.items():
        groups.setdefault(c, []).append(i)
    # a class of one object cannot be split: such objects are pooled and split together
    single = sorted(i for c, v in groups.items() if len(v) < 2 for i in v)
    groups = {c: v for c, v in groups.items() if len(v) >= 2}
    if single:
        groups.setdefault("", []).extend(single)
    train, test = [], []
    for c in sorted(groups):
        part = split_objects(groups[c], test_fraction, seed)
        train += part["train"]
        test += part["test"]
    return {"train": sorted(train), "test": sorted(test), "seed": seed, "test_fraction": test_fraction,
            "classes": {c: len(v) for c, v in sorted(groups.items())}}


def view_pairs(azimuths: np.ndarray, elevations: np.ndarray, mode: str = "same-elevation") -> list[tuple[int, int]]:
    """Ordered (source, target) view index pairs, s != t.

    same-elevation: both views at one elevation (paper: 18 x 17 per elevation);
    cross-elevation: different elevations; all: every ordered pair.
    """
    if mode not in PAIR_MODES:
        raise UserError(f"unknown pair mode {mode!r}; choose one of {', '.join(PAIR_MODES)}")
    n = len(azimuths)
    pairs = []
    for s in range(n):
        for t in range(n):
            if s == t:
                continue
            same = abs(elevations[s] - elevations[t]) < 1e-6
            if mode == "all" or (mode == "same-elevation") == same:
                pairs.append((s, t))
    return pairs


def copies_in(roots, objects) -> list[tuple[str, list[str]]]:
    """(root, ids) for each of ``roots``: its render folders made from the meshes of ``objects`` (by
    ``base_object_id``, e.g. the stretched copies of ``pc4novis render --copies``), so a copy of a held-out mesh
    stays out. A root without one is an error."""
    train, parts = {base_object_id(o) for o in objects}, []
    for r in roots:
        more = [o for o in list_render_folders(r) if base_object_id(o) in train]
        if not more:
            raise UserError(f"no objects in {r} are copies of this run's training objects")
        parts.append((r, more))
    return parts


def new_shapes_in(roots, split: dict, card: dict | None = None) -> list[tuple[str, list[str]]]:
    """(root, every object) for each of ``roots`` of new shapes (e.g. procedural furniture,
    ``scripts/make_shapes.py``); a root with a copy of a known object (the training root's ``split``, train and
    test, or the start weights' held-out objects, ``card``'s ``data.test_objects``) is refused, so the benchmark's
    own meshes cannot slip in as "new shapes"."""
    held = ((card or {}).get("data") or {}).get("test_objects") or []
    known = {base_object_id(o) for o in [*split["train"], *split["test"], *held]}
    parts = []
    for r in roots:
        ids = list_render_folders(r) if os.path.isdir(r) else []
        if not ids:
            raise UserError(f"no render folders in {r}")
        clash = [o for o in ids if base_object_id(o) in known]
        if clash:
            raise UserError(f"{r} holds objects of the training root's split ({clash[0]}, ...); give it as "
                            "extra data (copies), which keeps held-out copies out")
        parts.append((r, ids))
    return parts


def source_training_in(roots) -> list[tuple[str, list[str]]]:
    """(root, its split's training objects) for each render root of another mesh source (``pc4novis data
    SOURCE``, rendered): each root keeps its own held-out objects out (``load_split``, seeded, stratified by class),
    so every source has a held-out part for evaluation."""
    parts = []
    for r in roots:
        if not os.path.isdir(r) or not list_render_folders(r):
            raise UserError(f"no render folders in {r}")
        parts.append((r, load_split(r)["train"]))
    return parts


class PairDataset(Dataset):
    """(source, target) pairs of rendered views of the given objects.

    Each item is a dict of tensors:
      src_rgb, tgt_rgb: (3, H, W) in 0..1 composited on ``background``;
      src_mask, tgt_mask: (1, H, W) float {0, 1}, depth > 0 (the pixel centre sees the object);
      src_depth, tgt_depth: (1, H, W) z-depth (0 = background);
      K: (3, 3); theta: (4, 4) theta_{s->t}; src_pose, tgt_pose: (4, 4);
      src_azimuth, tgt_azimuth, src_elevation, tgt_elevation: () degrees;
    plus "object" (str) and "views" (s, t).

    Args:
        root: folder of render folders.
        objects: object ids (default: all under root).
        mode: pair mode (``view_pairs``).
        max_pairs_per_object: keep a seeded random subset of pairs per object.
        cache: keep decoded views in memory (training at small sizes).
        extra: more (root, object ids) parts (``copies_in``); all renders must have one size.
    """

    def __init__(self, root: str, objects: list[str] | None = None, mode: str = "same-elevation",
                 background: float = 1.0, max_pairs_per_object: int | None = None, seed: int = 0,
                 cache: bool = False, extra: list[tuple[str, list[str]]] = ()):
        objects = list_render_folders(root) if objects is None else list(objects)
        if not objects:
            raise UserError(f"no render folders in {root}")
        parts = [(root, objects), *extra]
        self.folders = [RenderFolder(os.path.join(r, o)) for r, ids in parts for o in ids]
        sizes = {tuple(f.cameras["image_size"]) for f in self.folders}
        if len(sizes) > 1:
            raise UserError(f"renders of several sizes ({', '.join(f'{h}x{w}' for h, w in sorted(sizes))}) in "
                            f"{', '.join(r for r, _ in parts)}; render every root with one --size")
        self.background = background
        self._cache: dict | None = {} if cache else None
        rng = np.random.default_rng(seed)
        self.index: list[tuple[int, int, int]] = []
        for k, f in enumerate(self.folders):
            pairs = view_pairs(f.azimuths, f.elevations, mode)
            if max_pairs_per_object is not None and len(pairs) > max_pairs_per_object:
                pick = rng.choice(len(pairs), max_pairs_per_object, replace=False)
                pairs = [pairs[i] for i in sorted(pick)]
            self.index.extend((k, s, t) for s, t in pairs)

    def __len__(self) -> int:
        return len(self.index)

    @property
    def image_size(self) -> tuple[int, int]:
        return tuple(self.folders[0].cameras["image_size"])

    def _view(self, f: RenderFolder, i: int):
        if self._cache is not None:
            key = (f.object_id, i)
            if key not in self._cache:
                self._cache[key] = self._load_view(f, i)
            return self._cache[key]
        return self._load_view(f, i)

    def _load_view(self, f: RenderFolder, i: int):
        return load_view(f, i, self.background)

    def __getitem__(self, idx: int) -> dict:
        k, s, t = self.index[idx]
        f = self.folders[k]
        src_rgb, src_mask, src_depth = self._view(f, s)
        tgt_rgb, tgt_mask, tgt_depth = self._view(f, t)
        Ts = torch.from_numpy(f.poses[s]).float()
        Tt = torch.from_numpy(f.poses[t]).float()
        return {
            "src_rgb": src_rgb, "src_mask": src_mask, "src_depth": src_depth,
            "tgt_rgb": tgt_rgb, "tgt_mask": tgt_mask, "tgt_depth": tgt_depth,
            "K": torch.from_numpy(f.K).float(),
            "theta": relative_transform(Ts, Tt),
            "src_pose": Ts, "tgt_pose": Tt,
            "src_azimuth": torch.tensor(float(f.azimuths[s])), "tgt_azimuth": torch.tensor(float(f.azimuths[t])),
            "src_elevation": torch.tensor(float(f.elevations[s])), "tgt_elevation": torch.tensor(float(f.elevations[t])),
            "object": f.object_id, "views": (s, t),
        }
