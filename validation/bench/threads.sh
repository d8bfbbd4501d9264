#!/usr/bin/env bash
# Speed-up of 2 threads over 1 for `lubdyn run` on the saved N = 859 state (configs of
# bench/configs), measured back to back in one invocation: prints seconds per strain with
# --threads 1 and --threads 2 and their ratio per solver setting. Usage (repository root):
#   bash validation/bench/threads.sh [lubdyn] ["cholmod cg_near_contact"]
set -euo pipefail
lubdyn="${1:-build/src/lubdyn}"
settings="${2:-cholmod cg_near_contact}"
mkdir -p out
printf "%-16s %14s %14s %8s\n" solver s_per_strain_1 s_per_strain_2 speedup
for s in $settings; do
  declare -A cost=()
  for t in 1 2; do
    "$lubdyn" run "bench/configs/solver_$s.json" --force --quiet --threads "$t" --out "out/threads-$s-$t"
    cost[$t]=$(/usr/bin/python3 -c "import json; print(json.load(open('out/threads-$s-$t/summary.json'))['seconds_per_strain'])")
  done
  /usr/bin/python3 -c "print(f'{\"$s\":<16} {${cost[1]}:14.1f} {${cost[2]}:14.1f} {${cost[1]} / ${cost[2]}:8.2f}')"
  unset cost
done
