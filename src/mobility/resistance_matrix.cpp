#include "lubdyn/mobility/resistance_matrix.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace lubdyn::mobility {
namespace {

using RowMajorMat6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;

// The two products of a block stored row by row. Entry r of either is summed as
// ((m_r0 v_0 + m_r2 v_2) + m_r4 v_4) + ((m_r1 v_1 + m_r3 v_3) + m_r5 v_5), with m the block
// applied, so that B v from B's storage (block_times) and (Bᵀ)ᵀ v from the storage of Bᵀ
// (block_transposed_times) have the same bits: the layouts and the loops of multiply() then
// agree bit for bit. (A build that lets the compiler fuse multiplications and additions,
// e.g. -march=native, may break that; Threads.* in test_restart.cpp would show it.)

/// B v: six dot products, their even and odd columns side by side in one SIMD register.
inline Vec6 block_times(const double* b, const double* v) {
  using Pair = Eigen::Map<const Eigen::Vector2d>;
  const Pair v01(v), v23(v + 2), v45(v + 4);
  Vec6 out;
  for (int r = 0; r < 6; ++r, b += 6) {
    const Eigen::Vector2d s = (Pair(b).cwiseProduct(v01) + Pair(b + 2).cwiseProduct(v23)) + Pair(b + 4).cwiseProduct(v45);
    out[r] = s[0] + s[1];
  }
  return out;
}

/// Bᵀ v: six scaled copies of the block's contiguous rows, in two chains (even, odd rows).
inline Vec6 block_transposed_times(const double* b, const double* v) {
  using Row = Eigen::Map<const Vec6>;
  const Vec6 even = (v[0] * Row(b) + v[2] * Row(b + 12)) + v[4] * Row(b + 24);
  const Vec6 odd = (v[1] * Row(b + 6) + v[3] * Row(b + 18)) + v[5] * Row(b + 30);
  return even + odd;
}

void add_row_major(double* stored, const Mat6& values) { Eigen::Map<RowMajorMat6>(stored) += values; }

Mat6 read_row_major(const double* stored) { return Eigen::Map<const RowMajorMat6>(stored); }

/// The Stokes drag of a sphere of radius a: a I for translation, (4/3)a³ I for rotation
/// (docs/model.md §2 and §12; a = 1 gives exactly 1 and 4/3).
void put_drag(double* stored, double radius) {
  std::fill(stored, stored + 36, 0.0);
  const double translation = radius, rotation = 4.0 / 3.0 * (radius * radius * radius);
  for (int c = 0; c < 6; ++c) stored[7 * c] = (c < 3) ? translation : rotation;
}

}  // namespace

