#!/usr/bin/env bash
# Copy a campaign's small results into the repository: for every finished and analysed run,
# runs/NAME/summary.json, runs/NAME/analysis.json and runs/NAME/c_yy.csv (C_yy(tau) for
# tau <= run_stats.C_YY_LAG_MAX = 5 from analysis/velocity_autocorrelation.csv, ~1 kB); then
# campaign.csv and campaign.json as `lubdyn campaign aggregate` wrote them. Trajectories and
# checkpoints stay where they are.
# Usage: bash validation/paper/collect.sh CAMPAIGN_DIR DEST    (e.g. DEST = validation/paper/fig3b)
set -euo pipefail
src="${1:?campaign directory}"
dest="${2:?destination}"
mkdir -p "$dest/runs"
# The lag bound of the swing count (run_stats.C_YY_LAG_MAX), so that the trim keeps all it reads.
lag_max="$(cd "$(dirname "$0")" && /usr/bin/python3 -c 'import run_stats; print(run_stats.C_YY_LAG_MAX)')"
copied=0
for run in "$src"/runs/*/; do
  name="$(basename "$run")"
  [ -f "$run/summary.json" ] && [ -f "$run/analysis/analysis.json" ] || continue
  mkdir -p "$dest/runs/$name"
  cp "$run/summary.json" "$dest/runs/$name/summary.json"
  cp "$run/analysis/analysis.json" "$dest/runs/$name/analysis.json"
  if [ -f "$run/analysis/velocity_autocorrelation.csv" ]; then
    awk -F, -v lag_max="$lag_max" 'NR == 1 || $2 <= lag_max + 1e-7 { print $2 "," $3 }' "$run/analysis/velocity_autocorrelation.csv" \
      > "$dest/runs/$name/c_yy.csv"
  elif [ -f "$run/analysis/c_yy.csv" ]; then  # a run restored from the committed ones
    cp "$run/analysis/c_yy.csv" "$dest/runs/$name/c_yy.csv"
  fi
  copied=$((copied + 1))
done
for f in campaign.csv campaign.json; do
  if [ -f "$src/$f" ]; then cp "$src/$f" "$dest/$f"; fi
done
echo "collect: $copied finished runs from $src into $dest"
