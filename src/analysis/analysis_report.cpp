#include "lubdyn/analysis/analysis_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "lubdyn/io/output_files.hpp"

namespace lubdyn::analysis {
namespace {

nlohmann::json value_or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

/// Mean over the runs that have the value; null if none has it.
nlohmann::json mean_of(const std::vector<RunAnalysis>& runs, std::optional<double> RunAnalysis::*field) {
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.*field) v.push_back(*(r.*field));
  if (v.empty() || v.size() != runs.size()) return nullptr;
  return mean_and_standard_error(v).mean;
}

class Csv {
 public:
  Csv(const std::string& path, const std::string& header) : path_(path), out_(path + ".tmp") {
    if (!out_) throw io::OutputError(path + ": cannot write");
    out_.precision(10);
    out_ << header << '\n';
  }
  template <typename... T>
  void row(const T&... v) {
    int k = 0;
    ((out_ << (k++ ? "," : "") << v), ...);
    out_ << '\n';
  }
  void close() {
    out_.close();
    if (!out_) throw io::OutputError(path_ + ": write failed");
    std::filesystem::rename(path_ + ".tmp", path_);
  }

 private:
  std::string path_;
  std::ofstream out_;
};

/// Shape of C_yy(τ) over τ ≤ 5 strain (the paper's Fig. 8): its minimum, where it is, and the
/// number of alternations between lobes beyond ±0.05 (noise of that size makes plain sign
/// changes meaningless where C_yy ≈ 0): 0 for a monotone decay, 1 for one negative lobe,
/// ≥ 2 for an oscillation. Null without velocities.
nlohmann::json autocorrelation_shape(const RunAnalysis& r) {
  if (!r.velocity_autocorrelation) return nullptr;
  constexpr double kLobe = 0.05, kLagMax = 5.0;
  const auto& c = *r.velocity_autocorrelation;
  double smallest = 1.0, at = 0.0;
  int alternations = 0, lobe = 0;  // +1 / −1: the sign of the last lobe beyond ±kLobe
  for (std::size_t k = 0; k < c.lag.size() && c.lag[k] <= kLagMax + 1e-9; ++k) {
    if (c.msd[k] < smallest) {
      smallest = c.msd[k];
      at = c.lag[k];
    }
    const int sign = c.msd[k] > kLobe ? 1 : c.msd[k] < -kLobe ? -1 : 0;
    if (sign != 0 && lobe != 0 && sign != lobe) ++alternations;
    if (sign != 0) lobe = sign;
  }
  return {{"min", smallest}, {"lag_of_min", at}, {"lobe_alternations", alternations}, {"lag_max", kLagMax},
          {"lobe_threshold", kLobe}};
}

/// Standard error over the runs (null below two runs or when one lacks the value).
nlohmann::json stderr_of(const std::vector<RunAnalysis>& runs, std::optional<double> RunAnalysis::*field) {
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.*field) v.push_back(*(r.*field));
  if (v.size() < 2 || v.size() != runs.size()) return nullptr;
  return value_or_null(mean_and_standard_error(v).stderr_);
}

/// λ of the largest run-averaged S(q_y) among the λ where each run has its S_max window.
nlohmann::json peak_wavelength_of_mean(const std::vector<RunAnalysis>& runs) {
  const auto& first = runs.front();
  if (!first.s_max) return nullptr;
  std::optional<double> best, best_lambda;
  for (std::size_t k = 0; k < first.wavelength.size(); ++k) {
    if (!in_layer_window(first.wavelength[k], first.layer_lambda_min, first.layer_lambda_max)) continue;
    double mean = 0.0;
    for (const auto& r : runs) {
      if (k >= r.structure_factor.size() || r.wavelength[k] != first.wavelength[k]) return nullptr;
      mean += r.structure_factor[k] / static_cast<double>(runs.size());
    }
    if (!best || mean > *best) {
      best = mean;
      best_lambda = first.wavelength[k];
    }
  }
  return value_or_null(best_lambda);
}

}  // namespace

