#pragma once
// Thread counts of the libraries under the mobility solve. Debian's CHOLMOD uses OpenMP
// with a hard-coded num_threads(4) in places and OpenBLAS its own pool; on a 2-core machine
// both must be capped or they oversubscribe (docs/building.md).
namespace lubdyn::mobility {

/// OpenMP at `threads` (≥ 1: the CG products, CHOLMOD's OpenMP loops) and OpenBLAS at one
/// thread, for the rest of the process.
void set_solver_threads(int threads);

/// Threads a parallel region opened now would get: OpenMP's thread count capped by
/// OMP_THREAD_LIMIT (omp_get_max_threads() alone ignores the limit).
int available_threads();

}  // namespace lubdyn::mobility
