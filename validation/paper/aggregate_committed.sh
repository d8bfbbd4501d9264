#!/usr/bin/env bash
# The table of the runs committed so far, while a campaign is still running: DEST/campaign.csv
# and DEST/campaign.json exactly as `lubdyn campaign aggregate` writes them from DEST/runs/
# (the small outputs collect.sh copied), with each point's `finished` count and every run
# not yet there listed under `failed` ("not run").
# Usage: bash validation/paper/aggregate_committed.sh CAMPAIGN.json DEST [LUBDYN]
#   e.g. bash validation/paper/aggregate_committed.sh configs/campaigns/fig9a.json validation/paper/fig9a
set -euo pipefail
campaign="${1:?campaign file}"
dest="${2:?destination folder, holding runs/NAME/summary.json and analysis.json}"
lubdyn="${3:-build/src/lubdyn}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The campaign expanded into $tmp with the committed runs in place (restore_committed.sh).
bash "$(dirname "$0")/restore_committed.sh" "$campaign" "$dest" "$tmp" "$lubdyn" > /dev/null
# The manifest names the campaign by its absolute path; the committed table names it as given.
/usr/bin/python3 - "$tmp/manifest.json" "$campaign" <<'PY'
import json, sys
path, campaign = sys.argv[1:]
with open(path) as f:
    manifest = json.load(f)
manifest["campaign"] = campaign
with open(path, "w") as f:
    json.dump(manifest, f)
PY
shopt -s nullglob
placed_runs=("$tmp"/runs/*/)
status=0
"$lubdyn" campaign aggregate "$tmp" > /dev/null 2> "$tmp/aggregate.log" || status=$?
# 3: some runs are not finished, which is what this table is for.
[ "$status" -eq 0 ] || [ "$status" -eq 3 ] || { cat "$tmp/aggregate.log" >&2; exit "$status"; }
cp "$tmp/campaign.csv" "$tmp/campaign.json" "$dest/"
echo "aggregate_committed: ${#placed_runs[@]} finished runs into $dest/campaign.csv"
