// The three mobility back-ends solve the same many-body system to the same answer.
#include <gtest/gtest.h>

#include "lubdyn/model/suspension_model.hpp"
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
