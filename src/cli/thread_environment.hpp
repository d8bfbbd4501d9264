#pragma once
// Debian's CHOLMOD requests 4 OpenMP threads with a num_threads clause, which only the
// OMP_THREAD_LIMIT environment variable can cap, and libgomp reads it once when the process
// starts (measured: 2.6× slower per step at N = 101 on 2 cores without the cap). So the CLI
// re-executes itself once with OMP_THREAD_LIMIT (and OPENBLAS_NUM_THREADS) set to --threads,
// unless the user has set them.
namespace lubdyn::cli {

/// Returns only if no re-execution was needed or it failed (then the run goes on uncapped).
void ensure_thread_environment(int threads, char** argv);

}  // namespace lubdyn::cli
