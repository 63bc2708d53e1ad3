#!/usr/bin/env bash
# The test command (README, .ci/run): set up, then the default test suite; with no arguments, then the
# numerically sensitive tests (marker "isa") again with the narrowest CPU kernels, so a float threshold or pin
# that holds on this CPU's instruction set only fails here and not on a newcomer's machine (issue 60; the
# setting is tests/pinned.py's ISA_SECOND_PASS, checked by tests/test_pinned.py).
# pytest exits 5 when it collects nothing; that fails here like any other error.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ $# -gt 0 ]; then
  exec .venv/bin/python -m pytest "$@"
fi
.venv/bin/python -m pytest
echo "test.sh: second pass: the tests marked isa with ATEN_CPU_CAPABILITY=default DNNL_MAX_CPU_ISA=SSE41" >&2
ATEN_CPU_CAPABILITY=default DNNL_MAX_CPU_ISA=SSE41 exec .venv/bin/python -m pytest -m isa --durations=5
