// Radii of polydisperse suspensions and their placement (docs/model.md §12): the bidisperse
// counts give the requested volume share and φ to one sphere; continuous distributions have
// number-mean 1 and the requested polydispersity to their sampling error; placement of a
// 1 : 1.4 mixture at φ = 0.45 leaves no pair closer than its target.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/particle_radii.hpp"

namespace lubdyn {
namespace {

using simulation::RadiiDistribution;
using simulation::RadiiSpec;

constexpr double kUnitVolume = 4.0 * std::numbers::pi / 3.0;

// Rounding each count to the nearest sphere moves the solid volume by at most half a sphere
// of each size: the tolerances below.
TEST(ParticleRadii, BidisperseCountsGiveTheVolumeShareAndFraction) {
  const double box = 20.0, phi = 0.45;
  for (const double ratio : {1.4, 2.0})
    for (const double share : {0.0, 0.3, 0.5, 1.0}) {
      const RadiiSpec spec{RadiiDistribution::bidisperse, ratio, share, 0.0};
      const auto radii = simulation::radii_for_volume_fraction(spec, phi, box, 1);
      double large = 0.0, total = 0.0;
      for (double a : radii) {
        EXPECT_TRUE(a == 1.0 || a == ratio);
        total += kUnitVolume * a * a * a;
        if (a == ratio) large += kUnitVolume * a * a * a;
      }
      const double l3 = box * box * box, half_large = 0.5 * kUnitVolume * ratio * ratio * ratio;
      EXPECT_NEAR(simulation::volume_fraction_of(radii, box), phi, (half_large + 0.5 * kUnitVolume) / l3);
      EXPECT_NEAR(large / total, share, (half_large + 0.5 * kUnitVolume) / total) << ratio << " " << share;
      EXPECT_TRUE(std::is_sorted(radii.rbegin(), radii.rend())) << "largest first";
      // Species 1 the large spheres, 0 the small; none when the share leaves one size only.
      const auto species = simulation::species_by_size(radii);
      if (share == 0.0 || share == 1.0) {
        EXPECT_TRUE(species.empty()) << share;
        continue;
      }
      ASSERT_EQ(species.size(), radii.size());
      for (std::size_t k = 0; k < radii.size(); ++k) EXPECT_EQ(species[k], radii[k] == ratio ? 1 : 0);
    }
}

// Number-mean radius 1 within 4 standard errors p/√N; the sample's std/mean within 4 of its own
// standard errors (≈ p/√(2N) for these nearly normal samples; lognormal's skew adds a little,
// covered by the factor); φ from the radii within 4 standard errors of the sum of a³.
TEST(ParticleRadii, ContinuousDistributionsHaveMeanOneAndThePolydispersity) {
  const double box = 30.0, phi = 0.45;
  for (const auto kind : {RadiiDistribution::lognormal, RadiiDistribution::uniform})
    for (const double p : {0.1, 0.2, 0.4}) {
      const RadiiSpec spec{kind, 1.4, 0.5, p};
      const auto radii = simulation::radii_for_volume_fraction(spec, phi, box, 7);
      const double n = static_cast<double>(radii.size());
      const double mean = std::accumulate(radii.begin(), radii.end(), 0.0) / n;
      double var = 0.0, cube = 0.0, cube2 = 0.0;
      for (double a : radii) {
        var += (a - mean) * (a - mean) / (n - 1.0);
        cube += a * a * a / n;
        cube2 += a * a * a * a * a * a / n;
      }
      EXPECT_NEAR(mean, 1.0, 4.0 * p / std::sqrt(n)) << p;
      EXPECT_NEAR(std::sqrt(var) / mean, p, 4.0 * p / std::sqrt(2.0 * n) * 1.5) << p;
      const double cube_error = std::sqrt((cube2 - cube * cube) / n);
      EXPECT_NEAR(simulation::volume_fraction_of(radii, box), phi, 4.0 * phi * cube_error / cube + kUnitVolume / (box * box * box))
          << p;
      if (kind == RadiiDistribution::uniform) {
        EXPECT_GE(radii.back(), 1.0 - std::sqrt(3.0) * p);
        EXPECT_LE(radii.front(), 1.0 + std::sqrt(3.0) * p);
      }
    }
}

TEST(ParticleRadii, ImpossibleSpecificationsAreRefused) {
  EXPECT_THROW(simulation::radii_for_volume_fraction({RadiiDistribution::bidisperse, -1.0, 0.5, 0.0}, 0.3, 10, 1),
               std::invalid_argument);
  EXPECT_THROW(simulation::radii_for_volume_fraction({RadiiDistribution::bidisperse, 1.4, 1.5, 0.0}, 0.3, 10, 1),
               std::invalid_argument);
  EXPECT_THROW(simulation::radii_for_volume_fraction({RadiiDistribution::uniform, 1.4, 0.5, 0.6}, 0.3, 10, 1),
               std::invalid_argument);
  EXPECT_THROW(simulation::radii_for_volume_fraction({RadiiDistribution::lognormal, 1.4, 0.5, -0.1}, 0.3, 10, 1),
               std::invalid_argument);
  EXPECT_THROW(simulation::radii_for_volume_fraction({}, 1e-4, 10, 1), std::invalid_argument);
}

// A 1 : 1.4 mixture (half the volume large) at φ = 0.45: placed at 0.8 of the radii, then
// pushed apart to the target of each pair; no pair ends closer than (a_i + a_j)(1 + g/2).
TEST(ParticleRadii, BidisperseMixturePlacesWithoutOverlapAtPhi045) {
  const double box = 14.0, target_gap = 0.038;
  const RadiiSpec spec{RadiiDistribution::bidisperse, 1.4, 0.5, 0.0};
  const auto radii = simulation::radii_for_volume_fraction(spec, 0.45, box, 3);
  auto placement = simulation::random_sequential_placement(radii, box, 0.8, 3);
  simulation::remove_overlaps(placement.positions, radii, box, target_gap);
  const auto& x = placement.positions;
  const auto geometry_box = geometry::ShearBox::lees_edwards(box);
  double worst = 1e300;
  for (const auto& pr : geometry::cell_search_pairs(geometry_box, x, 0.0, 3.0)) {
    const Vec3 d = geometry_box.minimum_image(
        Vec3(x[3 * pr.j] - x[3 * pr.i], x[3 * pr.j + 1] - x[3 * pr.i + 1], x[3 * pr.j + 2] - x[3 * pr.i + 2]), 0.0);
    const double required = (radii[pr.i] + radii[pr.j]) * (1.0 + 0.5 * target_gap);
    worst = std::min(worst, d.norm() - required);
  }
  EXPECT_GE(worst, -1e-12);
}

}  // namespace
}  // namespace lubdyn
