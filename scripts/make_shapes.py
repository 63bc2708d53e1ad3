"""Procedural furniture meshes as new training shapes for the depth network (issue 17).

    python scripts/make_shapes.py data/proc-shapes --n 2000 [--seed 0] [--kinds first|all|chair,lamp,...] [--sheet PNG]
    pc4novis render data/proc-shapes data/r64-proc --size 64 --workers 2
    pc4novis train-depth data/r64-all --extra-shapes data/r64-proc ...

Chairs, stools, tables, armchairs and shelves (``--kinds first``, the default: the first runs' data), also cabinets,
beds, benches, lamps and turned vessels (``--kinds all``), from boxes, cylinders and lathes
(``nvs.data.procedural``), mirror-symmetric, coloured per part, one PLY each (existing files kept: the same seed and
kinds give the same shapes). ``--sheet PNG``: a picture of two shapes of each kind written, rendered like the
training views (azimuth 40°, elevation 10°).
"""

from __future__ import annotations

import argparse
import sys



def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--n", type=int, default=2000, help="how many shapes")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--kinds", default="first", help="first (chair..shelf) | all | a comma-separated list")
    ap.add_argument("--sheet", default=None, help="also write a picture of two shapes of each kind (PNG)")
    a = ap.parse_args()
    if a.n < 1:
        sys.exit("make_shapes: --n must be at least 1")
    from pc4novis.nvs.data.procedural import FIRST_KINDS, KINDS, write_furniture

    kinds = {"first": FIRST_KINDS, "all": KINDS}.get(a.kinds) or tuple(k for k in a.kinds.split(",") if k)
    try:
        paths = write_furniture(a.out_dir, a.n, a.seed, kinds=kinds)
    except ValueError as e:
        sys.exit(f"make_shapes: {e}")
    print(f"{len(paths)} shapes in {a.out_dir}")
    if a.sheet:
        write_sheet(paths, a.sheet)
        print(f"wrote {a.sheet}")


def write_sheet(paths: list[str], out: str, per_kind: int = 2, size: int = 96) -> None:
    """Two shapes of each kind among ``paths``, rendered like a training view, as one labelled picture."""
    import os

    import torch

    from pc4novis.nvs.data.mesh import canonicalize, load_mesh
    from pc4novis.nvs.data.render import Renderer
    from pc4novis.nvs.export import atomic_save_image
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles
    from pc4novis.recon.preview import contact_sheet

    chosen = {}
    for p in paths:  # proc-KIND-NNNNN.ply
        chosen.setdefault(os.path.basename(p).split("-")[1], []).append(p)
    chosen = [(k, p) for k, ps in chosen.items() for p in ps[:per_kind]]
    K = intrinsics_from_fov(40.0, size, size, dtype=torch.float64).numpy()
    T = pose_from_angles(torch.tensor([40.0], dtype=torch.float64), torch.tensor([10.0], dtype=torch.float64)).numpy()
    imgs = []
    for _, p in chosen:
        r = Renderer(canonicalize(load_mesh(p))).render(T, K, size, size, samples=1)
        a = r["alpha"][0][..., None]
        imgs.append(torch.from_numpy(r["rgb"][0] * a + (1 - a)).permute(2, 0, 1).float())
    sheet = contact_sheet(torch.stack(imgs), [k for k, _ in chosen], cols=2 * per_kind, scale=1, highlight=None)
    atomic_save_image(sheet, out)


if __name__ == "__main__":
    main()
