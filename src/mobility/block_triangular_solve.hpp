#pragma once
// Triangular solves with a CHOLMOD simplicial LLᵀ factor of a matrix made of 6×6 blocks (one
// per particle), held as dense 6×6 blocks: one row index per 36 values and fixed-size block
// products, where CHOLMOD's scalar kernels load an index per value. For the subdomain factors
// of the near-contact preconditioner, whose triangular solves are most of a CG iteration's
// cost (BM_NearContactApply against BM_ResistanceProduct, docs/performance.md).
//
// It needs a fill-reducing permutation that moves whole blocks and keeps each block's six
// unknowns in order (block_permutation_for below, given to cholmod_analyze_p without
// postordering); L is then made of whole 6×6 blocks, since the symbolic factor of a block
// pattern is a block pattern. assign() checks that and declines any other factor.
// Private to src/mobility.
#include <cholmod.h>

#include <vector>

namespace lubdyn::mobility {

class BlockTriangularSolve {
 public:
  /// Copy L of `factor` (simplicial, LLᵀ, real) into 6×6 blocks. False, leaving this empty,
  /// if the factor is not of that form or its permutation splits a block.
  bool assign(const cholmod_factor& factor);
  bool empty() const { return order_.empty(); }
  /// x = (factor's matrix)⁻¹ b, both in the matrix's own (unpermuted) order, 6 × blocks long;
  /// `work` holds as many values. Throws nothing (called inside OpenMP loops).
  void solve(const double* b, double* x, double* work) const noexcept;

 private:
  std::vector<int> order_;              // position k of the permuted matrix → its block
  std::vector<double> diagonal_inverse_;  // per position: (L_kk)⁻¹, 36 values, column-major
  std::vector<int> column_start_;       // per position: its blocks below the diagonal
  std::vector<int> block_row_;          // position of each such block's rows (> k)
  std::vector<double> block_values_;    // 36 per block, column-major
};

/// The scalar permutation (6 × blocks entries) that puts block order[k] at position k.
std::vector<int> block_permutation_for(const std::vector<int>& order);

}  // namespace lubdyn::mobility