void ResistanceMatrix::set_pattern(int particles, std::span<const geometry::NeighbourPair> pairs, MatrixLayout layout,
                                   std::span<const int> order) {
  layout_ = layout;
  particles_ = particles;
  const auto n = static_cast<std::size_t>(particles);
  if (!order.empty() && order.size() != n)
    throw std::invalid_argument("ResistanceMatrix: the numbering has " + std::to_string(order.size()) +
                                " entries for " + std::to_string(particles) + " particles");
  if (!radii_.empty() && radii_.size() != n)
    throw std::invalid_argument("ResistanceMatrix: " + std::to_string(radii_.size()) + " radii for " +
                                std::to_string(particles) + " particles");
  order_.resize(n);
  position_.assign(n, -1);
  for (std::size_t s = 0; s < n; ++s) {
    const int p = order.empty() ? static_cast<int>(s) : order[s];
    if (p < 0 || p >= particles || position_[static_cast<std::size_t>(p)] >= 0)
      throw std::invalid_argument("ResistanceMatrix: the numbering is not a permutation of the particles");
    order_[s] = p;
    position_[static_cast<std::size_t>(p)] = static_cast<int>(s);
  }
  pairs_.resize(pairs.size());
  swapped_.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const int s = position(pairs[k].i), t = position(pairs[k].j);
    swapped_[k] = s > t;
    pairs_[k] = {std::min(s, t), std::max(s, t)};
  }
  // Stored, and summed by the product, in (s, t) order: the sums of multiply() then agree
  // across the layouts and thread counts whatever the order of the model's pairs.
  storage_order_.resize(pairs_.size());
  std::iota(storage_order_.begin(), storage_order_.end(), std::size_t{0});
  std::stable_sort(storage_order_.begin(), storage_order_.end(), [this](std::size_t a, std::size_t b) {
    return pairs_[a].i != pairs_[b].i ? pairs_[a].i < pairs_[b].i : pairs_[a].j < pairs_[b].j;
  });
  pair_gap_.assign(pairs_.size(), std::numeric_limits<double>::infinity());
  alpha_pairs_ = geometry::pairs_by_particle(particles, pairs_, geometry::PairEnd::i, storage_order_);
  beta_pairs_ = geometry::pairs_by_particle(particles, pairs_, geometry::PairEnd::j, storage_order_);
  diagonal_block_.resize(static_cast<std::size_t>(particles));
  upper_block_.resize(pairs_.size());
  lower_block_.assign(pairs_.size(), -1);
  column_start_.clear();
  column_rows_.clear();
  if (layout == MatrixLayout::upper) {
    for (int p = 0; p < particles; ++p) diagonal_block_[static_cast<std::size_t>(p)] = p;
    // Pair blocks in storage order, which is also the order of alpha_pairs_.pair: the
    // pairwise product streams them by its position q in that list.
    for (std::size_t q = 0; q < pairs_.size(); ++q) upper_block_[storage_order_[q]] = particles + static_cast<int>(q);
    values_.assign(36 * (static_cast<std::size_t>(particles) + pairs_.size()), 0.0);
  } else {
    // Block column p: the pairs p is j of (rows i < p), its diagonal, the pairs p is i of
    // (rows j > p): ascending rows, since the lists follow the storage order.
    column_start_.assign(static_cast<std::size_t>(particles) + 1, 0);
    for (int p = 0; p < particles; ++p) {
      const auto put = [&](int row) { column_rows_.push_back(row); return static_cast<int>(column_rows_.size()) - 1; };
      for (std::size_t k : beta_pairs_.of(p)) upper_block_[k] = put(pairs_[k].i);
      diagonal_block_[static_cast<std::size_t>(p)] = put(p);
      for (std::size_t k : alpha_pairs_.of(p)) lower_block_[k] = put(pairs_[k].j);
      column_start_[static_cast<std::size_t>(p) + 1] = static_cast<int>(column_rows_.size());
    }
    values_.assign(36 * column_rows_.size(), 0.0);
  }
  csc_built_ = false;
  csc_ = SparseMatrix();
  csc_blocks_.clear();
  ++pattern_version_;
}

void ResistanceMatrix::to_rows(const Eigen::VectorXd& by_particle, Eigen::VectorXd& by_row) const {
  by_row.resize(by_particle.size());
  for (std::size_t s = 0; s < order_.size(); ++s)
    by_row.segment<6>(6 * static_cast<Eigen::Index>(s)) = by_particle.segment<6>(6 * order_[s]);
}

void ResistanceMatrix::to_particles(const Eigen::VectorXd& by_row, Eigen::VectorXd& by_particle) const {
  for (std::size_t s = 0; s < order_.size(); ++s)
    by_particle.segment<6>(6 * order_[s]) = by_row.segment<6>(6 * static_cast<Eigen::Index>(s));
}

void ResistanceMatrix::build_csc_pattern() const {
  // Block rows of each block column, sorted, with the stored block each copies.
  struct Entry {
    int row_block;
    CscBlock source;
  };
  std::vector<std::vector<Entry>> column(static_cast<std::size_t>(particles_));
  for (int p = 0; p < particles_; ++p) column[static_cast<std::size_t>(p)].push_back({p, {diagonal_block_[static_cast<std::size_t>(p)], false}});
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const auto& pr = pairs_[k];
    column[static_cast<std::size_t>(pr.j)].push_back({pr.i, {upper_block_[k], false}});
    column[static_cast<std::size_t>(pr.i)].push_back(
        {pr.j, lower_block_[k] >= 0 ? CscBlock{lower_block_[k], false} : CscBlock{upper_block_[k], true}});
  }
  const int dim = 6 * particles_;
  csc_ = SparseMatrix(dim, dim);
  csc_.resizeNonZeros(static_cast<Eigen::Index>(36 * (static_cast<std::size_t>(particles_) + 2 * pairs_.size())));
  csc_blocks_.clear();
  csc_blocks_.reserve(static_cast<std::size_t>(particles_) + 2 * pairs_.size());
  int* outer = csc_.outerIndexPtr();
  int* inner = csc_.innerIndexPtr();
  int position = 0;
  for (int column_block = 0; column_block < particles_; ++column_block) {
    auto& rows = column[static_cast<std::size_t>(column_block)];
    std::sort(rows.begin(), rows.end(), [](const Entry& a, const Entry& b) { return a.row_block < b.row_block; });
    for (const auto& e : rows) csc_blocks_.push_back(e.source);
    for (int c = 0; c < 6; ++c) {
      outer[6 * column_block + c] = position;
      for (const auto& e : rows)
        for (int r = 0; r < 6; ++r) inner[position++] = 6 * e.row_block + r;
    }
  }
  outer[dim] = position;
  csc_built_ = true;
}

