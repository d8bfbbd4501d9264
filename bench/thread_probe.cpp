// What two threads of one process can gain on this machine, apart from lubdyn's own work: the
// cost of an OpenMP barrier (and of the TeamBarrier that lubdyn's CG uses instead), the round
// trip of one cache line between two threads, and whether two threads each doing private work
// slow each other down. The near-contact CG meets 5 barriers per iteration and moves vectors
// between the cores, so these are the overheads a second thread must beat
// (docs/performance.md, "Scaling with threads").
//   build/bench/lubdyn_thread_probe
#include <benchmark/benchmark.h>
#include <omp.h>

#include <atomic>
#include <vector>

#include "mobility/team_barrier.hpp"

namespace {

constexpr int kRounds = 1000;

// kRounds OpenMP barriers of a team of two: per barrier, the time divided by kRounds.
void BM_OmpBarrierTimes1000(benchmark::State& state) {
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    for (int i = 0; i < kRounds; ++i) {
#pragma omp barrier
    }
  }
}
BENCHMARK(BM_OmpBarrierTimes1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The same with lubdyn's TeamBarrier (src/mobility/team_barrier.hpp), which the near-contact
// CG's loops end at instead.
void BM_TeamBarrierTimes1000(benchmark::State& state) {
  lubdyn::mobility::TeamBarrier barrier;
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    for (int i = 0; i < kRounds; ++i) barrier.wait(omp_get_num_threads());
  }
}
BENCHMARK(BM_TeamBarrierTimes1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// kRounds round trips of one cache line: each thread waits for the other's write to a shared
// counter, then writes it back (acquire/release), so every round moves the line there and back.
// On a VM the round trip depends on whether the two vCPUs share a cache, which the
// two-thread CG's speed follows (docs/performance.md, "Scaling with threads").
void BM_CacheLineRoundTripTimes1000(benchmark::State& state) {
  int team = 0;
#pragma omp parallel num_threads(2)
#pragma omp single
  team = omp_get_num_threads();
  if (team != 2) {  // e.g. OMP_THREAD_LIMIT=1: the one thread would wait for a partner forever
    state.SkipWithError("needs a team of two OpenMP threads");
    return;
  }
  alignas(64) std::atomic<int> turn{0};
  for (auto _ : state) {
    turn.store(0);
#pragma omp parallel num_threads(2)
    {
      const int me = omp_get_thread_num();
      for (int i = 0; i < kRounds; ++i) {
        const int mine = 2 * i + me;
        while (turn.load(std::memory_order_acquire) != mine) {
        }
        turn.store(mine + 1, std::memory_order_release);
      }
    }
  }
}
BENCHMARK(BM_CacheLineRoundTripTimes1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Each of range(0) threads sums its own 24 kB array (in its core's L1) in four chains; with
// two threads on two free cores the time equals that of one, and more means that they share a
// core's units or that something else runs on one of the cores.
void BM_PrivateWorkPerThread(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    double total = 0.0;
#pragma omp parallel num_threads(threads) reduction(+ : total)
    {
      std::vector<double> v(3072, 1.0);
      double s[4] = {0.0, 0.0, 0.0, 0.0};
      for (int round = 0; round < 400; ++round) {
        for (std::size_t i = 0; i < v.size(); i += 4)
          for (int k = 0; k < 4; ++k) s[k] += v[i + static_cast<std::size_t>(k)];
        benchmark::DoNotOptimize(v.data());
      }
      total += (s[0] + s[1]) + (s[2] + s[3]);
    }
    benchmark::DoNotOptimize(total);
  }
}
BENCHMARK(BM_PrivateWorkPerThread)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
