"""Paper Table 1b (LS, PL, Sym, IC, SL) on held-out Sweet Home 3D chairs, one budget for every row.

    python bench/ablation.py [--config configs/ablation64.yaml] [--parallel 2] [--max-pairs 20]

Each row is `pc4novis train --config CONFIG -o runs/ablation/ROW [--no-…]` (resumable:
a killed run continues from its checkpoint) followed by
`pc4novis evaluate DATA --weights runs/ablation/ROW/model.safetensors --max-pairs N --json …`.
Rows run ``--parallel`` at a time (1 torch thread each). Writes
docs/results/ablation.json and prints the table.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROWS = {"full": [], "no LS": ["--no-ls"], "no PL": ["--no-pl"], "no Sym": ["--no-sym"], "no IC": ["--no-ic"],
        "no SL": ["--no-sl"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", default="configs/ablation64.yaml")
    p.add_argument("--parallel", type=int, default=2)
    p.add_argument("--max-pairs", type=int, default=20)
    p.add_argument("--rows", default=",".join(ROWS))
    p.add_argument("--json", default="docs/results/ablation.json")
    a = p.parse_args()
    os.chdir(ROOT)
    import yaml

    cfg = yaml.safe_load(open(a.config))
    data = cfg["data"]["root"]
    exe = [sys.executable, "-m", "pc4novis.apps.cli"]
    rows = [r for r in a.rows.split(",") if r]
    out = {r: os.path.join("runs", "ablation", r.replace(" ", "-")) for r in rows}
    pending = [r for r in rows if not os.path.isfile(os.path.join(out[r], "model.safetensors"))]
    running: dict[str, subprocess.Popen] = {}
    t0 = time.time()
    while pending or running:
        while pending and len(running) < a.parallel:
            r = pending.pop(0)
            os.makedirs(out[r], exist_ok=True)
            log = open(os.path.join(out[r], "train.log"), "a")
            running[r] = subprocess.Popen(exe + ["train", "--config", a.config, "-o", out[r], "--quiet"] + ROWS[r],
                                          stdout=log, stderr=subprocess.STDOUT)
            print(f"[{time.time() - t0:6.0f} s] training {r}", flush=True)
        time.sleep(5)
        for r, pr in list(running.items()):
            if pr.poll() is not None:
                if pr.returncode:
                    sys.exit(f"training {r} failed (see {out[r]}/train.log)")
                print(f"[{time.time() - t0:6.0f} s] trained {r}", flush=True)
                del running[r]
    results = {}
    for r in rows:
        js = os.path.join(out[r], "eval_same.json")
        if not os.path.isfile(js):
            subprocess.run(exe + ["evaluate", data, "--weights", os.path.join(out[r], "model.safetensors"),
                                  "--max-pairs", str(a.max_pairs), "--json", js, "--quiet"], check=True,
                           stdout=subprocess.DEVNULL)
        results[r] = json.load(open(js))
    table = {"config": a.config, "steps": cfg["train"]["steps"], "max_pairs": a.max_pairs, "rows": {}}
    print(f"{'row':8s} {'final L1':>9s} {'final SSIM':>10s} {'coarse L1':>9s} {'coarse SSIM':>11s}")
    for r, m in results.items():
        table["rows"][r] = {"final_l1": m["l1"], "final_ssim": m["ssim"], "coarse_l1": m["coarse_l1"],
                            "coarse_ssim": m["coarse_ssim"], "input_l1": m["input_l1"], "input_ssim": m["input_ssim"],
                            "pairs": m["pairs"]}
        print(f"{r:8s} {m['l1']:9.4f} {m['ssim']:10.4f} {m['coarse_l1']:9.4f} {m['coarse_ssim']:11.4f}")
    from pc4novis.nvs.export import atomic_write_json

    atomic_write_json(a.json, table)


if __name__ == "__main__":
    main()
