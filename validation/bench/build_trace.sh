#!/usr/bin/env bash
# The diagnostics-only lubdyn that cg_spectrum.sh and cg_start_residual.sh read: a Release
# build in build-trace/ with -DLUBDYN_TRACE_CG=ON (CG's step lengths, first residual and
# iterations per solve, the assembly's cutoff crossings on stderr), without the tests.
# Usage (repository root): bash validation/bench/build_trace.sh   # then build-trace/src/lubdyn
set -euo pipefail
cmake -S . -B build-trace -DCMAKE_BUILD_TYPE=Release -DLUBDYN_TRACE_CG=ON -DLUBDYN_BUILD_TESTS=OFF > /dev/null
cmake --build build-trace --target lubdyn -j "$(nproc)" > /dev/null
