"""Rendering throughput: Sweet Home 3D chairs through ``pc4novis render``'s code path.

    python bench/experiments/bench_render.py [--meshes DIR] [--objects 10] [--size 256] [--workers 1,2]

Without --meshes it imports the chairs of Debian's sweethome3d-furniture
(``pc4novis data sweethome3d``) into data/sh3d-chairs first. For each worker
count it renders the first N objects at the paper's grid (18 azimuths x 3
elevations) into a fresh temp folder and prints views per second, counting
everything: mesh loading, canonical orientation, ray casting, shading, PNG
writing.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile

from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--meshes", default=None)
    ap.add_argument("--objects", type=int, default=10)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--workers", default="1,2")
    a = ap.parse_args()
    meshes = a.meshes
    if meshes is None:
        meshes = os.path.join("data", "sh3d-chairs")
        if not os.path.isfile(os.path.join(meshes, "manifest.json")):
            from pc4novis.nvs.data.sweethome3d import import_catalogs

            import_catalogs(meshes, "chairs")
    for w in (int(x) for x in a.workers.split(",")):
        out = tempfile.mkdtemp(prefix="bench-render-")
        try:
            r = render_mesh_dir(meshes, out, RenderSettings(size=a.size), workers=w, limit=a.objects, progress=False)
        finally:
            shutil.rmtree(out, ignore_errors=True)
        print(f"workers={w}: {r['objects']} objects, {r['views']} views at {a.size}x{a.size} in {r['seconds']:.1f} s "
              f"= {r['views'] / r['seconds']:.1f} views/s ({len(r['skipped'])} skipped)")


if __name__ == "__main__":
    main()
