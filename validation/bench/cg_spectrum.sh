#!/usr/bin/env bash
# Why the near-contact CG needs more iterations with subdomains, and more at larger N: the
# extreme eigenvalues of P⁻¹A (one factor, the additive Schwarz sum over subdomains of 100,
# and the multiplicative sweep over the same subdomains), estimated from CG's own step
# lengths (cg_spectrum.py). Builds a diagnostics-only lubdyn into build-trace/
# (-DLUBDYN_TRACE_CG=ON), then for each state runs 10 steps at CG tolerance 1e-12 on one
# thread and reads the last solve.
# STATES: run configs to start from (default: the saved N = 859 steady state and the
# n_scaling.sh states of out/n_scaling, where present).
# Usage (repository root): bash validation/bench/cg_spectrum.sh [OUT=out/cg_spectrum] ["CONFIG ..."]
set -euo pipefail
out="${1:-out/cg_spectrum}"
default_states="bench/configs/solver_cg_near_contact_subdomains100.json"
for n in 250 859 2000 4000; do
  f="out/n_scaling/run_${n}_near_contact_1e-6_subdomains100.json"
  if [ -f "$f" ]; then default_states="$default_states $f"; fi
done
states="${2:-$default_states}"
py=/usr/bin/python3
bash validation/bench/build_trace.sh
mkdir -p "$out"
cases=()
for config in $states; do
  [ -f "$config" ] || { echo "cg_spectrum.sh: no config $config" >&2; exit 2; }
  name=$(basename "$config" .json)
  for size in 0 100 100m; do  # 100m: subdomains of 100, multiplicative sweep
    run="$out/${name}_subdomains$size"
    $py - "$config" "$run" "$size" > "$run.json" <<'PY'
import json, sys
config, run, size = sys.argv[1], sys.argv[2], sys.argv[3]
c = json.load(open(config))
c.pop("comment", None)
c["solver"] = {"kind": "cg", "preconditioner": "near_contact", "tolerance": 1e-12,
               "max_iterations": 5000, "subdomain_size": int(size.rstrip("m"))}
if size.endswith("m"):
    c["solver"]["schwarz"] = "multiplicative"
c["run"]["strain"] = c["run"]["sample_interval"] = 0.002  # 10 steps at dt = 2e-4
c["output"] = {"dir": run, "velocities": False}
print(json.dumps(c))
PY
    build-trace/src/lubdyn run "$run.json" --force --quiet --threads 1 2> "$run.trace"
    n=$($py -c "import json; print(json.load(open('$run/summary.json'))['N'])")
    cases+=("N=$n ${name}, subdomains $size=$run.trace")
  done
done
$py validation/bench/cg_spectrum.py "${cases[@]}"
