// The stress pieces of docs/model.md §11 against its identities: the lubrication stresslet's
// velocity part is minus the transpose of the strain forces (identity 9, pair by pair, so it
// holds for any sum of pairs), its E part is symmetric in its two rates of strain and
// dissipative; one sphere alone gives η_r = 1 + 2.5φ (identity 11); a repulsive contact gives
// a positive particle pressure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include "lubdyn/geometry/shear_box.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/physics/lubrication.hpp"
#include "lubdyn/physics/stress.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/pair_driver.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;

Mat3 random_traceless_symmetric(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Mat3 a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = g(rng);
  Mat3 e = 0.5 * (a + a.transpose());
  e -= (e.trace() / 3.0) * Mat3::Identity();
  return e;
}

// Identity 9: S_U : E = −u · (R̂ : E) for any disturbance velocities u (the grand resistance
// matrix is symmetric). Rounding only: 1e-12 relative to the terms' size (1/h at h = 1e-4).
TEST(Stress, StressletVelocityPartIsMinusTheStrainForcesTransposed) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> log_gap(std::log(1e-4), std::log(0.4));
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
    const double h = std::exp(log_gap(rng));
    const Mat3 E = random_traceless_symmetric(rng);
    Vec12 u;
    for (int k = 0; k < 12; ++k) u(k) = g(rng);
    const Mat3 velocity_part = physics::lubrication_stresslet(n, h, Mat3::Zero(), u);
    const double lhs = (velocity_part.array() * E.array()).sum();
    const double rhs = -u.dot(physics::lubrication_strain_forces(n, h, E));
    EXPECT_NEAR(lhs, rhs, 1e-12 * (std::abs(rhs) + u.norm() * E.norm() / h)) << "trial " << trial;
  }
}

// The E part (R_SE : E) is linear, symmetric (S_E(E) : E' = S_E(E') : E) and dissipative
// (S_E(E) : E ≥ 0), and the stresslet is the sum of its E and velocity parts.
TEST(Stress, StressletStrainPartIsSymmetricAndDissipative) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
    const double h = 1e-3 + 0.3 * std::abs(g(rng));
    const Mat3 E1 = random_traceless_symmetric(rng), E2 = random_traceless_symmetric(rng);
    const Vec12 zero = Vec12::Zero();
    const Mat3 s1 = physics::lubrication_stresslet(n, h, E1, zero), s2 = physics::lubrication_stresslet(n, h, E2, zero);
    const double scale = E1.norm() * E2.norm() / h;
    EXPECT_NEAR((s1.array() * E2.array()).sum(), (s2.array() * E1.array()).sum(), 1e-12 * scale);
    EXPECT_GE((s1.array() * E1.array()).sum(), -1e-12 * scale);
    EXPECT_LT((s1 - s1.transpose()).norm(), 1e-14 * s1.norm());
    Vec12 u;
    for (int k = 0; k < 12; ++k) u(k) = g(rng);
    const Mat3 whole = physics::lubrication_stresslet(n, h, E1, u);
    EXPECT_LT((whole - s1 - physics::lubrication_stresslet(n, h, Mat3::Zero(), u)).norm(), 1e-12 * whole.norm());
  }
}

// Identity 11: one sphere in the box, σ_p = (6π/V)(10/9)E∞, so η_r = 1 + 2.5φ with
// φ = (4π/3)/V; no normal stress differences, no pressure.
TEST(Stress, OneSphereGivesEinsteinViscosity) {
  Mat3 E = Mat3::Zero();
  E(0, 1) = E(1, 0) = 0.5;  // simple shear, docs/model.md §1
  for (const double box : {5.0, 10.0, 20.0}) {
    const double volume = box * box * box, phi = 4.0 * std::numbers::pi / 3.0 / volume;
    const auto r = physics::rheology_of(6.0 * std::numbers::pi / volume * physics::einstein_stresslet(E));
    EXPECT_NEAR(r.relative_viscosity, 1.0 + 2.5 * phi, 1e-15);
    EXPECT_EQ(r.first_normal_stress, 0.0);
    EXPECT_EQ(r.second_normal_stress, 0.0);
    EXPECT_EQ(r.particle_pressure, 0.0);
  }
}

