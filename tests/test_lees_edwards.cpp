// Lees–Edwards geometry (docs/model.md §5) and identity 8 of §9.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lubdyn/geometry/shear_box.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

using geometry::ShearBox;

// The inline rounding of the minimum image must be std::nearbyint bit for bit (to nearest,
// halves to even, the sign of zero kept), and so std::round everywhere but at exact halves
// (which no listed pair meets: shear_box.hpp), so that the trajectories do not depend on the
// change from std::round: the halves and their neighbours one ulp away, signed zeros, the
// 2^51 and 2^52 edges, infinities, NaN, and a million random doubles over all magnitudes.
// Compared as bit patterns (exact).
TEST(LeesEdwards, InlineRoundingIsNearbyintBitForBit) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  const auto check = [&](double v) {
    const double r = geometry::nearest_integer(v);
    EXPECT_EQ(bits(r), bits(std::nearbyint(v))) << "v = " << v;
    if (std::abs(v - std::trunc(v)) != 0.5) {
      EXPECT_EQ(bits(r), bits(std::round(v))) << "v = " << v;
    }
  };
  const double two51 = 2251799813685248.0, two52 = 4503599627370496.0;
  for (double v : {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.25, -0.25, 1e-300, -1e-300, two51, -two51,
                   two51 - 0.5, -(two51 - 0.5), two51 + 1.0, two52, -two52, two52 + 2.0, 1e300, -1e300,
                   std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::denorm_min()}) {
    check(v);
    check(std::nextafter(v, 0.0));
    check(std::nextafter(v, 1e308));
    check(std::nextafter(v, -1e308));
  }
  for (int k = -2000; k <= 2000; ++k) {
    const double half = k + 0.5;
    for (double v : {half, std::nextafter(half, -1e308), std::nextafter(half, 1e308)}) check(v);
  }
  EXPECT_TRUE(std::isnan(geometry::nearest_integer(std::numeric_limits<double>::quiet_NaN())));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 70);
  for (int trial = 0; trial < 1000000; ++trial) check(std::ldexp(mantissa(rng), exponent(rng)));
}

// Image mapping: a particle one box up in y is seen shifted by +γL in x (mod L), so the
// minimum image of d = (γL + a, L + b, c) is (a, b, c) for small a, b, c, at any strain.
TEST(LeesEdwards, MinimumImageAcrossTheShearedBoundary) {
  const double l = 10.0;
  const ShearBox box = ShearBox::lees_edwards(l);
  for (double strain : {0.0, 0.13, 0.5, 0.77, 1.0, 3.4, -2.25}) {
    const Vec3 small(0.3, -0.4, 0.2);
    for (int k : {-2, -1, 1, 2})
      for (int m : {-1, 0, 1}) {
        const Vec3 d = small + Vec3(k * strain * l + m * l, k * l, -m * l);
        const Vec3 image = box.minimum_image(d, strain);
        EXPECT_NEAR((image - small).norm(), 0.0, 1e-12) << "strain " << strain << " k " << k;
      }
  }
}

// The minimum image is the shortest of all lattice images (checked by enumeration).
TEST(LeesEdwards, MinimumImageIsShortestLatticeImage) {
  const double l = 8.0;
  const ShearBox box = ShearBox::lees_edwards(l);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  for (double strain : {0.0, 0.31, 0.5, 1.7}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Vec3 d(u(rng), u(rng), u(rng));
      const Vec3 image = box.minimum_image(d, strain);
      double best = 1e300;
      for (int k = -3; k <= 3; ++k)
        for (int i = -4; i <= 4; ++i)
          for (int j = -3; j <= 3; ++j)
            best = std::min(best, (d - Vec3(i * l + k * strain * l, k * l, j * l)).norm());
      // Only distances below L/2 are guaranteed unique/minimal by the rule; those are the
      // ones the neighbour list uses (box length > 2 × list cutoff).
      if (best < 0.5 * l) {
        EXPECT_NEAR(image.norm(), best, 1e-12);
      }
    }
  }
}

// Relative velocity across the boundary: with unwrapped positions, U_β − U_α computed from
// disturbances plus (d_y, 0, 0) equals the difference of the full velocities of the image.
TEST(LeesEdwards, RelativeImposedVelocityAcrossBoundary) {
  const double l = 10.0, strain = 0.37;
  const ShearBox box = ShearBox::lees_edwards(l);
  const Vec3 ra(1.0, 9.6, 2.0);
  const Vec3 rb(1.0 + 0.5 - strain * l, 0.3, 2.0);  // just above the top, wrapped to the bottom
  const Vec3 d = box.minimum_image(rb - ra, strain);
  EXPECT_NEAR(d.y(), 0.7, 1e-12);
  EXPECT_NEAR(d.x(), 0.5, 1e-12);
  // The image of β next to α is rb + (γL, L, 0); its imposed velocity minus α's is d_y.
  const Vec3 image = rb + Vec3(strain * l, l, 0.0);
  EXPECT_NEAR((geometry::imposed_velocity(image) - geometry::imposed_velocity(ra)).x(), d.y(), 1e-12);
}

// Identity 8: a configuration and its image under a shift of one particle by one box in y
// (with the γL x-offset) give identical forces and velocities relative to U∞.
TEST(LeesEdwards, Identity8_ImageShiftLeavesDisturbancesUnchanged) {
  const double l = 9.0;
  const int n = 40;
  auto positions = simulation::random_sequential_placement(n, l, 1.0, 5).positions;
  auto params = testing::paper_parameters();
  for (double strain : {0.0, 0.42, 1.3}) {
    model::SuspensionModel a(ShearBox::lees_edwards(l), n, params);
    std::vector<double> va(3 * n), vb(3 * n);
    a.initialize_contacts(strain, positions.data());
    a.velocities(strain, positions.data(), va.data());
    const Eigen::VectorXd disturbance_a = a.disturbance();
    for (int moved : {0, 7, 23}) {
      for (int k : {-1, 1}) {
        auto shifted = positions;
        shifted[3 * moved] += k * strain * l;
        shifted[3 * moved + 1] += k * l;
        model::SuspensionModel b(ShearBox::lees_edwards(l), n, params);
        b.initialize_contacts(strain, shifted.data());
        b.velocities(strain, shifted.data(), vb.data());
        EXPECT_LE((b.disturbance() - disturbance_a).cwiseAbs().maxCoeff(),
                  1e-10 * disturbance_a.cwiseAbs().maxCoeff())
            << "strain " << strain << " particle " << moved;
        // Full velocity of the moved particle differs by the imposed flow jump k·L in x.
        EXPECT_NEAR(vb[3 * moved] - va[3 * moved], k * l, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace lubdyn
