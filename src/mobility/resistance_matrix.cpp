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

  const int dim = 6 * particles;
  std::int64_t nnz = 0;
  for (const auto& rows : rows_of_column) nnz += 36 * static_cast<std::int64_t>(rows.size());

  matrix_ = SparseMatrix(dim, dim);
  matrix_.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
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
  block_rows_start_.assign(static_cast<std::size_t>(particles) + 1, 0);
  block_rows_.clear();
  for (int column_block = 0; column_block < particles; ++column_block) {
    const auto& rows = rows_of_column[column_block];
    block_rows_.insert(block_rows_.end(), rows.begin(), rows.end());
    block_rows_start_[static_cast<std::size_t>(column_block) + 1] = static_cast<int>(block_rows_.size());
  }

  auto offset_in_column = [&](int row_block, int column_block) {
    const auto& rows = rows_of_column[column_block];
    const auto it = std::lower_bound(rows.begin(), rows.end(), row_block);
    return 6 * static_cast<int>(it - rows.begin());
  };
  diagonal_offset_.resize(particles);
  for (int p = 0; p < particles; ++p) diagonal_offset_[p] = offset_in_column(p, p);
  pair_offset_ij_.resize(pairs_.size());
  pair_offset_ji_.resize(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    pair_offset_ij_[k] = offset_in_column(pairs_[k].i, pairs_[k].j);
    pair_offset_ji_[k] = offset_in_column(pairs_[k].j, pairs_[k].i);
  }
  ++pattern_version_;
}

void ResistanceMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
#pragma omp parallel
  multiply_in_team(x, y);
}

void ResistanceMatrix::multiply_in_team(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const int* outer = matrix_.outerIndexPtr();
  const double* values = matrix_.valuePtr();
  const double* xv = x.data();
  double* yv = y.data();
#pragma omp for schedule(static)
  for (int column_block = 0; column_block < particles_; ++column_block) {
    const int first = block_rows_start_[static_cast<std::size_t>(column_block)];
    const int blocks = block_rows_start_[static_cast<std::size_t>(column_block) + 1] - first;
    const int* rows = block_rows_.data() + first;
    for (int c = 0; c < 6; ++c) {
      // One pass along the stored column; six partial sums, one per row within a block, so
      // that the additions do not wait on each other; summed in a fixed order at the end.
      const double* column = values + outer[6 * column_block + c];
      double partial[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      for (int b = 0; b < blocks; ++b) {
        const double* xb = xv + 6 * rows[b];
        for (int r = 0; r < 6; ++r) partial[r] += column[6 * b + r] * xb[r];
      }
      yv[6 * column_block + c] = ((partial[0] + partial[1]) + (partial[2] + partial[3])) + (partial[4] + partial[5]);
    }
  }
}

void ResistanceMatrix::reset_to_drag() {
  std::fill_n(matrix_.valuePtr(), matrix_.nonZeros(), 0.0);
  std::fill(pair_gap_.begin(), pair_gap_.end(), std::numeric_limits<double>::infinity());
  const int* outer = matrix_.outerIndexPtr();
  double* values = matrix_.valuePtr();
  for (int p = 0; p < particles_; ++p)
    for (int c = 0; c < 6; ++c)
      values[outer[6 * p + c] + diagonal_offset_[p] + c] = (c < 3) ? 1.0 : 4.0 / 3.0;
}

void ResistanceMatrix::reset_block_column_to_drag(int p) {
  const int* outer = matrix_.outerIndexPtr();
  double* values = matrix_.valuePtr();
  std::fill(values + outer[6 * p], values + outer[6 * p + 6], 0.0);
  for (int c = 0; c < 6; ++c) values[outer[6 * p + c] + diagonal_offset_[p] + c] = (c < 3) ? 1.0 : 4.0 / 3.0;
}

void ResistanceMatrix::add_block(int column_block, int block_offset, const Mat6& block) {
  const int* outer = matrix_.outerIndexPtr();
  double* values = matrix_.valuePtr();
  for (int c = 0; c < 6; ++c) {
    double* column = values + outer[6 * column_block + c] + block_offset;
    for (int r = 0; r < 6; ++r) column[r] += block(r, c);
  }
}

Mat6 ResistanceMatrix::block_at(int column_block, int block_offset) const {
  const int* outer = matrix_.outerIndexPtr();
  const double* values = matrix_.valuePtr();
  Mat6 block;
  for (int c = 0; c < 6; ++c) {
    const double* column = values + outer[6 * column_block + c] + block_offset;
    for (int r = 0; r < 6; ++r) block(r, c) = column[r];
  }
  return block;
}

Mat6 ResistanceMatrix::diagonal_block(int p) const { return block_at(p, diagonal_offset_[p]); }

Mat6 ResistanceMatrix::lower_pair_block(std::size_t k) const {
  return block_at(pairs_[k].i, pair_offset_ji_[k]);
}

void ResistanceMatrix::add_pair(std::size_t k, const Mat6& aa, const Mat6& ab, const Mat6& ba,
                                const Mat6& bb, double gap) {
  const auto& pr = pairs_[k];
  pair_gap_[k] = gap;
  add_block(pr.i, diagonal_offset_[pr.i], aa);
  add_block(pr.j, pair_offset_ij_[k], ab);
  add_block(pr.i, pair_offset_ji_[k], ba);
  add_block(pr.j, diagonal_offset_[pr.j], bb);
}

}  // namespace lubdyn::mobility
