#!/usr/bin/env bash
# Run campaign runs in a chosen order, one per worker, across several campaign directories.
# `lubdyn campaign` leaves the order to Snakemake; when a campaign spans sessions and machines,
# this runs first what completes a state point, so that what a session finishes is whole seeds
# of the points that need them. Each run is run and analysed by workflow/run_one.sh, the script
# behind workflow/Snakefile's `run` and `analyze` rules, so its outputs are those of the campaign.
#
# QUEUE holds one run per line, "CAMPAIGN_DIR RUN_NAME" (a directory expanded by
# `lubdyn campaign expand` or restore_committed.sh; RUN_NAME as in its configs/). Each worker
# takes the first line off QUEUE (under flock), so lines may be added or reordered while it
# runs. A run with a summary.json is only analysed; one with a checkpoint resumes.
# Touch QUEUE.stop to let each worker finish its run and exit.
# Usage: bash validation/paper/run_queue.sh QUEUE LUBDYN [WORKERS]    (WORKERS: default 2)
#   e.g. setsid nohup bash -c 'echo 19 > /proc/self/autogroup; exec nice -n 19 bash \
#          validation/paper/run_queue.sh /path/queue.txt /path/build-campaign/src/lubdyn' >> /path/queue.log 2>&1 &
set -uo pipefail
queue="$(realpath "${1:?queue file}")"
lubdyn="$(realpath "${2:?lubdyn executable}")"
workers="${3:-2}"
run_one="$(realpath "$(dirname "${BASH_SOURCE[0]}")/../../workflow/run_one.sh")"
[ -f "$queue" ] || { echo "run_queue: $queue: no such file" >&2; exit 2; }
[ -x "$lubdyn" ] || { echo "run_queue: $lubdyn: not an executable" >&2; exit 2; }
[ -f "$run_one" ] || { echo "run_queue: $run_one: no such file" >&2; exit 2; }

log() { echo "$(date -u +%FT%TZ) worker $1: $2"; }

# The first line of the queue, removed from it; empty when the queue is empty.
next_run() {
  # shellcheck disable=SC2016  # $1 expands in the inner shell, on purpose
  flock "$queue.lock" bash -c 'line="$(head -n 1 "$1")"; [ -n "$line" ] && sed -i 1d "$1"; printf "%s\n" "$line"' _ "$queue"
}

worker() {
  local id="$1" line dir name rc
  while [ ! -e "$queue.stop" ]; do
    line="$(next_run)"
    [ -n "$line" ] || { log "$id" "queue empty"; return; }
    read -r dir name <<< "$line"
    if [ ! -f "$dir/configs/$name.json" ]; then
      log "$id" "skipped $line: no $dir/configs/$name.json"
      continue
    fi
    (
      cd "$dir" || exit 1
      if [ ! -f "runs/$name/summary.json" ]; then
        log "$id" "start $dir $name"
        bash "$run_one" run "$name" "$lubdyn"
        rc=$?
        log "$id" "run exit $rc $name"
        [ "$rc" -eq 0 ] || exit "$rc"
      fi
      if [ ! -f "runs/$name/analysis/analysis.json" ]; then
        bash "$run_one" analyze "$name" "$lubdyn"
        log "$id" "analyze exit $? $name"
      fi
    )
  done
  log "$id" "stopped ($queue.stop)"
}

for ((i = 1; i <= workers; i++)); do
  worker "$i" &
done
wait
