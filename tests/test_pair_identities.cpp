// docs/model.md §9 identities 4–7: two-sphere mobility problems with drag + lubrication, solved by
// the full model (matrix assembly + CHOLMOD) and compared with the closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lubdyn/mobility/mobility_solver.hpp"
#include "lubdyn/mobility/resistance_matrix.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

struct PairSolution {
  Eigen::VectorXd disturbance;  // Ũ_α, Ω̃_α, Ũ_β, Ω̃_β
  Vec3 velocity_alpha, velocity_beta;
  Vec3 omega_alpha, omega_beta;
};

/// Velocities of the pair α at −(2+h)/2 n, β at +(2+h)/2 n from the model.
PairSolution model_pair(const Vec3& n, double h, model::ModelParameters p,
                        const Vec3* spring = nullptr) {
  model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, p);
  const Vec3 ra = -0.5 * (2.0 + h) * n, rb = 0.5 * (2.0 + h) * n;
  double x[6] = {ra.x(), ra.y(), ra.z(), rb.x(), rb.y(), rb.z()};
  double v[6];
  m.initialize_contacts(0.0, x);
  if (spring) m.set_contact_spring(0, 1, *spring);
  m.velocities(0.0, x, v);
  return {m.disturbance(), Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]), m.angular_velocity(0),
          m.angular_velocity(1)};
}

// Identity 4 (squeeze): ±F along n, no imposed flow: dh/dt = −4Fh/(1+2h). The model always
// shears, so this one is assembled from the same library pieces (ResistanceMatrix + solver)
// with a force right-hand side and no strain term.
TEST(PairIdentities, Identity4_SqueezeFlow) {
  std::mt19937_64 rng(21);
  auto blocks_solver = mobility::make_mobility_solver({});
  for (double h : {1e-5, 1e-3, 0.02, 0.3}) {
    const Vec3 n = testing::random_unit_vector(rng);
    const double force = 0.7;
    mobility::ResistanceMatrix r;
    const geometry::NeighbourPair pair{0, 1};
    r.set_pattern(2, std::span(&pair, 1));
    r.reset_to_drag();
    const auto b = physics::lubrication_resistance(n, h);
    r.add_pair(0, b.aa, b.ab, b.bb, h);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(12), x;
    rhs.segment<3>(0) = force * n;   // pushes α towards β
    rhs.segment<3>(6) = -force * n;  // and β towards α
    blocks_solver->solve(r, rhs, x);
    const double dhdt = n.dot(x.segment<3>(6) - x.segment<3>(0));
    EXPECT_LE(testing::relative_difference(dhdt, -4 * force * h / (1 + 2 * h)), 1e-9) << "h = " << h;
  }
}

// Identity 5: force-free pair in the imposed flow, along n with e = n·E∞·n and Hertz force
// F_c: dh/dt = h[e(5 + 2h) + 4F_c]/(1 + 2h). Checked outside contact (F_c = 0) and inside.
TEST(PairIdentities, Identity5_ForceFreePairAlongNormal) {
  std::mt19937_64 rng(22);
  const auto params = testing::paper_parameters(2e-3, 0.0);
  const Mat3 e = geometry::imposed_strain_rate();
  for (double h : {1e-5, 1e-3, 3.9e-3, 0.05, 0.4}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Vec3 n = testing::random_unit_vector(rng);
      const PairSolution s = model_pair(n, h, params);
      const double dhdt = n.dot(s.velocity_beta - s.velocity_alpha);
      const double fc = params.contact.hertz_normal_force_magnitude(h);
      const double en = n.dot(e * n);
      const double expected = h * (en * (5 + 2 * h) + 4 * fc) / (1 + 2 * h);
      // Solve to ~1e-13 relative in a matrix with condition ~1/h: allow 1e-8 relative plus an
      // absolute 1e-12 for configurations where e ≈ 0.
      EXPECT_NEAR(dhdt, expected, 1e-8 * std::abs(expected) + 1e-12) << "h = " << h;
    }
  }
}

