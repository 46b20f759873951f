#!/usr/bin/env bash
# Creates .venv (Python 3.11+), installs the pinned dependencies from PyPI and builds the
# native extension in release mode. Safe to re-run; it only does what is missing.
#
# PyPI's Linux torch wheels are CUDA builds that do not import without the nvidia-* and
# cuda-* runtime libraries, so those come either way. triton (1 GB) serves only
# torch.compile, which nothing here uses: it is left out unless QUAD_GYM_CUDA=1, which
# installs the whole lock as pip resolves it (for GPU work). The lock includes the `ray`
# extra (Ray Tune and RLlib, for `python -m train sweep` and `--backend rllib`), so the
# tests of tests/test_ray.py run.
set -euo pipefail
cd "$(dirname "$0")/.."

PY=${PYTHON:-python3}
if ! "$PY" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
    echo "error: $PY is not Python 3.11 or newer, which requirements.lock needs;" \
        "set PYTHON=python3.11 (or newer) and re-run" >&2
    exit 1
fi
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
if [ "${QUAD_GYM_CUDA:-0}" = 1 ]; then
    python -m pip install --quiet -r requirements.lock
else
    # The lock pins every package, so without triton it installs as it stands: --no-deps
    # keeps pip from bringing triton back as a torch requirement.
    lock=$(mktemp)
    trap 'rm -f "$lock"' EXIT
    grep -v '^triton==' requirements.lock >"$lock"
    python -m pip install --quiet --no-deps -r "$lock"
fi
maturin develop --release
python -c "import quad_gym, sys; print(f'quad_gym {quad_gym.__version__} built for Python {sys.version.split()[0]}')"
