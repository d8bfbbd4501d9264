#pragma once
// The 6N×6N resistance matrix D + Σ R_αβ of docs/model.md §2 on a fixed block sparsity pattern.
//
// The pattern holds a 6×6 block for every particle (drag) and for every neighbour-list pair,
// whether or not the pair is inside the lubrication range at this instant: entries outside
// the range are stored as explicit zeros. The pattern (and with it the solvers' symbolic
// analysis) therefore changes only when the neighbour list is rebuilt, not every time a pair
// crosses h = h_c (docs/performance.md: LF_DEM spends ~40% of its time re-analysing).
//
// Storage, block by block (36 values per block, row by row), in one of two layouts:
// - upper (the default): A is symmetric (docs/model.md §2: R_βα = R_αβᵀ), so each pair k = (i, j)
//   keeps one block, (i, j), in pair order after the particles' diagonal blocks. Against both
//   triangles this halves the values the assembly writes and each product streams (12 → 6 MB
//   at N = 4000, where they no longer fit in the caches: docs/performance.md); the product on one
//   thread reads them pair by pair in one stream.
// - full: both triangles, each block column's blocks contiguous in ascending row order, for
//   the product on several threads, where each thread reads its own rows' block columns in
//   one stream (reading the upper layout's blocks from both ends there made a whole
//   two-thread run 1.16–1.18× slower).
//   SuspensionModel picks it when its assembly is shared over threads (N ≥ 256); below that
//   the upper layout's product runs row by row on several threads.
// Both layouts give the same bits (multiply). matrix() copies the values into the compressed-sparse-
// column form of both triangles (sorted row indices) that CHOLMOD (viewed as stype = −1,
// which ignores the upper part), KLU and Eigen accept.
//
// Numbering. A's block rows and columns follow a numbering of the particles given with the
// pattern (`order`: order[s] is the particle at block row s; the particles' own numbering when
// empty), so that spatial neighbours can sit close together in A and in the solvers' vectors
// (geometry/spatial_order.hpp). The assembly calls below take particles and pairs as the
// model numbers them and put their blocks where the numbering says; everything that reads A
// — pairs(), pair_gap, the blocks, matrix(), multiply — and every vector a solver is given,
// is in A's numbering: pairs() lists pair k as (s, t) = its two block rows, s < t, the blocks
// transposed where the numbering swaps the pair's ends. Within each layout the pairs are
// stored sorted by (s, t) (the model's order, for the identity numbering and the neighbour
// list's sorted pairs), which is what makes the product's sums the same in both layouts.
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/SparseCore>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::mobility {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

enum class MatrixLayout { upper, full };

class ResistanceMatrix {
 public:
  /// Build the block pattern for `particles` spheres and the given pairs (i < j, each once),
  /// A numbered by `order` (a permutation of 0 … particles − 1; empty: the identity).
  void set_pattern(int particles, std::span<const geometry::NeighbourPair> pairs,
                   MatrixLayout layout = MatrixLayout::upper, std::span<const int> order = {});
  MatrixLayout layout() const { return layout_; }
  /// Block row of a particle, and the particle at each block row (A's numbering).
  int position(int particle) const { return position_[static_cast<std::size_t>(particle)]; }
  std::span<const int> order() const { return order_; }
  /// A vector of 6 entries per particle copied from the particles' numbering into A's
  /// (by_row sized by the call), and back (by_particle sized by the caller).
  void to_rows(const Eigen::VectorXd& by_particle, Eigen::VectorXd& by_row) const;
  void to_particles(const Eigen::VectorXd& by_row, Eigen::VectorXd& by_particle) const;
  /// The pair indices in storage order, sorted by their block rows (s, t): the order in
  /// which an assembly pair by pair writes A's values in one pass.
  std::span<const std::size_t> pairs_in_storage_order() const { return storage_order_; }
  /// The pairs (row, t) whose first row is `row`, ascending t; those (s, row) whose second
  /// row it is, ascending s (A's numbering, pairs()).
  std::span<const std::size_t> pairs_with_first_row(int row) const { return alpha_pairs_.of(row); }
  std::span<const std::size_t> pairs_with_second_row(int row) const { return beta_pairs_.of(row); }

  /// Zero all values and put the Stokes drag on the diagonal: I for translation, (4/3) I for
  /// rotation (docs/model.md §2, eq. 2.4); a I and (4/3)a³ I for spheres of radius a (§12).
  void reset_to_drag();
  /// The particles' radii for the drag, by particle (empty: all 1, the default). Kept across
  /// set_pattern; takes effect at the next reset of the diagonal.
  void set_radii(std::span<const double> radii);

  /// Add the blocks of pair `pair_index` (index into the pairs given to set_pattern, whose
  /// particles i < j): aa → (i,i), ab → (i,j) and its transpose → (j,i), bb → (j,j), each
  /// at the particles' block rows. `gap` is the surface gap h the blocks were evaluated at;
  /// preconditioners use it to find the strongly coupled pairs.
  void add_pair(std::size_t pair_index, const Mat6& aa, const Mat6& ab, const Mat6& bb, double gap);

  /// For an assembly that writes each block once, pair by pair in storage order: put the drag
  /// alone on particle p's diagonal block; zero pair k's blocks and set its gap to +∞.
  void reset_diagonal_to_drag(int particle);
  void clear_pair(std::size_t pair_index);

  /// For an assembly in which each thread writes only its own particles' block columns: zero
  /// the stored blocks of particle p's block column (all of them in the full layout; in the
  /// upper, the diagonal and the blocks above it) and put the drag on its diagonal block; add
  /// to p's diagonal block; add `block`, the coupling of pair k's other particle (rows) to p
  /// (columns), as the block in p's column where the layout stores it (the upper layout keeps
  /// only the block above the diagonal, the transpose of the one below); and set pair k's gap
  /// (+∞ outside h_c).
  void reset_block_column_to_drag(int particle);
  void add_diagonal(int particle, const Mat6& block);
  void add_pair_block_in_column(std::size_t pair_index, int particle, const Mat6& block);
  void set_pair_gap(std::size_t pair_index, double gap) { pair_gap_[pair_index] = gap; }

  /// Pairs of the pattern, in the order given to set_pattern, as block rows (s < t) of A.
  std::span<const geometry::NeighbourPair> pairs() const { return pairs_; }
  /// Gap last given by add_pair or set_pair_gap (+∞ after reset_to_drag or clear_pair, and
  /// for a pair outside h_c).
  double pair_gap(std::size_t pair_index) const { return pair_gap_[pair_index]; }
  /// Diagonal block (s, s) of A and the lower off-diagonal block (t, s) of pair k = (s, t),
  /// in A's numbering.
  Mat6 diagonal_block(int row) const;
  Mat6 lower_pair_block(std::size_t pair_index) const;

  /// The values in compressed-sparse-column form, both triangles, copied from the blocks at
  /// each call (a few tenths of a millisecond at N = 859; for the direct solvers and Eigen's
  /// CG, once per solve; the pattern is built at the first call after set_pattern, so that a
  /// run that never calls it does not hold it). Not to be called by two threads at once.
  const SparseMatrix& matrix() const;
  /// y = A x (y sized by the caller, not aliasing x), split over the OpenMP threads. Row
  /// block p is the sum, from zero, of one term per block of block column p in ascending row
  /// order (A_Ipᵀ x_I: the pairs p is j of, the diagonal, the pairs p is i of), added in that
  /// order in every layout and on any thread count: on one thread in the upper layout pair by
  /// pair (each block read once and its two terms added to both rows), otherwise row by row.
  /// Each term is computed so that it has the same bits whether read from a block or from its
  /// transpose (resistance_matrix.cpp), and the pairs are stored sorted by (s, t), so the
  /// product has the same bits in both layouts and on any thread count (Threads.* in
  /// test_restart.cpp).
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// The same, called by every thread of an enclosing parallel region (an `omp for` with its
  /// closing barrier; outside a parallel region it runs on the calling thread alone).
  void multiply_in_team(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// Row blocks [first_row, last_row) of y = A x alone, by any thread, with the bits of
  /// multiply (for a caller that fuses them into a loop of its own: cg_solver.cpp).
  void multiply_rows(const double* x, double* y, int first_row, int last_row) const;
  int particles() const { return particles_; }
  /// Incremented whenever the pattern changes; solvers redo their symbolic analysis then.
  std::int64_t pattern_version() const { return pattern_version_; }

 private:
  void build_csc_pattern() const;
  double* block(int index) { return values_.data() + 36 * static_cast<std::size_t>(index); }
  const double* block(int index) const { return values_.data() + 36 * static_cast<std::size_t>(index); }
  void multiply_pairwise(const double* x, double* y) const;
  void reset_diagonal_at(int row);
  void add_diagonal_at(int row, const Mat6& block);

  MatrixLayout layout_ = MatrixLayout::upper;
  int particles_ = 0;
  std::vector<double> values_;         // 36 per stored block
  std::vector<int> diagonal_block_;    // per particle: index of its block (p, p)
  std::vector<int> upper_block_;       // per pair: index of block (i, j)
  std::vector<int> lower_block_;       // per pair: index of block (j, i); −1 in the upper layout
  std::vector<int> column_start_;      // full layout: block column p is blocks [start[p], start[p+1])
  std::vector<int> column_rows_;       //   and their row blocks, ascending
  geometry::PairsByParticle alpha_pairs_, beta_pairs_;  // each block row's pairs (s = p; t = p), by the other row
  std::vector<geometry::NeighbourPair> pairs_;  // in A's numbering, s < t
  std::vector<char> swapped_;                    // per pair: the numbering put the model's j first
  std::vector<std::size_t> storage_order_;       // pair indices sorted by (s, t)
  std::vector<int> order_, position_;            // block row → particle, particle → block row
  std::vector<double> pair_gap_;
  std::vector<double> radii_;  // by particle; empty: all 1
  std::int64_t pattern_version_ = 0;
  // matrix(): the pattern (built on first use) and, for each block in its column order, the
  // index of the stored block it copies and whether it is stored transposed.
  struct CscBlock {
    int stored;
    bool transposed;
  };
  mutable SparseMatrix csc_;
  mutable std::vector<CscBlock> csc_blocks_;
  mutable bool csc_built_ = false;
};

}  // namespace lubdyn::mobility
