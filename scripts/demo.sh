#!/usr/bin/env bash
# The main job on a fresh machine: set up .venv, build, train a hover policy from scratch with
# PPO (the fast trainer) and evaluate it against the open-loop and geometric baselines (prints
# the table and the time of each phase).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/setup.sh
setup=$(($(date +%s) - start))
# shellcheck disable=SC1091
. .venv/bin/activate
python -m train demo "$@"
echo "demo.sh: set-up ${setup} s, training and evaluation $(($(date +%s) - start - setup)) s"
