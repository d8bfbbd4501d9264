// Lubrication of unequal spheres against the identities of docs/model.md §12: at λ = 1 it is the
// equal-sphere table of §3; R is symmetric positive semi-definite at every radius ratio;
// exchanging the spheres (λ → 1/λ, n → −n) changes no force; a squeeze by ±F follows the
// closed form dh/dt = −F s/(1 + X s).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "lubdyn/physics/lubrication.hpp"
#include "lubdyn/physics/polydisperse_lubrication.hpp"
#include "lubdyn/physics/stress.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

// λ = 1, a = 1 (ξ = h): every block and the strain forces equal the equal-sphere model's, to
// rounding (the coefficients are the same rationals, evaluated in another order).
TEST(PolydisperseLubrication, EqualRadiiGiveTheMonodisperseModel) {
  std::mt19937_64 rng(21);
  for (const double h : {1e-4, 3e-3, 0.05, 0.4}) {
    const Vec3 n = testing::random_unit_vector(rng);
    const Mat3 E = testing::random_symmetric_traceless(rng);
    const Mat12 equal = physics::lubrication_resistance_dense(n, h);
    const Mat12 general = physics::lubrication_resistance_dense(n, h, {1.0, 1.0});
    EXPECT_LT((general - equal).norm(), 1e-14 * equal.norm()) << "h " << h;
    const Vec12 fe = physics::lubrication_strain_forces(n, h, E);
    const Vec12 fg = physics::lubrication_strain_forces(n, h, {1.0, 1.0}, E);
    EXPECT_LT((fg - fe).norm(), 1e-14 * fe.norm()) << "h " << h;
  }
}

/// Drag of each sphere (docs/model.md §12): a (translation), (4/3)a³ (rotation).
Mat12 drag(const physics::PairRadii& r) {
  Vec12 d;
  d << Vec3::Constant(r.alpha), Vec3::Constant(4.0 / 3.0 * r.alpha * r.alpha * r.alpha), Vec3::Constant(r.beta),
      Vec3::Constant(4.0 / 3.0 * r.beta * r.beta * r.beta);
  return d.asDiagonal();
}

// R symmetric (to rounding) and positive semi-definite: its smallest eigenvalue is ≥ −1e-12
// of its largest (rounding of an eigen-solve) for λ ∈ {0.5, 1.4, 2, 4} over gaps 1e-4 … 0.4.
TEST(PolydisperseLubrication, ResistanceIsSymmetricPositiveSemiDefinite) {
  std::mt19937_64 rng(22);
  for (const double lambda : {0.5, 1.4, 2.0, 4.0})
    for (const double xi : {1e-4, 1e-2, 0.1, 0.4}) {
      const physics::PairRadii radii{1.0, lambda};
      const Mat12 r = physics::lubrication_resistance_dense(testing::random_unit_vector(rng), xi, radii);
      EXPECT_LT((r - r.transpose()).norm(), 1e-14 * r.norm()) << "λ " << lambda << " ξ " << xi;
      const Eigen::SelfAdjointEigenSolver<Mat12> eigen(0.5 * (r + r.transpose()));
      EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-12 * eigen.eigenvalues().maxCoeff())
          << "λ " << lambda << " ξ " << xi;
    }
}

/// The 12 coordinates with the two spheres' halves swapped.
Vec12 swapped(const Vec12& v) {
  Vec12 s;
  s << v.tail<6>(), v.head<6>();
  return s;
}

// Exchanging α and β (radii swapped, n → −n) must give the same forces on the same spheres for
// the same motion, and the same strain forces: R' = P R P and f' = P f with P the swap.
TEST(PolydisperseLubrication, ExchangingTheSpheresChangesNoForce) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  for (const double lambda : {0.5, 1.4, 2.0, 4.0}) {
    const Vec3 n = testing::random_unit_vector(rng);
    const double xi = 3e-3;
    const Mat3 E = testing::random_symmetric_traceless(rng);
    const physics::PairRadii radii{1.0, lambda}, exchanged{lambda, 1.0};
    const Mat12 r = physics::lubrication_resistance_dense(n, xi, radii);
    const Mat12 r_exchanged = physics::lubrication_resistance_dense(-n, xi, exchanged);
    Vec12 u;
    for (int k = 0; k < 12; ++k) u(k) = g(rng);
    const Vec12 f = r * u, f_exchanged = swapped(r_exchanged * swapped(u));
    EXPECT_LT((f - f_exchanged).norm(), 1e-12 * f.norm()) << "λ " << lambda;
    const Vec12 s = physics::lubrication_strain_forces(n, xi, radii, E);
    const Vec12 s_exchanged = swapped(physics::lubrication_strain_forces(-n, xi, exchanged, E));
    EXPECT_LT((s - s_exchanged).norm(), 1e-12 * s.norm()) << "λ " << lambda;
  }
}