// A repulsive contact (F_β along +n, r_αβ = (2 + h) n) gives Π = (2 + h)|F|/3 per unit
// (6π/V) > 0, whatever the direction; a pair in the compressional quadrant of the shear
// (n ∝ (1, −1, 0)) adds to η_r.
TEST(Stress, RepulsiveContactGivesPositivePressure) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
    const double h = 0.003, force = 0.7;
    const auto r = physics::rheology_of(physics::contact_stresslet((2.0 + h) * n, force * n));
    EXPECT_NEAR(r.particle_pressure, (2.0 + h) * force / 3.0, 1e-14);
  }
  const Vec3 compressional = Vec3(1.0, -1.0, 0.0).normalized();
  EXPECT_GT(physics::rheology_of(physics::contact_stresslet(2.0 * compressional, compressional)).relative_viscosity, 1.0);
}

// The model's σ_p, identity 10 (power balance) on a contact-free configuration (F_C = 0):
// (V/6π) σ_hydro : E∞ = E∞:R_SE:E∞ − xᵀ(D + ΣR)x, with x the CHOLMOD solve's disturbance
// velocities and xᵀ(D + ΣR)x from the assembled matrix. This ties the stress pass to the
// solve: the same pairs, geometry, gap floor and numbering. Also identity 11 at the model
// level (the Einstein part is (6π/V)(10/9)N E∞) and no contact parts without contacts.
TEST(Stress, ModelStressBalancesThePowerOfTheSolve) {
  const double l = 15.5;
  const int n = 300;  // φ ≈ 0.34; from 256 particles A is numbered by slabs, not by particle
  // Placed at radius 1.003 then shrunk to 1: every gap ≥ 0.006 > 2ε, so no contact force.
  auto x = simulation::random_sequential_placement(n, l, 1.003, 3).positions;
  auto params = testing::paper_parameters(1e-3, 0.0);
  params.solver.kind = mobility::SolverKind::cholmod;
  model::SuspensionModel m(geometry::ShearBox::lees_edwards(l), n, params);
  const double strain = 2.0;  // a whole strain: the images of the placement (made at strain 0)
  m.initialize_contacts(strain, x.data());
  ASSERT_TRUE(m.contacts().empty());
  const auto [s, dissipated] = testing::solve_for_power(m, x, strain);  // σ_p, xᵀ(D + ΣR)x
  const Mat3 E = geometry::imposed_strain_rate();
  const double scale = 6.0 * std::numbers::pi / (l * l * l);
  double strain_part = 0.0;  // E:R_SE:E = Σ_pairs S_E(E):E
  int lubricated = 0;
  for (const auto& pr : m.neighbour_list().pairs()) {
    const Vec3 d = m.box().minimum_image(position_of(x.data(), pr.j) - position_of(x.data(), pr.i), strain);
    const double h = d.norm() - 2.0;
    if (h > params.lubrication_cutoff) continue;
    ++lubricated;
    strain_part += testing::contract(physics::lubrication_stresslet(d.normalized(), std::max(h, params.gap_floor), E,
                                                           Eigen::Matrix<double, 12, 1>::Zero()), E);
  }
  ASSERT_GT(lubricated, 20);
  const double lhs = testing::contract(s.hydrodynamic, E) / scale, rhs = strain_part - dissipated;
  EXPECT_NEAR(lhs, rhs, 1e-9 * (std::abs(strain_part) + dissipated)) << lhs << " " << rhs;
  EXPECT_LT((s.einstein - scale * n * (10.0 / 9.0) * E).norm(), 1e-15);
  EXPECT_EQ(s.contact_normal.norm(), 0.0);
  EXPECT_EQ(s.contact_tangential.norm(), 0.0);
}

