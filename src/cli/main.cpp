// lubdyn command line (../shared/INTERFACE.md): run, pair, --version.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "commands.hpp"
#include "thread_environment.hpp"
#include "lubdyn/io/config_reader.hpp"
#include "lubdyn/io/h5md_reader.hpp"
#include "lubdyn/simulation/run_driver.hpp"
#include "lubdyn/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lubdyn: dense non-Brownian suspensions in simple shear (lubrication, Hertz "
               "contact, Cundall–Strack friction, Lees–Edwards box)"};
  app.set_version_flag("--version", std::string("lubdyn ") + lubdyn::kVersion);
  app.require_subcommand(1);

  lubdyn::cli::RunArguments run_args;
  CLI::App* run = app.add_subcommand("run", "Shear a suspension: CONFIG.json → trajectory.h5, summary.json");
  run->add_option("config", run_args.config, "JSON config (keys: configs/README.md)")->required();
  run->add_option("--out", run_args.out, "Output directory (overrides output.dir)");
  run->add_flag("--resume", run_args.resume, "Continue from DIR/checkpoint.h5");
  run->add_flag("--force", run_args.force, "Write into a non-empty output directory");
  run->add_flag("--quiet,-q", run_args.quiet, "No progress lines on stderr");
  run->add_flag("--check", run_args.check, "Validate the config and exit (nothing is written)");
  run->add_option("--threads", run_args.threads, "Threads for the solver libraries (default 1)")
      ->check(CLI::Range(1, 1024));

  lubdyn::cli::PairArguments pair_args;
  CLI::App* pair = app.add_subcommand("pair", "Two-sphere collision in unbounded simple shear");
  pair->add_option("config", pair_args.config, "JSON config")->required();
  pair->add_option("--out", pair_args.out, "Output directory (overrides output.dir)");
  pair->add_flag("--force", pair_args.force, "Write into a non-empty output directory");
  pair->add_flag("--quiet,-q", pair_args.quiet, "No progress lines on stderr");
  pair->add_flag("--check", pair_args.check, "Validate the config and exit (nothing is written)");

  lubdyn::cli::AnalyzeArguments analyze_args;
  CLI::App* analyze = app.add_subcommand("analyze", "Diffusivity, structure and velocity statistics of H5MD trajectories");
  analyze->add_option("inputs", analyze_args.inputs, "Run directories or H5MD files (several: means and standard errors over runs)")
      ->required();
  analyze->add_option("--out", analyze_args.out, "Output directory (default: RUN_DIR/analysis)");
  analyze->add_flag("--force", analyze_args.force, "Write into a non-empty output directory");
  analyze->add_flag("--quiet,-q", analyze_args.quiet, "No progress lines on stderr");
  analyze->add_flag("--no-plots", analyze_args.no_plots, "Write the tables only (no matplotlib)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  lubdyn::cli::ensure_thread_environment(*run ? run_args.threads : 1, argv);
  try {
    if (*run) return lubdyn::cli::run_command(run_args);
    if (*pair) return lubdyn::cli::pair_command(pair_args);
    if (*analyze) return lubdyn::cli::analyze_command(analyze_args);
  } catch (const lubdyn::simulation::Interrupted& e) {
    std::fprintf(stderr, "lubdyn: %s\n", e.what());
    return 128 + e.signal();
  } catch (const lubdyn::io::ConfigError& e) {
    for (const auto& line : e.lines()) std::fprintf(stderr, "%s\n", line.c_str());
    return 2;
  } catch (const lubdyn::io::TrajectoryError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lubdyn: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
