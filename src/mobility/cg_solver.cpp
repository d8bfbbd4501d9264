// Preconditioned conjugate gradients (Eigen) with a 6×6 block-Jacobi preconditioner, warm
// started from the previous solution (NOTES.md: ~40 ms at N = 859, thousands of iterations
// once gaps reach 1e-6 — the direct solvers are the default for that reason).
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>

#include <vector>

#include "mobility_backends.hpp"

namespace lubdyn::mobility {
namespace {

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
      throw SolveError("CG did not converge: relative residual " + std::to_string(cg_.error()) +
                       " after " + std::to_string(cg_.iterations()) +
                       " iterations (solver.tolerance / solver.max_iterations)");
    return {static_cast<int>(cg_.iterations()), cg_.error()};
  }

 private:
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, BlockJacobiPreconditioner> cg_;
};

}  // namespace

std::unique_ptr<MobilitySolver> make_cg_solver(double tolerance, int max_iterations) {
  return std::make_unique<CgSolver>(tolerance, max_iterations);
}

}  // namespace lubdyn::mobility
