#include "lubdyn/mobility/resistance_matrix.hpp"

#include <algorithm>
#include <limits>

namespace lubdyn::mobility {

void ResistanceMatrix::set_pattern(int particles, std::span<const geometry::NeighbourPair> pairs) {
  particles_ = particles;
  pairs_.assign(pairs.begin(), pairs.end());
  pair_gap_.assign(pairs_.size(), std::numeric_limits<double>::infinity());

  // Block rows present in each block column, sorted.
  std::vector<std::vector<int>> rows_of_column(particles);
  for (int p = 0; p < particles; ++p) rows_of_column[p].push_back(p);
  for (const auto& pr : pairs_) {
    rows_of_column[pr.j].push_back(pr.i);
    rows_of_column[pr.i].push_back(pr.j);
  }
  for (auto& rows : rows_of_column) std::sort(rows.begin(), rows.end());

  block_rows_start_.assign(static_cast<std::size_t>(particles) + 1, 0);
  block_rows_.clear();
  for (int column_block = 0; column_block < particles; ++column_block) {
    const auto& rows = rows_of_column[column_block];
    block_rows_.insert(block_rows_.end(), rows.begin(), rows.end());
    block_rows_start_[static_cast<std::size_t>(column_block) + 1] = static_cast<int>(block_rows_.size());
  }
  block_values_.assign(36 * block_rows_.size(), 0.0);

  // The index of block (row_block, column_block) in block_rows_ order.
  auto block_index = [&](int row_block, int column_block) {
    const auto& rows = rows_of_column[column_block];
    const auto it = std::lower_bound(rows.begin(), rows.end(), row_block);
    return block_rows_start_[static_cast<std::size_t>(column_block)] + static_cast<int>(it - rows.begin());
  };
  diagonal_block_.resize(particles);
  for (int p = 0; p < particles; ++p) diagonal_block_[p] = block_index(p, p);
  pair_block_ij_.resize(pairs_.size());
  pair_block_ji_.resize(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    pair_block_ij_[k] = block_index(pairs_[k].i, pairs_[k].j);
    pair_block_ji_[k] = block_index(pairs_[k].j, pairs_[k].i);
  }

  // The compressed-column copy for the direct solvers: same pattern, scalar entries.
  const int dim = 6 * particles;
  const std::int64_t nnz = 36 * static_cast<std::int64_t>(block_rows_.size());
  csc_ = SparseMatrix(dim, dim);
  csc_.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* outer = csc_.outerIndexPtr();
  int* inner = csc_.innerIndexPtr();
  int position = 0;
  for (int column_block = 0; column_block < particles; ++column_block) {
    const auto& rows = rows_of_column[column_block];
    for (int c = 0; c < 6; ++c) {
      outer[6 * column_block + c] = position;
      for (int row_block : rows)
        for (int r = 0; r < 6; ++r) inner[position++] = 6 * row_block + r;
    }
  }
  outer[dim] = position;
  ++pattern_version_;
}

const SparseMatrix& ResistanceMatrix::matrix() const {
  const int* outer = csc_.outerIndexPtr();
  double* values = csc_.valuePtr();
  for (int column_block = 0; column_block < particles_; ++column_block) {
    const int first = block_rows_start_[static_cast<std::size_t>(column_block)];
    const int blocks = block_rows_start_[static_cast<std::size_t>(column_block) + 1] - first;
    for (int c = 0; c < 6; ++c) {
      double* column = values + outer[6 * column_block + c];
      for (int b = 0; b < blocks; ++b)
        for (int r = 0; r < 6; ++r) column[6 * b + r] = block_values_[36 * static_cast<std::size_t>(first + b) + 6 * r + c];
    }
  }
  return csc_;
}

void ResistanceMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
#pragma omp parallel
  multiply_in_team(x, y);
}