// A squeeze: +F n on α, −F n on β, with drag and lubrication; the closing speed n·(U_β − U_α)
// is −F s/(1 + X s), s = 1/a_α + 1/a_β, X = a_α 2λ²/((1+λ)³ ξ) (docs/model.md §12). The
// tangential coupling (Y^A, Y^B) cannot enter along n; rounding of a 12×12 solve: 1e-12.
TEST(PolydisperseLubrication, SqueezeOfUnequalSpheresHasTheClosedForm) {
  std::mt19937_64 rng(24);
  for (const double a : {0.7, 1.0, 1.3})
    for (const double lambda : {0.5, 1.4, 2.0, 4.0})
      for (const double xi : {1e-4, 1e-2, 0.2}) {
        const physics::PairRadii radii{a, lambda * a};
        const Vec3 n = testing::random_unit_vector(rng);
        const double force = 1.7;
        Vec12 f = Vec12::Zero();
        f.head<3>() = force * n;
        f.segment<3>(6) = -force * n;
        const Mat12 m = drag(radii) + physics::lubrication_resistance_dense(n, xi, radii);
        const Vec12 u = m.ldlt().solve(f);
        const double closing = n.dot(u.segment<3>(6) - u.head<3>());
        const double s = 1.0 / radii.alpha + 1.0 / radii.beta;
        const double x = radii.alpha * 2.0 * lambda * lambda / ((1.0 + lambda) * (1.0 + lambda) * (1.0 + lambda) * xi);
        EXPECT_NEAR(closing, -force * s / (1.0 + x * s), 1e-12 * force * s) << "a " << a << " λ " << lambda << " ξ " << xi;
      }
}

// The stresslet of unequal spheres: at λ = 1 the equal-sphere stresslet; its velocity part is
// minus the transpose of the strain forces (identity 9, S_U : E' = −u · (R̂ : E')); its E part
// is symmetric in the two rates of strain and dissipative; exchanging the spheres changes
// nothing. Rounding: 1e-12 relative to the terms' size (1/ξ).
TEST(PolydisperseLubrication, StressletIdentities) {
  std::mt19937_64 rng(25);
  std::normal_distribution<double> g(0.0, 1.0);
  const Vec12 zero = Vec12::Zero();
  for (const double lambda : {1.0, 0.5, 1.4, 2.0, 4.0})
    for (const double xi : {1e-4, 3e-3, 0.2}) {
      const physics::PairRadii radii{1.0, lambda}, exchanged{lambda, 1.0};
      const Vec3 n = testing::random_unit_vector(rng);
      const Mat3 E = testing::random_symmetric_traceless(rng), E2 = testing::random_symmetric_traceless(rng);
      Vec12 u;
      for (int k = 0; k < 12; ++k) u(k) = g(rng);
      const double scale = (1.0 + u.norm()) * E.norm() / xi;
      const Mat3 s = physics::lubrication_stresslet(n, xi, radii, E, u);
      if (lambda == 1.0) {
        EXPECT_LT((s - physics::lubrication_stresslet(n, xi, E, u)).norm(), 1e-13 * scale) << "ξ " << xi;
      }
      const Mat3 velocity_part = physics::lubrication_stresslet(n, xi, radii, Mat3::Zero(), u);
      EXPECT_NEAR((velocity_part.array() * E2.array()).sum(),
                  -u.dot(physics::lubrication_strain_forces(n, xi, radii, E2)), 1e-12 * scale * E2.norm())
          << "λ " << lambda << " ξ " << xi;
      const Mat3 s1 = physics::lubrication_stresslet(n, xi, radii, E, zero);
      const Mat3 s2 = physics::lubrication_stresslet(n, xi, radii, E2, zero);
      EXPECT_NEAR((s1.array() * E2.array()).sum(), (s2.array() * E.array()).sum(), 1e-12 * scale * E2.norm());
      EXPECT_GE((s1.array() * E.array()).sum(), -1e-12 * scale * E.norm());
      EXPECT_LT((s - physics::lubrication_stresslet(-n, xi, exchanged, E, swapped(u))).norm(), 1e-12 * scale)
          << "λ " << lambda;
    }
}

// The 1/ξ terms come from squeezing the gap alone, so they must agree with each other: the
// imposed flow closes the gap at (a_α + a_β)(n·E·n), so the normal strain force on α is
// X^A_αα (a_α + a_β)(n·E·n), and the pair's stresslet along nn is that force times the
// separation, n·S_E·n = (a_α + a_β) n·F_α. An independent check of the λ dependence of X^G and
// X^M (their table entries differ from X^A's); exact, since all three are pure 1/ξ terms.
TEST(PolydisperseLubrication, SingularTermsAreThoseOfTheSqueeze) {
  std::mt19937_64 rng(26);
  for (const double a : {0.7, 1.0})
    for (const double lambda : {0.5, 1.4, 2.0, 4.0}) {
      const physics::PairRadii radii{a, lambda * a};
      const double xi = 1e-3, sum = radii.alpha + radii.beta;
      const Vec3 n = testing::random_unit_vector(rng);
      const Mat3 E = testing::random_symmetric_traceless(rng);
      const double nen = n.dot(E * n);
      const auto scalars = physics::lubrication_scalars(xi, radii);
      const double normal_force = n.dot(physics::lubrication_strain_forces(n, xi, radii, E).head<3>());
      EXPECT_NEAR(normal_force, scalars.XA11 * sum * nen, 1e-12 * std::abs(scalars.XA11 * sum)) << "λ " << lambda;
      const Mat3 s = physics::lubrication_stresslet(n, xi, radii, E, Vec12::Zero());
      EXPECT_NEAR(n.dot(s * n), sum * normal_force, 1e-12 * std::abs(scalars.XA11 * sum * sum)) << "λ " << lambda;
    }
}

}  // namespace
}  // namespace lubdyn
