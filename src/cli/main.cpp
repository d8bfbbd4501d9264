// lubdyn command line (README.md, "Commands"): run, pair, --version.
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
  app.set_version_flag("--version",
                       std::string("lubdyn ") + lubdyn::kVersion + " (revision " + lubdyn::revision() + ")");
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
  analyze->add_option("--skip", analyze_args.skip_strain,
                      "Leave out the first STRAIN of each trajectory (a transient not covered by the run's warm-up)")
      ->check(CLI::NonNegativeNumber);
  analyze->add_option("--length", analyze_args.length_strain,
                      "Use only the STRAIN after the skipped part of each trajectory (an analysis window)")
      ->check(CLI::PositiveNumber);

  lubdyn::cli::CampaignArguments campaign_args;
  CLI::App* campaign = app.add_subcommand("campaign", "Parameter sweeps × seeds on Snakemake (local cores or a cluster)");
  campaign->require_subcommand(0, 1);
  campaign->add_option("campaign", campaign_args.campaign, "Campaign JSON (configs/campaigns/README.md)");
  campaign->add_option("--out", campaign_args.out, "Campaign directory (overrides the campaign's \"output\")");
  campaign->add_option("--jobs,-j", campaign_args.jobs, "Runs at once (Snakemake --cores)")->check(CLI::PositiveNumber);
  campaign->add_option("--reuse", campaign_args.reuse,
                       "Copy the finished runs of this other campaign directory whose configs are this campaign's");
  campaign->add_flag("--dry-run", campaign_args.dry_run, "Show what would run");
  campaign->add_flag("--quiet,-q", campaign_args.quiet, "Less output");
  CLI::App* expand = campaign->add_subcommand("expand", "Write one run config per state point and seed, and manifest.json");
  expand->add_option("campaign", campaign_args.campaign, "Campaign JSON")->required();
  expand->add_option("--out", campaign_args.out, "Campaign directory");
  expand->add_option("--reuse", campaign_args.reuse,
                     "Copy the finished runs of this other campaign directory whose configs are this campaign's");
  expand->add_flag("--dry-run", campaign_args.dry_run, "List the runs, write nothing");
  expand->add_flag("--quiet,-q", campaign_args.quiet, "No messages");
  CLI::App* aggregate = campaign->add_subcommand("aggregate", "campaign.csv / campaign.json: means and standard errors over seeds");
  aggregate->add_option("directory", campaign_args.directory, "Campaign directory")->required();
  aggregate->add_flag("--quiet,-q", campaign_args.quiet, "No messages");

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
    if (*expand) return lubdyn::cli::campaign_expand(campaign_args);
    if (*aggregate) return lubdyn::cli::campaign_aggregate(campaign_args);
    if (*campaign) {
      if (campaign_args.campaign.empty()) throw std::runtime_error("campaign: give CAMPAIGN.json, or expand/aggregate");
      return lubdyn::cli::campaign_run(campaign_args);
    }
  } catch (const lubdyn::simulation::Interrupted& e) {
    std::fprintf(stderr, "lubdyn: %s\n", e.what());
    return 128 + e.signal();
  } catch (const lubdyn::simulation::OverlapError& e) {
    std::fprintf(stderr, "lubdyn: numerical fault: %s\n", e.what());
    return 4;
  } catch (const lubdyn::simulation::NumericalStop& e) {
    std::fprintf(stderr, "lubdyn: numerical fault: %s\n", e.what());
    return 4;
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
