#include "lubdyn/simulation/run_summary.hpp"

#include <cmath>

#include "lubdyn/simulation/integrator_factory.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::simulation {

nlohmann::json run_summary(const RunSummaryInputs& in) {
  const auto& config = in.config;
  const auto& progress = in.progress;
  const auto& counters = in.model.counters();
  const double simulated = progress.strain - in.start.start_strain;
  const auto steady = in.detector.steady_at();
  return {
      {"lubdyn_version", kVersion},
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
      {"min_gap_production", std::isfinite(progress.min_gap_production) ? nlohmann::json(progress.min_gap_production)
                                                                         : nlohmann::json(nullptr)},
      {"segments", progress.segments},
      {"wall_seconds", in.total_wall},
      {"strain_per_second", simulated / in.total_wall},
      {"seconds_per_strain", in.total_wall / simulated},
      {"time_breakdown", in.time_breakdown},
  };
}

nlohmann::json segment_time_breakdown(const model::ModelTimes& t, const model::ModelTimes& s, double setup_seconds,
                                      double output_seconds, double wall) {
  const nlohmann::json parts = {{"setup", setup_seconds},
                                {"neighbour_list", t.neighbour_list - s.neighbour_list},
                                {"assembly", t.assembly - s.assembly},
                                {"mobility_solve", t.mobility_solve - s.mobility_solve},
                                {"contacts", t.contacts - s.contacts},
                                {"output", output_seconds}};
  double named = 0.0;
  for (const auto& [key, seconds] : parts.items()) named += seconds.get<double>();
  nlohmann::json breakdown = parts;
  breakdown["other"] = wall - named;
  breakdown["segment_wall_seconds"] = wall;
  return breakdown;
}

}  // namespace lubdyn::simulation