const SparseMatrix& ResistanceMatrix::matrix() const {
  if (!csc_built_) build_csc_pattern();
  const int* outer = csc_.outerIndexPtr();
  double* values = csc_.valuePtr();
  std::size_t first = 0;  // the block column's first entry in csc_blocks_
  for (int column_block = 0; column_block < particles_; ++column_block) {
    const std::size_t blocks = static_cast<std::size_t>(outer[6 * column_block + 1] - outer[6 * column_block]) / 6;
    for (int c = 0; c < 6; ++c) {
      double* column = values + outer[6 * column_block + c];
      for (std::size_t b = 0; b < blocks; ++b) {
        const CscBlock& s = csc_blocks_[first + b];
        const double* stored = block(s.stored);
        // Entry (r, c) of the block: stored[6r + c], or stored[6c + r] for the transpose.
        for (int r = 0; r < 6; ++r) column[6 * b + r] = s.transposed ? stored[6 * c + r] : stored[6 * r + c];
      }
    }
    first += blocks;
  }
  return csc_;
}

void ResistanceMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
#pragma omp parallel
  multiply_in_team(x, y);
}

void ResistanceMatrix::multiply_pairwise(const double* x, double* y) const {
  // Each pair block is read once, in storage order. Row block p has received its terms from
  // the pairs it is j of when its turn comes (those have i < p), then adds its diagonal and
  // the pairs it is i of, and hands each of those its term for the other particle.
  std::fill(y, y + 6 * static_cast<std::size_t>(particles_), 0.0);
  const int* alpha_start = alpha_pairs_.start.data();
  const std::size_t* alpha_pair = alpha_pairs_.pair.data();
  const double* pair_blocks = block(particles_);  // the upper layout: pair k's block is particles_ + k
  for (int p = 0; p < particles_; ++p) {
    const double* xp = x + 6 * p;
    // Row block p in a register over its turn: no other pair writes it meanwhile (j > p).
    Vec6 yp = Eigen::Map<const Vec6>(y + 6 * p);
    yp += block_transposed_times(block(diagonal_block_[static_cast<std::size_t>(p)]), xp);
    for (int q = alpha_start[p]; q < alpha_start[p + 1]; ++q) {
      const std::size_t k = alpha_pair[q];
      const int j = pairs_[k].j;
      const double* bk = pair_blocks + 36 * static_cast<std::size_t>(q);  // = block(upper_block_[k])
      yp += block_times(bk, x + 6 * j);
      Eigen::Map<Vec6>(y + 6 * j) += block_transposed_times(bk, xp);
    }
    Eigen::Map<Vec6>(y + 6 * p) = yp;
  }
}

void ResistanceMatrix::multiply_in_team(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  if (layout_ == MatrixLayout::upper && omp_get_num_threads() == 1) {
    multiply_pairwise(x.data(), y.data());
    return;
  }
#pragma omp for schedule(static)
  for (int p = 0; p < particles_; ++p) multiply_rows(x.data(), y.data(), p, p + 1);
}

void ResistanceMatrix::multiply_rows(const double* x, double* y, int first_row, int last_row) const {
  if (layout_ == MatrixLayout::full) {
    // Each row block from its block column, read in one stream: A_Ipᵀ x_I in row order.
    for (int p = first_row; p < last_row; ++p) {
      const int first = column_start_[static_cast<std::size_t>(p)], last = column_start_[static_cast<std::size_t>(p) + 1];
      Vec6 sum = Vec6::Zero();
      for (int b = first; b < last; ++b) sum += block_transposed_times(block(b), x + 6 * column_rows_[static_cast<std::size_t>(b)]);
      Eigen::Map<Vec6>(y + 6 * p) = sum;
    }
    return;
  }
  // Upper layout: the same terms in the same order as multiply_pairwise, each pair block
  // read by both its particles.
  for (int p = first_row; p < last_row; ++p) {
    Vec6 sum = Vec6::Zero();
    for (std::size_t k : beta_pairs_.of(p)) sum += block_transposed_times(block(upper_block_[k]), x + 6 * pairs_[k].i);
    sum += block_transposed_times(block(diagonal_block_[static_cast<std::size_t>(p)]), x + 6 * p);
    for (std::size_t k : alpha_pairs_.of(p)) sum += block_times(block(upper_block_[k]), x + 6 * pairs_[k].j);
    Eigen::Map<Vec6>(y + 6 * p) = sum;
  }
}