namespace {

const char* const kRheologyKeys[4] = {"eta_r", "N1", "N2", "particle_pressure"};

/// The rheology keys with standard errors: over runs, or over one run's 4 blocks; null when
/// an input has no stress series.
void add_rheology(nlohmann::json& out, const std::vector<RunAnalysis>& runs) {
  for (int q = 0; q < 4; ++q) {
    std::vector<double> values;
    for (const auto& r : runs)
      if (r.rheology) values.push_back((*r.rheology)[static_cast<std::size_t>(q)]);
    const std::string key = kRheologyKeys[q];
    if (values.size() != runs.size() || values.empty()) {
      out[key] = nullptr;
      out[key + "_stderr"] = nullptr;
      continue;
    }
    auto m = mean_and_standard_error(values);
    if (runs.size() == 1) {
      std::vector<double> blocks;
      for (const auto& b : runs[0].rheology_blocks) blocks.push_back(b[static_cast<std::size_t>(q)]);
      m.stderr_ = blocks.size() >= 2 ? mean_and_standard_error(blocks).stderr_ : std::nullopt;
    }
    out[key] = m.mean;
    out[key + "_stderr"] = value_or_null(m.stderr_);
  }
}

/// The `species` object (docs/model.md §12): per species, its D_yy and D_zz over the runs (or
/// one run's blocks), as for all particles; null when the runs have no species.
nlohmann::json species_summary(const std::vector<RunAnalysis>& runs) {
  if (runs.front().species.empty()) return nullptr;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& first : runs.front().species) {
    std::vector<double> dyy, dzz;
    const SpeciesDiffusion* only = nullptr;
    for (const auto& r : runs)
      for (const auto& d : r.species)
        if (d.species == first.species) {
          dyy.push_back(d.fit_y.diffusivity);
          dzz.push_back(d.fit_z.diffusivity);
          only = &d;
        }
    if (dyy.size() != runs.size()) continue;  // not in every run: no mean over the runs
    auto yy = mean_and_standard_error(dyy), zz = mean_and_standard_error(dzz);
    if (runs.size() == 1 && !only->block_d_yy.empty()) {
      yy.stderr_ = mean_and_standard_error(only->block_d_yy).stderr_;
      zz.stderr_ = mean_and_standard_error(only->block_d_zz).stderr_;
    }
    out[std::to_string(first.species)] = {{"count", first.count},
                                          {"mean_radius", first.mean_radius},
                                          {"D_yy", yy.mean},
                                          {"D_yy_stderr", value_or_null(yy.stderr_)},
                                          {"D_zz", zz.mean},
                                          {"D_zz_stderr", value_or_null(zz.stderr_)}};
  }
  return out;
}

}  // namespace

