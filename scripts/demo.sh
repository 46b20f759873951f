#!/usr/bin/env bash
# The main job on a fresh machine: set up .venv, build, train a hover policy from scratch with
# PPO and evaluate it against the open-loop and geometric baselines (prints the table).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# shellcheck disable=SC1091
. .venv/bin/activate
python -m train demo "$@"
