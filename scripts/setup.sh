#!/usr/bin/env bash
# Idempotent set-up for a fresh machine: system libraries (and Chromium for the
# browser tests), a virtual environment in .venv, and this package (editable)
# with its test and app extras. Re-running is fast.
#   PYTHON=python3.11 bash scripts/setup.sh     # pick the interpreter
#   PC4NOVIS_NO_APT=1 bash scripts/setup.sh     # skip the system-library step
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}

have_lib() { ldconfig -p 2>/dev/null | grep -q "$1" || [ -e "/usr/lib/x86_64-linux-gnu/$1" ] || [ -e "/usr/lib/aarch64-linux-gnu/$1" ]; }

# open3d's Python module links libusb-1.0 and libgomp (Debian: libusb-1.0-0, libgomp1).
if [ -z "${PC4NOVIS_NO_APT:-}" ] && ! { have_lib libusb-1.0.so.0 && have_lib libgomp.so.1; }; then
  if command -v apt-get >/dev/null 2>&1; then
    SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
    echo "setup: installing libusb-1.0-0 libgomp1 (open3d needs them)" >&2
    $SUDO apt-get install -y -qq libusb-1.0-0 libgomp1 >/dev/null 2>&1 \
      || { $SUDO apt-get update -qq >/dev/null && $SUDO apt-get install -y -qq libusb-1.0-0 libgomp1 >/dev/null; }
  else
    echo "setup: warning: install libusb-1.0 and libgomp with your package manager (open3d needs them)" >&2
  fi
fi

# The browser tests (web app, viewer.html) drive the system Chromium (Debian's chromium); Playwright's own
# browser download cannot be used offline. `pc4novis data kenney` converts FBX with assimp (Debian's assimp-utils).
tools=""
command -v chromium >/dev/null 2>&1 || tools="chromium"
command -v assimp >/dev/null 2>&1 || tools="$tools assimp-utils"
if [ -z "${PC4NOVIS_NO_APT:-}" ] && [ -n "$tools" ] && command -v apt-get >/dev/null 2>&1; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  echo "setup: installing$tools (browser tests; FBX meshes)" >&2
  $SUDO apt-get install -y -qq $tools >/dev/null 2>&1 \
    || { $SUDO apt-get update -qq >/dev/null && $SUDO apt-get install -y -qq $tools >/dev/null; } \
    || echo "setup: warning: could not install$tools; the tests that need them will be skipped" >&2
fi

[ -x .venv/bin/python ] || "$PY" -m venv .venv
. .venv/bin/activate

stamp=.venv/.pc4novis-setup
want=$(cat setup.cfg pyproject.toml | sha1sum | cut -c1-40)
if [ "$(cat "$stamp" 2>/dev/null || true)" != "$want" ]; then
  log=.venv/setup.log
  : > "$log"
  echo "setup: installing pc4novis and its dependencies into .venv (log: $log)" >&2
  if ! python -c "import torch" >/dev/null 2>&1; then
    # A torch wheel already on this machine (pip's find-links, e.g. a CPU build) is
    # taken first; without one, pip installs the registry's default build below.
    if pip install --no-index --no-deps "torch>=2.2" >>"$log" 2>&1; then
      pip install "torch==$(python -c 'import importlib.metadata as m; print(m.version("torch"))')" >>"$log" 2>&1 \
        || { tail -20 "$log" >&2; exit 1; }
    fi
  fi
  pip install -e ".[test,app]" >>"$log" 2>&1 || { tail -20 "$log" >&2; echo "setup: pip failed (see $log)" >&2; exit 1; }
  echo "$want" > "$stamp"
fi

# The package's bytecode, as pip writes it for an installed wheel: an editable install compiles on first import
# only where Python may write bytecode (PYTHONDONTWRITEBYTECODE unset); without it every run compiles the package's 74
# modules again (0.24 s all of them, issue 59). Up-to-date files are skipped; Python ignores a stale .pyc.
python -m compileall -q __init__.py apps nvs recon >/dev/null \
  || echo "setup: warning: could not write the package's bytecode" >&2
