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
# The machine's state, before and after each setting, from lubdyn_thread_probe: the round trip
# of one cache line between the two threads (0.11-0.12 us here when the host ran the two vCPUs
# on cores that share a cache, 0.40-0.50 us when it placed them apart; the two-thread runs then
# take ~1.25x their time: PERFORMANCE.md, "Where the host puts the two CPUs"), and private L1
# work on two threads over one (1.00 when both CPUs are free; 1.24 was seen while one was partly
# taken by the host: "Taking the other thread's subdomains"). Skipped when the probe is not
# built (LUBDYN_PROBE: another path).
probe="${LUBDYN_PROBE:-build/bench/lubdyn_thread_probe}"
machine_check() {
  [ -x "$probe" ] || return 0
  "$probe" --benchmark_filter='PrivateWork|RoundTrip' --benchmark_format=json 2>/dev/null | $py -c "
import json, sys
t = {b['name']: b['real_time'] for b in json.load(sys.stdin)['benchmarks']}
trip = t['BM_CacheLineRoundTripTimes1000/real_time'] / 1000  # us per round trip
work = t['BM_PrivateWorkPerThread/2/real_time'] / t['BM_PrivateWorkPerThread/1/real_time']
print(f'machine check ($1): cache-line round trip {trip:.2f} us, private L1 work 2 threads / 1 thread = {work:.2f}')" 2>/dev/null ||
    echo "machine check ($1): lubdyn_thread_probe failed"  # a hint only: never stops the series
}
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
