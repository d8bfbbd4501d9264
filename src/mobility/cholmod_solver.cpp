// CHOLMOD supernodal Cholesky: analyse when the pattern changes, factorise per solve,
// cholmod_solve2 with workspace reused between solves (docs/building.md).
#include <cholmod.h>

#include "cholmod_solve_workspace.hpp"
#include "mobility_backends.hpp"

namespace lubdyn::mobility {
namespace {

class CholmodSolver final : public MobilitySolver {
 public:
  CholmodSolver() {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.final_ll = 1;  // keep LLᵀ (no conversion back to LDLᵀ after the factorisation)
  }
  ~CholmodSolver() override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    workspace_.release(&common_);
    cholmod_finish(&common_);
  }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  std::string name() const override { return "cholmod"; }

  SolveStats solve(const ResistanceMatrix& a, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x) override {
    cholmod_sparse view = lower_view(a.matrix());
    if (!factor_ || analysed_version_ != a.pattern_version()) {
      if (factor_) cholmod_free_factor(&factor_, &common_);
      factor_ = cholmod_analyze(&view, &common_);
      if (!factor_) throw SolveError("cholmod_analyze failed (status " + std::to_string(common_.status) + ")");
      analysed_version_ = a.pattern_version();
    }
    if (!cholmod_factorize(&view, factor_, &common_) || common_.status == CHOLMOD_NOT_POSDEF)
      throw SolveError("CHOLMOD: resistance matrix is not positive definite (column " +
                       std::to_string(factor_->minor) + ")");
    workspace_.solve(factor_, b, x, &common_, "");
    return {};
  }

 private:
  // Zero-copy view of Eigen's CSC arrays; stype = −1 reads only the lower triangle.
  static cholmod_sparse lower_view(const SparseMatrix& m) {
    cholmod_sparse s{};
    s.nrow = static_cast<size_t>(m.rows());
    s.ncol = static_cast<size_t>(m.cols());
    s.nzmax = static_cast<size_t>(m.nonZeros());
    s.p = const_cast<int*>(m.outerIndexPtr());
    s.i = const_cast<int*>(m.innerIndexPtr());
    s.x = const_cast<double*>(m.valuePtr());
    s.stype = -1;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }

  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  CholmodSolveWorkspace workspace_;
  std::int64_t analysed_version_ = -1;
};

}  // namespace

std::unique_ptr<MobilitySolver> make_cholmod_solver() { return std::make_unique<CholmodSolver>(); }

}  // namespace lubdyn::mobility
