#pragma once
// A barrier for the threads of one OpenMP team that spins on one cache line: ~0.25–0.5 µs on
// two threads against libgomp's ~1.4 µs (build/bench/lubdyn_thread_probe), and the near-contact
// CG meets five per iteration of ~0.1 ms (docs/performance.md, "Scaling with threads"). The
// CG's shared loops (team_sum.hpp, the additive subdomain solves) therefore split their ranges
// by hand and end at one of these instead of an `omp for`'s barrier. Private to src/mobility.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <thread>

namespace lubdyn::mobility {

/// The spin-wait hint of the CPU (x86 `pause`, Arm `yield`), nothing elsewhere.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

class TeamBarrier {
 public:
  /// Called by every thread of a team of `team` (omp_get_num_threads()), the same number of
  /// times by each: returns once all have arrived, with every write made before the call by
  /// any of them visible to all. A team of one returns at once.
  void wait(int team) {
    if (team <= 1) return;
    const unsigned generation = generation_.load(std::memory_order_acquire);
    // The arrivals form one release sequence, which the last thread acquires before it opens
    // the next generation (release), which every waiting thread acquires.
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == static_cast<unsigned>(team) - 1) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    // A thread that is late because the OS has not run it is waited for on a yielded core:
    // at once when the team has more threads than the process has CPUs (as libgomp throttles
    // its spinning then; --threads 4 on 2 cores spun 8× slower with ~20 000 spins first),
    // after ~0.5 ms of spinning otherwise.
    const unsigned spins_before_yield = static_cast<unsigned>(team) > usable_cpus() ? 64u : 20000u;
    for (unsigned spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
      if (spins < spins_before_yield)
        cpu_relax();
      else
        std::this_thread::yield();
    }
  }

 private:
  // The process's CPUs (omp_get_num_procs: from its affinity mask, before OMP_PROC_BIND
  // narrows each thread's own), asked once: libgomp asks the kernel on every call
  // (pthread_getaffinity_np, a system call), which made each wait ~3× slower.
  static unsigned usable_cpus() {
    static const unsigned cpus = static_cast<unsigned>(std::max(1, omp_get_num_procs()));
    return cpus;
  }
  alignas(64) std::atomic<unsigned> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};  // a line of its own: the waiters read it
};

}  // namespace lubdyn::mobility
