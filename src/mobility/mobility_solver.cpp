#include "lubdyn/mobility/mobility_solver.hpp"

#include "mobility_backends.hpp"

namespace lubdyn::mobility {

std::unique_ptr<MobilitySolver> make_mobility_solver(const SolverOptions& options) {
  switch (options.kind) {
    case SolverKind::cholmod: return make_cholmod_solver();
    case SolverKind::klu: return make_klu_solver();
    case SolverKind::cg:
      if (options.cg_preconditioner == CgPreconditioner::near_contact)
        return make_near_contact_cg_solver(options.cg_tolerance, options.cg_max_iterations,
                                           options.coupling_gap, options.subdomain_size, options.schwarz);
      return make_cg_solver(options.cg_tolerance, options.cg_max_iterations);
  }
  throw std::invalid_argument("unknown solver kind");
}

std::string to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::cholmod: return "cholmod";
    case SolverKind::klu: return "klu";
    case SolverKind::cg: return "cg";
  }
  return "?";
}

}  // namespace lubdyn::mobility
