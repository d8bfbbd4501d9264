// The three mobility back-ends solve the same many-body system to the same answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

#include "lubdyn/model/suspension_model.hpp"
#include "mobility/team_barrier.hpp"
#include "mobility/team_work_ranges.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

Eigen::VectorXd disturbance_with(mobility::SolverOptions solver, const std::vector<double>& x,
                                 double l, double strain, std::int64_t* cg_iterations = nullptr) {
  auto params = testing::paper_parameters(2e-3, 0.5);
  params.solver = solver;
  const int n = static_cast<int>(x.size() / 3);
  model::SuspensionModel m(geometry::ShearBox::lees_edwards(l), n, params);
  std::vector<double> v(x.size());
  m.initialize_contacts(strain, x.data());
  m.velocities(strain, x.data(), v.data());
  if (cg_iterations) *cg_iterations = m.counters().cg_iterations;
  return m.disturbance();
}

/// The Stokes drag block of one particle: I for translation, (4/3) I for rotation
/// (docs/model.md eq. 2.4).
Mat6 drag_block() {
  Mat6 drag = Mat6::Zero();
  drag.diagonal() << 1, 1, 1, 4.0 / 3, 4.0 / 3, 4.0 / 3;
  return drag;
}

mobility::SolverOptions near_contact_cg(double tolerance, double coupling_gap, int subdomain_size = 0) {
  mobility::SolverOptions s{mobility::SolverKind::cg, tolerance, 100000};
  s.cg_preconditioner = mobility::CgPreconditioner::near_contact;
  s.coupling_gap = coupling_gap;
  s.subdomain_size = subdomain_size;
  return s;
}

/// N = 95 at φ = 0.4 in a box of 10 after overlap removal, with particle 1 pushed to
/// h = 1e-5 from particle 0 to stress the conditioning.
std::vector<double> stiff_test_system(double l) {
  auto x = simulation::random_sequential_placement(95, l, 0.8, 7).positions;
  simulation::remove_overlaps(x, l, 2 * (2e-3 - 1e-4));
  const Vec3 r0(x[0], x[1], x[2]), r1(x[3], x[4], x[5]);
  const Vec3 d = geometry::ShearBox::lees_edwards(l).minimum_image(r1 - r0, 0.3);
  const Vec3 moved = r0 + (2.0 + 1e-5) * d.normalized();
  for (int a = 0; a < 3; ++a) x[3 + a] = moved[a];
  return x;
}

