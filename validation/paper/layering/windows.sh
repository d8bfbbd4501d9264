#!/usr/bin/env bash
# Windows of strain inside the 200-strain rough-sphere runs, each analysed alone
# (`lubdyn analyze --skip S --length L`):
# - warmup/S/RUN.json: 100 strain from S = 15 (fig9a's automatic warm-up), 50, 80 (the
#   paper's) and 100, for the runs from placement at mu = 0, step 1e-3: what a longer
#   warm-up would change;
# - stretches/S/RUN.json: 25 strain from S = 50, 75, ..., 175, past the early transient, for
#   every finished run of the layering campaign and of the start campaign if given: layered
#   against unlayered stretches.
# windows.py tabulates them into windows.md.
# Usage: bash validation/paper/layering/windows.sh LAYERING_CAMPAIGN_DIR [START_CAMPAIGN_DIR]
#        (LUBDYN=path/to/lubdyn to choose the binary; default build/src/lubdyn)
set -euo pipefail
layering="${1:?layering campaign directory}"
start_dir="${2:-}"
lubdyn="$(realpath "${LUBDYN:-build/src/lubdyn}")"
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
for run in "$layering"/runs/friction-*_dt-*_seed-*/ ${start_dir:+"$start_dir"/runs/*/}; do
  [ -f "$run/summary.json" ] || continue
  case "$(basename "$run")" in
    friction-0_dt-0.001_seed-*) for s in 15 50 80 100; do window "$run" warmup "$s" 100; done ;;
  esac
  case "$(basename "$run")" in
    friction-0.25_*) ;;  # never layered: no layered stretches to compare
    *) for s in 50 75 100 125 150 175; do window "$run" stretches "$s" 25; done ;;
  esac
  echo "windows: $(basename "$run")"
done
