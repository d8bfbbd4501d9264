#include "lubdyn/simulation/run_driver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lubdyn/simulation/integrator_factory.hpp"
#include "lubdyn/io/output_files.hpp"
#include "lubdyn/io/trajectory_writer.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/progress.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::simulation {
nlohmann::json run_simulation(const io::RunConfig& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();

  // Initial state.
  std::vector<double> initial;
  double placement_radius = 1.0;
  int overlap_sweeps = 0;
  int particles = config.particles.count;
  double volume_fraction = config.particles.volume_fraction;
  const double box_length = config.particles.box_length;
  if (!config.particles.initial_state.empty()) {
    initial = read_positions_csv(config.particles.initial_state);
    particles = static_cast<int>(initial.size() / 3);
    volume_fraction = io::volume_fraction_for(particles, box_length);
  } else {
    placement_radius = placement_radius_for(volume_fraction);
    initial = random_sequential_placement(particles, box_length, placement_radius,
                                          config.particles.seed).positions;
    // Radius restored: remove the overlaps down to the gap at which the Hertz force balances
    // the unit force, 2(ε − δ) (eq. 2.7).
    if (placement_radius < 1.0) {
      const auto& law = config.model.contact;
      overlap_sweeps = remove_overlaps(initial, box_length, 2.0 * (law.roughness - law.delta));
    }
  }

  const geometry::ShearBox box = geometry::ShearBox::lees_edwards(box_length);
  model::SuspensionModel model(box, particles, config.model);
  integrators::SundialsContext context;
  integrators::StateVector state(model.state_size(), context);
  std::copy(initial.begin(), initial.end(), state.data());
  integrators::StateVector frame_velocities(model.state_size(), context);

  const double start = config.run.initial_strain;
  double strain = start;
  model.initialize_contacts(strain, state.data());
  const double initial_min_gap = model.minimum_gap(strain, state.data());
  if (initial_min_gap < -config.max_overlap)
    throw OverlapError("initial state: particles overlap by " + std::to_string(-initial_min_gap) +
                       ", more than lubrication.max_overlap = " + std::to_string(config.max_overlap));
  auto integrator = make_integrator(config.integrator, model, state, strain, context);

  io::TrajectoryLayout layout;
  layout.particles = particles;
  layout.box_length = box_length;
  layout.velocities = config.output.velocities;
  layout.parameters = config.resolved;
  const std::string dir = options.output_dir;
  auto writer = io::create_h5md_writer((std::filesystem::path(dir) / "trajectory.h5").string(), layout);

  const double production_start = start + config.run.warmup_strain;
  const double end = production_start + config.run.strain;
  const auto frame_count = std::llround(config.run.strain / config.run.sample_interval);
  auto frame_time = [&](std::int64_t k) {
    return k >= frame_count ? end : production_start + static_cast<double>(k) * config.run.sample_interval;
  };
  const double tolerance = 1e-9 * std::max(1.0, std::abs(end));
  std::vector<double> angular(3 * static_cast<std::size_t>(particles));
  ProgressReporter progress(options.quiet, end - start);
  const auto contacts_per_particle = [&] { return 2.0 * static_cast<double>(model.contacts().size()) / particles; };
  double contacts_integral = 0.0;  // ∫ N_c dγ over production (time average, any step sizes)
  double min_gap_production = std::numeric_limits<double>::infinity();

  auto write_frame = [&](std::int64_t step) {
    model.velocities(strain, state.data(), frame_velocities.data());
    for (int p = 0; p < particles; ++p) {
      const Vec3 w = model.angular_velocity(p);
      for (int a = 0; a < 3; ++a) angular[3 * p + a] = w[a];
    }
    io::FrameData frame;
    frame.step = step;
    frame.strain = strain;
    frame.positions = state.span();
    if (config.output.velocities) {
      frame.velocities = frame_velocities.span();
      frame.angular_velocities = angular;
    }
    frame.contacts_per_particle = contacts_per_particle();
    frame.gap_floor_uses = model.counters().gap_floor_uses;
    writer->write_frame(frame);
  };

  std::int64_t next_frame = 0;
  std::int64_t steps = 0;
  for (;;) {
    if (next_frame <= frame_count && std::abs(strain - frame_time(next_frame)) <= tolerance) {
      write_frame(steps);
      ++next_frame;
    }
    if (strain >= end - tolerance) break;
    const double target = strain < production_start - tolerance ? production_start
                                                                 : frame_time(next_frame);
    const double before = strain;
    const double nc_before = contacts_per_particle();
    strain = integrator->step(model, strain, state, target);
    ++steps;

    const double gap = model.min_gap();
    if (gap < -config.max_overlap)
      throw OverlapError("overlap of depth " + std::to_string(-gap) + " exceeds lubrication.max_overlap = " +
                         std::to_string(config.max_overlap) + " at strain " + std::to_string(strain));
    if (before >= production_start - tolerance) {
      contacts_integral += nc_before * (strain - before);
      min_gap_production = std::min(min_gap_production, gap);
    }
    progress.update(strain - start, "Nc " + std::to_string(contacts_per_particle()));
  }
  writer->flush();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  progress.finish(end - start, "done");

  const auto& counters = model.counters();
  const double simulated = end - start;
  nlohmann::json summary = {
      {"lubdyn_version", kVersion},
      {"N", particles},
      {"volume_fraction", volume_fraction},
      {"box_length", box_length},
      {"strain", config.run.strain},
      {"warmup_strain", config.run.warmup_strain},
      {"final_strain", strain},
      {"steps", steps},
      {"integrator", integrator->name()},
      {"integrator_statistics", integrator_statistics(*integrator)},
      {"integrator_config", config.resolved.at("integrator")},
      {"solver", mobility::to_string(config.model.solver.kind)},
      {"threads", options.threads},
      {"frames", writer->frames()},
      {"contacts_per_particle_mean", config.run.strain > 0 ? contacts_integral / config.run.strain : 0.0},
      {"mobility_solves", counters.mobility_solves},
      {"cg_iterations", counters.cg_iterations},
      {"gap_floor_uses", counters.gap_floor_uses},
      {"contact_onsets", counters.contact_onsets},
      {"contact_losses", counters.contact_losses},
      {"cutoff_crossings_located", counters.cutoff_crossings},
      {"neighbour_list_builds", model.neighbour_list().builds()},
      {"placement_radius", placement_radius},
      {"overlap_removal_sweeps", overlap_sweeps},
      {"initial_min_gap", initial_min_gap},
      {"min_gap_production", std::isfinite(min_gap_production) ? nlohmann::json(min_gap_production) : nlohmann::json(nullptr)},
      {"wall_seconds", wall},
      {"strain_per_second", simulated / wall},
      {"seconds_per_strain", wall / simulated},
  };
  io::write_json_atomically((std::filesystem::path(dir) / "summary.json").string(), summary);
  return summary;
}

}  // namespace lubdyn::simulation
