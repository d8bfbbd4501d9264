#!/usr/bin/env bash
# Run every pair collision of validation/pair/configs/ (the paper's Figs. 1 and 2) into OUT
# (default out/pair), then draw fig1_pair_trajectories.png and fig2_pair_friction.png there.
# Usage: bash validation/pair/make_figures.sh [OUT]   (from the repository root, after building)
set -euo pipefail
out="${1:-out/pair}"
here="$(cd "$(dirname "$0")" && pwd)"
lubdyn="${LUBDYN:-build/src/lubdyn}"
for config in "$here"/configs/*.json; do
  name="$(basename "$config" .json)"
  "$lubdyn" pair "$config" --out "$out/$name" --force --quiet
done
/usr/bin/python3 "$here/plot_pair_figures.py" "$out"
