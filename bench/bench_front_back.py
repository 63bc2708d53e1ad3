"""The front/back choice of ``fuse`` without poses, alone (issue 17): how often ``recon.multiview.front_back``
picks the right flips, given each photo's azimuth modulo 180 from the symmetry prior.

    python bench/bench_front_back.py data/r64-all [--azimuths 0,90,180,270] [--objects test|val] [--slack 1]
        [--heading W --heading-ratios 1.5,2,4]

For each object (test: the 15 test chairs and cars; val: every fourth other test object of the split, 36), its
renders nearest the azimuths (elevation 10), the default model's predicted depth (as ``fuse_images``), the
prior's azimuths; a set counts right when the chosen flips put every photo on the side of the truth (the true
relative azimuth within 90 degrees of the candidate), whatever the prior's own error. Objects that look alike
from front and back (round stools, tables) count wrong either way. Prints right sets of all, and right pairs
(each photo against the first alone). With ``--heading-ratios``: also the right sets when the heading net
(``recon.multiview.heading_flips`` at each ratio) fixes the flips it is sure of and free space the rest, and how
many photos the heading decided and how many of those rightly.
"""

from __future__ import annotations

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main() -> int:
    import torch

    from pc4novis.nvs.data.dataset import load_split, load_view
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.geometry import Camera
    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon.multiview import front_back, heading_flips
    from pc4novis.recon.evaluate import _view_index
    from pc4novis.recon.symmetry import prior_azimuth

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root")
    ap.add_argument("--azimuths", default="0,90,180,270")
    ap.add_argument("--objects", default="test", choices=("test", "val"))
    ap.add_argument("--slack", type=int, default=1, help="front_back's slack in pixels")
    ap.add_argument("--heading-ratios", default=None, help="comma-separated ratios for heading_flips")
    ap.add_argument("--heading", default=None, help="heading weights (train-azimuth --period 360)")
    a = ap.parse_args()
    torch.set_num_threads(2)
    model = load_model(default_weights(None))[0]
    test = sorted(load_split(a.root)["test"])
    cls = {o: RenderFolder(os.path.join(a.root, o)).cameras.get("catalog", {}).get("class") for o in test}
    ids = [o for o in test if (cls[o] in ("cars", "chairs")) == (a.objects == "test")]
    ids = ids if a.objects == "test" else ids[::4][:36]
    azimuths = [float(x) for x in a.azimuths.split(",")]
    if a.heading_ratios and not a.heading:
        ap.error("--heading-ratios needs --heading")
    ratios = [float(r) for r in a.heading_ratios.split(",")] if a.heading_ratios else []
    right = pairs = 0
    with_heading = {r: [0, 0, 0] for r in ratios}  # right sets, photos decided, decided rightly
    for oid in ids:
        f = RenderFolder(os.path.join(a.root, oid))
        idx = [_view_index(f, az, 10.0) for az in azimuths]
        views = [load_view(f, i)[:2] for i in idx]
        rgbs, masks = torch.stack([v[0] for v in views]), torch.stack([v[1] for v in views])
        with torch.no_grad():
            depth = model.depth(rgbs)["depth"] * masks
        K = Camera.from_fov(40.0, rgbs.shape[-1]).K[0]
        prior = [prior_azimuth(r * m + (1 - m), mask=m) for r, m in zip(rgbs, masks)]
        d = [(p - prior[0]) % 180.0 for p in prior]
        true = [float(f.azimuths[i] - f.azimuths[idx[0]]) for i in idx]
        truth = [0] + [int(abs((true[i] - d[i] + 180) % 360 - 180) > 90) for i in range(1, len(d))]
        right += front_back(depth, masks, K, d, 10.0, slack=a.slack) == truth
        pairs += sum(front_back(depth[[0, i]], masks[[0, i]], K, [0.0, d[i]], 10.0, slack=a.slack)[1] == truth[i]
                     for i in range(1, len(d)))
        for r in ratios:
            fixed = heading_flips(rgbs, masks, d, a.heading, r)
            h = with_heading[r]
            h[0] += front_back(depth, masks, K, d, 10.0, slack=a.slack, fixed=fixed) == truth
            h[1] += len(fixed)
            h[2] += sum(f == truth[i] for i, f in fixed.items())
    print(f"{a.objects} objects, azimuths {a.azimuths}, slack {a.slack}: right flips on {right} of {len(ids)} sets, "
          f"{pairs} of {len(ids) * (len(azimuths) - 1)} pairs")
    for r, (n, dec, ok) in with_heading.items():
        print(f"  with the heading at ratio {r:g}: right flips on {n} of {len(ids)} sets; it decided {dec} of "
              f"{len(ids) * (len(azimuths) - 1)} photos, {ok} rightly")
    return 0


if __name__ == "__main__":
    sys.exit(main())
