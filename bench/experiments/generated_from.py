"""Whose generated views fill what four posed photos miss (issue 59, item 0): the first photo's 360-degree
reconstruction, each photo's own (``recon.multiview.GENERATED_FROM``), or none. F@1 % / F@2 % of the fused 4 views
(and of the one image's 360 degrees on the same inputs), as ``evaluate-recon --inputs 1,4``.

    python bench/experiments/generated_from.py data/r64-quat --meshes data/quaternius --objects ID,ID,... [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import sys


def main() -> int:
    import torch

    from pc4novis.nvs.weights import default_weights, load_model
    from pc4novis.recon import multiview
    from pc4novis.recon.evaluate import evaluate_recon

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root")
    ap.add_argument("--meshes", required=True)
    ap.add_argument("--objects", default="test")
    ap.add_argument("--modes", default="first,each")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    torch.set_num_threads(2)
    model = load_model(default_weights(None))[0]
    out = {}
    real_with_generated = multiview.with_generated_views
    for mode in a.modes.split(","):
        multiview.GENERATED_FROM = "first" if mode == "none" else mode
        # none: the photos alone, no generated view fills what they miss
        multiview.with_generated_views = (lambda f, *args, **kw: (f, 0)) if mode == "none" else real_with_generated
        r = evaluate_recon(model, a.root, a.meshes, inputs=(1, 4), objects=a.objects, progress=False)
        out[mode] = {k: {m: round(v[m], 4) for m in ("fscore@1%", "fscore@2%")} for k, v in r["rows"].items()}
        print(mode, json.dumps(out[mode]), flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
