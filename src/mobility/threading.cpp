#include "lubdyn/mobility/threading.hpp"

#include <omp.h>

extern "C" void openblas_set_num_threads(int num_threads);

namespace lubdyn::mobility {

void set_solver_threads(int threads) {
  if (threads < 1) threads = 1;
  openblas_set_num_threads(threads);
  omp_set_num_threads(threads);
}

}  // namespace lubdyn::mobility
