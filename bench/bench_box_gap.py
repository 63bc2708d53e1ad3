"""The box prompt's seed chosen by the box's tightness too (R46; docs/benchmarks.md, Real photos; not shipped).

    python bench/bench_box_gap.py OUT.json bench/bench_dark_cloth.py --mode texture --box
    python bench/bench_box_gap.py OUT.json bench/bench_photos.py --objects val --mask-only --box --kinds solid,gradient,checker,noise,blobs,photo
    python bench/bench_box_gap.py OUT.json bench/bench_real_photos.py --set val --methods net --refine auto --box-all --box-worst 0

Runs a box bench (one that calls ``bench_real_photos.box_prompt_mask``) as it is, and scores every box prompt
also with the variant: GrabCut from the box (``grabcut_from_box``) where the automatic mask looks wrong (as
``foreground`` does) *or* where the automatic mask inside the box stops short of a side of the box by more than
g x the box's longer side (``loose_in_box``: a box is drawn tight round its object, the tightness prior of
Lempitsky et al., ICCV 2009), for g in ``GAPS``; and "keep" (R50c): where the automatic mask looks right, that
mask of the box (its holes filled by colour, as ``remove_background`` does) cut to the box, no GrabCut -- where it
looks wrong, ``grabcut_from_box`` as shipped; and "unsure" (R53): ``grabcut_from_box`` also where the net is
unsure of the whole photo's mask (``unsure_reason``, the --box note's second reason, read off the automatic mask
``box_prompt_start`` makes anyway). The variants reuse the bench's own automatic masks. OUT.json:
the summaries of the shipped choice ("none") and each g, how often the test fired, and every image's IoU in call
order (``bench_photos`` calls the prompt twice per image, the net's first, then the colour method's).
"""

from __future__ import annotations

import importlib
import json
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GAPS = (0.1, 0.2)


def loose_in_box(mask: np.ndarray, box: tuple[int, int, int, int], gap: float) -> bool:
    """Whether ``mask`` (H, W) bool, cut to ``box`` (x0, y0, x1, y1), stops short of a side of the box by more
    than ``gap`` x the box's longer side; an empty mask is loose."""
    H, W = mask.shape
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(W, box[2]), min(H, box[3])
    m = mask[y0:y1, x0:x1]
    if not m.any():
        return True
    ys, xs = np.nonzero(m.any(1))[0], np.nonzero(m.any(0))[0]
    h, w = m.shape
    return bool(max(ys[0], h - 1 - ys[-1], xs[0], w - 1 - xs[-1]) > gap * max(h, w))


def main() -> int:
    if len(sys.argv) < 3 or not os.path.isfile(sys.argv[2]):
        print(__doc__, file=sys.stderr)
        return 2
    sys.path.insert(0, ROOT)
    import bench.bench_real_photos as B
    import pc4novis.nvs.photo.matte as M
    from pc4novis.nvs.photo.refine import fill_object_holes, grabcut_from_box, grabcut_in_box

    rec = {"none": [], **{str(g): [] for g in GAPS}, "keep": [], "unsure": []}
    fired = {str(g): 0 for g in GAPS} | {"unsure": 0}

    def box_prompt_mask(rgb, true, matte="auto", refine=M.DEFAULT_REFINE):
        box = B.user_box(true)
        info: dict = {}  # the whole photo's unsure share, for "unsure"
        inside, doubt = M.box_prompt_start(rgb, box, M.resolve_matte(matte), refine, info)  # as ``foreground`` starts
        cache = {}

        def run(f):
            if f not in cache:
                cache[f] = f(rgb, inside, box)
            return cache[f]

        shipped = run(grabcut_from_box if doubt else grabcut_in_box)
        rec["none"].append(B.iou(shipped, true))
        for g in GAPS:
            loose = loose_in_box(inside, box, g)
            fired[str(g)] += loose and not doubt
            rec[str(g)].append(B.iou(run(grabcut_from_box if doubt or loose else grabcut_in_box), true))
        keep = run(grabcut_from_box) if doubt else M._in_box(fill_object_holes(rgb, inside), box)
        rec["keep"].append(B.iou(keep, true))
        unsure = M.unsure_reason(info) is not None
        fired["unsure"] += unsure and not doubt
        rec["unsure"].append(B.iou(run(grabcut_from_box if doubt or unsure else grabcut_in_box), true))
        return shipped

    B.box_prompt_mask = box_prompt_mask
    out = sys.argv[1]
    sys.argv = sys.argv[2:]
    # imported, not run as __main__: its main() then finds the patched prompt in bench_real_photos' namespace
    importlib.import_module("bench." + os.path.splitext(os.path.basename(sys.argv[0]))[0]).main()
    res = {k: B.summary(v) for k, v in rec.items() if v}
    res["fired"], res["per_image"] = fired, rec
    with open(out + ".tmp", "w") as f:
        json.dump(res, f, indent=1)
    os.replace(out + ".tmp", out)
    print({k: v for k, v in res.items() if k != "per_image"})
    return 0


if __name__ == "__main__":
    sys.exit(main())
