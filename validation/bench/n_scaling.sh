#!/usr/bin/env bash
# Cost per unit strain against N at φ = 0.45 (ε = 2e-3, μ = 0.5, AB4 Δγ = 2e-4, one core).
# For each N: random placement in a box of side L = (N (4π/3) / 0.45)^(1/3), 0.5 strain of
# shear with the near-contact CG (a sheared, not a steady, state: steady state at N = 4000
# takes hours), its last frame saved as CSV, then from that state short timed runs with each
# solver setting. Prints one table row per (N, setting) and the fitted exponent of
# seconds-per-strain ∝ N^b per setting (rows are appended to OUT/n_scaling.csv; the fit uses
# the fastest row per N, so several runs into one OUT take out a shared machine's noise). A
# state already in OUT is reused, so all settings see the same states.
# Usage (repository root, after building):
#   bash validation/bench/n_scaling.sh [OUT=out/n_scaling] ["250 500 859 2000 4000"] ["SETTING ..."]
# (LUBDYN=path: another build, e.g. to interleave the series of two builds, each into its own
# OUT with copies of the same states.)
# SETTING: near_contact_1e-6 near_contact_1e-10 near_contact_1e-6_subdomains100
# near_contact_1e-6_subdomains100_multiplicative block_jacobi_1e-6 cholmod (default: all).
set -euo pipefail
out="${1:-out/n_scaling}"
sizes="${2:-250 500 859 2000 4000}"
settings="${3:-near_contact_1e-6 near_contact_1e-10 near_contact_1e-6_subdomains100 near_contact_1e-6_subdomains100_multiplicative block_jacobi_1e-6 cholmod}"
lubdyn="${LUBDYN:-$PWD/build/src/lubdyn}"
py=/usr/bin/python3
mkdir -p "$out"
table="$out/n_scaling.csv"
[ -f "$table" ] || echo "N,setting,steps,mobility_solves,cg_iterations,wall_seconds,seconds_per_strain,ms_per_solve,peak_rss_mb" > "$table"

config() {  # N L dir solver-json strain [initial_state strain0]
  local state=""
  if [ -n "${6:-}" ]; then
    state="\"initial_state\": \"$6\", \"box_length\": $2"
    run="\"initial_strain\": $7, \"strain\": $5, \"sample_interval\": $5"
  else
    state="\"count\": $1, \"box_length\": $2, \"seed\": 1"
    run="\"strain\": $5, \"sample_interval\": $5"
  fi
  cat <<JSON
{"particles": {$state}, "contact": {"roughness": 0.002, "friction": 0.5},
 "integrator": {"kind": "ab4", "dt": 0.0002}, "solver": $4,
 "run": {$run}, "output": {"dir": "$3", "velocities": false}}
JSON
}

fast='{"kind": "cg", "preconditioner": "near_contact", "tolerance": 1e-6}'
for n in $sizes; do
  l=$($py -c "import math; print(round((${n} * 4 * math.pi / 3 / 0.45) ** (1 / 3), 6))")
  if [ ! -f "$out/state_$n.csv" ]; then
    config "$n" "$l" "$out/state_$n" "$fast" 0.5 > "$out/state_$n.json"
    "$lubdyn" run "$out/state_$n.json" --force --quiet --threads 1
    $py validation/adaptive/export_last_frame.py "$out/state_$n/trajectory.h5" "$out/state_$n.csv" > /dev/null
  fi
  for setting in $settings; do
    case $setting in
      near_contact_1e-6) solver="$fast"; strain=0.1 ;;
      near_contact_1e-10) solver='{"kind": "cg", "preconditioner": "near_contact", "tolerance": 1e-10}'; strain=0.1 ;;
      near_contact_1e-6_subdomains100)
        solver='{"kind": "cg", "preconditioner": "near_contact", "tolerance": 1e-6, "subdomain_size": 100}'; strain=0.1 ;;
      near_contact_1e-6_subdomains100_multiplicative)
        solver='{"kind": "cg", "preconditioner": "near_contact", "tolerance": 1e-6, "subdomain_size": 100, "schwarz": "multiplicative"}'
        strain=0.1 ;;
      block_jacobi_1e-6) solver='{"kind": "cg", "tolerance": 1e-6}'; strain=0.1 ;;
      cholmod) solver='{"kind": "cholmod"}'; strain=0.01 ;;  # 50 steps: enough for ms per solve
      *) echo "n_scaling.sh: unknown setting '$setting'" >&2; exit 2 ;;
    esac
    dir="$out/run_${n}_$setting"
    config "$n" "$l" "$dir" "$solver" "$strain" "$PWD/$out/state_$n.csv" 0.5 > "$dir.json"
    /usr/bin/time -v "$lubdyn" run "$dir.json" --force --quiet --threads 1 2> "$dir.time"
    $py - "$dir" "$n" "$setting" >> "$table" <<'PY'
import json, re, sys
d, n, setting = sys.argv[1:]
s = json.load(open(f"{d}/summary.json"))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{d}.time").read()).group(1)) / 1024
ms = 1e3 * s["wall_seconds"] / s["mobility_solves"]
# AB4 solves once per step after the 3 RK4 start-up steps: a long run costs ms_per_solve per step.
print(f"{n},{setting},{s['steps']},{s['mobility_solves']},{s['cg_iterations']},{s['wall_seconds']:.2f},"
      f"{ms * 5000 / 1e3:.1f},{ms:.2f},{rss:.1f}")
PY
    tail -1 "$table"
  done
done
$py - "$table" <<'PY'
import csv, sys
import numpy as np
rows = list(csv.DictReader(open(sys.argv[1])))
for setting in dict.fromkeys(r["setting"] for r in rows):
    sel = [r for r in rows if r["setting"] == setting]
    # Repeated rows (the script run again into the same OUT): the fastest run per N, since
    # on a shared machine other tenants only ever add time.
    sizes = sorted({int(r["N"]) for r in sel})
    if len(sizes) < 2:
        continue
    n = np.array(sizes, dtype=float)
    cost = np.array([min(float(r["seconds_per_strain"]) for r in sel if int(r["N"]) == m) for m in sizes])
    mem = np.array([min(float(r["peak_rss_mb"]) for r in sel if int(r["N"]) == m) for m in sizes])
    runs = min(sum(1 for r in sel if int(r["N"]) == m) for m in sizes)
    b = np.polyfit(np.log(n), np.log(cost), 1)[0]
    bm = np.polyfit(np.log(n), np.log(mem), 1)[0]
    print(f"{setting}: seconds per strain ∝ N^{b:.2f}, peak RSS ∝ N^{bm:.2f} (N = {sizes[0]}…{sizes[-1]}, "
          f"fastest of ≥ {runs} runs per N: " + ", ".join(f"{c:.1f}" for c in cost) + " s)")
PY
