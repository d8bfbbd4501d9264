#include "lubdyn/mobility/threading.hpp"

#include <omp.h>

#include <algorithm>

extern "C" void openblas_set_num_threads(int num_threads);

namespace lubdyn::mobility {

void set_solver_threads(int threads) {
  if (threads < 1) threads = 1;
  // OpenBLAS stays single-threaded: its spinning thread pool and the OpenMP team fight for
  // the same cores (measured at N = 859 on 2 cores: 3× slower with both at 2 threads, and
  // no gain from BLAS threads alone; docs/performance.md).
  openblas_set_num_threads(1);
  omp_set_num_threads(threads);
  // No nested teams: CHOLMOD's OpenMP loops, called from the subdomain loop's threads
  // (near_contact_preconditioner.cpp), run on the calling thread.
  omp_set_max_active_levels(1);
}

int available_threads() { return std::min(omp_get_max_threads(), omp_get_thread_limit()); }

}  // namespace lubdyn::mobility
