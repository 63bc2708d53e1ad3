"""Issue 21's structure bars, kept: no function over 80 lines in the package, a thin apps/cli.py."""

import ast
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def long_functions(limit: int = 80) -> list[str]:
    out = []
    for pkg in ("nvs", "recon", "apps"):
        for d, _, files in os.walk(os.path.join(ROOT, pkg)):
            for f in (f for f in files if f.endswith(".py")):
                path = os.path.join(d, f)
                for n in ast.walk(ast.parse(open(path).read())):
                    if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef)) and n.end_lineno - n.lineno >= limit:
                        out.append(f"{os.path.relpath(path, ROOT)}:{n.lineno} {n.name} ({n.end_lineno - n.lineno + 1})")
    return out


def test_no_function_over_80_lines():
    assert long_functions(10), "the walk finds functions"  # the check can fail
    assert long_functions() == []


def test_the_cli_module_stays_thin():
    with open(os.path.join(ROOT, "apps", "cli.py")) as f:
        n = sum(1 for _ in f)
    assert n < 300, f"apps/cli.py has {n} lines"


def test_the_architecture_picture_names_real_modules():
    import importlib
    import sys

    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    try:
        from draw_architecture import STAGES
    finally:
        sys.path.pop(0)
    for _, module, _ in STAGES:
        importlib.import_module(f"pc4novis.{module}")