// Identity 12: σ_p does not change when a particle is replaced by its Lees–Edwards image one
// box up or down in y (shifted by ±γL in x), contacts and springs included.
TEST(Stress, ModelStressIsInvariantUnderLeesEdwardsImages) {
  const double l = 9.0;
  const int n = 60;
  const auto positions = simulation::random_sequential_placement(n, l, 1.0, 4).positions;
  auto params = testing::paper_parameters(2e-2, 0.5);  // rough: some pairs touch
  params.solver.kind = mobility::SolverKind::cholmod;
  const double strain = 0.61;
  auto stress_of = [&](const std::vector<double>& x) {
    model::SuspensionModel m(geometry::ShearBox::lees_edwards(l), n, params);
    m.initialize_contacts(strain, x.data());
    for (const auto& [key, c] : m.contacts()) m.set_contact_spring(c.i, c.j, Vec3(1e-3, -2e-3, 5e-4));
    std::vector<double> v(3 * n);
    m.velocities(strain, x.data(), v.data());
    return m.particle_stress(strain, x.data());
  };
  const auto a = stress_of(positions);
  ASSERT_GT(a.contact_normal.norm(), 0.0);
  for (int moved : {0, 11, 42})
    for (int k : {-1, 1}) {
      auto shifted = positions;
      shifted[3 * moved] += k * strain * l;
      shifted[3 * moved + 1] += k * l;
      const auto b = stress_of(shifted);
      EXPECT_LT((b.total() - a.total()).norm(), 1e-10 * a.total().norm()) << moved << " " << k;
      EXPECT_LT((b.contact_tangential - a.contact_tangential).norm(), 1e-12 * (1.0 + a.contact_tangential.norm()));
    }
}

// A pair collision (lubdyn pair) reports its stresslet per row and ∫ σ_xy dγ per part. With a
// row at every step (output interval below the step) the summary's integral is the step sum
// of the rows' σ_xy (each step weighted by its start, 1e-12 relative: rounding of the two
// sums); the frictional collision has contact parts, and a pair that stays beyond contact
// has none while its hydrodynamic integral is positive (without contact forces the stresslet's
// power S:E∞ = σ_xy is a Schur complement of the drag-plus-lubrication resistance: ≥ 0).
TEST(Stress, PairCollisionStressletIntegral) {
  const auto run = [](double y0, double friction) {
    const nlohmann::json j = {{"contact", {{"roughness", 0.002}, {"friction", friction}}},
                              {"integrator", {{"kind", "ab4"}, {"dt", 1e-3}}},
                              {"pair", {{"initial_separation", {-4.0, y0, 0.0}}, {"output_interval", 1e-4}}}};
    return simulation::run_pair(io::parse_pair_config(j, "pair"), {});
  };
  for (const auto& [y0, friction] : {std::pair{0.3, 0.5}, std::pair{1.2, 0.0}}) {
    const auto r = run(y0, friction);
    double sum[3] = {0, 0, 0};
    for (std::size_t k = 0; k + 1 < r.rows.size(); ++k) {
      const double dgamma = r.rows[k + 1].strain - r.rows[k].strain;
      sum[0] += dgamma * r.rows[k].sxy_hydrodynamic;
      sum[1] += dgamma * r.rows[k].sxy_contact_normal;
      sum[2] += dgamma * r.rows[k].sxy_contact_tangential;
    }
    const auto& integral = r.summary.at("stresslet_xy_integral");
    const double hydro = integral.at("hydrodynamic").get<double>();
    EXPECT_NEAR(hydro, sum[0], 1e-12 * std::abs(hydro)) << y0;
    EXPECT_NEAR(integral.at("contact_normal").get<double>(), sum[1], 1e-12 * (1.0 + std::abs(sum[1])));
    EXPECT_NEAR(integral.at("contact_tangential").get<double>(), sum[2], 1e-12 * (1.0 + std::abs(sum[2])));
    EXPECT_GT(hydro, 0.0);
    if (friction > 0.0) {
      EXPECT_GT(integral.at("contact_normal").get<double>(), 0.0);
      EXPECT_NE(integral.at("contact_tangential").get<double>(), 0.0);
    } else {
      EXPECT_GT(r.summary.at("h_min").get<double>(), 0.004) << "touched: not a contact-free case";
      EXPECT_EQ(integral.at("contact_normal").get<double>(), 0.0);
      EXPECT_EQ(integral.at("contact_tangential").get<double>(), 0.0);
    }
  }
}

}  // namespace
}  // namespace lubdyn
