#pragma once
// Preconditioner for CG on the resistance matrix A = D + Σ R_αβ (MODEL.md §2): the exact
// Cholesky factor of
//     P = block-diagonal of A  +  the off-diagonal blocks of the nearly touching pairs.
// The ill-conditioning of A comes from the 1/h squeeze terms of pairs at small gaps h (λ_max
// ≈ 1/(2h) against λ_min ≥ 1 from the drag); P keeps exactly those couplings, so P⁻¹A has a
// spread of eigenvalues set by the weak (h ≳ coupling_gap, log(1/h)-sized) couplings alone.
// P is SPD: each pair's 12×12 block is positive semi-definite, and so is its block diagonal.
//
// The coupled pairs form a sparse graph (a few per particle), but at φ = 0.45 it percolates
// and its factor fills in like a 3D mesh: cheap at N ≈ 1000, dominant by N = 4000
// (PERFORMANCE.md). Its symbolic analysis (AMD) is redone only when a pair outside P's pattern
// closes below coupling_gap or the neighbour pattern of A changes; the pattern keeps pairs up
// to 2 × coupling_gap (hysteresis), their blocks entering with their current values. The CG
// solver refactors P only every few tens of steps (cg_solver.cpp).
#include <cholmod.h>

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "cholmod_solve_workspace.hpp"
#include "lubdyn/mobility/resistance_matrix.hpp"

namespace lubdyn::mobility {

class NearContactPreconditioner {
 public:
  explicit NearContactPreconditioner(double coupling_gap);
  ~NearContactPreconditioner();
  NearContactPreconditioner(const NearContactPreconditioner&) = delete;
  NearContactPreconditioner& operator=(const NearContactPreconditioner&) = delete;

  /// Refactor P from the current values of A (re-analysing first if its pattern is stale).
  void update(const ResistanceMatrix& a);
  /// True when P cannot be used for A: no factor yet, A's pattern changed, or a pair outside
  /// P's pattern has closed below the coupling gap. Otherwise an older factor of P is still
  /// an SPD preconditioner for A, only a less exact one.
  bool pattern_is_stale(const ResistanceMatrix& a) const;
  /// Drop the pattern and the factor: the next update() starts from scratch.
  void reset() { release(); }
  /// z = P⁻¹ r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);

 private:
  void build_pattern(const ResistanceMatrix& a);
  void fill_values(const ResistanceMatrix& a);
  void release();

  double coupling_gap_;
  cholmod_common common_{};
  cholmod_sparse* p_ = nullptr;        // lower triangle of P (stype = −1)
  cholmod_factor* factor_ = nullptr;
  CholmodSolveWorkspace workspace_;
  std::vector<std::size_t> coupled_;   // pair indices of A in P's pattern
  std::vector<char> in_pattern_;       // per pair of A
  std::vector<int> pair_slot_;         // per coupled pair: its rank among column block i's coupled pairs
  std::int64_t pattern_version_ = -1;
};

}  // namespace lubdyn::mobility
