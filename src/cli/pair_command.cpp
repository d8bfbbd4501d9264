#include <cstdio>

#include "commands.hpp"
#include "lubdyn/io/output_files.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/simulation/pair_driver.hpp"

namespace lubdyn::cli {

int pair_command(const PairArguments& args) {
  io::PairConfig config = io::load_pair_config(args.config);
  if (args.check) {
    std::printf("%s: config OK\n", args.config.c_str());
    return 0;
  }
  const std::string dir = args.out.empty() ? config.output.dir : args.out;
  io::prepare_output_directory(dir, args.force);
  simulation::PairOptions options;
  options.output_dir = dir;
  const auto result = simulation::run_pair(config, options);
  if (!args.quiet) {
    const auto& s = result.summary;
    std::fprintf(stderr, "lubdyn: wrote %s/pair.csv, summary.json: y_final = %.8g (%s)\n", dir.c_str(),
                 s.at("y_final").get<double>(), s.at("stopped_by").get<std::string>().c_str());
  }
  return 0;
}

}  // namespace lubdyn::cli
