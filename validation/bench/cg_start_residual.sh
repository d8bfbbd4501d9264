#!/usr/bin/env bash
# Why the near-contact CG takes more iterations per solve at larger N: for each state, the
# solves grouped by how many pairs crossed the lubrication cutoff since the previous assembly, with
# the median initial relative residual and the mean iterations (cg_start_residual.py). Builds the
# diagnostics-only lubdyn into build-trace/ (build_trace.sh: -DLUBDYN_TRACE_CG=ON) and reruns
# each config on one thread as it is (the n_scaling.sh timing runs: 0.1 strain).
# Usage (repository root): bash validation/bench/cg_start_residual.sh [OUT=out/cg_start_residual] ["CONFIG ..."]
set -euo pipefail
out="${1:-out/cg_start_residual}"
default_states=""
for n in 250 859 2000 4000 8000; do
  f="out/n_scaling/run_${n}_near_contact_1e-6_subdomains100.json"
  if [ -f "$f" ]; then default_states="$default_states $f"; fi
done
states="${2:-$default_states}"
[ -n "$states" ] || { echo "cg_start_residual.sh: no configs (run validation/bench/n_scaling.sh first)" >&2; exit 2; }
py=/usr/bin/python3
bash validation/bench/build_trace.sh
mkdir -p "$out"
cases=()
for config in $states; do
  [ -f "$config" ] || { echo "cg_start_residual.sh: no config $config" >&2; exit 2; }
  name=$(basename "$config" .json)
  build-trace/src/lubdyn run "$config" --force --quiet --threads 1 --out "$out/$name" 2> "$out/$name.trace"
  n=$($py -c "import json; print(json.load(open('$out/$name/summary.json'))['N'])")
  cases+=("N=$n=$out/$name.trace")
done
$py validation/bench/cg_start_residual.py "${cases[@]}"
