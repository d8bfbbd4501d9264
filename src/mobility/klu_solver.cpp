// KLU sparse LU (the design card's solver): analyse when the pattern changes, a full
// factorisation after each analysis, klu_refactor (same pivot order) otherwise.
// KLU reads both triangles, which ResistanceMatrix::matrix() gives.
#include <klu.h>

#include <vector>

#include "mobility_backends.hpp"

namespace lubdyn::mobility {
namespace {

class KluSolver final : public MobilitySolver {
 public:
  KluSolver() {
    klu_defaults(&common_);
    common_.btf = 0;  // the resistance matrix is irreducible: block triangular form only costs time
  }
  ~KluSolver() override { release(); }
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  std::string name() const override { return "klu"; }

  SolveStats solve(const ResistanceMatrix& a, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x) override {
    const SparseMatrix& m = a.matrix();
    int* p = const_cast<int*>(m.outerIndexPtr());
    int* i = const_cast<int*>(m.innerIndexPtr());
    double* v = const_cast<double*>(m.valuePtr());
    const int n = static_cast<int>(m.rows());
    if (!symbolic_ || analysed_version_ != a.pattern_version()) {
      release();
      symbolic_ = klu_analyze(n, p, i, &common_);
      if (!symbolic_) throw SolveError("klu_analyze failed (status " + std::to_string(common_.status) + ")");
      analysed_version_ = a.pattern_version();
    }
    if (!numeric_) {
      numeric_ = klu_factor(p, i, v, symbolic_, &common_);
      if (!numeric_) throw SolveError("klu_factor failed (status " + std::to_string(common_.status) + ")");
    } else if (!klu_refactor(p, i, v, symbolic_, numeric_, &common_)) {
      throw SolveError("klu_refactor failed (status " + std::to_string(common_.status) + ")");
    }
    x = b;
    if (!klu_solve(symbolic_, numeric_, n, 1, x.data(), &common_))
      throw SolveError("klu_solve failed (status " + std::to_string(common_.status) + ")");
    return {};
  }

 private:
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
    numeric_ = nullptr;
    symbolic_ = nullptr;
  }
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  std::int64_t analysed_version_ = -1;
};

}  // namespace

std::unique_ptr<MobilitySolver> make_klu_solver() { return std::make_unique<KluSolver>(); }

}  // namespace lubdyn::mobility
