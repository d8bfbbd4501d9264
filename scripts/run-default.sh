#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the main job on its default config.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
./build/src/lubdyn run configs/default.json --force
echo "summary: out/default/summary.json   trajectory: out/default/trajectory.h5"
