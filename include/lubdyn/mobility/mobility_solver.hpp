#pragma once
// One interface for the mobility solve (D + Σ R) x = b of docs/model.md §2, with interchangeable
// back-ends: CHOLMOD supernodal Cholesky (default), KLU, and block-Jacobi preconditioned CG.
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "lubdyn/mobility/resistance_matrix.hpp"

namespace lubdyn::mobility {

enum class SolverKind { cholmod, klu, cg };
/// CG preconditioners: the inverse 6×6 diagonal blocks, or the Cholesky factor of the block
/// diagonal plus the blocks of the nearly touching pairs (near_contact_preconditioner.hpp).
enum class CgPreconditioner { block_jacobi, near_contact };
/// How the near-contact preconditioner combines its subdomain solves (subdomain_size > 0):
/// the additive Schwarz sum, or one symmetric multiplicative sweep (forward then backward
/// over the subdomains, each solve on the residual left by the previous ones).
enum class SchwarzSweep { additive, multiplicative };

struct SolverOptions {
  SolverKind kind = SolverKind::cholmod;
  double cg_tolerance = 1e-10;   // relative residual |r|/|b| (cg only)
  int cg_max_iterations = 20000;  // cg only
  bool fallback_to_direct = false;  // cg only: redo a failed solve with CHOLMOD
  CgPreconditioner cg_preconditioner = CgPreconditioner::block_jacobi;  // cg only
  double coupling_gap = 0.02;  // near_contact only: pairs with h below it are coupled in P
  int subdomain_size = 0;      // near_contact only: couple only within subdomains of ~this many particles (0: one)
  SchwarzSweep schwarz = SchwarzSweep::additive;  // near_contact with subdomain_size > 0 only
};

/// A solve that could not be completed (matrix not positive definite, CG not converged, ...).
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SolveStats {
  int iterations = 0;        // CG iterations (0 for direct solvers)
  double residual = 0.0;     // relative residual reported by the back-end (CG)
  int preconditioner_factorizations = 0;  // near-contact CG: 1 when P was refactored
};

class MobilitySolver {
 public:
  virtual ~MobilitySolver() = default;
  /// Solve A x = b. On entry x holds the previous solution (warm start for CG; ignored by the
  /// direct solvers). The symbolic analysis is redone only when A.pattern_version() changes.
  virtual SolveStats solve(const ResistanceMatrix& a, const Eigen::VectorXd& b,
                           Eigen::VectorXd& x) = 0;
  virtual std::string name() const = 0;
  /// Drop what a back-end carries from solve to solve besides x (the near-contact CG's reused
  /// factor), so that the next solve depends on A, b and x alone. The run driver calls it at
  /// every checkpoint and after every frame's solve, the points a resumed run restarts from,
  /// so that it repeats the uninterrupted run bit for bit.
  virtual void forget_history() {}
};

std::unique_ptr<MobilitySolver> make_mobility_solver(const SolverOptions& options);
std::string to_string(SolverKind kind);

}  // namespace lubdyn::mobility
