"""Weights from a training run's resume checkpoint, to evaluate a run before it ends.

    python bench/export_checkpoint.py runs/all64-truedepth -o /tmp/step.safetensors

Writes the generator (depth + completion) as shipped weights with a model card
naming the run, its step and config. The run itself is untouched.
"""

from __future__ import annotations

import argparse
import os
import sys


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    import json

    from safetensors import safe_open

    from pc4novis.nvs.config import config_from_dict
    from pc4novis.nvs.models import NVSModel
    from pc4novis.nvs.models.nvs_model import build_discriminator
    from pc4novis.nvs.weights import load_resume_state, save_weights

    ckpt = os.path.join(a.run_dir, "checkpoint.safetensors")
    with safe_open(ckpt, "pt") as f:
        cfg = config_from_dict(json.loads(f.metadata()["meta"])["config"])
    G, D = NVSModel(cfg.model), build_discriminator(cfg.model)
    step, _ = load_resume_state(ckpt, {"G": G, "D": D}, {})
    out = a.output[:-len(".safetensors")] if a.output.endswith(".safetensors") else a.output
    save_weights(G, out, {"data": {"root": cfg.data.root}, "training": {"steps": step, "run": os.path.abspath(a.run_dir),
                                                                        "config": json.loads(json.dumps(cfg, default=vars))},
                          "metrics": {}})
    print(f"wrote {out}.safetensors (step {step})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
