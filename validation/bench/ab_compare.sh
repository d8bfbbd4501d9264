#!/usr/bin/env bash
# Interleaved A/B comparison of two lubdyn builds on one run config: PAIRS times, run A then
# B, and print each pair's seconds per strain and the ratio B/A, then the median ratio. On a
# shared machine the speed drifts by more than most code changes over minutes, so two series
# run one after the other can mislead (docs/performance.md, "How to measure"); pairs of adjacent runs
# see the same machine. Build the two versions first, e.g. `git worktree add ../lubdyn-a
# <commit> && (cd ../lubdyn-a && bash scripts/build.sh)`.
# Usage (repository root): bash validation/bench/ab_compare.sh LUBDYN_A LUBDYN_B CONFIG [THREADS=1] [PAIRS=5]
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,8p "$0" >&2; exit 2; }
a="$1"; b="$2"; config="$3"; threads="${4:-1}"; pairs="${5:-5}"
for f in "$a" "$b"; do [ -x "$f" ] || { echo "ab_compare.sh: $f is not an executable" >&2; exit 2; }; done
[ -f "$config" ] || { echo "ab_compare.sh: no config $config" >&2; exit 2; }
py=/usr/bin/python3
mkdir -p out
cost() { $py -c "import json, sys; print(json.load(open(sys.argv[1]))['seconds_per_strain'])" "$1/summary.json"; }
ratios=()
printf "%5s %14s %14s %8s\n" pair A_s_per_strain B_s_per_strain B/A
for p in $(seq "$pairs"); do
  "$a" run "$config" --force --quiet --threads "$threads" --out out/ab-A
  "$b" run "$config" --force --quiet --threads "$threads" --out out/ab-B
  ca=$(cost out/ab-A); cb=$(cost out/ab-B)
  r=$($py -c "print($cb / $ca)")
  ratios+=("$r")
  $py -c "print(f'{$p:5d} {$ca:14.2f} {$cb:14.2f} {$r:8.3f}')"
done
$py -c "import statistics; print(f'median B/A over $pairs pairs: {statistics.median([$(IFS=,; echo "${ratios[*]}")]):.3f}')"
