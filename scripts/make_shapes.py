"""Procedural furniture meshes as new training shapes for the depth network (issue 17).

    python scripts/make_shapes.py data/proc-shapes --n 2000 [--seed 0] [--kinds first|all|chair,lamp,...]
    pc4novis render data/proc-shapes data/r64-proc --size 64 --workers 2
    pc4novis train-depth data/r64-all --extra-shapes data/r64-proc ...

Chairs, stools, tables, armchairs and shelves (``--kinds first``, the default: the first runs' data), also cabinets,
beds, benches, lamps and turned vessels (``--kinds all``), from boxes, cylinders and lathes
(``nvs.data.procedural``), mirror-symmetric, coloured per part, one PLY each (existing files kept: the same seed and
kinds give the same shapes).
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


if __name__ == "__main__":
    main()
