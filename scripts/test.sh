#!/usr/bin/env bash
# README command 2 (and what CI runs): install dependencies, build, run the default test
# suite (everything but the `validation` label), then the same unit tests built with
# AddressSanitizer + UndefinedBehaviorSanitizer (clang) and a 30 s fuzzing run of the config
# parser on the corpus in fuzz/corpus/config.
#   bash scripts/test.sh                 # all of the above (~21 min on 2 cores from scratch)
#   bash scripts/test.sh --quick         # release build and default suite only
#   bash scripts/test.sh -L validation   # the validation suite instead (ctest arguments)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
jobs="$(nproc)"
if [ "$#" -gt 0 ] && [ "$1" != "--quick" ]; then
  ctest --test-dir build --output-on-failure -j "$jobs" "$@"
  exit 0
fi
ctest --test-dir build --output-on-failure -j "$jobs" -LE validation
echo "== setup, build and default suite: $SECONDS s"
if [ "${1:-}" = "--quick" ]; then exit 0; fi

echo "== sanitizer build (ASan + UBSan, clang) and fuzzing"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLUBDYN_SANITIZE=ON -DLUBDYN_FUZZ=ON > build-asan.configure.log
cmake --build build-asan -j "$jobs" --target lubdyn_unit_tests lubdyn lubdyn_config_fuzzer
# The slowest end-to-end tests (campaigns, restarts and resumes, the smoke run, long synthetic series) are covered by
# the release run above; under the sanitizers the unit and CLI tests below suffice. Thread binding
# (Threads.BoundThreads*) is checked by the release run only: this build loads two OpenMP runtimes
# (clang's libomp for lubdyn, libgomp for CHOLMOD), and libgomp's binding of the initial thread at
# start-up leaves libomp one place, whatever lubdyn does.
# Two processes side by side: the longest test (six two-thread runs, ~140 s under the
# sanitizers) and all the others (~170 s); one after the other they take ~6 min.
skip='CampaignCli.*:Restart.*:SmokeRun.*:ShearReversalRun.Resumed*:Analysis.RandomWalk*:Analysis.Ballistic*:Analysis.VelocityAuto*:Threads.BoundThreads*'
longest='Threads.NearContactCgOnTwoThreads*'
sanitized_tests() {
  OMP_THREAD_LIMIT=1 OPENBLAS_NUM_THREADS=1 KMP_WARNINGS=0 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
    build-asan/tests/lubdyn_unit_tests --gtest_filter="$1"
}
shard_logs="$(mktemp -d)"
failed=0
if [ "$jobs" -gt 1 ]; then
  sanitized_tests "$longest" > "$shard_logs/longest.log" 2>&1 &
  longest_pid=$!
  sanitized_tests "-$skip:$longest" > "$shard_logs/others.log" 2>&1 || failed=1
  wait "$longest_pid" || failed=1
else
  sanitized_tests "$longest" > "$shard_logs/longest.log" 2>&1 || failed=1
  sanitized_tests "-$skip:$longest" > "$shard_logs/others.log" 2>&1 || failed=1
fi
for part in longest others; do tail -1 "$shard_logs/$part.log"; done
[ "$failed" -eq 0 ] || cat "$shard_logs/longest.log" "$shard_logs/others.log"
rm -rf "$shard_logs"
if [ "$failed" -ne 0 ]; then echo "sanitizer unit tests failed"; exit 1; fi
echo "== sanitizer unit tests done: $SECONDS s"
corpus="$(mktemp -d)"
cp fuzz/corpus/config/* "$corpus"/
build-asan/fuzz/lubdyn_config_fuzzer "$corpus" -max_total_time=30 -max_len=4096 -print_final_stats=1 2>&1 | tail -4
rm -rf "$corpus"
echo "sanitizer and fuzz stages passed ($SECONDS s in all)"
