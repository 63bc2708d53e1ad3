"""Procedural furniture: chairs, stools, tables, armchairs, shelves and more, built from boxes, cylinders and lathes.

Why: the depth network has learnt the 656 training meshes' shapes and fails on held-out chairs of unusual build
(docs/experiment-log.md, Geometry); these are new shapes of the kinds the product sees (legs, slats, frames, thin parts), not
chimeras. Every shape is mirror-symmetric about x = 0, up +y, front +z (docs/conventions.md), coloured per part
(vertex colours), written as PLY so ``pc4novis render`` takes the folder like any other.
"""

from __future__ import annotations

import os

import numpy as np

KINDS = ("chair", "stool", "table", "armchair", "shelf", "cabinet", "bed", "bench", "lamp", "vessel")
FIRST_KINDS = KINDS[:5]  # the first set (2026-12-18, early), drawn with the weights below: its data stay reproducible
_KIND_W = {"chair": 0.45, "stool": 0.15, "table": 0.2, "armchair": 0.1, "shelf": 0.1,
           "cabinet": 0.1, "bed": 0.05, "bench": 0.08, "lamp": 0.08, "vessel": 0.1}


def _palette(rng: np.random.Generator) -> dict:
    """Colours of one object's materials (RGB 0..1): wood, metal, fabric, paint."""
    wood = np.array([0.55, 0.35, 0.18]) * rng.uniform(0.5, 1.4) + rng.uniform(-0.05, 0.05, 3)
    metal = np.full(3, rng.uniform(0.1, 0.8)) + rng.uniform(-0.03, 0.03, 3)
    hsv = np.array([rng.uniform(), rng.uniform(0.1, 0.9), rng.uniform(0.15, 0.95)])
    fabric = _hsv_to_rgb(hsv)
    paint = _hsv_to_rgb(np.array([rng.uniform(), rng.uniform(0.0, 0.7), rng.uniform(0.2, 1.0)]))
    return {k: np.clip(v, 0.02, 0.98) for k, v in dict(wood=wood, metal=metal, fabric=fabric, paint=paint).items()}


def _hsv_to_rgb(hsv: np.ndarray) -> np.ndarray:
    from skimage.color import hsv2rgb

    return hsv2rgb(hsv[None, None])[0, 0]


class _Parts:
    """Accumulates coloured primitives; ``mirrored`` adds a part and its mirror image about x = 0."""

    def __init__(self):
        self.meshes = []

    def add(self, mesh, colour) -> None:
        c = np.clip(np.asarray(colour) * 255, 0, 255).astype(np.uint8)
        mesh.visual.vertex_colors = np.concatenate([np.tile(c, (len(mesh.vertices), 1)),
                                                    np.full((len(mesh.vertices), 1), 255, np.uint8)], 1)
        self.meshes.append(mesh)

    def box(self, centre, size, colour, tilt_x: float = 0.0, mirrored: bool = False) -> None:
        import trimesh

        for sx in ((1, -1) if mirrored else (1,)):
            m = trimesh.creation.box(extents=size)
            if tilt_x:
                m.apply_transform(trimesh.transformations.rotation_matrix(np.radians(tilt_x), [1, 0, 0]))
            m.apply_translation([centre[0] * sx, centre[1], centre[2]])
            self.add(m, colour)

    def rod(self, a, b, radius: float, colour, round_: bool, mirrored: bool = False, sections: int = 10) -> None:
        """A cylinder (or square bar) from point a to point b; a short, wide one is a disc."""
        import trimesh

        for sx in ((1, -1) if mirrored else (1,)):
            p, q = np.array(a, float) * [sx, 1, 1], np.array(b, float) * [sx, 1, 1]
            if round_:
                m = trimesh.creation.cylinder(radius=radius, segment=[p, q], sections=sections)
            else:
                d = q - p
                L = float(np.linalg.norm(d))
                m = trimesh.creation.box(extents=[2 * radius, L, 2 * radius])
                axis = np.cross([0, 1, 0], d / L)
                ang = float(np.arccos(np.clip(d[1] / L, -1, 1)))
                if np.linalg.norm(axis) > 1e-8:
                    m.apply_transform(trimesh.transformations.rotation_matrix(ang, axis))
                m.apply_translation((p + q) / 2)
            self.add(m, colour)

    def lathe(self, profile, colour, y0: float = 0.0, sections: int = 24) -> None:
        """A solid of revolution about the y axis: ``profile`` (N, 2) of (radius, height above y0), bottom to top."""
        import trimesh

        m = trimesh.creation.revolve(np.asarray(profile, float), sections=sections)  # about z
        m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))  # z -> y
        m.apply_translation([0, y0, 0])
        self.add(m, colour)

    def mesh(self):
        import trimesh

        return trimesh.util.concatenate(self.meshes)


