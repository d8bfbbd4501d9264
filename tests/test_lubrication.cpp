// docs/model.md §9 identities 1–3 and the strain terms (A9, A10) of the lubrication model.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "lubdyn/physics/lubrication.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

constexpr double kGaps[] = {1e-6, 1e-4, 3e-3, 0.05, 0.3, 0.5};

// Identity 1: R_αβ is symmetric PSD with eigenvalues 1/(2h), L/5 (×2), 2L/3 (×2), 0 (×7).
// Tolerance: eigenvalues of a symmetric matrix are computed to ~1e-15 × its largest entry
// (up to 1/(4h) = 2.5e5 at h = 1e-6), so zeros are checked absolutely at 1e-9 × 1/h.
TEST(Lubrication, Identity1_SymmetricWithKnownSpectrum) {
  std::mt19937_64 rng(11);
  for (double h : kGaps) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vec3 n = testing::random_unit_vector(rng);
      const Matrix12 r = physics::lubrication_resistance_dense(n, h);
      EXPECT_LE((r - r.transpose()).cwiseAbs().maxCoeff(), 1e-14 / h) << "h = " << h;
      Eigen::SelfAdjointEigenSolver<Matrix12> eig(r);
      std::vector<double> values(eig.eigenvalues().data(), eig.eigenvalues().data() + 12);
      std::sort(values.begin(), values.end());
      const double l = std::log(1.0 / h);
      std::vector<double> expected = {0, 0, 0, 0, 0, 0, 0, l / 5, l / 5, 2 * l / 3, 2 * l / 3, 1 / (2 * h)};
      std::sort(expected.begin(), expected.end());
      for (int k = 0; k < 12; ++k)
        EXPECT_NEAR(values[k], expected[k], 1e-9 / h + 1e-12 * expected[k]) << "h = " << h << " k = " << k;
    }
  }
}

// Identity 2: rigid-body motion U_i = V + W × r_i, Ω_i = W gives R·u = 0, for any origin.
// As for identity 3, the leading-order scalars are those of touching spheres: the motion is
// annihilated to rounding when r_β − r_α = 2n. At the true distance 2 + h the pair also
// translates relatively by h W × n, which the tangential blocks (|Y^A|, |Y^B| = L/6) turn into
// a residual of at most (L/6)·h·|W| — checked as a bound so that the O(h) term is understood.
TEST(Lubrication, Identity2_RigidBodyMotionFeelsNoForce) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (double h : kGaps) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vec3 n = testing::random_unit_vector(rng);
      const Vec3 ra(normal(rng), normal(rng), normal(rng));
      const Vec3 v(normal(rng), normal(rng), normal(rng)), w(normal(rng), normal(rng), normal(rng));
      const auto r = physics::lubrication_resistance_dense(n, h);
      auto rigid = [&](double distance) {
        const Vec3 rb = ra + distance * n;
        Vector12 u;
        u << v + w.cross(ra), w, v + w.cross(rb), w;
        return u;
      };
      const Vector12 u = rigid(2.0);
      const Vector12 f = r * u;
      // Each entry is a difference of terms of size ~|R|·|u| ≤ (1/h)·|u|: rounding ~1e-15 of it.
      EXPECT_LE(f.cwiseAbs().maxCoeff(), 1e-13 * (1.0 / h) * u.cwiseAbs().maxCoeff()) << "h = " << h;
      const Vector12 f_true = r * rigid(2.0 + h);
      const double bound = std::log(1.0 / h) / 6.0 * h * w.norm();
      EXPECT_LE(f_true.cwiseAbs().maxCoeff(), bound * (1 + 1e-9) + 1e-13 / h * u.cwiseAbs().maxCoeff())
          << "h = " << h;
    }
  }
}

// Identity 3: R̂:E = −R·(E·r_α, E·r_β, 0, 0) for symmetric traceless E. The leading-order
// scalars are those of touching spheres, so the identity holds to rounding for the contact
// geometry r_β − r_α = 2n; at the true centre distance 2 + h both sides differ by a relative
// O(h/2), which is checked too (so a sign or factor error in either term cannot hide).
TEST(Lubrication, Identity3_StrainForcesEqualMinusResistanceTimesStrainFlow) {
  std::mt19937_64 rng(13);
  for (double h : kGaps) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vec3 n = testing::random_unit_vector(rng);
      const Mat3 e = testing::random_symmetric_traceless(rng);
      const Vector12 strain = physics::lubrication_strain_forces(n, h, e);
      const Matrix12 r = physics::lubrication_resistance_dense(n, h);
      const Vec3 ra = testing::random_unit_vector(rng) * 3.0;  // arbitrary origin
      auto affine = [&](double distance) {
        Vector12 u = Vector12::Zero();
        u.segment<3>(0) = e * ra;
        u.segment<3>(6) = e * (ra + distance * n);
        return u;
      };
      const Vector12 at_contact = -r * affine(2.0);
      EXPECT_LE((strain - at_contact).cwiseAbs().maxCoeff(), 1e-12 * strain.cwiseAbs().maxCoeff() + 1e-12)
          << "h = " << h;
      const Vector12 at_distance = -r * affine(2.0 + h);
      EXPECT_LE((at_distance - strain).norm(), 0.51 * h * strain.norm() + 1e-12) << "h = " << h;
    }
  }
}

