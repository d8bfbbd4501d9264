// Neighbour search (docs/model.md §5): cell search equals the O(N²) search under Lees–Edwards at
// several strains, and the Verlet rebuild criterion never lets a close pair go missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <tuple>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/geometry/spatial_order.hpp"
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

// With radii each pair is listed within its own range, (a_i + a_j)(1 + h_c/2) + skin for
// range = a_max (2 + h_c): the brute-force pairs within that distance of each, no more.
TEST(NeighbourList, RadiiListEachPairWithinItsOwnRange) {
  const double l = 14.0, hc = 0.5, skin = 0.3, largest = 1.4;
  const ShearBox box = ShearBox::lees_edwards(l);
  const auto x = random_points(300, l, 8);
  std::vector<double> radii(300);
  for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = k % 3 == 0 ? largest : 1.0;
  geometry::NeighbourList list(largest * (2.0 + hc), skin);
  list.set_radii(radii);
  for (double strain : {0.0, 0.37}) {
    list.build(box, x, strain);
    std::vector<NeighbourPair> expected;
    for (const auto& p : geometry::brute_force_pairs(box, x, strain, list.list_cutoff())) {
      const Vec3 d = box.minimum_image(position_of(x.data(), p.j) - position_of(x.data(), p.i), strain);
      if (d.norm() < (radii[p.i] + radii[p.j]) * (1.0 + hc / 2.0) + skin) expected.push_back(p);
    }
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(list.pairs(), expected) << "strain " << strain;
    EXPECT_LT(list.pairs().size(), geometry::brute_force_pairs(box, x, strain, list.list_cutoff()).size());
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

// The slab numbering of A (geometry/spatial_order.hpp), worked by hand: L = 10, strain 0.5,
// cells of 2.5. Particle 1 sits one box up in y (unwrapped): folded back it moves to y = 1
// and, by the Lees–Edwards shift γL = 5, to x = 2 − 5 + 10 = 7, which puts it after particle
// 2 (x = 5) in the same slab and column; without the shift (x = 2) it would come before.
// Particle 0 (y = 9) is in the top slab, particle 3 in the first column (z = 1) of slab 0.
TEST(SlabOrder, SortsBySlabColumnThenXOfTheFoldedPositions) {
  const auto box = geometry::ShearBox::lees_edwards(10.0);
  const std::vector<double> x = {1, 9, 1, 2, 11, 6, 5, 1, 6, 5, 1, 1};
  EXPECT_EQ(geometry::slab_order(box, x, 0.5, 2.5), (std::vector<int>{3, 2, 1, 0}));
  EXPECT_THROW(geometry::slab_order(box, x, 0.5, 0.0), std::invalid_argument);
}

// On a random suspension the numbering is a permutation whose (slab, column, x) keys,
// recomputed here from the folded positions, never decrease: so each contiguous half of it
// (a thread's static share) holds whole slabs but one, the split the threads rely on.
TEST(SlabOrder, IsAPermutationSortedBySlabs) {
  const auto box = geometry::ShearBox::lees_edwards(12.0);
  const std::vector<double> x = random_points(300, 12.0, 5);  // unwrapped, up to a box outside
  const double cell = 2.5, strain = 0.37;
  const std::vector<int> order = geometry::slab_order(box, x, strain, cell);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int p = 0; p < 300; ++p) ASSERT_EQ(sorted[static_cast<std::size_t>(p)], p);
  const auto key = [&](int p) {
    const Vec3 r = box.wrap(Vec3(x[3 * p], x[3 * p + 1], x[3 * p + 2]), strain);
    return std::make_tuple(std::floor(r.y() / cell), std::floor(r.z() / cell), r.x());
  };
  for (std::size_t s = 1; s < order.size(); ++s) EXPECT_LE(key(order[s - 1]), key(order[s])) << "position " << s;
}

}  // namespace
}  // namespace lubdyn