def _legs(P: _Parts, rng, w: float, d: float, h: float, colour, inset: float) -> tuple[float, bool]:
    """Four legs (mirrored pairs) under a w x d top at height h, with optional splay and stretchers."""
    t = rng.uniform(0.012, 0.045)
    round_ = rng.random() < 0.5
    splay = rng.uniform(0, 0.08) if rng.random() < 0.4 else 0.0
    x, z = w / 2 - inset, d / 2 - inset
    for zz in (z, -z):
        P.rod([x, h, zz], [x + splay, 0, zz + np.sign(zz) * splay], t, colour, round_, mirrored=True)
    if rng.random() < 0.4:  # stretchers
        y = h * rng.uniform(0.15, 0.4)
        P.rod([-x - splay * 0.7, y, z], [x + splay * 0.7, y, z], t * 0.7, colour, round_)
        P.rod([-x - splay * 0.7, y, -z], [x + splay * 0.7, y, -z], t * 0.7, colour, round_)
        P.rod([x + splay * 0.7, y, -z], [x + splay * 0.7, y, z], t * 0.7, colour, round_, mirrored=True)
    return t, round_


def _pedestal(P: _Parts, rng, h: float, colour, star: bool) -> None:
    r = rng.uniform(0.02, 0.05)
    P.rod([0, h, 0], [0, 0.06, 0], r, colour, True)
    if star:
        n = int(rng.choice([4, 5]))
        L = rng.uniform(0.22, 0.32)
        for k in range(n):
            a = 2 * np.pi * k / n + (np.pi / 2 if n == 4 else 0)
            P.rod([0, 0.06, 0], [L * np.sin(a), 0.02, L * np.cos(a)], 0.018, colour, False)
    else:  # a round foot
        P.rod([0, 0, 0], [0, 0.03, 0], rng.uniform(0.15, 0.28), colour, True, sections=24)


def chair(rng: np.random.Generator, pal: dict):
    P = _Parts()
    w, d, h = rng.uniform(0.38, 0.6), rng.uniform(0.38, 0.58), rng.uniform(0.38, 0.5)
    seat_t = rng.uniform(0.02, 0.1)
    seat_c = pal[rng.choice(["wood", "fabric", "paint"])]
    frame_c = pal[rng.choice(["wood", "metal", "paint"])]
    P.box([0, h, 0], [w, seat_t, d], seat_c)
    if rng.random() < 0.2:
        _pedestal(P, rng, h - seat_t / 2, frame_c, star=rng.random() < 0.7)
        t, round_ = 0.025, True
    else:
        t, round_ = _legs(P, rng, w, d, h - seat_t / 2, frame_c, inset=rng.uniform(0.01, 0.06))
    # the back: a panel, vertical slats, horizontal rails or a spindle frame, between two posts
    bh, tilt = rng.uniform(0.25, 0.6), rng.uniform(0, 18)
    top = h + seat_t / 2
    zb = -d / 2 + 0.02
    dz = -np.tan(np.radians(tilt)) * bh
    style = rng.choice(["panel", "slats", "rails", "panel"])
    if style == "panel":
        P.box([0, top + bh / 2, zb + dz / 2], [w * rng.uniform(0.8, 1.0), bh, rng.uniform(0.02, 0.08)],
              pal[rng.choice(["wood", "fabric", "paint"])], tilt_x=-tilt)
    else:
        px = w / 2 - t
        P.rod([px, top, zb], [px, top + bh, zb + dz], t, frame_c, round_, mirrored=True)
        if style == "slats":
            n = int(rng.integers(2, 7))
            for x in np.linspace(-px, px, n + 2)[1:-1]:
                P.rod([x, top, zb], [x, top + bh * 0.9, zb + dz * 0.9], rng.uniform(0.008, 0.03), frame_c, round_)
            P.rod([-px, top + bh * 0.9, zb + dz * 0.9], [px, top + bh * 0.9, zb + dz * 0.9], t, frame_c, round_)
        else:
            for f in np.linspace(0.35, 1.0, int(rng.integers(2, 5))):
                P.rod([-px, top + bh * f, zb + dz * f], [px, top + bh * f, zb + dz * f], t, frame_c, round_)
    if rng.random() < 0.3:  # arms
        ah = rng.uniform(0.18, 0.28)
        P.rod([w / 2, top + ah, -d / 2 + 0.03], [w / 2, top + ah, d / 2 - 0.03], t * 1.2, frame_c, round_,
              mirrored=True)
        P.rod([w / 2, top, d / 2 - 0.05], [w / 2, top + ah, d / 2 - 0.05], t, frame_c, round_, mirrored=True)
    return P.mesh()


