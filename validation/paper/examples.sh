#!/usr/bin/env bash
# The paper's example figures at phi = 0.45 (MSD, Fig. 3a; g(r, theta), Fig. 5; S(q_y), Fig. 6a;
# C_yy, Fig. 8) for rough/smooth x mu = 0/0.25: `lubdyn analyze` over every finished seed of
# the fig9a campaign at each of the four states, from the campaign directory's trajectories.
# The small tables are kept in validation/paper/fig9a/examples/STATE/; plot_examples.py draws
# them (redraw.sh calls it).
# Runs without a trajectory (put in place by restore_committed.sh) are left out.
# Usage: bash validation/paper/examples.sh CAMPAIGN_DIR [LUBDYN [STATE ...]]
#   e.g. bash validation/paper/examples.sh /path/runs/fig9a
# STATE (eps-0.002_mu-0.25, ...) limits the work to those states, so that a campaign directory
# holding only some of a state's seeds does not replace the example kept from all of them.
set -euo pipefail
src="${1:?fig9a campaign directory}"
lubdyn="${2:-build/src/lubdyn}"
shift $(($# < 2 ? $# : 2))
only=("$@")
src="$(cd "$src" && pwd)"
cd "$(dirname "$0")/../.."
for state in "0.02 0" "0.002 0" "0.02 0.25" "0.002 0.25"; do
  set -- $state
  if ((${#only[@]})) && [[ ! " ${only[*]} " == *" eps-$1_mu-$2 "* ]]; then
    continue
  fi
  runs=()
  for run in "$src"/runs/friction-$2_roughness-$1_seed-*/; do
    [ -f "$run/summary.json" ] && [ -f "$run/trajectory.h5" ] && runs+=("$run")  # restored runs have none
  done
  dest="validation/paper/fig9a/examples/eps-$1_mu-$2"
  if [ "${#runs[@]}" -eq 0 ]; then
    echo "examples: no finished run at eps = $1, mu = $2 yet"
    continue
  fi
  # Written inside the campaign directory, so that analysis.json names each run's trajectory
  # relative to it (../../runs/NAME/trajectory.h5), not by this machine's path.
  out="$src/examples/eps-$1_mu-$2"
  "$lubdyn" analyze "${runs[@]}" --out "$out" --force --quiet --no-plots
  mkdir -p "$dest"
  for f in analysis.json msd.csv pair_correlation.csv structure_factor.csv velocity_autocorrelation.csv; do
    cp "$out/$f" "$dest/$f"
  done
  echo "examples: eps = $1, mu = $2 from ${#runs[@]} runs into $dest"
done
