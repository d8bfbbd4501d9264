#!/usr/bin/env bash
# Waits for the host to run the VM's two vCPUs on cores that share a cache, then measures the
# two-thread speed-up there: the placement is the host's, can stay either way for hours, and
# two-thread runs are slower when apart (docs/performance.md, "Scaling with threads"). This
# probes the cache-line round trip every INTERVAL seconds (machine_check.sh) and, on the first
# reading under THRESHOLD, runs `threads.sh LUBDYN "SETTINGS" REPEATS` (which prints the
# round trip before and after each setting). Every probe is logged with its UTC time, so a watch that finds nothing says so.
# Nothing else should run on the machine meanwhile: a busy core changes both readings.
# Usage (repository root, after scripts/build.sh):
#   bash validation/bench/near_watch.sh [LUBDYN] ["SETTINGS"] [REPEATS=3] [MAX_SECONDS=3600]
# Environment: THRESHOLD (us, default 0.2), INTERVAL (s, default 20). Exit status 3: no reading
# under THRESHOLD within MAX_SECONDS; 1: no probe binary.
set -euo pipefail
lubdyn="${1:-build/src/lubdyn}"
settings="${2:-cg_near_contact_subdomains100}"
repeats="${3:-3}"
max_seconds="${4:-3600}"
threshold="${THRESHOLD:-0.2}"
interval="${INTERVAL:-20}"
# shellcheck source=validation/bench/machine_check.sh
source "$(dirname "$0")/machine_check.sh"
[ -x "$probe" ] || { echo "near_watch.sh: no probe at $probe (build it with scripts/build.sh, or set LUBDYN_PROBE)" >&2; exit 1; }

deadline=$(( $(date +%s) + max_seconds ))
readings=0
while [ "$(date +%s)" -lt "$deadline" ]; do
  trip=$(round_trip_us)
  readings=$((readings + 1))
  echo "probe $(date -u +%H:%M:%S) round_trip_us $trip"
  if [ "$trip" != "?" ] && awk -v t="$trip" -v limit="$threshold" 'BEGIN { exit !(t < limit) }'; then
    echo "near at $(date -u +%H:%M:%S) UTC (round trip $trip us < $threshold): bash validation/bench/threads.sh $lubdyn \"$settings\" $repeats"
    bash "$(dirname "$0")/threads.sh" "$lubdyn" "$settings" "$repeats"
    exit 0
  fi
  sleep "$interval"
done
echo "no near placement in $readings probes over ${max_seconds} s (threshold $threshold us)"
exit 3