def stool(rng, pal):
    P = _Parts()
    h = rng.uniform(0.4, 0.8)
    r = rng.uniform(0.14, 0.24)
    c = pal[rng.choice(["wood", "fabric", "paint"])]
    frame = pal[rng.choice(["wood", "metal"])]
    if rng.random() < 0.5:  # a round seat
        ht = rng.uniform(0.03, 0.08)
        P.rod([0, h - ht / 2, 0], [0, h + ht / 2, 0], r, c, True, sections=24)
    else:
        P.box([0, h, 0], [2 * r, rng.uniform(0.03, 0.08), 2 * r], c)
    n = int(rng.choice([3, 4]))
    t = rng.uniform(0.012, 0.03)
    splay = rng.uniform(1.0, 1.4)
    angles = 2 * np.pi * np.arange(n) / n + (np.pi / n if n == 4 else 0)
    for a in angles:
        top = [0.75 * r * np.sin(a), h, 0.75 * r * np.cos(a)]
        P.rod(top, [top[0] * splay, 0, top[2] * splay], t, frame, rng.random() < 0.7)
    if rng.random() < 0.5:  # a foot ring as n bars
        y = h * rng.uniform(0.25, 0.4)
        f = 0.75 * r * (1 + (splay - 1) * (1 - y / h))
        pts = [[f * np.sin(a), y, f * np.cos(a)] for a in angles]
        for k in range(n):
            P.rod(pts[k], pts[(k + 1) % n], t * 0.7, frame, True)
    return P.mesh()


def table(rng, pal):
    P = _Parts()
    w, d, h = rng.uniform(0.5, 1.6), rng.uniform(0.4, 0.9), rng.uniform(0.4, 0.78)
    tt = rng.uniform(0.02, 0.07)
    top_c = pal[rng.choice(["wood", "paint", "metal"])]
    P.box([0, h, 0], [w, tt, d], top_c)
    if rng.random() < 0.2 and w < 1.0:
        _pedestal(P, rng, h - tt / 2, pal[rng.choice(["wood", "metal"])], star=False)
    else:
        frame = pal[rng.choice(["wood", "metal", "paint"])]
        _legs(P, rng, w, d, h - tt / 2, frame, inset=rng.uniform(0.02, 0.1))
        if rng.random() < 0.4:  # an apron or a lower shelf
            y = h - tt / 2 - 0.04 if rng.random() < 0.5 else h * 0.2
            P.box([0, y, 0], [w * 0.9, 0.02, d * 0.85], top_c)
    return P.mesh()


