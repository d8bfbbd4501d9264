// Many-body check of the adaptive integrator: N = 200, φ = 0.40 (initial_state_N200.csv),
// ε = 2e-3, μ = 0.5, 5 strain units with AB4 (Δγ = 2e-4) and with CVODE (defaults), same
// start. The trajectories decorrelate (the dynamics is chaotic), so what must agree are the
// statistics: the strain averages of contacts per particle N_c and of σ_U² (variance of U_y),
// within 3 combined standard errors estimated from block averages (10 blocks of 0.5 strain).
// Writes many_body_comparison.json with the means, errors and the cost of each integrator.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lubdyn/io/run_config.hpp"
#include "lubdyn/simulation/run_driver.hpp"

namespace lubdyn {
namespace {

std::vector<double> read_dataset(hid_t file, const char* name, std::vector<hsize_t>& dims) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  dims.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  std::vector<double> v(total);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

struct Series {
  std::vector<double> contacts, sigma2_uy;
  nlohmann::json summary;
};

Series simulate(const nlohmann::json& integrator, const std::filesystem::path& dir) {
  const nlohmann::json j = {
      {"particles", {{"initial_state", std::string(LUBDYN_SOURCE_DIR) + "/validation/adaptive/initial_state_N200.csv"},
                     {"box_length", 12.79}}},
      {"contact", {{"roughness", 2e-3}, {"friction", 0.5}}},
      {"integrator", integrator},
      {"solver", {{"kind", "cg"}, {"tolerance", 1e-10}}},
      {"run", {{"strain", 5.0}, {"sample_interval", 0.05}}},
      {"output", {{"dir", dir.string()}}}};
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  simulation::RunOptions options;
  options.output_dir = dir.string();
  options.quiet = true;
  Series s;
  s.summary = simulation::run_simulation(io::parse_run_config(j, "many-body"), options);
  const hid_t file = H5Fopen((dir / "trajectory.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::vector<hsize_t> dims;
  s.contacts = read_dataset(file, "/observables/contacts_per_particle/value", dims);
  const auto velocity = read_dataset(file, "/particles/all/velocity/value", dims);
  H5Fclose(file);
  const std::size_t frames = dims[0], n = dims[1];
  for (std::size_t f = 0; f < frames; ++f) {
    double mean = 0, square = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double uy = velocity[(f * n + i) * 3 + 1];
      mean += uy;
      square += uy * uy;
    }
    mean /= n;
    s.sigma2_uy.push_back(square / n - mean * mean);
  }
  return s;
}

/// Mean over frames after the first, and its standard error from `blocks` block means.
std::pair<double, double> block_mean(const std::vector<double>& v, int blocks) {
  const std::size_t usable = (v.size() - 1) / blocks * blocks;
  std::vector<double> means(blocks, 0.0);
  for (std::size_t k = 0; k < usable; ++k) means[k * blocks / usable] += v[1 + k] / (usable / blocks);
  double mean = 0, var = 0;
  for (double m : means) mean += m / blocks;
  for (double m : means) var += (m - mean) * (m - mean) / (blocks - 1);
  return {mean, std::sqrt(var / blocks)};
}

TEST(AdaptiveVsFixed, ManyBodyStatisticsAgree) {
  const auto base = std::filesystem::temp_directory_path() / "lubdyn-many-body";
  const Series fixed = simulate({{"kind", "ab4"}, {"dt", 2e-4}}, base / "ab4");
  const Series adaptive = simulate({{"kind", "cvode"}}, base / "cvode");
  nlohmann::json report;
  for (const auto& [name, a, b] : {std::tuple{"contacts_per_particle", fixed.contacts, adaptive.contacts},
                                   std::tuple{"sigma2_Uy", fixed.sigma2_uy, adaptive.sigma2_uy}}) {
    const auto [ma, ea] = block_mean(a, 10);
    const auto [mb, eb] = block_mean(b, 10);
    report[name] = {{"ab4_mean", ma}, {"ab4_stderr", ea}, {"cvode_mean", mb}, {"cvode_stderr", eb}};
    EXPECT_LT(std::abs(ma - mb), 3 * std::hypot(ea, eb)) << name;
  }
  for (const auto& [name, s] : {std::pair{"ab4", fixed.summary}, std::pair{"cvode", adaptive.summary}}) {
    report["cost"][name] = {{"wall_seconds_per_strain", s.at("seconds_per_strain")},
                            {"mobility_solves_per_strain", s.at("mobility_solves").get<double>() / 5.0},
                            {"integrator_statistics", s.at("integrator_statistics")}};
  }
  std::ofstream("many_body_comparison.json") << report.dump(2) << '\n';
}

}  // namespace
}  // namespace lubdyn
