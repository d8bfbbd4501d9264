#!/usr/bin/env bash
# Speed-up of 2 threads over 1 for `lubdyn run`: for each setting, REPEATS pairs of runs
# (--threads 1, then --threads 2, back to back) and the ratio of their seconds per strain in
# each pair; prints every pair and the median ratio (on a shared machine single runs vary by
# up to ~30%; a pair's ratio much less). A SETTING is a name of bench/configs/solver_NAME.json
# (the saved N = 859 steady state) or the path of any run config (for instance the
# run_N_SETTING.json files that validation/bench/n_scaling.sh writes, for other N).
# Usage (repository root):
#   bash validation/bench/threads.sh [lubdyn] ["SETTING ..."] [REPEATS=3]
set -euo pipefail
lubdyn="${1:-build/src/lubdyn}"
settings="${2:-cholmod cg_near_contact}"
repeats="${3:-3}"
mkdir -p out
py=/usr/bin/python3
# The machine's state before and after each setting: the cache-line round trip between the two
# threads and private L1 work on two threads over one (machine_check.sh).
source "$(dirname "$0")/machine_check.sh"
printf "%-44s %14s %14s %8s\n" setting s_per_strain_1 s_per_strain_2 speedup
for s in $settings; do
  machine_check before
  if [ -f "$s" ]; then config="$s"; name=$(basename "$s" .json); else config="bench/configs/solver_$s.json"; name="$s"; fi
  ratios=()
  for r in $(seq "$repeats"); do
    declare -A cost=()
    for t in 1 2; do
      "$lubdyn" run "$config" --force --quiet --threads "$t" --out "out/threads-$name-$t"
      cost[$t]=$($py -c "import json; print(json.load(open('out/threads-$name-$t/summary.json'))['seconds_per_strain'])")
    done
    ratio=$($py -c "print(${cost[1]} / ${cost[2]})")
    ratios+=("$ratio")
    $py -c "print(f'{\"$name\":<44} {${cost[1]}:14.1f} {${cost[2]}:14.1f} {$ratio:8.2f}')"
    unset cost
  done
  $py -c "import statistics; print(f'{\"$name median of $repeats\":<74} {statistics.median([$(IFS=,; echo "${ratios[*]}")]):8.2f}')"
  machine_check after
done
