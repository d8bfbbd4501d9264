#include "lubdyn/simulation/run_summary.hpp"

#include <algorithm>
#include <cmath>

#include "lubdyn/physics/stress.hpp"
#include "lubdyn/simulation/integrator_factory.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::simulation {
namespace {
nlohmann::json rheology_json(const std::vector<double>& integral, double strain);

/// The strains of run.shear_reversals at which the flow was reversed (all of them once the run
/// has finished; the checkpoint carries the count across a resume).
nlohmann::json made_reversals(const io::RunConfig& config, const io::RunProgress& progress) {
  const auto& listed = config.run.shear_reversals;
  const auto made = static_cast<std::size_t>(std::clamp<std::int64_t>(progress.reversals_done, 0, static_cast<std::int64_t>(listed.size())));
  return std::vector<double>(listed.begin(), listed.begin() + static_cast<std::ptrdiff_t>(made));
}
}  // namespace

nlohmann::json run_summary(const RunSummaryInputs& in) {
  const auto& config = in.config;
  const auto& progress = in.progress;
  const auto& counters = in.model.counters();
  const double simulated = progress.strain - in.start.start_strain;
  const auto steady = in.detector.steady_at();
  nlohmann::json summary = {
      {"lubdyn_version", kVersion},
      {"lubdyn_revision", revision()},
      {"N", in.start.particles},
      {"volume_fraction", in.start.volume_fraction},
      {"box_length", config.particles.box_length},
      {"strain", config.run.strain},
      {"warmup_strain", progress.production_start - in.start.start_strain},
      {"warmup", config.run.auto_warmup ? "auto" : "fixed"},
      {"steady_state_strain", steady ? nlohmann::json(*steady - in.start.start_strain) : nlohmann::json(nullptr)},
      {"warmup_window_means_Nc", in.detector.window_means()},
      {"final_strain", progress.strain},
      {"steps", progress.steps},
      {"integrator", in.integrator.name()},
      {"integrator_statistics", integrator_statistics(in.integrator)},
      {"integrator_config", config.resolved.at("integrator")},
      {"solver", mobility::to_string(config.model.solver.kind)},
      {"solver_choice", config.solver_choice},
      {"threads", in.threads},
      {"frames", in.frames},
      {"contacts_per_particle_mean", config.run.strain > 0 ? progress.contacts_integral / config.run.strain : 0.0},
      {"mobility_solves", counters.mobility_solves},
      {"cg_iterations", counters.cg_iterations},
      {"preconditioner_factorizations", counters.preconditioner_factorizations},
      {"gap_floor_uses", counters.gap_floor_uses},
      {"contact_onsets", counters.contact_onsets},
      {"contact_losses", counters.contact_losses},
      {"cutoff_crossings_located", counters.cutoff_crossings},
      {"spring_loss_restarts", counters.spring_loss_restarts},
      {"solver_fallbacks", counters.solver_fallbacks},
      {"neighbour_list_builds", in.model.neighbour_list().builds()},
      {"placement_radius", in.start.placement_radius},
      {"overlap_removal_sweeps", in.start.overlap_removal_sweeps},
      {"initial_min_gap", in.start.initial_min_gap},
      {"min_gap_production", io::finite_or_null(progress.min_gap_production)},
      {"segments", progress.segments},
      {"segment_revisions", io::segment_revisions(progress)},
      {"shear_reversals_made", made_reversals(config, progress)},
      {"wall_seconds", in.total_wall},
      {"cpu_seconds", io::finite_or_null(in.total_cpu)},
      {"strain_per_second", simulated / in.total_wall},
      {"seconds_per_strain", in.total_wall / simulated},
      {"time_breakdown", in.time_breakdown},
  };
  if (config.run.strain > 0.0) summary.update(rheology_json(progress.stress_production, config.run.strain));
  return summary;
}

model::StressComponents in_forward_shear_frame(const model::StressComponents& s, double shear_rate) {
  model::StressComponents f;
  f.einstein = physics::in_forward_shear_frame(s.einstein, shear_rate);
  f.hydrodynamic = physics::in_forward_shear_frame(s.hydrodynamic, shear_rate);
  f.contact_normal = physics::in_forward_shear_frame(s.contact_normal, shear_rate);
  f.contact_tangential = physics::in_forward_shear_frame(s.contact_tangential, shear_rate);
  return f;
}

void add_stress(std::vector<double>& integral, const model::StressComponents& s, double weight) {
  const Mat3* parts[4] = {&s.einstein, &s.hydrodynamic, &s.contact_normal, &s.contact_tangential};
  for (int p = 0; p < 4; ++p)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) integral[static_cast<std::size_t>(9 * p + 3 * i + j)] += weight * (*parts[p])(i, j);
}

std::array<std::array<double, 9>, 5> stress_frame(const std::vector<double>& integral, double strain) {
  std::array<std::array<double, 9>, 5> f{};
  const double scale = strain > 0.0 ? 1.0 / strain : 1.0;
  for (int p = 0; p < 4; ++p)
    for (int c = 0; c < 9; ++c) {
      const double v = scale * integral[static_cast<std::size_t>(9 * p + c)];
      f[static_cast<std::size_t>(p + 1)][static_cast<std::size_t>(c)] = v;
      f[0][static_cast<std::size_t>(c)] += v;
    }
  return f;
}

std::array<std::array<double, 9>, 5> stress_frame(const model::StressComponents& s) {
  std::vector<double> one(36, 0.0);
  add_stress(one, s, 1.0);
  return stress_frame(one, 0.0);
}

namespace {

/// η_r, N1, N2, Π of a production-mean σ_p, and η_r's parts (σ_xy of each).
nlohmann::json rheology_json(const std::vector<double>& integral, double strain) {
  const auto f = stress_frame(integral, strain);
  Mat3 total;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) total(i, j) = f[0][static_cast<std::size_t>(3 * i + j)];
  const physics::Rheology r = physics::rheology_of(total);
  return {{"eta_r", r.relative_viscosity},
          {"N1", r.first_normal_stress},
          {"N2", r.second_normal_stress},
          {"particle_pressure", r.particle_pressure},
          {"eta_r_components",
           {{"solvent", 1.0}, {"einstein", f[1][1]}, {"hydrodynamic", f[2][1]}, {"contact_normal", f[3][1]},
            {"contact_tangential", f[4][1]}}},
          {"particle_stress_mean", f[0]}};
}

}  // namespace

nlohmann::json segment_time_breakdown(const model::ModelTimes& t, const model::ModelTimes& s, double setup_seconds,
                                      double output_seconds, double wall) {
  const nlohmann::json parts = {{"setup", setup_seconds},
                                {"neighbour_list", t.neighbour_list - s.neighbour_list},
                                {"assembly", t.assembly - s.assembly},
                                {"mobility_solve", t.mobility_solve - s.mobility_solve},
                                {"contacts", t.contacts - s.contacts},
                                {"stress", t.stress - s.stress},
                                {"output", output_seconds}};
  double named = 0.0;
  for (const auto& [key, seconds] : parts.items()) named += seconds.get<double>();
  nlohmann::json breakdown = parts;
  breakdown["other"] = wall - named;
  breakdown["segment_wall_seconds"] = wall;
  return breakdown;
}

}  // namespace lubdyn::simulation