nlohmann::json combine_runs(const std::vector<RunAnalysis>& runs) {
  std::vector<double> dyy, dzz, gamma0;
  for (const auto& r : runs) {
    dyy.push_back(r.fit_y.diffusivity);
    dzz.push_back(r.fit_z.diffusivity);
    gamma0.push_back(r.fit_y.gamma0);
  }
  auto yy = mean_and_standard_error(dyy), zz = mean_and_standard_error(dzz);
  std::string method = "runs";
  if (runs.size() == 1) {
    method = runs[0].block_d_yy.empty() ? "none" : "blocks";
    if (!runs[0].block_d_yy.empty()) {
      yy.stderr_ = mean_and_standard_error(runs[0].block_d_yy).stderr_;
      zz.stderr_ = mean_and_standard_error(runs[0].block_d_zz).stderr_;
    }
  }
  nlohmann::json per_run = nlohmann::json::array();
  bool diffusive = true;
  for (const auto& r : runs) {
    diffusive = diffusive && r.fit_y.diffusive && r.fit_z.diffusive;
    per_run.push_back({{"path", r.path},
                       {"N", r.particles},
                       {"frames", r.frames},
                       {"skipped_frames", r.skipped_frames},
                       {"dropped_frames", r.dropped_frames},
                       {"frame_spacing", r.frame_spacing},
                       {"duration", r.duration},
                       {"D_yy", r.fit_y.diffusivity},
                       {"D_zz", r.fit_z.diffusivity},
                       {"gamma0_y", r.fit_y.gamma0},
                       {"gamma0_z", r.fit_z.gamma0},
                       {"fit_lag_max", r.fit_y.lag_max},
                       {"diffusive", r.fit_y.diffusive && r.fit_z.diffusive},
                       {"D_yy_blocks", r.block_d_yy},
                       {"S_max", value_or_null(r.s_max)},
                       {"S_max_wavelength", value_or_null(r.s_max_wavelength)},
                       {"structure_factor", {{"wavelength", r.wavelength}, {"S", r.structure_factor}}},
                       {"layer_order",
                        {{"strain", r.layer_order.strain},
                         {"S_peak", r.layer_order.peak},
                         {"wavelength", r.layer_order.wavelength},
                         {"N_c", r.layer_order.contacts_per_particle}}},
                       {"N_c", value_or_null(r.contacts_per_particle)},
                       {"sigma2_Uy", value_or_null(r.sigma2_uy)},
                       {"sigma2_Omega", value_or_null(r.sigma2_omega)},
                       {"C_yy_shape", autocorrelation_shape(r)},
                       {"eta_r", r.rheology ? nlohmann::json((*r.rheology)[0]) : nlohmann::json(nullptr)}});
  }
  nlohmann::json combined = {{"n_runs", runs.size()},
          {"box_length", value_or_null(runs.front().box_length)},
          {"D_yy", yy.mean},
          {"D_yy_stderr", value_or_null(yy.stderr_)},
          {"D_zz", zz.mean},
          {"D_zz_stderr", value_or_null(zz.stderr_)},
          {"stderr_method", method},
          {"gamma0", mean_and_standard_error(gamma0).mean},
          {"diffusive", diffusive},
          {"S_max", mean_of(runs, &RunAnalysis::s_max)},
          {"S_max_stderr", stderr_of(runs, &RunAnalysis::s_max)},
          {"S_max_wavelength", peak_wavelength_of_mean(runs)},
          {"N_c", mean_of(runs, &RunAnalysis::contacts_per_particle)},
          {"sigma2_Omega", mean_of(runs, &RunAnalysis::sigma2_omega)},
          {"sigma2_Uy", mean_of(runs, &RunAnalysis::sigma2_uy)},
          {"species", species_summary(runs)},
          {"runs", per_run},
          {"method",
           {{"msd", "over particles and every frame as time origin, lags up to half the trajectory"},
            {"fit", "eq. 4.1 by least squares from gamma0 (local log-slope within 0.85-1.15 from there on) "
                    "to a quarter of the trajectory"},
            {"stderr", "standard error over runs; with one run, over its 4 consecutive blocks"},
            {"S", "S(q_y) = |sum exp(i q_y y)|^2 / N averaged over frames, q_y = 2 pi k / L, lambda = L / k; "
                  "S_max: per run the peak of S over 1.6 <= lambda <= 2.4, then the mean over runs; "
                  "S_max_wavelength: the lambda of the peak of the run-averaged S"},
            {"layer_order", "per frame the largest |sum exp(i q_y y)|^2 / N over 1.6 <= lambda <= 2.4, "
                            "averaged over blocks of 5 strain (strain from the first analysed frame); "
                            "every frame in layer_order.csv; N_c: contacts per particle over the same blocks"},
            {"g", "g(r, theta): theta about the y axis, both orientations of each pair, normalised by "
                  "frames N rho V_bin"},
            {"radii", "S(q_y) and g(r, theta) count sphere centres, each sphere once whatever its radius; "
                      "species: D_yy and D_zz from the MSD over that species' spheres alone"},
            {"rheology", "eta_r = 1 + sigma_p,xy, N1, N2, Pi = -tr(sigma_p)/3 from /observables/stress, the mean "
                         "over the analysed frames after frame 0; stderr over runs, or over 4 blocks of one run"}}}};
  add_rheology(combined, runs);
  return combined;
}