void ResistanceMatrix::reset_to_drag() {
  std::fill(values_.begin(), values_.end(), 0.0);
  std::fill(pair_gap_.begin(), pair_gap_.end(), std::numeric_limits<double>::infinity());
  for (int s = 0; s < particles_; ++s) reset_diagonal_at(s);
}

void ResistanceMatrix::reset_diagonal_at(int s) {
  const double radius = radii_.empty() ? 1.0 : radii_[static_cast<std::size_t>(order_[static_cast<std::size_t>(s)])];
  put_drag(block(diagonal_block_[static_cast<std::size_t>(s)]), radius);
}

void ResistanceMatrix::set_radii(std::span<const double> radii) {
  if (!radii.empty() && particles_ > 0 && radii.size() != static_cast<std::size_t>(particles_))
    throw std::invalid_argument("ResistanceMatrix: " + std::to_string(radii.size()) + " radii for " +
                                std::to_string(particles_) + " particles");
  radii_.assign(radii.begin(), radii.end());
}

void ResistanceMatrix::add_diagonal_at(int s, const Mat6& values) {
  add_row_major(block(diagonal_block_[static_cast<std::size_t>(s)]), values);
}

void ResistanceMatrix::reset_diagonal_to_drag(int p) { reset_diagonal_at(position(p)); }

void ResistanceMatrix::clear_pair(std::size_t k) {
  std::fill_n(block(upper_block_[k]), 36, 0.0);
  if (lower_block_[k] >= 0) std::fill_n(block(lower_block_[k]), 36, 0.0);
  pair_gap_[k] = std::numeric_limits<double>::infinity();
}

void ResistanceMatrix::reset_block_column_to_drag(int p) {
  const int s = position(p);
  if (layout_ == MatrixLayout::full) {
    std::fill(block(column_start_[static_cast<std::size_t>(s)]), block(column_start_[static_cast<std::size_t>(s) + 1]), 0.0);
  } else {
    for (std::size_t k : beta_pairs_.of(s)) std::fill_n(block(upper_block_[k]), 36, 0.0);
  }
  reset_diagonal_at(s);
}

void ResistanceMatrix::add_diagonal(int p, const Mat6& values) { add_diagonal_at(position(p), values); }

void ResistanceMatrix::add_pair_block_in_column(std::size_t k, int p, const Mat6& values) {
  // Column position(p): the block above the diagonal when p holds the pair's larger row.
  if (position(p) == pairs_[k].j) add_row_major(block(upper_block_[k]), values);
  else if (lower_block_[k] >= 0) add_row_major(block(lower_block_[k]), values);
}

Mat6 ResistanceMatrix::diagonal_block(int s) const { return read_row_major(block(diagonal_block_[static_cast<std::size_t>(s)])); }

Mat6 ResistanceMatrix::lower_pair_block(std::size_t k) const {
  if (lower_block_[k] >= 0) return read_row_major(block(lower_block_[k]));
  return read_row_major(block(upper_block_[k])).transpose();
}

void ResistanceMatrix::add_pair(std::size_t k, const Mat6& aa, const Mat6& ab, const Mat6& bb, double gap) {
  // In A's numbering the pair is (s, t) = (i, j), or (j, i) when swapped: then the block
  // above the diagonal, (s, t), is (j, i) = abᵀ.
  const auto& pr = pairs_[k];
  const bool swapped = swapped_[k] != 0;
  pair_gap_[k] = gap;
  add_diagonal_at(pr.i, swapped ? bb : aa);
  if (swapped) {
    add_row_major(block(upper_block_[k]), ab.transpose());
    if (lower_block_[k] >= 0) add_row_major(block(lower_block_[k]), ab);
  } else {
    add_row_major(block(upper_block_[k]), ab);
    if (lower_block_[k] >= 0) add_row_major(block(lower_block_[k]), ab.transpose());
  }
  add_diagonal_at(pr.j, swapped ? aa : bb);
}

}  // namespace lubdyn::mobility