def armchair(rng, pal):
    P = _Parts()
    w, d = rng.uniform(0.6, 1.8), rng.uniform(0.6, 0.9)
    fab = pal["fabric"]
    base_h = rng.uniform(0.15, 0.35)
    y0 = rng.uniform(0.0, 0.12)
    P.box([0, y0 + base_h / 2, 0], [w, base_h, d], fab)
    cush = rng.uniform(0.05, 0.15)
    P.box([0, y0 + base_h + cush / 2, 0.05], [w * 0.85, cush, d * 0.85], fab * rng.uniform(0.85, 1.1))
    bt = rng.uniform(0.1, 0.22)
    P.box([0, y0 + base_h + 0.25, -d / 2 + bt / 2], [w, rng.uniform(0.35, 0.7), bt], fab)
    if rng.random() < 0.8:
        at, ah = rng.uniform(0.06, 0.2), rng.uniform(0.15, 0.35)
        P.box([w / 2 - at / 2, y0 + base_h + ah / 2, 0], [at, ah, d], fab, mirrored=True)
    if y0 > 0.02:
        x, z = w / 2 - 0.06, d / 2 - 0.06
        for zz in (z, -z):
            P.rod([x, y0, zz], [x, 0, zz], 0.02, pal[rng.choice(["wood", "metal"])], True, mirrored=True)
    return P.mesh()


def shelf(rng, pal):
    P = _Parts()
    w, d, h = rng.uniform(0.4, 1.2), rng.uniform(0.25, 0.5), rng.uniform(0.5, 1.8)
    t = rng.uniform(0.015, 0.04)
    c = pal[rng.choice(["wood", "paint", "metal"])]
    P.box([w / 2 - t / 2, h / 2, 0], [t, h, d], c, mirrored=True)
    for y in np.linspace(t / 2, h - t / 2, int(rng.integers(2, 6))):
        P.box([0, y, 0], [w - 2 * t, t, d], c)
    if rng.random() < 0.6:
        P.box([0, h / 2, -d / 2 + t / 4], [w, h, t / 2], c * 0.9)
    return P.mesh()


def cabinet(rng, pal):
    """A cupboard, dresser or sideboard: a body on a plinth or legs, doors or drawers standing proud, handles."""
    P = _Parts()
    w, d, h = rng.uniform(0.4, 1.6), rng.uniform(0.3, 0.6), rng.uniform(0.4, 2.0)
    c = pal[rng.choice(["wood", "paint"])]
    if rng.random() < 0.5:
        base = rng.uniform(0.1, 0.3)
        _legs(P, rng, w, d, base, pal[rng.choice(["wood", "metal"])], inset=0.03)
    else:
        base = rng.uniform(0.02, 0.1)
        P.box([0, base / 2, -0.02], [w - 0.04, base, d - 0.04], c * 0.7)
    P.box([0, base + h / 2, 0], [w, h, d], c)
    if rng.random() < 0.5:  # a top that overhangs
        P.box([0, base + h + 0.015, 0.01], [w + 0.04, 0.03, d + 0.03], c * rng.uniform(0.7, 1.1))
    front = pal[rng.choice(["wood", "paint"])] if rng.random() < 0.4 else c * 0.92
    knob = pal["metal"]
    m = 0.02
    if rng.random() < 0.5:  # two doors with a gap between them, knobs by the gap
        dw = (w - 3 * m) / 2
        P.box([m / 2 + dw / 2, base + h / 2, d / 2 + 0.008], [dw, h - 2 * m, 0.016], front, mirrored=True)
        P.box([m + 0.03, base + h * rng.uniform(0.4, 0.6), d / 2 + 0.025], [0.015, 0.1, 0.02], knob, mirrored=True)
    else:  # drawers, each with a bar handle
        n = int(rng.integers(2, 6))
        dh = (h - (n + 1) * m) / n
        for k in range(n):
            y = base + m + dh / 2 + k * (dh + m)
            P.box([0, y, d / 2 + 0.008], [w - 2 * m, dh, 0.016], front)
            P.rod([-w * 0.15, y, d / 2 + 0.03], [w * 0.15, y, d / 2 + 0.03], 0.008, knob, True)
    return P.mesh()


