#include "lubdyn/simulation/run_driver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lubdyn/integrators/adams_bashforth4.hpp"
#include "lubdyn/io/output_files.hpp"
#include "lubdyn/io/trajectory_writer.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/progress.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::simulation {
namespace {

std::int64_t whole_steps(double strain, double dt) { return std::llround(strain / dt); }

}  // namespace

nlohmann::json run_simulation(const io::RunConfig& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (config.integrator.kind != io::IntegratorKind::ab4)
    throw std::runtime_error(config.file + ": integrator.kind: \"cvode\" is not available for "
                                           "lubdyn run in this version");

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
  integrators::AdamsBashforth4 integrator(config.integrator.dt, model.state_size(), context);
  integrators::StateVector frame_velocities(model.state_size(), context);

  io::TrajectoryLayout layout;
  layout.particles = particles;
  layout.box_length = box_length;
  layout.velocities = config.output.velocities;
  layout.parameters = config.resolved;
  const std::string dir = options.output_dir;
  auto writer = io::create_h5md_writer((std::filesystem::path(dir) / "trajectory.h5").string(), layout);

  const double dt = config.integrator.dt;
  const std::int64_t warmup_steps = whole_steps(config.run.warmup_strain, dt);
  const std::int64_t production_steps = whole_steps(config.run.strain, dt);
  const std::int64_t sample_every = std::max<std::int64_t>(1, whole_steps(config.run.sample_interval, dt));
  const std::int64_t total_steps = warmup_steps + production_steps;

  double strain = config.run.initial_strain;
  model.initialize_contacts(strain, state.data());
  std::vector<double> angular(3 * static_cast<std::size_t>(particles));

  const double initial_min_gap = model.minimum_gap(strain, state.data());
  if (initial_min_gap < -config.max_overlap)
    throw OverlapError("initial state: particles overlap by " + std::to_string(-initial_min_gap) +
                       ", more than lubrication.max_overlap = " + std::to_string(config.max_overlap));

  ProgressReporter progress(options.quiet, (total_steps)*dt);
  double contacts_sum = 0.0;
  std::int64_t contacts_samples = 0;
  double min_gap_production = std::numeric_limits<double>::infinity();
  const auto contacts_per_particle = [&] { return 2.0 * static_cast<double>(model.contacts().size()) / particles; };

  for (std::int64_t k = 0;; ++k) {
    const bool production = k >= warmup_steps;
    if (production && (k - warmup_steps) % sample_every == 0) {
      model.velocities(strain, state.data(), frame_velocities.data());
      for (int p = 0; p < particles; ++p) {
        const Vec3 w = model.angular_velocity(p);
        for (int a = 0; a < 3; ++a) angular[3 * p + a] = w[a];
      }
      io::FrameData frame;
      frame.step = k;
      frame.strain = strain;
      frame.positions = state.span();
      if (config.output.velocities) {
        frame.velocities = frame_velocities.span();
        frame.angular_velocities = angular;
      }
      frame.contacts_per_particle = contacts_per_particle();
      frame.gap_floor_uses = model.counters().gap_floor_uses;
      writer->write_frame(frame);
    }
    if (k == total_steps) break;

    strain = integrator.step(model, strain, state, strain + dt);

    const double gap = model.min_gap();
    if (gap < -config.max_overlap) {
      throw OverlapError("overlap of depth " + std::to_string(-gap) + " exceeds lubrication.max_overlap = " +
                         std::to_string(config.max_overlap) + " at strain " + std::to_string(strain));
    }
    if (k + 1 > warmup_steps) {
      contacts_sum += contacts_per_particle();
      ++contacts_samples;
      min_gap_production = std::min(min_gap_production, gap);
    }
    progress.update((k + 1) * dt, "Nc " + std::to_string(contacts_per_particle()));
  }
  writer->flush();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  progress.finish(total_steps * dt, "done");

  const auto& counters = model.counters();
  const double simulated = total_steps * dt;
  nlohmann::json summary = {
      {"lubdyn_version", kVersion},
      {"N", particles},
      {"volume_fraction", volume_fraction},
      {"box_length", box_length},
      {"strain", config.run.strain},
      {"warmup_strain", config.run.warmup_strain},
      {"final_strain", strain},
      {"steps", integrator.stats().steps},
      {"integrator", integrator.name()},
      {"dt", dt},
      {"solver", mobility::to_string(config.model.solver.kind)},
      {"threads", options.threads},
      {"frames", writer->frames()},
      {"contacts_per_particle_mean", contacts_samples ? contacts_sum / contacts_samples : 0.0},
      {"mobility_solves", counters.mobility_solves},
      {"cg_iterations", counters.cg_iterations},
      {"gap_floor_uses", counters.gap_floor_uses},
      {"contact_onsets", counters.contact_onsets},
      {"contact_losses", counters.contact_losses},
      {"neighbour_list_builds", model.neighbour_list().builds()},
      {"placement_radius", placement_radius},
      {"initial_min_gap", initial_min_gap},
      {"overlap_removal_sweeps", overlap_sweeps},
      {"min_gap_production", std::isfinite(min_gap_production) ? nlohmann::json(min_gap_production) : nlohmann::json(nullptr)},
      {"wall_seconds", wall},
      {"strain_per_second", simulated / wall},
      {"seconds_per_strain", wall / simulated},
  };
  io::write_json_atomically((std::filesystem::path(dir) / "summary.json").string(), summary);
  return summary;
}

}  // namespace lubdyn::simulation
