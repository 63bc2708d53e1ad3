"""Run a mask bench with the matting net's pass 2 averaged over object sizes (``nvs.photo.matte.PASS2_SCALES``).

    python bench/with_pass2_scales.py 1.0,1.33 bench/bench_real_photos.py --set val --methods net --refine auto
    python bench/with_pass2_scales.py 1.0,0.75 bench/bench_dark_cloth.py --mode texture --json OUT

The first argument: the factors of ``object_px`` (the default: 1.0 alone); the rest: the bench and its arguments,
run in this process with the setting changed (docs/benchmarks.md, Real photos: "Pass 2 averaged over object sizes").
"""

from __future__ import annotations

import os
import runpy
import sys


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        scales = tuple(float(x) for x in sys.argv[1].split(","))
    except ValueError:
        print(f"error: scales must be numbers separated by commas, got {sys.argv[1]!r}", file=sys.stderr)
        return 2
    if min(scales) <= 0:  # checked before the bench starts, not at its first photo
        print(f"error: scales must be positive, got {sys.argv[1]!r}", file=sys.stderr)
        return 2
    return run_with("PASS2_SCALES", scales, sys.argv[2:])


def run_with(setting: str, value, argv: list[str]) -> int:
    """Run the bench ``argv[0]`` with its arguments ``argv[1:]`` in this process, ``nvs.photo.matte.<setting>``
    set to ``value`` (also for bench/with_pass2_views.py); 2 with a one-line error if there is no such bench."""
    if not os.path.isfile(argv[0]):
        print(f"error: no such bench: {argv[0]}", file=sys.stderr)
        return 2
    import pc4novis.nvs.photo.matte as matte

    setattr(matte, setting, value)
    sys.argv = list(argv)
    runpy.run_path(argv[0], run_name="__main__")
    return 0


if __name__ == "__main__":
    sys.exit(main())