// The block storage of ResistanceMatrix, in both layouts (the upper triangle: one block per
// pair; full: both triangles by block column) and two numberings of A (the particles' own;
// a permutation that swaps the ends of pairs 0, 1 and 3 and stores the pairs in the order
// 0, 2, 1, 3), against a dense matrix built here from the same blocks in the particles'
// numbering and permuted: matrix() (both triangles), the block accessors and the product.
// Blocks are not symmetric, so a block stored or read transposed, or put at the wrong
// particle's row, shows; pair (1, 2) is in the pattern but holds zeros (outside h_c) after
// its block was filled and then cleared by clear_pair, and pair (0, 3) is written block
// column by block column, as the threaded assembly does, so a product that skipped a
// written block, or read another's, or a clear that missed an entry, fails. Tolerance: each
// entry of the product sums up to 18 terms of order 1 in another order than Eigen's dense
// product, a few ulps of the largest row sum. Within a numbering the two layouts' products
// must agree bit for bit (the pairs are summed in (s, t) order in both; resistance_matrix.hpp),
// and on several threads too: Threads.* in test_restart.cpp, whose runs use both layouts,
// both loops inside CG and, from 256 particles, a numbering by slabs.
TEST(ResistanceMatrix, BlockStorageAndProductMatchDenseMatrix) {
  const std::vector<geometry::NeighbourPair> pairs = {{0, 1}, {0, 3}, {1, 2}, {2, 3}};
  const std::vector<std::vector<int>> numberings = {{}, {1, 3, 0, 2}};
  for (const auto& order : numberings) {
    SCOPED_TRACE(order.empty() ? "the particles' numbering" : "numbered 1, 3, 0, 2");
    // P: row block s of P·A·Pᵀ is the particle order[s]'s.
    Eigen::MatrixXd permutation = Eigen::MatrixXd::Zero(24, 24);
    for (int s = 0; s < 4; ++s)
      permutation.block<6, 6>(6 * s, 6 * (order.empty() ? s : order[static_cast<std::size_t>(s)])).setIdentity();
    Eigen::VectorXd product[2];
    for (const auto layout : {mobility::MatrixLayout::upper, mobility::MatrixLayout::full}) {
      SCOPED_TRACE(layout == mobility::MatrixLayout::upper ? "upper layout" : "full layout");
      mobility::ResistanceMatrix a;
      a.set_pattern(4, pairs, layout, order);
      a.reset_to_drag();
      Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(24, 24);
      for (int p = 0; p < 4; ++p) dense.block<6, 6>(6 * p, 6 * p) = drag_block();
      std::srand(11);
      const auto symmetric = [] { const Mat6 m = Mat6::Random(); return Mat6(m + m.transpose()); };
      for (std::size_t k : {std::size_t{0}, std::size_t{3}}) {  // pair by pair
        const int i = pairs[k].i, j = pairs[k].j;
        const Mat6 aa = symmetric(), bb = symmetric(), ab = Mat6::Random();
        a.add_pair(k, aa, ab, bb, 0.1);
        dense.block<6, 6>(6 * i, 6 * i) += aa;
        dense.block<6, 6>(6 * j, 6 * j) += bb;
        dense.block<6, 6>(6 * i, 6 * j) += ab;
        dense.block<6, 6>(6 * j, 6 * i) += ab.transpose();
      }
      a.add_pair(2, Mat6::Zero(), Mat6::Random(), Mat6::Zero(), 0.3);  // then cleared:
      a.clear_pair(2);                                                   // zeros, gap +∞
      {  // pair (0, 3) block column by block column
        const Mat6 aa = symmetric(), bb = symmetric(), ab = Mat6::Random();
        a.add_diagonal(0, aa);
        a.add_pair_block_in_column(1, 0, ab.transpose());  // block (3, 0) of column 0
        a.set_pair_gap(1, 0.2);
        a.add_diagonal(3, bb);
        a.add_pair_block_in_column(1, 3, ab);  // block (0, 3) of column 3
        dense.block<6, 6>(0, 0) += aa;
        dense.block<6, 6>(18, 18) += bb;
        dense.block<6, 6>(0, 18) += ab;
        dense.block<6, 6>(18, 0) += ab.transpose();
      }
      const Eigen::MatrixXd numbered = permutation * dense * permutation.transpose();
      EXPECT_EQ(Eigen::MatrixXd(a.matrix()), numbered);
      for (int s = 0; s < 4; ++s) EXPECT_EQ(a.diagonal_block(s), Mat6(numbered.block<6, 6>(6 * s, 6 * s)));
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const int s = a.position(pairs[k].i), t = a.position(pairs[k].j);
        EXPECT_EQ(a.pairs()[k], (geometry::NeighbourPair{std::min(s, t), std::max(s, t)})) << "pair " << k;
        EXPECT_EQ(a.lower_pair_block(k), Mat6(numbered.block<6, 6>(6 * a.pairs()[k].j, 6 * a.pairs()[k].i))) << "pair " << k;
      }
      EXPECT_EQ(a.pair_gap(2), std::numeric_limits<double>::infinity());
      EXPECT_EQ(a.pair_gap(1), 0.2);
      std::srand(12);
      const Eigen::VectorXd x = Eigen::VectorXd::Random(24);
      Eigen::VectorXd& y = product[layout == mobility::MatrixLayout::full];
      y.resize(24);
      a.multiply(x, y);
      const double largest_row_sum = dense.cwiseAbs().rowwise().sum().maxCoeff();
      EXPECT_LT((y - numbered * x).lpNorm<Eigen::Infinity>(), 1e-14 * largest_row_sum);
      // A block column's reset zeroes what the layout stores of it (full: every block of the
      // column; upper: those above the diagonal) and puts the drag back.
      a.reset_block_column_to_drag(3);
      const Eigen::MatrixXd reset(a.matrix());
      const int c = a.position(3);
      EXPECT_EQ((Mat6(reset.block<6, 6>(6 * c, 6 * c))), drag_block());
      for (std::size_t k : {std::size_t{1}, std::size_t{3}}) {  // (0, 3), (2, 3)
        const int row = a.position(pairs[k].i);
        const bool stored_in_column = layout == mobility::MatrixLayout::full || row < c;
        EXPECT_EQ((reset.block<6, 6>(6 * row, 6 * c).norm() == 0.0), stored_in_column) << "pair " << k;
      }
      const int r0 = a.position(0), r1 = a.position(1);  // pair (0, 1) kept
      EXPECT_EQ((Mat6(reset.block<6, 6>(6 * r0, 6 * r1))), (Mat6(numbered.block<6, 6>(6 * r0, 6 * r1))));
    }
    EXPECT_TRUE(product[0] == product[1]) << "the layouts' products differ in their bits";
  }
}