void ResistanceMatrix::multiply_in_team(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const double* xv = x.data();
  double* yv = y.data();
#pragma omp for schedule(static)
  for (int column_block = 0; column_block < particles_; ++column_block) {
    const int first = block_rows_start_[static_cast<std::size_t>(column_block)];
    const int blocks = block_rows_start_[static_cast<std::size_t>(column_block) + 1] - first;
    const int* rows = block_rows_.data() + first;
    const double* entries = block_values_.data() + 36 * static_cast<std::size_t>(first);
    // (A x)_J = Σ_I A_IJᵀ x_I (A is symmetric), and A_IJ is stored row by row, so A_IJᵀ x_I
    // is six scaled copies of contiguous rows, read in one stream along the block column; two
    // accumulators (even and odd rows) so that the additions of a block do not wait on each
    // other. The zero blocks of pairs beyond h_c are read too: skipping them (a quarter of the
    // blocks) was slower, 1.5× at N = 859 and more at N = 4000, where the gaps in the stream
    // defeat the prefetcher (PERFORMANCE.md).
    using Row = Eigen::Map<const Vec6>;
    Vec6 even = Vec6::Zero(), odd = Vec6::Zero();
    for (int b = 0; b < blocks; ++b, entries += 36) {
      const double* xb = xv + 6 * rows[b];
      even += (xb[0] * Row(entries) + xb[2] * Row(entries + 12)) + xb[4] * Row(entries + 24);
      odd += (xb[1] * Row(entries + 6) + xb[3] * Row(entries + 18)) + xb[5] * Row(entries + 30);
    }
    Eigen::Map<Vec6>(yv + 6 * column_block) = even + odd;
  }
}

void ResistanceMatrix::reset_to_drag() {
  std::fill(block_values_.begin(), block_values_.end(), 0.0);
  std::fill(pair_gap_.begin(), pair_gap_.end(), std::numeric_limits<double>::infinity());
  for (int p = 0; p < particles_; ++p) put_drag(p);
}

void ResistanceMatrix::reset_block_column_to_drag(int p) {
  const auto first = 36 * static_cast<std::size_t>(block_rows_start_[static_cast<std::size_t>(p)]);
  const auto last = 36 * static_cast<std::size_t>(block_rows_start_[static_cast<std::size_t>(p) + 1]);
  std::fill(block_values_.begin() + static_cast<std::ptrdiff_t>(first), block_values_.begin() + static_cast<std::ptrdiff_t>(last), 0.0);
  put_drag(p);
}

void ResistanceMatrix::put_drag(int p) {
  double* d = block_values_.data() + 36 * static_cast<std::size_t>(diagonal_block_[p]);
  for (int c = 0; c < 6; ++c) d[7 * c] = (c < 3) ? 1.0 : 4.0 / 3.0;
}

void ResistanceMatrix::add_block(int block, const Mat6& values) {
  // Stored row by row: the column-major map of the stored 36 values is the block's transpose.
  Eigen::Map<Mat6>(block_values_.data() + 36 * static_cast<std::size_t>(block)) += values.transpose();
}

Mat6 ResistanceMatrix::block_at(int block) const {
  return Eigen::Map<const Mat6>(block_values_.data() + 36 * static_cast<std::size_t>(block)).transpose();
}

Mat6 ResistanceMatrix::diagonal_block(int p) const { return block_at(diagonal_block_[p]); }

Mat6 ResistanceMatrix::lower_pair_block(std::size_t k) const { return block_at(pair_block_ji_[k]); }

void ResistanceMatrix::add_pair(std::size_t k, const Mat6& aa, const Mat6& ab, const Mat6& ba,
                                const Mat6& bb, double gap) {
  const auto& pr = pairs_[k];
  pair_gap_[k] = gap;
  add_block(diagonal_block_[pr.i], aa);
  add_block(pair_block_ij_[k], ab);
  add_block(pair_block_ji_[k], ba);
  add_block(diagonal_block_[pr.j], bb);
}

}  // namespace lubdyn::mobility
