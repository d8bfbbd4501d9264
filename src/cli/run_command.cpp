#include <cstdio>

#include "commands.hpp"
#include "lubdyn/io/output_files.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/mobility/threading.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/particle_radii.hpp"
#include "lubdyn/simulation/run_driver.hpp"

namespace lubdyn::cli {

int run_command(const RunArguments& args) {
  // Validate everything before touching the output directory.
  io::RunConfig config = io::load_run_config(args.config);
  if (args.check) {
    int count = config.particles.count;
    double fraction = config.particles.volume_fraction;
    if (!config.particles.initial_state.empty()) {  // N and φ follow from the file: read it too
      const auto state = simulation::read_initial_state_csv(config.particles.initial_state);
      simulation::check_box_holds_radii(state.radii, config.particles.box_length, config.model.lubrication_cutoff,
                                        config.model.neighbour_skin, config.particles.initial_state);
      count = static_cast<int>(state.positions.size() / 3);
      fraction = simulation::volume_fraction_of(state.radii, count, config.particles.box_length);
    }
    std::printf("%s: config OK (N = %d, phi = %.4f)\n", args.config.c_str(), count, fraction);
    return 0;
  }
  const std::string dir = args.out.empty() ? config.output.dir : args.out;
  config.resolved["output"]["dir"] = dir;
  if (!args.resume) io::prepare_output_directory(dir, args.force);
  mobility::set_solver_threads(args.threads);

  simulation::RunOptions options;
  options.output_dir = dir;
  options.quiet = args.quiet;
  options.threads = args.threads;
  options.resume = args.resume;
  const auto summary = simulation::run_simulation(config, options);
  if (!args.quiet)
    std::fprintf(stderr, "lubdyn: wrote %s/summary.json (%.3g strain/s, N_c = %.3f)\n", dir.c_str(),
                 summary.at("strain_per_second").get<double>(),
                 summary.at("contacts_per_particle_mean").get<double>());
  return 0;
}

}  // namespace lubdyn::cli
