# The machine's state for the two-thread benchmarks, from lubdyn_thread_probe (bench/); sourced
# by threads.sh and time_breakdown.sh, not run on its own.
# - the round trip of one cache line between two threads: ~0.1-0.2 us when the two vCPUs
#   share a cache, ~0.4-0.55 us when they are apart, where two-thread runs are slower
#   (docs/performance.md, "Scaling with threads");
# - private L1 work on two threads over one: 1.00 when both CPUs are free, more when another
#   tenant takes part of one.
# A hint only: a missing or failing probe (LUBDYN_PROBE: another path) never stops a series.
probe="${LUBDYN_PROBE:-build/bench/lubdyn_thread_probe}"

# The probe's benchmarks matching FILTER as "name seconds" lines (real time per iteration).
probe_times() {
  [ -x "$probe" ] || return 1
  "$probe" --benchmark_filter="$1" --benchmark_format=json 2>/dev/null | /usr/bin/python3 -c "
import json, sys
for b in json.load(sys.stdin)['benchmarks']:
    print(b['name'], b['real_time'] * {'ns': 1e-9, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}[b['time_unit']])"
}

# The cache-line round trip in us, or "?" (and success either way: callers run under set -e
# and pipefail).
round_trip_us() {
  { probe_times RoundTrip 2>/dev/null || true; } | awk '/RoundTripTimes1000/ { printf "%.2f\n", $2 / 1000 * 1e6; found = 1 }
    END { if (!found) print "?" }'
}

# One line: "machine check (LABEL): cache-line round trip ... us, private L1 work ...".
machine_check() {
  local times
  if ! times=$(probe_times 'PrivateWork|RoundTrip' 2>/dev/null) || [ -z "$times" ]; then
    [ -x "$probe" ] && echo "machine check ($1): lubdyn_thread_probe failed"
    return 0
  fi
  awk -v label="$1" '/RoundTripTimes1000/ { trip = $2 / 1000 * 1e6 } /PrivateWorkPerThread\/1\// { one = $2 }
    /PrivateWorkPerThread\/2\// { two = $2 }
    END { printf "machine check (%s): cache-line round trip %.2f us, private L1 work 2 threads / 1 thread = %.2f\n", label, trip, two / one }' <<<"$times"
}
