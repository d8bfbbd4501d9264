#!/usr/bin/env bash
# What a longer warm-up would change at the rough frictionless state: `lubdyn analyze` over
# windows of 100 strain that start at strain 15 (fig9a's automatic warm-up), 50, 80 (the
# paper's) and 100 of each finished 200-strain run from placement (mu = 0, step 1e-3) of the
# layering campaign. Keeps each window's analysis.json in warmup/START/RUN.json; warmup.py
# tabulates them into warmup.md.
# Usage: bash validation/paper/layering/warmup.sh LAYERING_CAMPAIGN_DIR [LUBDYN]
set -euo pipefail
src="${1:?layering campaign directory}"
lubdyn="$(realpath "${2:-build/src/lubdyn}")"
cd "$(dirname "$0")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for run in "$src"/runs/friction-0_dt-0.001_seed-*/; do
  [ -f "$run/summary.json" ] || continue
  name="$(basename "$run")"
  for start in 15 50 80 100; do
    "$lubdyn" analyze "$run" --skip "$start" --length 100 --out "$tmp/$name-$start" --force --quiet --no-plots
    mkdir -p "warmup/$start"
    cp "$tmp/$name-$start/analysis.json" "warmup/$start/$name.json"
  done
  echo "warmup: $name"
done
