#pragma once
// The 6N×6N resistance matrix D + Σ R_αβ of MODEL.md §2 on a fixed block sparsity pattern.
//
// The pattern holds a 6×6 block for every particle (drag) and for every neighbour-list pair,
// whether or not the pair is inside the lubrication range at this instant: entries outside
// the range are stored as explicit zeros. The pattern (and with it the solvers' symbolic
// analysis) therefore changes only when the neighbour list is rebuilt, not every time a pair
// crosses h = h_c (PERF.md: LF_DEM spends ~40% of its time re-analysing).
//
// Storage: both triangles, block by block — each 6×6 block's 36 values contiguous, row by
// row, the blocks of a block column in ascending row order — so that the product and the
// assembly read and write whole blocks. matrix() copies the values into the
// compressed-sparse-column form (sorted row indices) that CHOLMOD (viewed as stype = −1,
// which ignores the upper part), KLU and Eigen accept.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/SparseCore>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::mobility {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class ResistanceMatrix {
 public:
  /// Build the block pattern for `particles` spheres and the given pairs (i < j).
  void set_pattern(int particles, std::span<const geometry::NeighbourPair> pairs);

  /// Zero all values and put the Stokes drag on the diagonal: I for translation, (4/3) I for
  /// rotation (MODEL.md §2, eq. 2.4).
  void reset_to_drag();

  /// Add the four blocks of pair `pair_index` (index into the pairs given to set_pattern):
  /// aa → (i,i), ab → (i,j), ba → (j,i), bb → (j,j). `gap` is the surface gap h the blocks
  /// were evaluated at; preconditioners use it to find the strongly coupled pairs.
  void add_pair(std::size_t pair_index, const Mat6& aa, const Mat6& ab, const Mat6& ba,
                const Mat6& bb, double gap);

  /// The same, block column by block column, for an assembly in which each thread writes only
  /// its own particles' columns: zero block column p and put the drag on its diagonal block;
  /// add to the diagonal block (p, p); add to pair k's block in block column p — (j, i) when
  /// p = i, (i, j) when p = j; and set pair k's gap (+∞ outside h_c).
  void reset_block_column_to_drag(int particle);
  void add_diagonal(int particle, const Mat6& block) { add_block(diagonal_block_[particle], block); }
  void add_pair_block_in_column(std::size_t pair_index, int particle, const Mat6& block) {
    add_block(particle == pairs_[pair_index].i ? pair_block_ji_[pair_index] : pair_block_ij_[pair_index], block);
  }
  void set_pair_gap(std::size_t pair_index, double gap) { pair_gap_[pair_index] = gap; }

  /// Pairs of the pattern, in the order given to set_pattern.
  std::span<const geometry::NeighbourPair> pairs() const { return pairs_; }
  /// Gap given to add_pair since the last reset_to_drag (+∞ for a pair outside h_c).
  double pair_gap(std::size_t pair_index) const { return pair_gap_[pair_index]; }
  /// Diagonal block (p, p) and the lower off-diagonal block (j, i) of pair k = (i < j).
  Mat6 diagonal_block(int particle) const;
  Mat6 lower_pair_block(std::size_t pair_index) const;

  /// The values in compressed-sparse-column form, copied from the blocks at each call (a
  /// few tenths of a millisecond at N = 859; for the direct solvers and Eigen's CG, once per
  /// solve). Not to be called by two threads at once.
  const SparseMatrix& matrix() const;
  /// y = A x (y sized by the caller), split over the OpenMP threads. A is symmetric, so the
  /// six rows of particle J come from its block column alone: each thread writes its own
  /// rows, and each sum runs in one fixed order whatever the thread count.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// The same, called by every thread of an enclosing parallel region (an `omp for` with its
  /// closing barrier; outside a parallel region it runs on the calling thread alone).
  void multiply_in_team(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  int particles() const { return particles_; }
  /// Incremented whenever the pattern changes; solvers redo their symbolic analysis then.
  std::int64_t pattern_version() const { return pattern_version_; }

 private:
  void add_block(int block, const Mat6& values);
  Mat6 block_at(int block) const;
  void put_drag(int particle);  // the drag on the diagonal block of a zeroed block column

  int particles_ = 0;
  std::vector<int> block_rows_start_;    // CSR over block columns: their row blocks, ascending
  std::vector<int> block_rows_;
  std::vector<double> block_values_;     // 36 per block, in block_rows_ order
  std::vector<int> diagonal_block_;      // per particle: index of its block (p, p)
  std::vector<int> pair_block_ij_;       // per pair: index of block (i, j), in column block j
  std::vector<int> pair_block_ji_;       // per pair: index of block (j, i), in column block i
  mutable SparseMatrix csc_;             // matrix(): the pattern, values copied per call
  std::vector<geometry::NeighbourPair> pairs_;
  std::vector<double> pair_gap_;
  std::int64_t pattern_version_ = 0;
};

}  // namespace lubdyn::mobility
