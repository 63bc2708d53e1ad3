"""The depth network of a ``train-depth`` resume checkpoint in the default model, as weights, to score a run
before it ends (``bench/bench_depth.py``, ``evaluate-recon``). The run itself is untouched.

    python bench/export_depth_checkpoint.py runs/union64/depth.ckpt.safetensors -o /tmp/union.safetensors
        [--weights weights/pc4novis64.safetensors]
"""

from __future__ import annotations

import argparse
import sys


def main() -> int:
    from pc4novis.nvs.weights import card_after_stage, default_weights, load_model, load_resume_state, save_weights

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--weights", default=None, help="the model the run started from (default: the shipped one)")
    a = ap.parse_args()
    model, card = load_model(default_weights(a.weights))
    step, _ = load_resume_state(a.checkpoint, {"depth": model.depth}, {})
    save_weights(model, a.output, card_after_stage(card, {"stage": "train-depth (unfinished)",
                                                          "checkpoint": a.checkpoint, "step": step}))
    print(f"step {step} -> {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
