"""Procedural furniture meshes as new training shapes for the depth network (issue 17).

    python scripts/make_shapes.py data/proc-shapes --n 2000 [--seed 0]
    pc4novis render data/proc-shapes data/r64-proc --size 64 --workers 2
    pc4novis train-depth data/r64-all --extra-shapes data/r64-proc ...

Chairs, stools, tables, armchairs and shelves from boxes and cylinders (``nvs.data.procedural``), mirror-symmetric,
coloured per part, one PLY each (existing files kept: the same seed gives the same shapes).
"""

from __future__ import annotations

import argparse
import sys



def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--n", type=int, default=2000, help="how many shapes")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    if a.n < 1:
        sys.exit("make_shapes: --n must be at least 1")
    from pc4novis.nvs.data.procedural import write_furniture

    paths = write_furniture(a.out_dir, a.n, a.seed)
    print(f"{len(paths)} shapes in {a.out_dir}")


if __name__ == "__main__":
    main()
