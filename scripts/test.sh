#!/usr/bin/env bash
# README command 2: install dependencies, build, and run the default test suite (everything
# except the long `validation` label). Pass "-L validation" to run the validation suite instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
if [ "$#" -eq 0 ]; then set -- -LE validation; fi
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
