#!/usr/bin/env bash
# Windows of strain inside the layering campaign's 200-strain runs from placement (mu = 0,
# step 1e-3), each analysed alone (`lubdyn analyze --skip S --length L`):
# - warmup/S/RUN.json: 100 strain from S = 15 (fig9a's automatic warm-up), 50, 80 (the
#   paper's) and 100: what a longer warm-up would change;
# - stretches/S/RUN.json: 25 strain from S = 50, 75, ..., 175, past the early transient:
#   layered against unlayered stretches.
# windows.py tabulates them into windows.md.
# Usage: bash validation/paper/layering/windows.sh LAYERING_CAMPAIGN_DIR [LUBDYN]
set -euo pipefail
src="${1:?layering campaign directory}"
lubdyn="$(realpath "${2:-build/src/lubdyn}")"
cd "$(dirname "$0")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
window() {  # window RUN_DIR KIND START LENGTH
  local name
  name="$(basename "$1")"
  "$lubdyn" analyze "$1" --skip "$3" --length "$4" --out "$tmp/$name-$2-$3" --force --quiet --no-plots
  mkdir -p "$2/$3"
  cp "$tmp/$name-$2-$3/analysis.json" "$2/$3/$name.json"
}
for run in "$src"/runs/friction-0_dt-0.001_seed-*/; do
  [ -f "$run/summary.json" ] || continue
  for start in 15 50 80 100; do window "$run" warmup "$start" 100; done
  for start in 50 75 100 125 150 175; do window "$run" stretches "$start" 25; done
  echo "windows: $(basename "$run")"
done