def bed(rng, pal):
    """A frame with a mattress, a headboard, maybe a footboard and pillows."""
    P = _Parts()
    w, L = rng.uniform(0.9, 1.9), rng.uniform(1.9, 2.2)
    fh = rng.uniform(0.15, 0.4)
    wood = pal[rng.choice(["wood", "paint", "metal"])]
    y0 = rng.uniform(0.0, 0.15) if rng.random() < 0.5 else 0.0
    P.box([0, (y0 + fh) / 2, 0], [w, fh - y0, L], wood)  # the frame, from the legs (or the floor) up
    if y0:
        x, z = w / 2 - 0.05, L / 2 - 0.05
        for zz in (z, -z):
            P.rod([x, y0, zz], [x, 0, zz], 0.03, wood, rng.random() < 0.5, mirrored=True)
    mt = rng.uniform(0.12, 0.3)
    P.box([0, fh + mt / 2, 0.02], [w - 0.06, mt, L - 0.1], np.clip(pal["fabric"] * 0.3 + 0.65, 0, 1))
    hb = rng.uniform(0.4, 1.0)
    P.box([0, hb / 2, -L / 2 - 0.03], [w + 0.04, hb, 0.05], wood)
    if rng.random() < 0.5:
        fb = rng.uniform(fh + 0.05, max(hb, fh + 0.1))
        P.box([0, fb / 2, L / 2 + 0.03], [w + 0.04, fb, 0.05], wood)
    if rng.random() < 0.7:
        pw = (w - 0.2) / 2
        P.box([pw / 2 + 0.04, fh + mt + 0.05, -L / 2 + 0.25], [pw, 0.1, 0.35], pal["fabric"], mirrored=True)
    return P.mesh()


def bench(rng, pal):
    """A long seat on legs or two slab ends, with or without a back."""
    P = _Parts()
    w, d, h = rng.uniform(0.8, 2.0), rng.uniform(0.3, 0.55), rng.uniform(0.35, 0.5)
    st = rng.uniform(0.03, 0.08)
    c = pal[rng.choice(["wood", "paint", "metal"])]
    if rng.random() < 0.5:  # slats along its length
        n = int(rng.integers(3, 7))
        sw = d / n * 0.8
        for z in np.linspace(-d / 2 + sw / 2, d / 2 - sw / 2, n):
            P.box([0, h, z], [w, st, sw], c)
    else:
        P.box([0, h, 0], [w, st, d], c)
    frame = pal[rng.choice(["wood", "metal", "paint"])]
    if rng.random() < 0.5:
        _legs(P, rng, w, d, h - st / 2, frame, inset=rng.uniform(0.03, 0.15))
    else:
        et = rng.uniform(0.03, 0.08)
        P.box([w / 2 - rng.uniform(0.05, 0.2), (h - st / 2) / 2, 0], [et, h - st / 2, d * 0.9], frame, mirrored=True)
    if rng.random() < 0.5:  # a back on two posts
        bh = rng.uniform(0.25, 0.5)
        x = w / 2 - 0.08
        P.rod([x, h, -d / 2 + 0.03], [x, h + bh, -d / 2 - 0.03], 0.025, frame, False, mirrored=True)
        for f in np.linspace(0.4, 1.0, int(rng.integers(1, 4))):
            P.box([0, h + bh * f, -d / 2 + 0.03 - 0.06 * f], [w - 0.1, rng.uniform(0.04, 0.1), 0.025], c)
    return P.mesh()


def _bulge(rng, n: int = 7) -> np.ndarray:
    """A smooth random radius profile (n, 2) of (radius, height 0..1): a vase, a pot, a bottle, a bin."""
    t = np.linspace(0, 1, n)
    base = rng.uniform(0.2, 0.5)
    r = base + rng.uniform(-0.15, 0.35) * np.sin(np.pi * t * rng.uniform(0.5, 1.5) + rng.uniform(0, 1))
    if rng.random() < 0.4:  # a neck
        r[-2:] = r[-2:] * rng.uniform(0.25, 0.6)
    return np.stack([np.clip(r, 0.05, 0.8), t], 1)


