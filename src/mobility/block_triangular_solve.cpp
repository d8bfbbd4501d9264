#include "block_triangular_solve.hpp"

#include <Eigen/Core>

#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::mobility {

std::vector<int> block_permutation_for(const std::vector<int>& order) {
  std::vector<int> permutation(6 * order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c = 0; c < 6; ++c) permutation[6 * k + static_cast<std::size_t>(c)] = 6 * order[k] + c;
  return permutation;
}

bool BlockTriangularSolve::assign(const cholmod_factor& factor) {
  order_.clear();
  if (factor.is_super || !factor.is_ll || factor.xtype != CHOLMOD_REAL || factor.dtype != CHOLMOD_DOUBLE ||
      factor.itype != CHOLMOD_INT || factor.n % 6 != 0 || !factor.Perm)
    return false;
  const int blocks = static_cast<int>(factor.n / 6);
  const int* perm = static_cast<const int*>(factor.Perm);
  const int* colp = static_cast<const int*>(factor.p);
  const int* rows = static_cast<const int*>(factor.i);
  const int* counts = static_cast<const int*>(factor.nz);
  const double* values = static_cast<const double*>(factor.x);
  std::vector<int> order(static_cast<std::size_t>(blocks));
  for (int k = 0; k < blocks; ++k) {
    if (perm[6 * k] % 6 != 0) return false;
    for (int c = 1; c < 6; ++c)
      if (perm[6 * k + c] != perm[6 * k] + c) return false;
    order[static_cast<std::size_t>(k)] = perm[6 * k] / 6;
  }

  diagonal_inverse_.assign(36 * static_cast<std::size_t>(blocks), 0.0);
  column_start_.assign(1, 0);
  block_row_.clear();
  block_values_.clear();
  std::vector<int> slot(static_cast<std::size_t>(blocks), -1);  // row position → block index in column k
  for (int k = 0; k < blocks; ++k) {
    const int first = column_start_.back();
    // The blocks below the diagonal, from the pattern of the block's first column.
    for (int q = colp[6 * k]; q < colp[6 * k] + counts[6 * k]; ++q) {
      const int row_block = rows[q] / 6;
      if (row_block < k) return false;
      if (row_block > k && slot[static_cast<std::size_t>(row_block)] < 0) {
        slot[static_cast<std::size_t>(row_block)] = static_cast<int>(block_row_.size());
        block_row_.push_back(row_block);
      }
    }
    block_values_.resize(36 * block_row_.size(), 0.0);
    Mat6 diagonal = Mat6::Zero();
    for (int c = 0; c < 6; ++c) {
      const int column = 6 * k + c;
      for (int q = colp[column]; q < colp[column] + counts[column]; ++q) {
        const int row_block = rows[q] / 6, r = rows[q] % 6;
        if (row_block == k) {
          if (r < c) return false;
          diagonal(r, c) = values[q];
        } else {
          const int b = row_block > k ? slot[static_cast<std::size_t>(row_block)] : -1;
          if (b < first) return false;  // a row block that the first column does not have
          block_values_[36 * static_cast<std::size_t>(b) + 6 * static_cast<std::size_t>(c) + static_cast<std::size_t>(r)] = values[q];
        }
      }
    }
    for (std::size_t b = static_cast<std::size_t>(first); b < block_row_.size(); ++b)
      slot[static_cast<std::size_t>(block_row_[b])] = -1;
    Eigen::Map<Mat6>(diagonal_inverse_.data() + 36 * static_cast<std::size_t>(k)) =
        diagonal.triangularView<Eigen::Lower>().solve(Mat6::Identity());
    column_start_.push_back(static_cast<int>(block_row_.size()));
  }
  order_ = std::move(order);
  return true;
}

void BlockTriangularSolve::solve(const double* b, double* x, double* work) const noexcept {
  using ConstMat6 = Eigen::Map<const Mat6>;
  using Block = Eigen::Map<Vec6>;
  const int blocks = static_cast<int>(order_.size());
  for (int k = 0; k < blocks; ++k) Block(work + 6 * k) = Eigen::Map<const Vec6>(b + 6 * order_[static_cast<std::size_t>(k)]);
  // L w = y, column by column: w_k = L_kk⁻¹ y_k, then y_i −= L_ik w_k below it.
  for (int k = 0; k < blocks; ++k) {
    const Vec6 wk = ConstMat6(diagonal_inverse_.data() + 36 * k) * Block(work + 6 * k);
    Block(work + 6 * k) = wk;
    for (int q = column_start_[static_cast<std::size_t>(k)]; q < column_start_[static_cast<std::size_t>(k) + 1]; ++q)
      Block(work + 6 * block_row_[static_cast<std::size_t>(q)]).noalias() -=
          ConstMat6(block_values_.data() + 36 * static_cast<std::size_t>(q)) * wk;
  }
  // Lᵀ v = w, backwards: v_k = L_kk⁻ᵀ (w_k − Σ_i L_ikᵀ v_i).
  for (int k = blocks - 1; k >= 0; --k) {
    Vec6 sum = Block(work + 6 * k);
    for (int q = column_start_[static_cast<std::size_t>(k)]; q < column_start_[static_cast<std::size_t>(k) + 1]; ++q)
      sum.noalias() -= ConstMat6(block_values_.data() + 36 * static_cast<std::size_t>(q)).transpose() *
                       Block(work + 6 * block_row_[static_cast<std::size_t>(q)]);
    Block(work + 6 * k) = ConstMat6(diagonal_inverse_.data() + 36 * k).transpose() * sum;
  }
  for (int k = 0; k < blocks; ++k) Eigen::Map<Vec6>(x + 6 * order_[static_cast<std::size_t>(k)]) = Block(work + 6 * k);
}

}  // namespace lubdyn::mobility
