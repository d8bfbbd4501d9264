#!/usr/bin/env bash
# One campaign run's two steps, shared by workflow/Snakefile's `run` and `analyze` rules and by
# validation/paper/run_queue.sh, so that every way of running a campaign gives the same outputs.
# Run it in a campaign directory (one holding configs/NAME.json and runs/):
#   bash workflow/run_one.sh run NAME LUBDYN      resume from runs/NAME/checkpoint.h5 if it
#                                                 exists, otherwise start anew (--force)
#   bash workflow/run_one.sh analyze NAME LUBDYN  analyse runs/NAME into runs/NAME/analysis
# lubdyn's messages go to runs/NAME/run.log or analyze.log; the exit status is lubdyn's.
set -euo pipefail
step="${1:?usage: run_one.sh run|analyze NAME LUBDYN}"
name="${2:?usage: run_one.sh run|analyze NAME LUBDYN}"
lubdyn="${3:?usage: run_one.sh run|analyze NAME LUBDYN}"
mkdir -p "runs/$name"
case "$step" in
  run)
    mode=--force
    [ -f "runs/$name/checkpoint.h5" ] && mode=--resume
    exec "$lubdyn" run "configs/$name.json" --out "runs/$name" "$mode" --quiet 2> "runs/$name/run.log"
    ;;
  analyze)
    exec "$lubdyn" analyze "runs/$name" --out "runs/$name/analysis" --force --quiet --no-plots \
      2> "runs/$name/analyze.log"
    ;;
  *)
    echo "run_one.sh: unknown step '$step' (expected run or analyze)" >&2
    exit 2
    ;;
esac
