// Smoke run of the main command: N ≈ 100, φ = 0.3, ε = 2e-3, μ = 0.5, one strain unit with
// AB4 at the paper's Δγ: it finishes, writes a readable trajectory without NaN, and reports
// the gap-floor count.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <fstream>

#include "cli_helpers.hpp"
#include "lubdyn/io/run_config.hpp"

namespace lubdyn {
namespace {

TEST(SmokeRun, HundredParticlesOneStrainUnit) {
  const auto dir = testing::scratch_directory("smoke");
  const nlohmann::json config = {
      {"particles", {{"volume_fraction", 0.3}, {"box_length", 11.2}, {"seed", 1}}},
      {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
      {"integrator", {{"kind", "ab4"}, {"dt", 2e-4}}},
      {"run", {{"strain", 1.0}, {"sample_interval", 0.25}}},
      {"output", {{"dir", (dir / "out").string()}}}};
  testing::write_text(dir / "c.json", config.dump());
  const auto r = testing::run_lubdyn("run --quiet " + (dir / "c.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;

  std::ifstream in(dir / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary.at("N").get<int>(), io::particle_count_for(0.3, 11.2));
  EXPECT_GE(summary.at("N").get<int>(), 95);
  EXPECT_EQ(summary.at("steps").get<int>(), 5000);
  EXPECT_TRUE(summary.contains("gap_floor_uses"));
  EXPECT_GE(summary.at("gap_floor_uses").get<long>(), 0);
  const double nc = summary.at("contacts_per_particle_mean").get<double>();
  EXPECT_TRUE(std::isfinite(nc));
  EXPECT_GT(nc, 0.0);  // at φ = 0.3 pairs do touch within one strain
  EXPECT_GT(summary.at("strain_per_second").get<double>(), 0.0);

  // time_breakdown: where this process's wall seconds went. Each part is timed over intervals
  // of its own inside the run's wall time, none nested in another, so no part is negative and
  // together they cannot exceed the wall time. Time counted twice shows as an "other" (the wall
  // time left over) below zero once it is more than what is left over: timing evaluate() a
  // second time as contacts gave −6.6 s. The solves and the assembly take time in any run; the
  // last check says the listed parts are all there are.
  const auto& breakdown = summary.at("time_breakdown");
  const double wall = breakdown.at("segment_wall_seconds").get<double>();
  EXPECT_DOUBLE_EQ(wall, summary.at("wall_seconds").get<double>());  // a fresh run: one segment
  double parts = 0.0;
  for (const char* part : {"setup", "neighbour_list", "assembly", "mobility_solve", "contacts", "output"}) {
    const double seconds = breakdown.at(part).get<double>();
    EXPECT_GE(seconds, 0.0) << part;
    parts += seconds;
  }
  EXPECT_GT(breakdown.at("mobility_solve").get<double>(), 0.0);
  EXPECT_GT(breakdown.at("assembly").get<double>(), 0.0);
  EXPECT_GE(breakdown.at("other").get<double>(), -1e-9 * wall);
  EXPECT_NEAR(parts + breakdown.at("other").get<double>(), wall, 1e-9 * wall);

  const hid_t file = H5Fopen((dir / "out" / "trajectory.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "/particles/all/position/value", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  hsize_t dims[3];
  const hid_t space = H5Dget_space(set);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], 5u);  // strain 0, 0.25, 0.5, 0.75, 1
  EXPECT_EQ(dims[1], static_cast<hsize_t>(summary.at("N").get<int>()));
  std::vector<double> values(dims[0] * dims[1] * dims[2]);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  for (double v : values) ASSERT_TRUE(std::isfinite(v));
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(file);
}

}  // namespace
}  // namespace lubdyn