// A numbering that is not a permutation of the particles is refused with a message.
TEST(ResistanceMatrix, RejectsANumberingThatIsNotAPermutation) {
  const std::vector<geometry::NeighbourPair> pairs = {{0, 1}};
  mobility::ResistanceMatrix a;
  EXPECT_THROW(a.set_pattern(3, pairs, mobility::MatrixLayout::upper, std::vector<int>{0, 1}), std::invalid_argument);
  EXPECT_THROW(a.set_pattern(3, pairs, mobility::MatrixLayout::upper, std::vector<int>{0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(a.set_pattern(3, pairs, mobility::MatrixLayout::full, std::vector<int>{0, 3, 1}), std::invalid_argument);
  EXPECT_NO_THROW(a.set_pattern(3, pairs, mobility::MatrixLayout::full, std::vector<int>{2, 0, 1}));
  EXPECT_EQ(a.position(0), 1);
}

// Two coincident spheres stop the assembly with a fault naming them. The pair loop stops at
// that pair, so A must not keep the later pairs' blocks from the assembly before: here pair
// (2, 3) comes after the coincident pair (0, 1) and was lubricated at the previous state
// (gap 0.1); particle 1 moves only 0.1, within the neighbour list's skin, so the pattern and
// its values are not rebuilt. After the fault A is the drag alone (it fails when the fault
// path leaves A half assembled: pair (2, 3)'s block and diagonals keep their values).
TEST(ResistanceMatrix, CoincidentPairFaultLeavesDragOnly) {
  std::vector<double> x = {1, 1, 1, 1.1, 1, 1, 5, 5, 5, 7.1, 5, 5};
  model::SuspensionModel m(geometry::ShearBox::lees_edwards(10.0), 4, testing::paper_parameters(2e-3, 0.5));
  m.assemble(0.0, x.data());
  ASSERT_GT(m.resistance().lower_pair_block(1).norm(), 0.0) << "pair (2, 3) should be lubricated";
  x[3] = 1.0;  // particle 1 onto particle 0
  try {
    m.assemble(0.0, x.data());
    FAIL() << "no fault for coincident particles";
  } catch (const model::NumericalFault& e) {
    EXPECT_EQ(e.particles(), (std::vector<int>{0, 1}));
  }
  for (int p = 0; p < 4; ++p) EXPECT_EQ(m.resistance().diagonal_block(p), drag_block()) << "particle " << p;
  EXPECT_EQ(m.resistance().lower_pair_block(1).norm(), 0.0);
}

// φ = 0.4 in a box of 10 (N = 95) after overlap removal: many lubricated pairs, some in
// contact (Hertz), gaps down to 2(ε − δ) and one pair pushed to h = 1e-5 to stress the
// conditioning. Bound: ‖x − x*‖/‖x*‖ ≤ κ ‖r‖/‖b‖, with κ = λ_max/λ_min ≤ 1e5 here (drag
// gives λ_min ≥ 1; the squeeze mode of the h = 1e-5 pair gives λ_max ≈ 1/(2h) = 5e4, doubled
// for the other pairs of the same spheres). CG runs to ‖r‖/‖b‖ = 1e-13, hence 1e-8 relative
// (2-norm); the direct solvers are bounded by κ × 1e-16 × a few, so 1e-10.
TEST(Solvers, CholmodKluAndCgAgreeOnManyBodySystem) {
  const double l = 10.0;
  const auto x = stiff_test_system(l);

  mobility::SolverOptions cholmod{mobility::SolverKind::cholmod, 0, 0};
  mobility::SolverOptions klu{mobility::SolverKind::klu, 0, 0};
  mobility::SolverOptions cg{mobility::SolverKind::cg, 1e-13, 100000};
  const Eigen::VectorXd a = disturbance_with(cholmod, x, l, 0.3);
  const Eigen::VectorXd b = disturbance_with(klu, x, l, 0.3);
  const Eigen::VectorXd c = disturbance_with(cg, x, l, 0.3);
  const Eigen::VectorXd d = disturbance_with(near_contact_cg(1e-13, 0.05), x, l, 0.3);
  const Eigen::VectorXd e = disturbance_with(near_contact_cg(1e-13, 0.05, 20), x, l, 0.3);
  ASSERT_GT(a.norm(), 0.0);
  EXPECT_LE((a - b).norm(), 1e-10 * a.norm());
  EXPECT_LE((a - c).norm(), 1e-8 * a.norm());
  EXPECT_LE((a - d).norm(), 1e-8 * a.norm());  // same κ · tolerance bound as block-Jacobi CG
  EXPECT_LE((a - e).norm(), 1e-8 * a.norm());  // and with the subdomain (additive Schwarz) split
}

// With every lubricated pair coupled (coupling gap 0.9 > h_c = 0.5) the preconditioner is A
// itself, so PCG must stop after one iteration: P⁻¹ b is the solution to rounding
// (κ · 1e-16 ≈ 1e-11 < the 1e-10 tolerance). This pins the assembly of P block by block.
TEST(Solvers, NearContactPreconditionerEqualsMatrixWhenAllPairsCoupled) {
  const double l = 10.0;
  const auto x = stiff_test_system(l);
  std::int64_t iterations = -1;
  disturbance_with(near_contact_cg(1e-10, 0.9), x, l, 0.3, &iterations);
  EXPECT_EQ(iterations, 1);
}

// The near-contact preconditioner takes the 1/h stiffness out of the iteration: on the stiff
// system it needs far fewer iterations than block Jacobi to the same residual (measured 12
// against 451; the assertion asks for 10×, a margin for other BLAS builds and compilers).
TEST(Solvers, NearContactPreconditionerCutsIterations) {
  const double l = 10.0;
  const auto x = stiff_test_system(l);
  std::int64_t jacobi = 0, near_contact = 0;
  disturbance_with({mobility::SolverKind::cg, 1e-10, 100000}, x, l, 0.3, &jacobi);
  disturbance_with(near_contact_cg(1e-10, 0.05), x, l, 0.3, &near_contact);
  RecordProperty("block_jacobi_iterations", static_cast<int>(jacobi));
  RecordProperty("near_contact_iterations", static_cast<int>(near_contact));
  EXPECT_GT(near_contact, 0);
  EXPECT_LE(10 * near_contact, jacobi) << "near-contact " << near_contact << ", block Jacobi " << jacobi;
}

TEST(Solvers, CgReportsNonConvergence) {
  const double l = 10.0;
  auto x = simulation::random_sequential_placement(95, l, 0.8, 7).positions;
  simulation::remove_overlaps(x, l, 2 * (2e-3 - 1e-4));
  mobility::SolverOptions cg{mobility::SolverKind::cg, 1e-14, 2};
  EXPECT_THROW(disturbance_with(cg, x, l, 0.0), mobility::SolveError);
}

}  // namespace
}  // namespace lubdyn

// The CG's own barrier (src/mobility/team_barrier.hpp) on two std::threads (the suite caps
// OpenMP at one): in each round each thread publishes the round number, waits, and must then
// see the other's number of this round (the barrier's release/acquire), then waits again
// before the next round overwrites it. Relaxed stores and loads for the numbers, so that only
// the barrier orders them; with a barrier that returns at once this fails within a few rounds
// (tried). 20 000 rounds: ~0.1 s.
TEST(TeamBarrier, TwoThreadsSeeEachOthersWritesOfTheRound) {
  lubdyn::mobility::TeamBarrier barrier;
  std::atomic<int> published[2] = {-1, -1};
  std::atomic<int> stale_reads{0};
  constexpr int kRounds = 20000;
  const auto worker = [&](int me) {
    for (int round = 0; round < kRounds; ++round) {
      published[me].store(round, std::memory_order_relaxed);
      barrier.wait(2);
      if (published[1 - me].load(std::memory_order_relaxed) != round) stale_reads.fetch_add(1);
      barrier.wait(2);
    }
  };
  std::thread other(worker, 1);
  worker(0);
  other.join();
  EXPECT_EQ(stale_reads.load(), 0);
  barrier.wait(1);  // a team of one does not wait
}

// The additive subdomain solves' sharing (src/mobility/team_work_ranges.hpp) on three
// std::threads: thirty items in runs of ten, thread 1 slowed by a sleep per item (so that
// thread 0 takes from the front of its run and thread 2 from the end), for 20
// rounds separated by barriers (as the CG's iterations are). Every item must be taken exactly
// once in every round (a claim from a stale or torn run would take one twice or not at all),
// and the fast threads must have taken some of the slow one's run (otherwise nothing is
// shared). The sleep (0.2 ms) is ~1000× a claim, so the second check cannot fail by chance;
// ~50 ms in all.
TEST(TeamWorkRanges, EveryItemOnceAndTheSlowThreadsRunShared) {
  constexpr int kThreads = 3, kPerThread = 10, kItems = kThreads * kPerThread, kRounds = 20;
  lubdyn::mobility::TeamWorkRanges ranges(kThreads);
  ASSERT_EQ(ranges.capacity(), kThreads);
  lubdyn::mobility::TeamBarrier barrier;
  std::atomic<int> taken[kRounds][kItems] = {};
  std::atomic<int> stolen_from_slow{0};
  const auto worker = [&](int me) {
    for (int round = 0; round < kRounds; ++round) {
      ranges.run(me * kPerThread, (me + 1) * kPerThread, kThreads, me, [&](int item) {
        taken[round][item].fetch_add(1, std::memory_order_relaxed);
        if (me == 1) std::this_thread::sleep_for(std::chrono::microseconds(200));
        if (me != 1 && item >= kPerThread && item < 2 * kPerThread) stolen_from_slow.fetch_add(1, std::memory_order_relaxed);
      });
      barrier.wait(kThreads);
    }
  };
  std::thread second(worker, 1), third(worker, 2);
  worker(0);
  second.join();
  third.join();
  int wrong = 0;
  for (auto& round : taken)
    for (auto& count : round) wrong += count.load() != 1;
  EXPECT_EQ(wrong, 0) << "items taken other than once";
  EXPECT_GT(stolen_from_slow.load(), kRounds) << "the fast threads did not share the slow one's run";
}
