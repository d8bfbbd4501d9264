// Neighbour search (MODEL.md §5): cell search equals the O(N²) search under Lees–Edwards at
// several strains, and the Verlet rebuild criterion never lets a close pair go missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/simulation/initial_state.hpp"

namespace lubdyn {
namespace {

using geometry::NeighbourPair;
using geometry::ShearBox;

std::vector<double> random_points(int n, double l, std::uint64_t seed, double spread = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spread * l, 2 * spread * l);  // unwrapped, off-cell
  std::vector<double> x(3 * n);
  for (double& v : x) v = u(rng);
  return x;
}

TEST(NeighbourList, CellSearchEqualsBruteForceUnderLeesEdwards) {
  for (double l : {8.0, 12.5, 20.0}) {
    const ShearBox box = ShearBox::lees_edwards(l);
    const auto x = random_points(400, l, 41);
    for (double strain : {0.0, 0.1, 0.25, 0.5, 0.99, 1.0, 2.37, -0.6}) {
      for (double cutoff : {2.5, 2.8, 3.9}) {
        if (2 * cutoff >= l) continue;
        auto expected = geometry::brute_force_pairs(box, x, strain, cutoff);
        const auto found = geometry::cell_search_pairs(box, x, strain, cutoff);
        ASSERT_FALSE(expected.empty());
        EXPECT_EQ(found, expected) << "L " << l << " strain " << strain << " cutoff " << cutoff;
      }
    }
  }
}

// Move particles with shear plus random non-affine motion in small steps; whenever the
// criterion says the list is still valid, every pair closer than `range` must be in it.
TEST(NeighbourList, VerletCriterionKeepsListComplete) {
  const double l = 12.0, range = 2.5, skin = 0.3;
  const ShearBox box = ShearBox::lees_edwards(l);
  auto x = simulation::random_sequential_placement(150, l, 1.0, 3).positions;
  geometry::NeighbourList list(range, skin);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.01);
  double strain = 0.0;
  const double dstrain = 0.005;
  int checks = 0;
  for (int step = 0; step < 600; ++step) {
    if (list.needs_rebuild(x, strain)) list.build(box, x, strain);
    const auto close = geometry::brute_force_pairs(box, x, strain, range);
    const auto& listed = list.pairs();
    for (const auto& p : close) {
      ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), p,
                                     [](const NeighbourPair& a, const NeighbourPair& b) {
                                       return a.i != b.i ? a.i < b.i : a.j < b.j;
                                     }))
          << "pair " << p.i << "," << p.j << " missing at strain " << strain;
      ++checks;
    }
    for (std::size_t i = 0; i < x.size() / 3; ++i) {
      x[3 * i] += x[3 * i + 1] * dstrain + noise(rng);  // affine shear + non-affine motion
      x[3 * i + 1] += noise(rng);
      x[3 * i + 2] += noise(rng);
    }
    strain += dstrain;
  }
  EXPECT_GT(list.builds(), 3);  // the criterion did fire
  EXPECT_GT(checks, 1000);
}

}  // namespace
}  // namespace lubdyn
