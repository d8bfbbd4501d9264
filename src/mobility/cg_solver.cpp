// Preconditioned conjugate gradients, warm started from the previous solution:
// - Eigen's CG with a 6×6 block-Jacobi preconditioner (NOTES.md: ~40 ms at N = 859, thousands
//   of iterations once gaps reach 1e-6);
// - our PCG loop with the near-contact Cholesky preconditioner (near_contact_preconditioner.hpp),
//   which takes the 1/h stiffness of the nearly touching pairs out of the iteration.
// Both stop at ‖b − A x‖ ≤ tolerance ‖b‖ (Eigen's criterion).
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>

#include <vector>

#include "mobility_backends.hpp"
#include "near_contact_preconditioner.hpp"

namespace lubdyn::mobility {
namespace {

SolveError not_converged(double relative_residual, long iterations) {
  return SolveError("CG did not converge: relative residual " + std::to_string(relative_residual) +
                    " after " + std::to_string(iterations) +
                    " iterations (solver.tolerance / solver.max_iterations)");
}

/// Inverse of each particle's 6×6 diagonal block, in Eigen's preconditioner interface.
class BlockJacobiPreconditioner {
 public:
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  BlockJacobiPreconditioner() = default;
  template <typename MatType>
  explicit BlockJacobiPreconditioner(const MatType& m) {
    compute(m);
  }
  template <typename MatType>
  BlockJacobiPreconditioner& analyzePattern(const MatType&) {
    return *this;
  }
  template <typename MatType>
  BlockJacobiPreconditioner& factorize(const MatType& m) {
    const Eigen::Index blocks = m.cols() / 6;
    inverse_.resize(static_cast<std::size_t>(blocks));
    for (Eigen::Index k = 0; k < blocks; ++k) {
      Mat6 block = Mat6::Zero();
      for (int c = 0; c < 6; ++c)
        for (typename MatType::InnerIterator it(m, 6 * k + c); it; ++it)
          if (it.row() >= 6 * k && it.row() < 6 * k + 6) block(it.row() - 6 * k, c) = it.value();
      inverse_[static_cast<std::size_t>(k)] = block.inverse();
    }
    return *this;
  }
  template <typename MatType>
  BlockJacobiPreconditioner& compute(const MatType& m) {
    return factorize(m);
  }
  template <typename Rhs>
  Eigen::VectorXd solve(const Rhs& b) const {
    Eigen::VectorXd x(b.size());
    for (std::size_t k = 0; k < inverse_.size(); ++k)
      x.segment<6>(6 * static_cast<Eigen::Index>(k)) =
          inverse_[k] * b.template segment<6>(6 * static_cast<Eigen::Index>(k));
    return x;
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  std::vector<Mat6> inverse_;
};

class CgSolver final : public MobilitySolver {
 public:
  CgSolver(double tolerance, int max_iterations) {
    cg_.setTolerance(tolerance);
    cg_.setMaxIterations(max_iterations);
  }
  std::string name() const override { return "cg"; }

  SolveStats solve(const ResistanceMatrix& a, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x) override {
    cg_.compute(a.matrix());
    if (x.size() != b.size()) x = Eigen::VectorXd::Zero(b.size());
    Eigen::VectorXd guess = x;
    x = cg_.solveWithGuess(b, guess);
    if (cg_.info() != Eigen::Success)
      throw not_converged(cg_.error(), static_cast<long>(cg_.iterations()));
    return {static_cast<int>(cg_.iterations()), cg_.error()};
  }

 private:
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, BlockJacobiPreconditioner> cg_;
};

class NearContactCgSolver final : public MobilitySolver {
 public:
  NearContactCgSolver(double tolerance, int max_iterations, double coupling_gap, int subdomain_size)
      : tolerance_(tolerance), max_iterations_(max_iterations), preconditioner_(coupling_gap, subdomain_size) {}
  std::string name() const override { return "cg"; }
  void forget_history() override {
    preconditioner_.reset();
    refactor_next_ = true;
  }

  SolveStats solve(const ResistanceMatrix& a, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x) override {
    // Refactor P only when it no longer fits A's pattern or when the iteration count has grown
    // past twice (+4) its value right after the last refactorisation: between steps A changes
    // little, and a factor of P from a few steps back still preconditions it well.
    const bool refactor = refactor_next_ || preconditioner_.pattern_is_stale(a);
    if (refactor) preconditioner_.update(a);
    if (x.size() != b.size()) x = Eigen::VectorXd::Zero(b.size());
    const double b_norm = b.norm();
    if (b_norm == 0.0) {
      x.setZero();
      return {};
    }
    residual_.resize(b.size());
    product_.resize(b.size());
    a.multiply(x, product_);
    residual_ = b - product_;
    const double threshold = tolerance_ * b_norm;
    double r_norm = residual_.norm();
    int iteration = 0;
    if (r_norm > threshold) {
      preconditioner_.apply(residual_, z_);
      direction_ = z_;
      double rz = residual_.dot(z_);
      while (iteration < max_iterations_) {
        a.multiply(direction_, product_);
        const double alpha = rz / direction_.dot(product_);
        x.noalias() += alpha * direction_;
        residual_.noalias() -= alpha * product_;
        ++iteration;
        r_norm = residual_.norm();
        if (r_norm <= threshold) break;
        preconditioner_.apply(residual_, z_);
        const double rz_next = residual_.dot(z_);
        direction_ = z_ + (rz_next / rz) * direction_;
        rz = rz_next;
      }
    }
    const double relative = r_norm / b_norm;
    if (!(r_norm <= threshold)) {
      refactor_next_ = true;
      throw not_converged(relative, iteration);
    }
    if (refactor) iterations_after_refactor_ = iteration;
    refactor_next_ = iteration > 2 * iterations_after_refactor_ + 4;
    return {iteration, relative, refactor ? 1 : 0};
  }

 private:
  double tolerance_;
  int max_iterations_;
  bool refactor_next_ = true;
  int iterations_after_refactor_ = 0;
  NearContactPreconditioner preconditioner_;
  Eigen::VectorXd residual_, z_, direction_, product_;
};

}  // namespace

std::unique_ptr<MobilitySolver> make_near_contact_cg_solver(double tolerance, int max_iterations,
                                                            double coupling_gap, int subdomain_size) {
  return std::make_unique<NearContactCgSolver>(tolerance, max_iterations, coupling_gap, subdomain_size);
}

std::unique_ptr<MobilitySolver> make_cg_solver(double tolerance, int max_iterations) {
  return std::make_unique<CgSolver>(tolerance, max_iterations);
}

}  // namespace lubdyn::mobility
