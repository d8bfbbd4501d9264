#include "thread_environment.hpp"

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace lubdyn::cli {
namespace {

// With OMP_PROC_BIND set, libgomp binds the initial thread to its first place as the process
// starts, and exec keeps that mask: the re-executed process then found one usable CPU and ran
// all its threads there (libgomp: "Number of places reduced from 2 to 1"; measured 1.7× the
// time on two threads with OMP_PROC_BIND=true OMP_PLACES=cores, as cluster job scripts often
// set). So the mask goes back to all the places' CPUs before the exec.
void widen_affinity_to_all_places() {
  if (omp_get_proc_bind() == omp_proc_bind_false) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int place = 0; place < omp_get_num_places(); ++place) {
    std::vector<int> ids(static_cast<std::size_t>(omp_get_place_num_procs(place)));
    omp_get_place_proc_ids(place, ids.data());
    for (int id : ids)
      if (id >= 0 && id < CPU_SETSIZE) CPU_SET(id, &set);
  }
  if (CPU_COUNT(&set) > 0 && sched_setaffinity(0, sizeof set, &set) != 0)
    std::fprintf(stderr, "lubdyn: warning: could not undo OpenMP's binding before re-executing; "
                         "the threads may share one core\n");
}

}  // namespace

void ensure_thread_environment(int threads, char** argv) {
  // Both are read as the libraries load, so both must be set before the process starts: an
  // OMP_THREAD_LIMIT of the user's is kept, but without OPENBLAS_NUM_THREADS OpenBLAS would
  // still start a pool that spins on the cores (set by the user or by us before: no exec).
  const char* user_limit = std::getenv("OMP_THREAD_LIMIT");
  const bool user_blas = std::getenv("OPENBLAS_NUM_THREADS") != nullptr;
  if (user_limit && user_blas) return;
  const std::string value = user_limit ? user_limit : std::to_string(threads);
  if (!user_limit) setenv("OMP_THREAD_LIMIT", value.c_str(), 1);
  // One OpenBLAS thread whatever N (see mobility::set_solver_threads).
  if (!user_blas) setenv("OPENBLAS_NUM_THREADS", "1", 1);
  widen_affinity_to_all_places();
  execv("/proc/self/exe", argv);
  std::fprintf(stderr, "lubdyn: warning: could not re-execute with OMP_THREAD_LIMIT=%s; "
                       "CHOLMOD may oversubscribe the cores\n", value.c_str());
}

}  // namespace lubdyn::cli
