#pragma once
// Preconditioner for CG on the resistance matrix A = D + Σ R_αβ (docs/model.md §2): the exact
// Cholesky factor of
//     P = block-diagonal of A  +  the off-diagonal blocks of the nearly touching pairs.
// The ill-conditioning of A comes from the 1/h squeeze terms of pairs at small gaps h (λ_max
// ≈ 1/(2h) against λ_min ≥ 1 from the drag); P keeps exactly those couplings, so P⁻¹A has a
// spread of eigenvalues set by the weak (h ≳ coupling_gap, log(1/h)-sized) couplings alone.
// P is SPD: each pair's 12×12 block is positive semi-definite, and so is its block diagonal.
//
// The coupled pairs form a sparse graph (a few per particle), but at φ = 0.45 it percolates
// and its factor fills in like a 3D mesh: cheap at N ≈ 1000, dominant by N = 4000
// (docs/performance.md). With subdomain_size > 0 the particles are split into subdomains of about
// that many (subdomain_partition.hpp), each extended by the particles coupled to it, and P⁻¹
// is replaced by the additive Schwarz sum Σ_s R_sᵀ P_s⁻¹ R_s over the principal submatrices
// P_s of P on the extended subdomains: every coupled pair lies whole in some P_s, the factor
// of the block-diagonal diag(P_s) grows linearly with N, and the sum is SPD (each term is PSD
// and the cores cover every particle). CG pays with more iterations (no coarse space).
//
// With schwarz = multiplicative, P⁻¹ is instead replaced by one symmetric multiplicative
// Schwarz sweep: starting from z = 0 and the residual ρ = r, each subdomain in turn solves
// P_s δ = R_s ρ, adds R_sᵀ δ to z and updates ρ ← ρ − P R_sᵀ δ (zero on its own particles,
// the blocks of its cut couplings on their partners outside), forward over the subdomains and
// back. It is SPD, and with exact subdomain solves its eigenvalues against P lie in (0, 1],
// so it loses the additive sum's top end (λ_max ≈ the number of subdomains a particle
// belongs to): κ(P⁻¹A) = 7.0–7.7 at N = 250–4000 as for one factor, against 20–38.5
// additive, for twice the subdomain solves per application (docs/performance.md,
// "Subdomains"). The subdomains are coloured so that no two of one
// colour share a particle or a cut coupling's partner; the sweep runs colour by colour (in
// parallel within a colour), so its result is that of one fixed order whatever the thread
// count.
//
// Subdomain factors (several subdomains) are simplicial and ordered block by block, so that
// their triangular solves run on 6×6 blocks (block_triangular_solve.hpp); one factor for the
// whole box stays supernodal and is solved by CHOLMOD.
//
// The symbolic analysis (AMD) is redone only when a pair outside P's pattern closes below
// coupling_gap or the neighbour pattern of A changes; the pattern keeps pairs up to
// 2 × coupling_gap (hysteresis), their blocks entering with their current values. The CG
// solver refactors P only every few tens of steps (cg_solver.cpp).
#include <cholmod.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "block_triangular_solve.hpp"
#include "cholmod_solve_workspace.hpp"
#include "team_barrier.hpp"
#include "team_work_ranges.hpp"
#include "lubdyn/mobility/mobility_solver.hpp"
#include "lubdyn/mobility/resistance_matrix.hpp"

namespace lubdyn::mobility {

class NearContactPreconditioner {
 public:
  NearContactPreconditioner(double coupling_gap, int subdomain_size,
                            SchwarzSweep schwarz = SchwarzSweep::additive);
  ~NearContactPreconditioner();
  NearContactPreconditioner(const NearContactPreconditioner&) = delete;
  NearContactPreconditioner& operator=(const NearContactPreconditioner&) = delete;

  /// Refactor P from the current values of A (re-analysing first if its pattern is stale).
  void update(const ResistanceMatrix& a);
  /// True when P cannot be used for A: no factor yet, A's pattern changed, or a pair outside
  /// P's pattern has closed below the coupling gap. Otherwise an older factor of P is still
  /// an SPD preconditioner for A, only a less exact one.
  bool pattern_is_stale(const ResistanceMatrix& a) const;
  /// Drop the pattern and the factors: the next update() starts from scratch.
  void reset() { release(); }
  /// z = P⁻¹ r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);
  /// The same, called by every thread of an enclosing parallel region, z sized by the caller:
  /// the subdomain solves (each gathering its own R_s r) and the sum of the copies are `omp
  /// for` loops, each closed by its barrier (a single factor is solved by one thread); the
  /// multiplicative sweep is one `omp for` over each colour's subdomains per pass. Throws nothing; false,
  /// in every thread, when a triangular solve failed since the last clear_failure().
  bool apply_in_team(const Eigen::VectorXd& r, Eigen::VectorXd& z);
  /// The additive sum in two parts, for a caller that fuses the second into a loop of its own
  /// (cg_solver.cpp: into the dot product r·z, one barrier fewer): solve the subdomains (each
  /// thread a run of them, then what its neighbours have left of theirs, then a barrier;
  /// false as apply_in_team), then z's rows [first, last) as the
  /// sums of their copies, by any thread, once the solves are done. Only when sums_copies().
  bool solve_subdomains_in_team(const Eigen::VectorXd& r);
  void sum_copies(int first_row, int last_row, double* z) const;
  bool sums_copies() const { return schwarz_ == SchwarzSweep::additive && !identity_copies_ && !subdomains_.empty(); }
  void clear_failure() { failed_subdomain_ = -1; }
  /// Throw the SolveError for a failed apply_in_team (with CHOLMOD's status); nothing otherwise.
  void throw_if_failed() const;
  /// Number of subdomains (1 with subdomain_size 0) of the current pattern; 0 before update().
  int subdomains() const { return static_cast<int>(subdomains_.size()); }
  /// Subdomains whose factor is solved as 6×6 blocks (block_triangular_solve.hpp), the others
  /// by CHOLMOD: all of them when there are several, none with one factor (supernodal).
  int block_solved_subdomains() const;
  /// Multiplicative sweep: its colours in sweep order, each the subdomain indices (ascending)
  /// solved in parallel; empty for the additive sum or one subdomain.
  std::vector<std::vector<int>> sweep_colours() const;
  /// Whether apply() shares its work over the OpenMP threads: more than one subdomain and more
  /// than one thread (one factor stays on the calling thread), and for the multiplicative
  /// sweep colours of two subdomains or more on average. Callers that open their own team around
  /// apply_in_team follow the same rule.
  bool shares_over_threads() const;

