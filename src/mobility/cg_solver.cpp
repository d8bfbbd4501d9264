// Preconditioned conjugate gradients, warm started from the previous solution:
// - Eigen's CG with a 6×6 block-Jacobi preconditioner (thousands of iterations once gaps
//   reach 1e-6);
// - our PCG loop with the near-contact Cholesky preconditioner (near_contact_preconditioner.hpp),
//   which takes the 1/h stiffness of the nearly touching pairs out of the iteration. The whole
//   loop runs in one parallel region (products, preconditioner, vector updates and dot
//   products all shared over the threads), with dot products summed in a fixed order
//   (team_sum.hpp), so that the iterates do not depend on the thread count.
// Both stop at ‖b − A x‖ ≤ tolerance ‖b‖ (Eigen's criterion).
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>

#include <cmath>
#include <vector>
#ifdef LUBDYN_TRACE_CG
#include <cstdio>
#endif

#include "mobility_backends.hpp"
#include "near_contact_preconditioner.hpp"
#include "team_sum.hpp"

namespace lubdyn::mobility {
namespace {

#ifdef LUBDYN_TRACE_CG
// Diagnostics build only (validation/bench/cg_spectrum.sh): one line per CG step length,
// "cg alpha|beta ITERATION VALUE", from which the Lanczos matrix of P⁻¹A and its extreme
// eigenvalues follow. Called by one thread of the team.
void trace_step(const char* what, int iteration, double value) {
  std::fprintf(stderr, "cg %s %d %.17g\n", what, iteration, value);
}
// And per solve (validation/bench/cg_start_residual.sh): "cg-start ‖r₀‖/‖b‖" from the first
// guess, "cg-end ITERATIONS".
void trace_solve(const char* what, double value) { std::fprintf(stderr, "%s %.9g\n", what, value); }
#endif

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
  NearContactCgSolver(double tolerance, int max_iterations, double coupling_gap, int subdomain_size,
                      SchwarzSweep schwarz)
      : tolerance_(tolerance), max_iterations_(max_iterations), preconditioner_(coupling_gap, subdomain_size, schwarz) {}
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
    const Eigen::Index n = b.size();
    residual_.resize(n);
    product_.resize(n);
    z_.resize(n);
    direction_.resize(n);
    sums_.resize(n);
    preconditioner_.clear_failure();
    // One factor: the loop stays on this thread with only the product parallel (a team
    // around its serial triangular solves was 6% slower on two threads).
    const Outcome out = iterate(a, b, x, preconditioner_.shares_over_threads());
    if (out.preconditioner_failed) {
      refactor_next_ = true;
      preconditioner_.throw_if_failed();
    }
    if (out.b_norm == 0.0) {
      x.setZero();
      return {};
    }
    const double relative = out.r_norm / out.b_norm;
    if (!(out.r_norm <= tolerance_ * out.b_norm)) {
      refactor_next_ = true;
      throw not_converged(relative, out.iterations);
    }
    if (refactor) iterations_after_refactor_ = out.iterations;
    refactor_next_ = out.iterations > 2 * iterations_after_refactor_ + 4;
    return {out.iterations, relative, refactor ? 1 : 0};
  }

 private:
  struct Outcome {
    double b_norm = 0.0, r_norm = 0.0;
    int iterations = 0;
    bool preconditioner_failed = false;
  };

