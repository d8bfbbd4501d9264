#include "thread_environment.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace lubdyn::cli {

void ensure_thread_environment(int threads, char** argv) {
  if (std::getenv("OMP_THREAD_LIMIT") != nullptr) return;  // set by the user or by us before
  const std::string value = std::to_string(threads);
  setenv("OMP_THREAD_LIMIT", value.c_str(), 1);
  // One OpenBLAS thread whatever N (see mobility::set_solver_threads).
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) setenv("OPENBLAS_NUM_THREADS", "1", 1);
  execv("/proc/self/exe", argv);
  std::fprintf(stderr, "lubdyn: warning: could not re-execute with OMP_THREAD_LIMIT=%s; "
                       "CHOLMOD may oversubscribe the cores\n", value.c_str());
}

}  // namespace lubdyn::cli
