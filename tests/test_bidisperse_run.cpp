// A bidisperse run end to end (docs/model.md §12): `particles.radii` places the spheres,
// the trajectory holds their radii and species, a run continued with --resume repeats the
// uninterrupted one bit for bit (the radii come back from the checkpoint), and `lubdyn
// analyze` reports D_yy and D_zz per species.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "cli_helpers.hpp"
#include "h5_helpers.hpp"
#include <nlohmann/json.hpp>

namespace lubdyn {
namespace {

nlohmann::json bidisperse_config(const std::filesystem::path& out, double strain) {
  return {{"particles",
           {{"volume_fraction", 0.3},
            {"box_length", 9.0},
            {"seed", 2},
            {"radii", {{"distribution", "bidisperse"}, {"ratio", 1.4}, {"large_volume_share", 0.5}}}}},
          {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
          {"run", {{"strain", strain}, {"sample_interval", 0.04}, {"checkpoint_interval", 0.08}}},
          {"output", {{"dir", out.string()}}}};
}

TEST(BidisperseRun, WritesRadiiAndSpeciesResumesAndAnalyzesPerSpecies) {
  const auto dir = testing::scratch_directory("bidisperse");
  testing::write_text(dir / "full.json", bidisperse_config(dir / "full", 0.48).dump());
  auto r = testing::run_lubdyn("run --quiet " + (dir / "full.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;

  // Radii: the counts of §12's formula, N_small = round(φL³/2 / v₁), N_large = round(φL³/2 /
  // (1.4³ v₁)); the species are 1 exactly for the large ones; φ of the radii as summarised.
  const auto radius = testing::read_all(dir / "full" / "trajectory.h5", "/particles/all/radius");
  const auto species = testing::read_all(dir / "full" / "trajectory.h5", "/particles/all/species");
  const double solid = 0.3 * 9.0 * 9.0 * 9.0, v1 = 4.0 * std::numbers::pi / 3.0;
  const long small = std::lround(0.5 * solid / v1), large = std::lround(0.5 * solid / (v1 * 1.4 * 1.4 * 1.4));
  ASSERT_EQ(radius.size(), static_cast<std::size_t>(small + large));
  ASSERT_EQ(species.size(), radius.size());
  long large_seen = 0;
  double volume = 0.0;
  for (std::size_t k = 0; k < radius.size(); ++k) {
    EXPECT_TRUE(radius[k] == 1.0 || radius[k] == 1.4) << radius[k];
    EXPECT_EQ(species[k], radius[k] == 1.4 ? 1.0 : 0.0);
    large_seen += radius[k] == 1.4;
    volume += v1 * radius[k] * radius[k] * radius[k];
  }
  EXPECT_EQ(large_seen, large);
  std::ifstream in(dir / "full" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_NEAR(summary.at("volume_fraction").get<double>(), volume / (9.0 * 9.0 * 9.0), 1e-12);
  EXPECT_EQ(summary.at("N").get<long>(), small + large);
  // No sphere overlaps another by more than the asperities after the start protocol.
  EXPECT_GT(summary.at("initial_min_gap").get<double>(), -0.01);

  // Half the run, then continued: the same frames, bit for bit.
  testing::write_text(dir / "half.json", bidisperse_config(dir / "split", 0.24).dump());
  r = testing::run_lubdyn("run --quiet " + (dir / "half.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  testing::write_text(dir / "rest.json", bidisperse_config(dir / "split", 0.48).dump());
  r = testing::run_lubdyn("run --quiet --resume " + (dir / "rest.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto full = testing::read_all(dir / "full" / "trajectory.h5", "/particles/all/position/value");
  const auto split = testing::read_all(dir / "split" / "trajectory.h5", "/particles/all/position/value");
  ASSERT_EQ(full.size(), split.size());
  EXPECT_TRUE(full == split) << "a resumed bidisperse run differs from the uninterrupted one";

  r = testing::run_lubdyn("analyze --quiet --no-plots " + (dir / "full").string() + " --out " +
                              (dir / "analysis").string(),
                          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream a(dir / "analysis" / "analysis.json");
  const auto analysis = nlohmann::json::parse(a);
  ASSERT_TRUE(analysis.at("species").is_object());
  EXPECT_EQ(analysis.at("species").at("0").at("count").get<long>(), small);
  EXPECT_EQ(analysis.at("species").at("1").at("count").get<long>(), large);
  EXPECT_NEAR(analysis.at("species").at("1").at("mean_radius").get<double>(), 1.4, 1e-14);
  for (const char* s : {"0", "1"})
    for (const char* key : {"D_yy", "D_zz"}) EXPECT_TRUE(std::isfinite(analysis.at("species").at(s).at(key).get<double>()));
}

}  // namespace
}  // namespace lubdyn

namespace lubdyn {
namespace {

// An initial state whose largest radius needs a larger box is refused by `run --check` as by
// `run`, naming the file, and nothing is written.
TEST(BidisperseRun, InitialStateRadiiTooLargeForTheBoxAreRefused) {
  const auto dir = testing::scratch_directory("bidisperse_box");
  testing::write_text(dir / "state.csv", "x,y,z,r\n1,1,1,1\n5,5,5,3\n");
  // Box 14 < 2 (3 (2 + 0.5) + 0.3) = 15.6, which radius 3 needs.
  const nlohmann::json config = {{"particles", {{"initial_state", (dir / "state.csv").string()}, {"box_length", 14.0}}},
                                 {"contact", {{"roughness", 0.002}, {"friction", 0.0}}},
                                 {"run", {{"strain", 0.008}, {"sample_interval", 0.008}}},
                                 {"output", {{"dir", (dir / "out").string()}}}};
  testing::write_text(dir / "c.json", config.dump());
  for (const char* verb : {"run --check ", "run --quiet "}) {
    const auto r = testing::run_lubdyn(std::string(verb) + (dir / "c.json").string(), dir);
    EXPECT_NE(r.status, 0) << verb;
    EXPECT_NE(r.err.find("state.csv: the largest radius 3"), std::string::npos) << verb << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

}  // namespace
}  // namespace lubdyn
