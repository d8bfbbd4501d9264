#include "near_contact_preconditioner.hpp"

#include <algorithm>
#include <string>

#include "lubdyn/mobility/mobility_solver.hpp"

namespace lubdyn::mobility {

NearContactPreconditioner::NearContactPreconditioner(double coupling_gap) : coupling_gap_(coupling_gap) {
  cholmod_start(&common_);
  // AMD only: METIS, CHOLMOD's other default try, gave no smaller factor here (66 against 68 ms
  // per solve at N = 4000, PERFORMANCE.md) and costs more to run at each re-analysis.
  common_.nmethods = 1;
  common_.method[0].ordering = CHOLMOD_AMD;
  common_.final_ll = 1;
}

NearContactPreconditioner::~NearContactPreconditioner() {
  release();
  workspace_.release(&common_);
  cholmod_finish(&common_);
}

void NearContactPreconditioner::release() {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  if (p_) cholmod_free_sparse(&p_, &common_);
}

bool NearContactPreconditioner::pattern_is_stale(const ResistanceMatrix& a) const {
  if (!p_ || pattern_version_ != a.pattern_version()) return true;
  const std::size_t pairs = a.pairs().size();
  for (std::size_t k = 0; k < pairs; ++k)
    if (!in_pattern_[k] && a.pair_gap(k) < coupling_gap_) return true;
  return false;
}

void NearContactPreconditioner::build_pattern(const ResistanceMatrix& a) {
  release();
  const auto pairs = a.pairs();
  const int particles = a.particles();
  coupled_.clear();
  in_pattern_.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (a.pair_gap(k) < 2.0 * coupling_gap_) {
      coupled_.push_back(k);
      in_pattern_[k] = 1;
    }
  // Rows of column block i: the diagonal block, then the coupled partners j > i in order.
  std::vector<std::vector<int>> partners(static_cast<std::size_t>(particles));
  for (std::size_t k : coupled_) partners[static_cast<std::size_t>(pairs[k].i)].push_back(pairs[k].j);
  for (auto& list : partners) std::sort(list.begin(), list.end());
  pair_slot_.resize(coupled_.size());
  for (std::size_t c = 0; c < coupled_.size(); ++c) {
    const auto& list = partners[static_cast<std::size_t>(pairs[coupled_[c]].i)];
    pair_slot_[c] = static_cast<int>(std::lower_bound(list.begin(), list.end(), pairs[coupled_[c]].j) - list.begin());
  }

  const std::size_t n = 6 * static_cast<std::size_t>(particles);
  std::size_t nnz = 21 * static_cast<std::size_t>(particles) + 36 * coupled_.size();
  p_ = cholmod_allocate_sparse(n, n, nnz, /*sorted=*/1, /*packed=*/1, /*stype=*/-1, CHOLMOD_REAL, &common_);
  if (!p_) throw SolveError("near-contact preconditioner: out of memory");
  int* colp = static_cast<int*>(p_->p);
  int* rows = static_cast<int*>(p_->i);
  int position = 0;
  for (int block = 0; block < particles; ++block)
    for (int c = 0; c < 6; ++c) {
      colp[6 * block + c] = position;
      for (int r = c; r < 6; ++r) rows[position++] = 6 * block + r;
      for (int j : partners[static_cast<std::size_t>(block)])
        for (int r = 0; r < 6; ++r) rows[position++] = 6 * j + r;
    }
  colp[n] = position;

  factor_ = cholmod_analyze(p_, &common_);
  if (!factor_) throw SolveError("near-contact preconditioner: cholmod_analyze failed (status " +
                                 std::to_string(common_.status) + ")");
  pattern_version_ = a.pattern_version();
}

void NearContactPreconditioner::fill_values(const ResistanceMatrix& a) {
  const int* colp = static_cast<const int*>(p_->p);
  double* values = static_cast<double*>(p_->x);
  for (int block = 0; block < a.particles(); ++block) {
    const Mat6 d = a.diagonal_block(block);
    for (int c = 0; c < 6; ++c)
      for (int r = c; r < 6; ++r) values[colp[6 * block + c] + (r - c)] = d(r, c);
  }
  const auto pairs = a.pairs();
  for (std::size_t c = 0; c < coupled_.size(); ++c) {
    const Mat6 b = a.lower_pair_block(coupled_[c]);  // rows of particle j, columns of particle i
    const int i = pairs[coupled_[c]].i;
    for (int col = 0; col < 6; ++col) {
      double* column = values + colp[6 * i + col] + (6 - col) + 6 * pair_slot_[c];
      for (int r = 0; r < 6; ++r) column[r] = b(r, col);
    }
  }
}

void NearContactPreconditioner::update(const ResistanceMatrix& a) {
  if (pattern_is_stale(a)) build_pattern(a);
  fill_values(a);
  if (!cholmod_factorize(p_, factor_, &common_) || common_.status == CHOLMOD_NOT_POSDEF)
    throw SolveError("near-contact preconditioner is not positive definite (column " +
                     std::to_string(factor_->minor) + ")");
}

void NearContactPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  workspace_.solve(factor_, r, z, &common_, "near-contact preconditioner: ");
}

}  // namespace lubdyn::mobility
