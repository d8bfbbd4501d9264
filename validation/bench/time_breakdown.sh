#!/usr/bin/env bash
# Where one and two threads spend a run: for each of PAIRS pairs, lubdyn_thread_probe's
# cache-line round trip (machine_check.sh), then a one-thread
# and a two-thread `lubdyn run` of CONFIG, each printed with its seconds per strain and
# summary.json's time_breakdown (seconds by part).
# Usage (repository root, after scripts/build.sh):
#   bash validation/bench/time_breakdown.sh [LUBDYN] [CONFIG] [PAIRS=6]
set -euo pipefail
lubdyn="${1:-build/src/lubdyn}"
config="${2:-bench/configs/solver_cg_near_contact_subdomains100.json}"
pairs="${3:-6}"
source "$(dirname "$0")/machine_check.sh"
mkdir -p out
for p in $(seq "$pairs"); do
  trip=$(round_trip_us)
  for t in 1 2; do
    "$lubdyn" run "$config" --force --quiet --threads "$t" --out "out/breakdown-$t"
    /usr/bin/python3 -c "
import json; s=json.load(open('out/breakdown-$t/summary.json')); b=s['time_breakdown']
print('pair $p round_trip_us $trip threads $t s_per_strain %.2f' % s['seconds_per_strain'], ' '.join('%s %.3f' % (k, b[k]) for k in ['segment_wall_seconds','mobility_solve','assembly','contacts','neighbour_list','output','setup','other']))"
  done
done
