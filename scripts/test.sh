#!/usr/bin/env bash
# The test command (README, .ci/run): set up, then the default test suite.
# pytest exits 5 when it collects nothing; that fails here like any other error.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/python -m pytest "$@"