// Identity 6: frictionless pair in the shear plane, n = (cos θ, sin θ, 0), g = ½ cos 2θ:
// Ω_z = −½ + 3Lg/(12 + 7L) on both spheres; sliding speed along t = ẑ × n:
// ΔU_t·t = 24g/(12 + 7L) + h(g − ½). Outside contact so no Hertz force acts.
TEST(PairIdentities, Identity6_FrictionlessPairInShearPlane) {
  const auto params = testing::paper_parameters(2e-3, 0.0);
  for (double h : {5e-3, 0.01, 0.1, 0.45}) {
    for (double theta_deg : {10.0, 45.0, 80.0, 120.0, 160.0, 200.0, 300.0}) {
      const double theta = theta_deg * std::numbers::pi / 180.0;
      const Vec3 n(std::cos(theta), std::sin(theta), 0.0);
      const Vec3 t = Vec3::UnitZ().cross(n);
      const PairSolution s = model_pair(n, h, params);
      const double l = std::log(1.0 / h), g = 0.5 * std::cos(2 * theta);
      const double omega = -0.5 + 3 * l * g / (12 + 7 * l);
      EXPECT_NEAR(s.omega_alpha.z(), omega, 1e-10) << h << " " << theta_deg;
      EXPECT_NEAR(s.omega_beta.z(), omega, 1e-10) << h << " " << theta_deg;
      const Vec3 d = (2.0 + h) * n;
      const Vec3 sliding = physics::relative_surface_velocity(
          n, d, s.disturbance.segment<3>(0), s.disturbance.segment<3>(6), s.omega_alpha, s.omega_beta);
      EXPECT_NEAR(sliding.dot(t), 24 * g / (12 + 7 * l) + h * (g - 0.5), 1e-10) << h << " " << theta_deg;
      EXPECT_NEAR(sliding.z(), 0.0, 1e-12);
    }
  }
}

// Identity 7: a tangential contact force +F_t t on α, −F_t t on β (torque n × F_t t on both)
// changes ΔU_t·t by −42F_t/(12+7L), Ω_z by +9F_t/(12+7L) and U_α·t by +12F_t/(12+7L).
// The force is made by the model itself from a spring ξ = F_t t / k_t in a contact (h < 2ε),
// so this also checks the sign convention of eq. 2.10 in the assembly.
TEST(PairIdentities, Identity7_TangentialContactForceResponse) {
  const auto params = testing::paper_parameters(2e-3, 0.5);
  const double h = 3.5e-3;  // inside contact (2ε = 4e-3)
  for (double theta_deg : {20.0, 75.0, 135.0}) {
    const double theta = theta_deg * std::numbers::pi / 180.0;
    const Vec3 n(std::cos(theta), std::sin(theta), 0.0);
    const Vec3 t = Vec3::UnitZ().cross(n);
    const double ft = 0.8, l = std::log(1.0 / h);
    const Vec3 zero = Vec3::Zero();
    const Vec3 spring = (ft / params.contact.tangential_stiffness) * t;
    const PairSolution base = model_pair(n, h, params, &zero);
    const PairSolution loaded = model_pair(n, h, params, &spring);
    const Vec3 d = (2.0 + h) * n;
    auto sliding = [&](const PairSolution& s) {
      return physics::relative_surface_velocity(n, d, s.disturbance.segment<3>(0),
                                                s.disturbance.segment<3>(6), s.omega_alpha, s.omega_beta)
          .dot(t);
    };
    const double tol = 1e-9;
    EXPECT_NEAR(sliding(loaded) - sliding(base), -42 * ft / (12 + 7 * l), tol) << theta_deg;
    EXPECT_NEAR(loaded.omega_alpha.z() - base.omega_alpha.z(), 9 * ft / (12 + 7 * l), tol);
    EXPECT_NEAR(loaded.omega_beta.z() - base.omega_beta.z(), 9 * ft / (12 + 7 * l), tol);
    EXPECT_NEAR((loaded.velocity_alpha - base.velocity_alpha).dot(t), 12 * ft / (12 + 7 * l), tol);
  }
}

// Overlapping spheres (h < 0): lubrication at the gap floor, finite velocities, and the Hertz
// force separates them at the rate identity 5 gives with h replaced by the floor in the
// lubrication terms: dh/dt ≈ 4 F_c h_floor (the floor is tiny, so (1 + 2h) → 1).
TEST(PairIdentities, OverlapUsesGapFloorAndSeparates) {
  auto params = testing::paper_parameters(2e-3, 0.5);
  const Vec3 n = Vec3(1.0, 0.3, -0.2).normalized();
  const double h = -0.2;
  const PairSolution s = model_pair(n, h, params);
  ASSERT_TRUE(s.disturbance.allFinite());
  const double dhdt = n.dot(s.velocity_beta - s.velocity_alpha);
  const double fc = params.contact.hertz_normal_force_magnitude(h);
  const double floor = params.gap_floor;
  const double en = n.dot(geometry::imposed_strain_rate() * n);
  // With the floor h_f in the lubrication and the true centre distance 2 + h in the affine
  // flow, the derivation of identity 5 gives dh/dt = [4 h_f F_c − 2e]/(1 + 2h_f) + (2 + h) e.
  const double expected = (4 * floor * fc - 2 * en) / (1 + 2 * floor) + (2 + h) * en;
  EXPECT_NEAR(dhdt, expected, 1e-8 * std::abs(expected));
  EXPECT_GT(4 * floor * fc, 0.0);
}

}  // namespace
}  // namespace lubdyn
