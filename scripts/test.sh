#!/usr/bin/env bash
# The whole test suite: Rust (fmt, clippy, unit + integration tests) and Python (ruff, pytest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# shellcheck disable=SC1091
. .venv/bin/activate

echo "== cargo fmt / clippy"
cargo fmt --all --check
cargo clippy --workspace --all-targets --release -- -D warnings
echo "== cargo test"
cargo test --release
echo "== ruff"
mapfile -t pyfiles < <(git ls-files '*.py' '*.pyi' 2>/dev/null || find . -name '*.py' -not -path './.venv/*')
ruff check "${pyfiles[@]}"
ruff format --check "${pyfiles[@]}"
echo "== pytest"
set +e
python -m pytest "$@"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    echo "pytest collected no tests" >&2
    exit 1
fi
exit "$rc"
