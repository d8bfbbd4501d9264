// The stress pieces of docs/model.md §11 against its identities: the lubrication stresslet's
// velocity part is minus the transpose of the strain forces (identity 9, pair by pair, so it
// holds for any sum of pairs), its E part is symmetric in its two rates of strain and
// dissipative; one sphere alone gives η_r = 1 + 2.5φ (identity 11); a repulsive contact gives
// a positive particle pressure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lubdyn/physics/lubrication.hpp"
#include "lubdyn/physics/stress.hpp"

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

}  // namespace
}  // namespace lubdyn