def lamp(rng, pal):
    """A floor or table lamp: a base, a pole and a turned shade."""
    P = _Parts()
    h = rng.uniform(0.4, 1.7)
    metal = pal[rng.choice(["metal", "paint", "wood"])]
    if rng.random() < 0.5:
        P.rod([0, 0, 0], [0, 0.03, 0], rng.uniform(0.1, 0.2), metal, True, sections=24)
    else:
        P.lathe(_bulge(rng) * [rng.uniform(0.15, 0.35), h * rng.uniform(0.2, 0.4)], pal["paint"])
    P.rod([0, 0.02, 0], [0, h, 0], rng.uniform(0.01, 0.025), metal, True)
    sh = rng.uniform(0.15, 0.4)
    r0, r1 = rng.uniform(0.12, 0.3), rng.uniform(0.06, 0.25)
    P.lathe([[r0, 0], [r1, sh]], np.clip(pal["fabric"] * 0.5 + 0.45, 0, 1), y0=h - sh * 0.6)
    return P.mesh()


def vessel(rng, pal):
    """A turned object: a vase, a pot, a bin, a jar or a bottle (a lathe of a smooth profile, closed below)."""
    P = _Parts()
    h = rng.uniform(0.3, 1.2)
    prof = _bulge(rng, int(rng.integers(4, 9))) * [h * rng.uniform(0.4, 0.9), h]
    prof = np.concatenate([[[0.0, 0.0]], prof], 0)  # the bottom, closed
    P.lathe(prof, pal[rng.choice(["paint", "fabric", "wood", "metal"])], sections=int(rng.choice([8, 16, 32])))
    return P.mesh()


_MAKERS = {"chair": chair, "stool": stool, "table": table, "armchair": armchair, "shelf": shelf,
           "cabinet": cabinet, "bed": bed, "bench": bench, "lamp": lamp, "vessel": vessel}


def _drawn_kind(seed: int, kind: str | None, kinds: tuple = FIRST_KINDS) -> tuple[np.random.Generator, str]:
    """(the object's generator, its kind): the kind is the seed's first draw among ``kinds`` unless given."""
    rng = np.random.default_rng(seed)
    if kind is None:
        bad = [k for k in kinds if k not in _MAKERS]
        if bad or not kinds:
            raise ValueError(f"kinds must be among {', '.join(KINDS)}; got {', '.join(bad) or 'none'}")
        w = np.array([_KIND_W[k] for k in kinds])
        kind = str(rng.choice(list(kinds), p=w / w.sum()))
    if kind not in _MAKERS:
        raise ValueError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}")
    return rng, kind


def random_furniture(seed: int, kind: str | None = None):
    """(trimesh.Trimesh with vertex colours, kind) of one random object; the same seed gives the same object."""
    rng, kind = _drawn_kind(seed, kind)
    return _MAKERS[kind](rng, _palette(rng)), kind


def write_furniture(out_dir: str, n: int, seed: int = 0, progress: bool = True, kinds: tuple = FIRST_KINDS
                    ) -> list[str]:
    """``n`` random objects as ``out_dir/proc-KIND-NNNNN.ply`` (written atomically; existing ones kept), each of a
    kind drawn among ``kinds`` by their weights (the default, the first five, gives the data of the first runs)."""
    from tqdm import tqdm

    _drawn_kind(0, None, tuple(kinds))  # an unknown kind is refused before anything is written
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for i in tqdm(range(n), desc="shapes", disable=not progress):
        rng, kind = _drawn_kind(seed * 1_000_003 + i, None, tuple(kinds))  # the name needs only the kind: a kept file is not rebuilt
        path = os.path.join(out_dir, f"proc-{kind}-{i:05d}.ply")
        if not os.path.exists(path):
            tmp = path + ".tmp.ply"
            _MAKERS[kind](rng, _palette(rng)).export(tmp)
            os.replace(tmp, path)
        paths.append(path)
    return paths