// The compact strain forces must equal the full tensor contraction of A9/A10 with the table's
// scalars (X^G, Y^G, Y^H), computed here index by index and independently of the code.
TEST(Lubrication, StrainForcesMatchTensorFormsA9A10) {
  std::mt19937_64 rng(14);
  auto levi = [](int i, int j, int k) {
    return static_cast<double>((i - j) * (j - k) * (k - i)) / 2.0;
  };
  for (double h : kGaps) {
    const Vec3 n = testing::random_unit_vector(rng);
    const Mat3 e = testing::random_symmetric_traceless(rng);
    const double x = 1.0 / (4.0 * h), l = std::log(1.0 / h);
    // The table of docs/model.md §3 as [γ][δ] with α = 0, β = 1.
    const double XG[2][2] = {{x, -x}, {x, -x}};                 // αα, αβ / βα, ββ
    const double YG[2][2] = {{l / 12, -l / 12}, {l / 12, -l / 12}};
    const double YH[2][2] = {{l / 30, 2 * l / 15}, {2 * l / 15, l / 30}};
    Vector12 expected = Vector12::Zero();
    for (int g = 0; g < 2; ++g)
      for (int d = 0; d < 2; ++d) {
        // G̃^(γδ) uses the scalars with indices (δγ).
        const double xg = XG[d][g], yg = YG[d][g], yh = YH[d][g];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) {
              const double delta_jk = j == k, delta_ik = i == k, delta_ij = i == j;
              const double gt = xg * (n[j] * n[k] - delta_jk / 3.0) * n[i] +
                                yg * (n[j] * delta_ik + n[k] * delta_ij - 2 * n[i] * n[j] * n[k]);
              double ht = 0.0;
              for (int m = 0; m < 3; ++m) ht += yh * (levi(j, i, m) * n[m] * n[k] + levi(k, i, m) * n[m] * n[j]);
              expected[6 * g + i] += gt * e(j, k);
              expected[6 * g + 3 + i] += ht * e(j, k);
            }
      }
    const Vector12 actual = physics::lubrication_strain_forces(n, h, e);
    EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
        << "h = " << h;
  }
}

// The table of docs/model.md §3 entry by entry (guards against a transcription slip in one cell).
TEST(Lubrication, ScalarTableMatchesModel) {
  const double h = 0.01, x = 1.0 / (4.0 * h), l = std::log(100.0);
  const auto s = physics::lubrication_scalars(h);
  EXPECT_DOUBLE_EQ(s.XA11, x);
  EXPECT_DOUBLE_EQ(s.XA12, -x);
  EXPECT_DOUBLE_EQ(s.YA11, l / 6);
  EXPECT_DOUBLE_EQ(s.YA12, -l / 6);
  EXPECT_DOUBLE_EQ(s.YB11, -l / 6);
  EXPECT_DOUBLE_EQ(s.YB22, l / 6);
  EXPECT_DOUBLE_EQ(s.YB12, l / 6);
  EXPECT_DOUBLE_EQ(s.YB21, -l / 6);
  EXPECT_DOUBLE_EQ(s.YC11, 4 * l / 15);
  EXPECT_DOUBLE_EQ(s.YC12, l / 15);
  EXPECT_DOUBLE_EQ(s.XG11, x);
  EXPECT_DOUBLE_EQ(s.XG22, -x);
  EXPECT_DOUBLE_EQ(s.XG12, -x);
  EXPECT_DOUBLE_EQ(s.XG21, x);
  EXPECT_DOUBLE_EQ(s.YG11, l / 12);
  EXPECT_DOUBLE_EQ(s.YG22, -l / 12);
  EXPECT_DOUBLE_EQ(s.YG12, -l / 12);
  EXPECT_DOUBLE_EQ(s.YG21, l / 12);
  EXPECT_DOUBLE_EQ(s.YH11, l / 30);
  EXPECT_DOUBLE_EQ(s.YH12, 2 * l / 15);
}

TEST(Lubrication, GapGuardFloorsAndCounts) {
  const physics::GapGuard guard{1e-6};
  EXPECT_EQ(guard.effective_gap(-0.3), 1e-6);
  EXPECT_EQ(guard.effective_gap(1e-7), 1e-6);
  EXPECT_EQ(guard.effective_gap(1e-3), 1e-3);
  EXPECT_TRUE(guard.floored(-0.1));
  EXPECT_FALSE(guard.floored(1e-3));
  // At the floor the blocks are finite and the spectrum still PSD (no negative X).
  const auto r = physics::lubrication_resistance_dense(Vec3::UnitX(), guard.effective_gap(-0.5));
  EXPECT_TRUE(r.allFinite());
  Eigen::SelfAdjointEigenSolver<Matrix12> eig(r);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-6);
}

}  // namespace
}  // namespace lubdyn
