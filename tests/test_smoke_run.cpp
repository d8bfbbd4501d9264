// Smoke run of the main command: N ≈ 100, φ = 0.3, ε = 2e-3, μ = 0.5, one strain unit with
// AB4 at the paper's Δγ: it finishes, writes a readable trajectory without NaN, and reports
// the gap-floor count.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "cli_helpers.hpp"
#include "lubdyn/io/run_config.hpp"

namespace lubdyn {
namespace {

// The first line a shell command prints; empty if it fails.
std::string first_line_of(const std::string& command) {
  std::string out;
  if (FILE* pipe = ::popen((command + " 2> /dev/null").c_str(), "r")) {
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    if (::pclose(pipe) != 0) out.clear();
  }
  return out.substr(0, out.find_first_of("\r\n"));
}

// What cmake/write_revision.cmake records, asked of git now: the commit, if the source folder
// is the top of a git checkout, else "unknown".
std::string source_revision() {
  const std::string git = std::string("git -C '") + LUBDYN_SOURCE_DIR + "' ";
  const std::string top = first_line_of(git + "rev-parse --show-toplevel");
  std::error_code error;
  if (top.empty() || std::filesystem::canonical(top, error) != std::filesystem::canonical(LUBDYN_SOURCE_DIR, error))
    return "unknown";
  const std::string described = first_line_of(git + "describe --always --dirty --abbrev=12 --exclude='*'");
  return described.empty() ? "unknown" : described;
}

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
  // The run's cost in CPU seconds: some, and no more than its threads could spend in its wall
  // time (1% and 10 ms for the two clocks' reading points).
  const double cpu = summary.at("cpu_seconds").get<double>();
  EXPECT_GT(cpu, 0.0);
  EXPECT_LE(cpu, summary.at("threads").get<int>() * wall * 1.01 + 0.01);
  // The run names the source it was built from: the commit git reports for this tree now (a
  // binary older than the last commit fails here), or "unknown" outside a git checkout. Only
  // the commit is compared: the tree may have been edited since the build ("-dirty").
  const auto strip_dirty = [](std::string r) { return r.ends_with("-dirty") ? r.substr(0, r.size() - 6) : r; };
  EXPECT_EQ(strip_dirty(summary.at("lubdyn_revision").get<std::string>()), strip_dirty(source_revision()));
  double parts = 0.0;
  // Every part does work in a run of 5000 steps with frames (a timer that is not wired in
  // reads 0 and fails here).
  for (const char* part : {"setup", "neighbour_list", "assembly", "mobility_solve", "contacts", "stress", "output"}) {
    const double seconds = breakdown.at(part).get<double>();
    EXPECT_GT(seconds, 0.0) << part;
    parts += seconds;
  }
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

  // The stress series (docs/model.md §11): frames × 3 × 3; the total is the sum of its four
  // parts; frames 1 … 4 are the means over their 0.25 strain each, so their mean is the
  // production mean that summary.json's η_r, N1, N2 and Π come from (to rounding); the
  // Einstein part alone is 2.5φ in η_r.
  auto read = [&](const char* name) {
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    std::vector<double> v(dims[0] * 9);
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name;
    H5Dclose(d);
    return v;
  };
  const auto total = read("/observables/stress/value");
  std::vector<double> parts_sum(total.size(), 0.0);
  for (const char* part : {"/observables/stress_einstein/value", "/observables/stress_hydrodynamic/value",
                           "/observables/stress_contact_normal/value", "/observables/stress_contact_tangential/value"}) {
    const auto p = read(part);
    for (std::size_t k = 0; k < p.size(); ++k) parts_sum[k] += p[k];
  }
  for (std::size_t k = 0; k < total.size(); ++k) EXPECT_NEAR(total[k], parts_sum[k], 1e-12 * (1.0 + std::abs(total[k])));
  double xy = 0, xx_yy = 0, yy_zz = 0, trace = 0;
  for (std::size_t f = 1; f < dims[0]; ++f) {
    const double* s = total.data() + 9 * f;
    xy += s[1] / 4.0;
    xx_yy += (s[0] - s[4]) / 4.0;
    yy_zz += (s[4] - s[8]) / 4.0;
    trace += (s[0] + s[4] + s[8]) / 4.0;
  }
  EXPECT_NEAR(summary.at("eta_r").get<double>(), 1.0 + xy, 1e-12);
  EXPECT_NEAR(summary.at("N1").get<double>(), xx_yy, 1e-12);
  EXPECT_NEAR(summary.at("N2").get<double>(), yy_zz, 1e-12);
  EXPECT_NEAR(summary.at("particle_pressure").get<double>(), -trace / 3.0, 1e-12);
  // φ of the N spheres actually placed (the config's 0.3 rounds to a whole N).
  const double l = summary.at("box_length").get<double>();
  const double phi = summary.at("N").get<double>() * (4.0 * std::numbers::pi / 3.0) / (l * l * l);
  EXPECT_GT(summary.at("eta_r").get<double>(), 1.0 + 2.5 * phi);
  EXPECT_NEAR(summary.at("eta_r_components").at("einstein").get<double>(), 2.5 * phi, 1e-12);
  H5Fclose(file);
}

// gap_floor_uses counts the pair evaluations at the floor (docs/model.md §3). With the floor
// raised above the contact range 2ε, every touching pair is evaluated at the floor in every
// assembly, so the count is at least Σ_steps contacts(step) = N_c · (N/2) · steps (N_c the
// production mean of contacts per particle, sampled at each step's start, where the step's
// assembly is) — and with it the gap-floor series of the trajectory must be non-zero. With the
// default floor (1e-6) gaps that small are rare at φ = 0.3: fewer uses than contacts.
TEST(SmokeRun, GapFloorUsesAreCounted) {
  const auto dir = testing::scratch_directory("smoke-gap-floor");
  nlohmann::json config = {
      {"particles", {{"volume_fraction", 0.3}, {"box_length", 11.2}, {"seed", 1}}},
      {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
      {"lubrication", {{"gap_floor", 0.01}}},
      {"run", {{"strain", 0.2}, {"sample_interval", 0.1}}},
      {"output", {{"dir", (dir / "raised").string()}}}};
  testing::write_text(dir / "raised.json", config.dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (dir / "raised.json").string(), dir).status, 0);
  config["lubrication"] = nlohmann::json::object();
  config["output"]["dir"] = (dir / "default").string();
  testing::write_text(dir / "default.json", config.dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (dir / "default.json").string(), dir).status, 0);
  auto summary_of = [&](const char* run) {
    std::ifstream in(dir / run / "summary.json");
    return nlohmann::json::parse(in);
  };
  const auto raised = summary_of("raised"), standard = summary_of("default");
  const double contact_steps = raised.at("contacts_per_particle_mean").get<double>() * raised.at("N").get<double>() /
                               2.0 * raised.at("steps").get<double>();
  ASSERT_GT(contact_steps, 100.0);  // pairs do touch
  EXPECT_GE(raised.at("gap_floor_uses").get<double>(), contact_steps * (1.0 - 1e-9));
  EXPECT_LT(standard.at("gap_floor_uses").get<double>(), contact_steps);
}

}  // namespace
}  // namespace lubdyn
