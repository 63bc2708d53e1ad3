"""Average the parameters of one network over several models fine-tuned from one start (a "model soup").

    python bench/average_weights.py W1.safetensors W2.safetensors [...] -o OUT.safetensors [--part completion]

``--part`` depth | completion | all; the first model's other tensors are kept. The models must share the
architecture and the held-out objects. The card records every source and its sha256 in ``training.lineage``
(``nvs.weights.average_weights``); evaluate the result before shipping it (bench/eval_val.sh).
"""

from __future__ import annotations

import argparse
import sys


def main() -> int:
    from pc4novis.nvs.errors import UserError
    from pc4novis.nvs.weights import SOUP_PARTS, average_weights

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("weights", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--part", default="completion", choices=SOUP_PARTS)
    a = ap.parse_args()
    try:
        e = average_weights(a.weights, a.output, a.part)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(f"averaged {e['tensors']} tensors of the {a.part} network over {len(e['from'])} models -> {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