  // The PCG loop, in one parallel region: every thread runs the whole loop, the product, the
  // preconditioner and the vector updates share out their ranges (`omp for`), and the dot
  // products are TeamSums, which every thread gets bit for bit the same, so all threads take
  // the same branches and the result does not depend on their number.
  Outcome iterate(const ResistanceMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool in_parallel) {
    Outcome out;
    const double* bv = b.data();
    double* xv = x.data();
    double* rv = residual_.data();
    double* zv = z_.data();
    double* dv = direction_.data();
    double* qv = product_.data();
    // Outside a team the loop runs on this thread and the product opens its own parallel
    // region (not nested inside an inactive one: libgomp then starts a fresh team at every
    // product, measured 2.3× slower).
    const auto product = [&a, in_parallel](const Eigen::VectorXd& v, Eigen::VectorXd& av) {
      if (in_parallel)
        a.multiply_in_team(v, av);
      else
        a.multiply(v, av);
    };
    // z = P⁻¹ r: with the additive subdomains, the solves here and each chunk's sums of
    // copies inside the dot product r·z that follows (one barrier fewer); otherwise whole.
    static_assert(TeamSum::chunk_length % 6 == 0, "chunks hold whole row blocks");
    const bool fused_sums = preconditioner_.sums_copies();
    const auto precondition = [this, fused_sums]() {
      return fused_sums ? preconditioner_.solve_subdomains_in_team(residual_) : preconditioner_.apply_in_team(residual_, z_);
    };
    const auto sum_copies = [this, fused_sums, zv](Eigen::Index first, Eigen::Index last) {
      if (fused_sums) preconditioner_.sum_copies(static_cast<int>(first / 6), static_cast<int>(last / 6), zv);
    };
    const auto loop = [&]() {
      int parity = 0;
      const double b_norm = std::sqrt(sums_(parity, [bv](Eigen::Index f, Eigen::Index l) { return chunk_dot(bv, bv, f, l); }));
      const double threshold = tolerance_ * b_norm;
      double r_norm = 0.0;
      int iteration = 0;
      bool failed = false;
      if (b_norm > 0.0) {
        product(x, product_);
        r_norm = std::sqrt(sums_(parity, [=](Eigen::Index f, Eigen::Index l) {
          for (Eigen::Index i = f; i < l; ++i) rv[i] = bv[i] - qv[i];
          return chunk_dot(rv, rv, f, l);
        }));
      }
#ifdef LUBDYN_TRACE_CG
#pragma omp single nowait
      {
        if (b_norm > 0.0) trace_solve("cg-start", r_norm / b_norm);
      }
#endif
      if (b_norm > 0.0 && r_norm > threshold) {
        failed = !precondition();
        double rz = sums_(parity, [=](Eigen::Index f, Eigen::Index l) {
          sum_copies(f, l);
          for (Eigen::Index i = f; i < l; ++i) dv[i] = zv[i];
          return chunk_dot(rv, zv, f, l);
        });
        while (!failed && iteration < max_iterations_) {
          double dq;
          if (in_parallel) {  // each chunk's rows of A d, then their part of d·q: no barrier between
            dq = sums_(parity, [=, &a](Eigen::Index f, Eigen::Index l) {
              a.multiply_rows(dv, qv, static_cast<int>(f / 6), static_cast<int>(l / 6));
              return chunk_dot(dv, qv, f, l);
            });
          } else {
            product(direction_, product_);
            dq = sums_(parity, [=](Eigen::Index f, Eigen::Index l) { return chunk_dot(dv, qv, f, l); });
          }
          const double alpha = rz / dq;
#ifdef LUBDYN_TRACE_CG
#pragma omp single nowait
          trace_step("alpha", iteration, alpha);
#endif
          r_norm = std::sqrt(sums_(parity, [=](Eigen::Index f, Eigen::Index l) {
            for (Eigen::Index i = f; i < l; ++i) {
              xv[i] += alpha * dv[i];
              rv[i] -= alpha * qv[i];
            }
            return chunk_dot(rv, rv, f, l);
          }));
          ++iteration;
          if (r_norm <= threshold) break;
          failed = !precondition();
          const double rz_next = sums_(parity, [=](Eigen::Index f, Eigen::Index l) {
            sum_copies(f, l);
            return chunk_dot(rv, zv, f, l);
          });
          const double beta = rz_next / rz;
#ifdef LUBDYN_TRACE_CG
#pragma omp single nowait
          trace_step("beta", iteration, beta);
#endif
          sums_.for_each_chunk([=](Eigen::Index, Eigen::Index f, Eigen::Index l) {
            for (Eigen::Index i = f; i < l; ++i) dv[i] = zv[i] + beta * dv[i];
          });
          rz = rz_next;
        }
      }
#pragma omp single
      {
        out = {b_norm, r_norm, iteration, failed};
#ifdef LUBDYN_TRACE_CG
        trace_solve("cg-end", iteration);
#endif
      }
    };
    if (in_parallel) {
#pragma omp parallel
      loop();
    } else {
      loop();
    }
    return out;
  }

  double tolerance_;
  int max_iterations_;
  bool refactor_next_ = true;
  int iterations_after_refactor_ = 0;
  NearContactPreconditioner preconditioner_;
  Eigen::VectorXd residual_, z_, direction_, product_;
  TeamSum sums_;
};

}  // namespace

std::unique_ptr<MobilitySolver> make_near_contact_cg_solver(double tolerance, int max_iterations,
                                                            double coupling_gap, int subdomain_size,
                                                            SchwarzSweep schwarz) {
  return std::make_unique<NearContactCgSolver>(tolerance, max_iterations, coupling_gap, subdomain_size, schwarz);
}

std::unique_ptr<MobilitySolver> make_cg_solver(double tolerance, int max_iterations) {
  return std::make_unique<CgSolver>(tolerance, max_iterations);
}

}  // namespace lubdyn::mobility