std::vector<std::string> write_report(const std::string& dir, const std::vector<RunAnalysis>& runs,
                                      const nlohmann::json& summary) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  auto file = [&](const char* name) {
    written.push_back(name);
    return (fs::path(dir) / name).string();
  };
  {
    Csv csv(file("msd.csv"), "run,lag,msd_y,msd_z");
    for (std::size_t r = 0; r < runs.size(); ++r)
      for (std::size_t k = 0; k < runs[r].msd_y.lag.size(); ++k)
        csv.row(r, runs[r].msd_y.lag[k], runs[r].msd_y.msd[k], runs[r].msd_z.msd[k]);
    csv.close();
  }
  const double count = static_cast<double>(runs.size());
  if (!runs.front().structure_factor.empty()) {
    Csv csv(file("structure_factor.csv"), "k,q_y,wavelength,S");
    for (std::size_t k = 0; k < runs.front().structure_factor.size(); ++k) {
      double s = 0;
      for (const auto& r : runs) s += (k < r.structure_factor.size() ? r.structure_factor[k] : NAN) / count;
      csv.row(k + 1, runs.front().q[k], runs.front().wavelength[k], s);
    }
    csv.close();
  }
  if (!runs.front().frame_rheology.empty()) {
    Csv csv(file("rheology.csv"), "run,strain,shear_direction,eta_r,N1,N2,particle_pressure");
    for (std::size_t r = 0; r < runs.size(); ++r)
      for (std::size_t k = 0; k < runs[r].frame_rheology.size(); ++k) {
        const auto& v = runs[r].frame_rheology[k];
        csv.row(r, runs[r].frame_rheology_strain[k], runs[r].frame_shear_direction[k], v[0], v[1], v[2], v[3]);
      }
    csv.close();
  }
  if (!runs.front().frame_layer_order.empty()) {
    Csv csv(file("layer_order.csv"), "run,strain,S_peak,wavelength");
    for (std::size_t r = 0; r < runs.size(); ++r)
      for (std::size_t k = 0; k < runs[r].frame_layer_order.size(); ++k)
        csv.row(r, static_cast<double>(k) * runs[r].frame_spacing, runs[r].frame_layer_order[k],
                runs[r].frame_layer_wavelength[k]);
    csv.close();
  }
  if (const auto& first = runs.front(); first.box_length && !first.last_positions.empty()) {
    // The first input's last frame folded into the primary cell (Lees–Edwards: an image k
    // boxes up in y is shifted by k γ L in x), for the layer snapshots of the paper's Fig. 4.
    // Unequal radii go with it as a fourth column r, so that the file is a valid initial_state.
    const double l = *first.box_length;
    const bool radii = std::any_of(first.radii.begin(), first.radii.end(), [](double a) { return a != 1.0; }) &&
                       3 * first.radii.size() == first.last_positions.size();
    Csv csv(file("snapshot.csv"), radii ? "x,y,z,r" : "x,y,z");
    for (std::size_t i = 0; i + 2 < first.last_positions.size(); i += 3) {
      const double images = std::floor(first.last_positions[i + 1] / l);
      const auto fold = [l](double v) { return v - l * std::floor(v / l); };
      const double x = fold(first.last_positions[i] - images * first.last_strain * l);
      if (radii)
        csv.row(x, fold(first.last_positions[i + 1]), fold(first.last_positions[i + 2]), first.radii[i / 3]);
      else
        csv.row(x, fold(first.last_positions[i + 1]), fold(first.last_positions[i + 2]));
    }
    csv.close();
  }
  if (runs.front().pair_correlation) {
    const auto& g0 = *runs.front().pair_correlation;
    const std::size_t ny = g0.y_edges.size() - 1;
    Csv csv(file("pair_correlation.csv"), "r_lo,r_hi,theta_lo_deg,theta_hi_deg,g");
    for (std::size_t ix = 0; ix + 1 < g0.x_edges.size(); ++ix)
      for (std::size_t iy = 0; iy < ny; ++iy) {
        double g = 0;
        for (const auto& r : runs) g += r.pair_correlation ? r.pair_correlation->values[ix * ny + iy] / count : NAN;
        csv.row(g0.x_edges[ix], g0.x_edges[ix + 1], g0.y_edges[iy], g0.y_edges[iy + 1], g);
      }
    csv.close();
  }
  if (!runs.front().omega_density.empty()) {
    Csv csv(file("omega_histogram.csv"), "omega_lo,omega_hi,density");
    for (std::size_t b = 0; b < runs.front().omega_density.size(); ++b) {
      double d = 0;
      for (const auto& r : runs) d += (b < r.omega_density.size() ? r.omega_density[b] : NAN) / count;
      csv.row(runs.front().omega_edges[b], runs.front().omega_edges[b + 1], d);
    }
    csv.close();
  }
  if (runs.front().velocity_autocorrelation) {
    Csv csv(file("velocity_autocorrelation.csv"), "run,lag,C_yy");
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (runs[r].velocity_autocorrelation)
        for (std::size_t k = 0; k < runs[r].velocity_autocorrelation->lag.size(); ++k)
          csv.row(r, runs[r].velocity_autocorrelation->lag[k], runs[r].velocity_autocorrelation->msd[k]);
    csv.close();
  }
  if (runs.front().slip_map) {
    const auto& s0 = *runs.front().slip_map;
    const std::size_t ny = s0.y_edges.size() - 1;
    Csv csv(file("slip_map.csv"), "h_lo,h_hi,theta_lo_deg,theta_hi_deg,mean_dUt,count");
    for (std::size_t ix = 0; ix + 1 < s0.x_edges.size(); ++ix)
      for (std::size_t iy = 0; iy < ny; ++iy) {
        double sum = 0, n = 0;
        for (const auto& r : runs)
          if (r.slip_map && r.slip_map->counts[ix * ny + iy] > 0) {
            sum += r.slip_map->values[ix * ny + iy] * r.slip_map->counts[ix * ny + iy];
            n += r.slip_map->counts[ix * ny + iy];
          }
        csv.row(s0.x_edges[ix], s0.x_edges[ix + 1], s0.y_edges[iy], s0.y_edges[iy + 1], n > 0 ? sum / n : NAN, n);
      }
    csv.close();
  }
  io::write_json_atomically(file("analysis.json"), summary);
  return written;
}

}  // namespace lubdyn::analysis