 private:
  // A coupled pair of A inside one subdomain, as the block (high, low) of P_s, in copy indices
  // local to the subdomain.
  struct CopyPair {
    int low, high;           // low < high
    std::size_t pair;        // pair index of A
    bool transposed;         // the copy of particle i is `high`
    int slot = 0;            // rank of `high` among column block low's partners
  };
  // A coupled pair cut by a subdomain's boundary: its copy `copy` (local) of one particle,
  // and the other particle, outside; `block` = P's block (rows outside, columns copy), set
  // with P's values at each update() (multiplicative sweep only).
  struct CutCoupling {
    int copy;
    int outside;
    std::size_t pair;
    bool transposed;         // the copy is of particle j > i: block = lower_pair_blockᵀ
    Mat6 block = Mat6::Zero();
  };
  // One extended subdomain: its blocks are the copies [first_copy, first_copy + copies) of
  // the concatenated copy vector; P_s, its factor and the CHOLMOD state that owns them.
  struct Subdomain {
    Subdomain();
    ~Subdomain();
    Subdomain(const Subdomain&) = delete;
    Subdomain& operator=(const Subdomain&) = delete;
    bool analyse();                 // P_s's pattern from `pairs`, then cholmod_analyze; false: out of memory
    void fill_values(const ResistanceMatrix& a, const int* copy_particle);
    bool factorize();               // false: P_s is not positive definite
    /// x = P_s⁻¹ b (local copy order), with the block solve when the factor has one.
    bool solve(const double* b, double* x) noexcept;
    int first_copy = 0, copies = 0;
    std::vector<CopyPair> pairs;
    std::vector<CutCoupling> cuts;
    cholmod_common common{};
    cholmod_sparse* p = nullptr;    // lower triangle of P_s (stype = −1)
    cholmod_factor* factor = nullptr;
    CholmodSolveWorkspace workspace;
    // Simplicial subdomain factors: ordered block by block (AMD on the copies' graph), and
    // solved as 6×6 blocks (block_triangular_solve.hpp).
    bool block_ordering = false;
    BlockTriangularSolve blocks;
    std::vector<double> block_work;
  };

  void build_pattern(const ResistanceMatrix& a);
  void build_subdomain_copies(const ResistanceMatrix& a);
  void colour_subdomains();
  bool apply_multiplicative_in_team(const Eigen::VectorXd& r, Eigen::VectorXd& z);
  void solve_on_residual(int s, Eigen::VectorXd& z);  // one step of the multiplicative sweep
  void release();

  double coupling_gap_;
  int subdomain_size_;                 // 0: one subdomain
  SchwarzSweep schwarz_;
  std::vector<std::unique_ptr<Subdomain>> subdomains_;
  std::vector<int> schedule_;          // subdomain indices, largest first (dynamic schedule)
  std::vector<int> by_position_;       // additive: subdomain indices by the mean block row of their copies
  TeamWorkRanges solve_runs_;          // shares out the additive solves (solve_subdomains_in_team)
  TeamBarrier solve_barrier_;          // closes them
  std::vector<std::size_t> coupled_;   // pair indices of A in P's pattern
  std::vector<char> in_pattern_;       // per pair of A
  std::vector<int> copy_particle_;     // per copy (block of some P_s): its particle's row of A
  std::vector<int> copies_start_;      // CSR over particles: its copies, ascending
  std::vector<int> copies_of_particle_;
  bool identity_copies_ = true;        // copy e is particle e (no gather/scatter needed)
  Eigen::VectorXd copy_rhs_, copy_solution_;
  std::vector<int> sweep_;             // multiplicative: subdomains ordered by colour, then index
  std::vector<int> colour_start_;      // CSR over colours into sweep_
  Eigen::VectorXd sweep_residual_;     // multiplicative: ρ
  int failed_subdomain_ = -1;          // highest subdomain whose solve failed in apply_in_team
  std::int64_t pattern_version_ = -1;
};

}  // namespace lubdyn::mobility
