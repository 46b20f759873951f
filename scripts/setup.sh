#!/usr/bin/env bash
# Creates .venv (Python 3.10+), installs the pinned dependencies from PyPI and builds the
# native extension in release mode. Safe to re-run; it only does what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

PY=${PYTHON:-python3}
if ! command -v cargo >/dev/null 2>&1; then
    if [ -x "$HOME/.cargo/bin/cargo" ]; then
        export PATH="$HOME/.cargo/bin:$PATH"
    else
        echo "error: cargo not found; install Rust (https://rustup.rs) and re-run" >&2
        exit 1
    fi
fi
if [ ! -x .venv/bin/python ]; then
    "$PY" -m venv .venv
fi
# shellcheck disable=SC1091
. .venv/bin/activate
python -m pip install --quiet --upgrade pip
python -m pip install --quiet -r requirements.lock
maturin develop --release
python -c "import quad_gym, sys; print(f'quad_gym {quad_gym.__version__} built for Python {sys.version.split()[0]}')"
