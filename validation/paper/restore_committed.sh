#!/usr/bin/env bash
# Start or continue a campaign on a machine that lacks its earlier runs: expand CAMPAIGN.json
# into CAMPAIGN_DIR and put each run committed under COMMITTED (runs/NAME/summary.json and
# analysis.json, and c_yy.csv where there, as collect.sh copied them) in place as a finished, analysed run. The campaign
# command then runs only what is not committed, and `--reuse CAMPAIGN_DIR` from another
# campaign copies these runs too. Run directories already in CAMPAIGN_DIR are left as they are.
# The restored runs have no trajectory: examples.sh skips them.
# Usage: bash validation/paper/restore_committed.sh CAMPAIGN.json COMMITTED CAMPAIGN_DIR [LUBDYN]
#   e.g. bash validation/paper/restore_committed.sh configs/campaigns/fig9a.json validation/paper/fig9a /path/runs/fig9a
set -euo pipefail
campaign="${1:?campaign file}"
committed="${2:?folder of committed runs, e.g. validation/paper/fig9a}"
dir="${3:?campaign directory}"
lubdyn="${4:-build/src/lubdyn}"
"$lubdyn" campaign expand "$campaign" --out "$dir" --quiet
restored=0
for run in "$committed"/runs/*/; do
  [ -d "$run" ] || continue
  name="$(basename "$run")"
  if [ ! -f "$run/summary.json" ] || [ ! -f "$run/analysis.json" ]; then
    echo "restore_committed: $run lacks summary.json or analysis.json" >&2
    exit 1
  fi
  if [ ! -f "$dir/configs/$name.json" ]; then
    echo "restore_committed: $run is not a run of $campaign" >&2
    exit 1
  fi
  [ -e "$dir/runs/$name" ] && continue
  # Assembled beside and renamed into place, so that an interruption leaves no half run.
  partial="$dir/runs/$name.partial"
  rm -rf "$partial"
  mkdir -p "$partial/analysis"
  cp "$run/summary.json" "$partial/summary.json"
  cp "$run/analysis.json" "$partial/analysis/analysis.json"
  # The trimmed C_yy, where committed, so that collect.sh (and --reuse's copies) keep it.
  if [ -f "$run/c_yy.csv" ]; then cp "$run/c_yy.csv" "$partial/analysis/c_yy.csv"; fi
  mv "$partial" "$dir/runs/$name"
  restored=$((restored + 1))
done
echo "restore_committed: $restored committed runs put in place in $dir"
