#include "near_contact_preconditioner.hpp"

#include <algorithm>
#include <string>

#include "lubdyn/mobility/mobility_solver.hpp"
#include "lubdyn/mobility/subdomain_partition.hpp"

namespace lubdyn::mobility {

NearContactPreconditioner::NearContactPreconditioner(double coupling_gap, int subdomain_size)
    : coupling_gap_(coupling_gap), subdomain_size_(subdomain_size) {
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

void NearContactPreconditioner::build_subdomain_copies(const ResistanceMatrix& a) {
  const auto pairs = a.pairs();
  const int particles = a.particles();
  const std::vector<int> core = grow_subdomains(particles, pairs, subdomain_size_);
  const int subdomains = particles > 0 ? *std::max_element(core.begin(), core.end()) + 1 : 0;
  // Each subdomain: its core particles plus every particle coupled to one of them, so that
  // every coupled pair lies whole inside at least one subdomain.
  std::vector<std::vector<int>> members(static_cast<std::size_t>(subdomains));
  for (int p = 0; p < particles; ++p) members[static_cast<std::size_t>(core[static_cast<std::size_t>(p)])].push_back(p);
  for (std::size_t k : coupled_) {
    const int ci = core[static_cast<std::size_t>(pairs[k].i)], cj = core[static_cast<std::size_t>(pairs[k].j)];
    if (ci == cj) continue;
    members[static_cast<std::size_t>(ci)].push_back(pairs[k].j);
    members[static_cast<std::size_t>(cj)].push_back(pairs[k].i);
  }
  copy_particle_.clear();
  std::vector<std::vector<std::pair<int, int>>> copies(static_cast<std::size_t>(particles));  // (subdomain, copy)
  for (int s = 0; s < subdomains; ++s) {
    auto& list = members[static_cast<std::size_t>(s)];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int p : list) {
      copies[static_cast<std::size_t>(p)].emplace_back(s, static_cast<int>(copy_particle_.size()));
      copy_particle_.push_back(p);
    }
  }
  identity_copies_ = copy_particle_.size() == static_cast<std::size_t>(particles);
  for (std::size_t e = 0; identity_copies_ && e < copy_particle_.size(); ++e)
    identity_copies_ = copy_particle_[e] == static_cast<int>(e);
  // The coupled pairs, once per subdomain that holds both particles, as pairs of copies.
  copy_pairs_.clear();
  for (std::size_t k : coupled_)
    for (const auto& [si, ei] : copies[static_cast<std::size_t>(pairs[k].i)])
      for (const auto& [sj, ej] : copies[static_cast<std::size_t>(pairs[k].j)])
        if (si == sj) copy_pairs_.push_back({std::min(ei, ej), std::max(ei, ej), k, ei > ej});
}

void NearContactPreconditioner::build_pattern(const ResistanceMatrix& a) {
  release();
  const auto pairs = a.pairs();
  coupled_.clear();
  in_pattern_.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (a.pair_gap(k) < 2.0 * coupling_gap_) {
      coupled_.push_back(k);
      in_pattern_[k] = 1;
    }
  build_subdomain_copies(a);

  // Rows of column block e: the diagonal block, then the partner copies f > e in order.
  const int blocks = static_cast<int>(copy_particle_.size());
  std::vector<std::vector<int>> partners(static_cast<std::size_t>(blocks));
  for (const auto& cp : copy_pairs_) partners[static_cast<std::size_t>(cp.low)].push_back(cp.high);
  for (auto& list : partners) std::sort(list.begin(), list.end());
  for (auto& cp : copy_pairs_) {
    const auto& list = partners[static_cast<std::size_t>(cp.low)];
    cp.slot = static_cast<int>(std::lower_bound(list.begin(), list.end(), cp.high) - list.begin());
  }

  const std::size_t n = 6 * static_cast<std::size_t>(blocks);
  const std::size_t nnz = 21 * static_cast<std::size_t>(blocks) + 36 * copy_pairs_.size();
  p_ = cholmod_allocate_sparse(n, n, nnz, /*sorted=*/1, /*packed=*/1, /*stype=*/-1, CHOLMOD_REAL, &common_);
  if (!p_) throw SolveError("near-contact preconditioner: out of memory");
  int* colp = static_cast<int*>(p_->p);
  int* rows = static_cast<int*>(p_->i);
  int position = 0;
  for (int block = 0; block < blocks; ++block)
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
  for (std::size_t e = 0; e < copy_particle_.size(); ++e) {
    const Mat6 d = a.diagonal_block(copy_particle_[e]);
    for (int c = 0; c < 6; ++c)
      for (int r = c; r < 6; ++r) values[colp[6 * e + c] + (r - c)] = d(r, c);
  }
  for (const auto& cp : copy_pairs_) {
    // lower_pair_block: rows of particle j, columns of particle i (i < j); the copy of i may
    // come after the copy of j, and then the block enters transposed.
    const Mat6 lower = a.lower_pair_block(cp.pair);
    const Mat6 b = cp.transposed ? Mat6(lower.transpose()) : lower;
    for (int col = 0; col < 6; ++col) {
      double* column = values + colp[6 * cp.low + col] + (6 - col) + 6 * cp.slot;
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
  if (identity_copies_) {  // one subdomain (or no overlap, in particle order): P's blocks are the particles
    workspace_.solve(factor_, r, z, &common_, "near-contact preconditioner: ");
    return;
  }
  // Additive Schwarz: z = Σ_s R_sᵀ P_s⁻¹ R_s r, all subdomains in one block-diagonal solve.
  const std::size_t copies = copy_particle_.size();
  copy_rhs_.resize(static_cast<Eigen::Index>(6 * copies));
  for (std::size_t e = 0; e < copies; ++e)
    copy_rhs_.segment<6>(static_cast<Eigen::Index>(6 * e)) = r.segment<6>(6 * copy_particle_[e]);
  workspace_.solve(factor_, copy_rhs_, copy_solution_, &common_, "near-contact preconditioner: ");
  z.setZero(r.size());
  for (std::size_t e = 0; e < copies; ++e)
    z.segment<6>(6 * copy_particle_[e]) += copy_solution_.segment<6>(static_cast<Eigen::Index>(6 * e));
}

}  // namespace lubdyn::mobility
