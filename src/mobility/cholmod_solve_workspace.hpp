#pragma once
// cholmod_solve2 on an Eigen vector, with the solution and workspace buffers kept between
// calls (docs/building.md: reallocating them per solve costs measurably). Shared by the CHOLMOD
// back-end and the near-contact preconditioner (private to src/mobility).
#include <cholmod.h>

#include <algorithm>
#include <string>

#include <Eigen/Core>

#include "lubdyn/mobility/mobility_solver.hpp"

namespace lubdyn::mobility {

class CholmodSolveWorkspace {
 public:
  /// x = A⁻¹ b with `factor`; throws SolveError (message starting with `error_prefix`) if
  /// CHOLMOD fails.
  void solve(cholmod_factor* factor, const Eigen::VectorXd& b, Eigen::VectorXd& x,
             cholmod_common* common, const char* error_prefix) {
    x.resize(b.size());
    if (!solve(factor, b.data(), x.data(), b.size(), common))
      throw SolveError(std::string(error_prefix) + "cholmod_solve2 failed (status " +
                       std::to_string(common->status) + ")");
  }

  /// The same on raw arrays of length n; false (common->status tells why) if CHOLMOD fails.
  /// Throws nothing, so that it can run inside an OpenMP loop.
  bool solve(cholmod_factor* factor, const double* b, double* x, Eigen::Index n,
             cholmod_common* common) noexcept {
    cholmod_dense rhs{};  // zero-copy view of b
    rhs.nrow = static_cast<size_t>(n);
    rhs.ncol = 1;
    rhs.nzmax = rhs.nrow;
    rhs.d = rhs.nrow;
    rhs.x = const_cast<double*>(b);
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, factor, &rhs, nullptr, &solution_, nullptr, &work_y_, &work_e_, common))
      return false;
    std::copy_n(static_cast<const double*>(solution_->x), n, x);
    return true;
  }

  /// Free the buffers; call before cholmod_finish on the same common.
  void release(cholmod_common* common) {
    if (solution_) cholmod_free_dense(&solution_, common);
    if (work_y_) cholmod_free_dense(&work_y_, common);
    if (work_e_) cholmod_free_dense(&work_e_, common);
  }

 private:
  cholmod_dense* solution_ = nullptr;
  cholmod_dense* work_y_ = nullptr;
  cholmod_dense* work_e_ = nullptr;
};

}  // namespace lubdyn::mobility
