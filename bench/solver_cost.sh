#!/usr/bin/env bash
# Seconds per unit strain of each mobility back-end on one core for the paper's densest
# system (N = 859, φ = 0.45, ε = 2e-3, μ = 0.5, AB4 at Δγ = 2e-4; the last setting at
# Δγ = 8e-4), from a saved steady state (strain 63). Short runs (KLU: 5 steps); the first
# three steps are RK4 start-up with 4 solves each, so s_per_strain slightly overstates a long
# run: ab4_s_per_strain = ms_per_solve / Δγ is the steady AB4 figure (one solve per step).
# The first row, `defaults`, sets no solver or integrator key (solver.kind "auto"); the last
# line is its cost per strain over CHOLMOD's.
# Usage (repository root, after building):
#   bash bench/solver_cost.sh [lubdyn]
set -euo pipefail
lubdyn="${1:-build/src/lubdyn}"
mkdir -p out
printf "%-30s %8s %8s %10s %13s %13s %17s %12s\n" solver steps solves wall_s ms_per_solve s_per_strain ab4_s_per_strain peak_RSS_MB
for s in defaults cholmod cg cg_near_contact cg_near_contact_subdomains100 cg_near_contact_subdomains100_multiplicative cg_near_contact_dt8e-4 klu; do
  /usr/bin/time -v "$lubdyn" run "bench/configs/solver_$s.json" --force --quiet --threads 1 2> "out/bench-$s.time"
  rss=$(awk -F: '/Maximum resident/ {print $2/1024}' "out/bench-$s.time")
  /usr/bin/python3 - "$s" "$rss" <<'PY'
import json, sys
s = json.load(open(f"out/bench-{sys.argv[1]}/summary.json"))
ms = 1e3 * s["wall_seconds"] / s["mobility_solves"]
dt = s["integrator_config"]["dt"]
print(f"{sys.argv[1]:<30} {s['steps']:8d} {s['mobility_solves']:8d} {s['wall_seconds']:10.2f} {ms:13.2f} "
      f"{s['seconds_per_strain']:13.1f} {ms / 1e3 / dt:17.1f} {float(sys.argv[2]):12.1f}")
PY
done
/usr/bin/python3 - <<'PY'
import json
cost = {}
for s in ("defaults", "cholmod"):
    j = json.load(open(f"out/bench-{s}/summary.json"))
    cost[s] = j["wall_seconds"] / j["mobility_solves"] / j["integrator_config"]["dt"]
print(f"defaults (solver {json.load(open('out/bench-defaults/summary.json'))['solver_choice']['kind']}) "
      f"run {cost['cholmod'] / cost['defaults']:.1f}x faster than CHOLMOD per strain (ab4_s_per_strain)")
PY
