"""Run a mask bench with the matting net's pass 2 averaged over turned / mirrored copies (``PASS2_VIEWS``).

    python bench/with_pass2_views.py id,r90,r180,r270 bench/bench_real_photos.py --set val --methods net --refine auto
    python bench/with_pass2_views.py id,mirror bench/bench_dark_cloth.py --mode texture --json OUT

The first argument: the views of ``nvs.photo.matte._VIEWS`` (the default: id alone); the rest: the bench and its
arguments, run in this process with the setting changed (docs/benchmarks.md, Real photos: "Objects at any
angle", R48).
"""

from __future__ import annotations

import sys

from with_pass2_scales import run_with  # the same runner, another setting (bench/ is this script's sys.path[0])


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    import pc4novis.nvs.photo.matte as matte

    views = tuple(sys.argv[1].split(","))
    bad = [v for v in views if v not in matte._VIEWS]
    if bad:  # checked before the bench starts, not at its first photo
        print(f"error: unknown view(s) {bad}; views: {','.join(matte._VIEWS)}", file=sys.stderr)
        return 2
    return run_with("PASS2_VIEWS", views, sys.argv[2:])


if __name__ == "__main__":
    sys.exit(main())
