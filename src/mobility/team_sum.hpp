#pragma once
// Sums over the threads of an OpenMP parallel region that come out the same, bit for bit,
// whatever the number of threads: the range is cut into chunks of a fixed length (not one
// chunk per thread), each chunk is summed in index order, and every thread then adds the chunk
// sums in chunk order. The fused CG loop (cg_solver.cpp) relies on it for its dot products, so
// that a run on two threads reproduces the one-thread trajectory exactly (tests/test_restart.cpp,
// Threads). Private to src/mobility.
#include <omp.h>

#include <algorithm>
#include <array>
#include <vector>

#include <Eigen/Core>

#include "team_barrier.hpp"

namespace lubdyn::mobility {

class TeamSum {
 public:
  // 40 particles: a few chunks even for the ~100-particle test systems, so that the tests see
  // sums of several chunks; the threads then add a few hundred chunk sums at N = 4000.
  static constexpr Eigen::Index chunk_length = 240;

  /// Size the chunk buffers for vectors of length n (outside the parallel region).
  void resize(Eigen::Index n) {
    length_ = n;
    const auto chunks = static_cast<std::size_t>((n + chunk_length - 1) / chunk_length);
    for (auto& b : buffers_) b.assign(chunks, 0.0);
  }
  Eigen::Index chunks() const { return static_cast<Eigen::Index>(buffers_[0].size()); }

  /// Called by every thread of the team (each its run of the chunks, then a barrier):
  /// Σ_chunks chunk_sum(first, last). `parity` is the calling thread's own toggle: the two
  /// buffers alternate, so a thread that races ahead into the next sum does not overwrite
  /// chunk sums another thread is still adding (a barrier separates every second sum).
  template <class ChunkSum>
  double operator()(int& parity, ChunkSum chunk_sum) {
    std::vector<double>& partial = buffers_[static_cast<std::size_t>(parity)];
    parity ^= 1;
    for_each_chunk([&](Eigen::Index c, Eigen::Index first, Eigen::Index last) {
      partial[static_cast<std::size_t>(c)] = chunk_sum(first, last);
    });
    double sum = 0.0;
    for (double v : partial) sum += v;
    return sum;
  }

  /// Called by every thread of the team: body(chunk, first, last) for each chunk of the
  /// calling thread's run (thread t of T: chunks [count·t/T, count·(t+1)/T), the same runs in
  /// every such loop), then a barrier; for element-wise updates over the same chunks. Outside
  /// a parallel region, every chunk on this thread. (A TeamBarrier, not an `omp for`'s:
  /// team_barrier.hpp.)
  template <class Body>
  void for_each_chunk(Body body) const {
    const Eigen::Index count = chunks();
    const int team = omp_get_num_threads(), thread = omp_get_thread_num();
    const Eigen::Index first = count * thread / team, last = count * (thread + 1) / team;
    for (Eigen::Index c = first; c < last; ++c) body(c, c * chunk_length, std::min(length_, (c + 1) * chunk_length));
    barrier_.wait(team);
  }

 private:
  mutable TeamBarrier barrier_;
  Eigen::Index length_ = 0;
  std::array<std::vector<double>, 2> buffers_;
};

/// Σ_{i in [first, last)} a_i b_i with four running sums in a fixed order (no compiler
/// reassociation is needed to keep the pipeline busy, and none changes the result).
inline double chunk_dot(const double* a, const double* b, Eigen::Index first, Eigen::Index last) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Index i = first;
  for (; i + 4 <= last; i += 4)
    for (int k = 0; k < 4; ++k) s[k] += a[i + k] * b[i + k];
  for (; i < last; ++i) s[0] += a[i] * b[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

}  // namespace lubdyn::mobility
