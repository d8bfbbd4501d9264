// Initial states (docs/model.md §7): random sequential placement and overlap removal give no
// overlaps and the requested volume fraction, up to φ = 0.50 at L = 20.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_helpers.hpp"
#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/simulation/initial_state.hpp"

namespace lubdyn {
namespace {

double smallest_gap(const std::vector<double>& x, double l) {
  const auto box = geometry::ShearBox::lees_edwards(l);
  double smallest = 1e300;
  for (const auto& p : geometry::cell_search_pairs(box, x, 0.0, 3.0)) {
    const Vec3 d = box.minimum_image(Vec3(x[3 * p.j] - x[3 * p.i], x[3 * p.j + 1] - x[3 * p.i + 1],
                                          x[3 * p.j + 2] - x[3 * p.i + 2]), 0.0);
    smallest = std::min(smallest, d.norm() - 2.0);
  }
  return smallest;
}

TEST(InitialState, PlacementHasNoOverlapsAndTheRequestedVolumeFraction) {
  const double l = 20.0, target_gap = 2 * (2e-3 - 1e-4);
  for (double phi : {0.25, 0.35, 0.45, 0.50}) {
    const int n = io::particle_count_for(phi, l);
    const double radius = simulation::placement_radius_for(phi);
    auto placement = simulation::random_sequential_placement(n, l, radius, 11);
    ASSERT_EQ(placement.positions.size(), 3u * n);
    if (radius < 1.0) simulation::remove_overlaps(placement.positions, l, target_gap);
    EXPECT_GE(smallest_gap(placement.positions, l), radius < 1.0 ? target_gap : 0.0) << phi;
    EXPECT_NEAR(io::volume_fraction_for(n, l), phi, 0.5 * (4.18879 / 8000.0)) << phi;  // N rounding
    for (double v : placement.positions) {
      EXPECT_GE(v, 0.0);
      EXPECT_LT(v, l);
    }
  }
}

TEST(InitialState, PlacementIsReproducibleFromTheSeed) {
  const auto a = simulation::random_sequential_placement(200, 15.0, 1.0, 5).positions;
  const auto b = simulation::random_sequential_placement(200, 15.0, 1.0, 5).positions;
  const auto c = simulation::random_sequential_placement(200, 15.0, 1.0, 6).positions;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(InitialState, CsvErrorsNameFileAndLine) {
  const auto dir = testing::scratch_directory("csv");
  testing::write_text(dir / "ok.csv", "x,y,z\n1,2,3\n4,5,6\n");
  EXPECT_EQ(simulation::read_positions_csv((dir / "ok.csv").string()).size(), 6u);
  testing::write_text(dir / "bad.csv", "x,y,z\n1,2,3\n4,nan,6\n");
  try {
    simulation::read_positions_csv((dir / "bad.csv").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  testing::write_text(dir / "short.csv", "1,2\n");
  EXPECT_THROW(simulation::read_positions_csv((dir / "short.csv").string()), std::runtime_error);
}

// The fourth column r: the radii, every row alike and positive.
TEST(InitialState, CsvRadiusColumn) {
  const auto dir = testing::scratch_directory("csv_r");
  testing::write_text(dir / "r.csv", "x,y,z,r\n1,2,3,1.4\n4,5,6,1\n");
  const auto state = simulation::read_initial_state_csv((dir / "r.csv").string());
  EXPECT_EQ(state.positions, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(state.radii, (std::vector<double>{1.4, 1.0}));
  testing::write_text(dir / "xyz.csv", "1,2,3\n4,5,6\n");
  EXPECT_TRUE(simulation::read_initial_state_csv((dir / "xyz.csv").string()).radii.empty());
  const auto message = [&](const char* name, const char* text) {
    testing::write_text(dir / name, text);
    try {
      simulation::read_initial_state_csv((dir / name).string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("mixed.csv", "1,2,3,1.4\n4,5,6\n").find("mixed.csv:2: 3 columns where the first row has 4"),
            std::string::npos);
  EXPECT_NE(message("zero.csv", "1,2,3,0\n4,5,6,1\n").find("zero.csv:1: radius r must be positive"), std::string::npos);
  EXPECT_NE(message("five.csv", "1,2,3,1,9\n4,5,6,1,9\n").find("more than 4 columns"), std::string::npos);
}

}  // namespace
}  // namespace lubdyn
