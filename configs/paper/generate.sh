#!/usr/bin/env bash
# Writes the paper's run configs (Zhang, Kopelevich & Butler 2024, §2.3 and §4) into this
# folder: L = 20, δ = 0.05ε, m = 2/7, no integrator or solver keys (the defaults: the
# validated AB4 step for each ε, configs/README.md, and solver.kind "auto", the near-contact
# CG), steady state detected automatically ("auto"), then 100 strain units of data sampled
# every 0.1. Seeds 1…8 are the paper's eight runs per point: pass --seed to lubdyn campaigns, or
# edit particles.seed. Re-run this script after changing it; the JSON files are committed.
set -euo pipefail
cd "$(dirname "$0")"
write() {  # name phi eps mu
  local name=$1 phi=$2 eps=$3 mu=$4
  cat > "$name.json" <<JSON
{
  "comment": "Paper run: phi = $phi, eps = $eps, mu = $mu, L = 20, the default AB4 step for this eps and solver.kind auto (configs/README.md), auto warm-up, 100 strain units of data.",
  "particles":   {"volume_fraction": $phi, "box_length": 20.0, "seed": 1},
  "contact":     {"roughness": $eps, "friction": $mu, "delta_over_roughness": 0.05, "tangential_stiffness_factor": 0.2857142857},
  "lubrication": {"cutoff": 0.5, "gap_floor": 1e-6},
  "run":         {"warmup_strain": "auto", "max_warmup_strain": 200, "strain": 100, "sample_interval": 0.1, "checkpoint_interval": 5},
  "output":      {"dir": "out/paper/$name", "velocities": true, "contacts": false}
}
JSON
}
# Fig. 3(b): D_yy(φ) for two roughnesses, μ ∈ {0, 0.5}.
for phi in 0.25 0.30 0.35 0.40 0.45; do
  for eps in 0.002 0.02; do
    for mu in 0 0.5; do write "phi${phi}_eps${eps}_mu${mu}" "$phi" "$eps" "$mu"; done
  done
done
# Fig. 9: D_yy(μ) at φ = 0.45 for ε = 2e-3, 3.8e-3, 2e-2.
for eps in 0.002 0.0038 0.02; do
  for mu in 0 0.1 0.18 0.25 0.5 0.75 1; do write "phi0.45_eps${eps}_mu${mu}" 0.45 "$eps" "$mu"; done
done
