// lubdyn campaign: expand a campaign file into run configs, run them with Snakemake, and
// aggregate the results. Scheduling, resuming and failure isolation are Snakemake's.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "lubdyn/analysis/campaign_table.hpp"
#include "lubdyn/io/campaign.hpp"
#include "lubdyn/io/campaign_reuse.hpp"
#include "lubdyn/io/output_files.hpp"

namespace lubdyn::cli {
namespace {

namespace fs = std::filesystem;

/// Write `text` unless the file already holds exactly it (Snakemake reruns a job whose
/// input is newer than its output, so unchanged configs must keep their timestamps).
void write_if_changed(const fs::path& path, const std::string& text) {
  std::ifstream in(path);
  if (in) {
    std::stringstream old;
    old << in.rdbuf();
    if (old.str() == text) return;
  }
  const fs::path temporary = path.string() + ".tmp";
  std::ofstream(temporary) << text;
  fs::rename(temporary, path);
}

std::string own_executable() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("lubdyn") : p.string();
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void copy_shared_runs(const io::Campaign& c, const std::string& dir, const std::string& other, bool quiet) {
  const auto reused = io::reuse_finished_runs(c, dir, other);
  if (quiet) return;
  std::fprintf(stderr, "lubdyn: copied %zu finished run(s) from %s\n", reused.size(), other.c_str());
  for (const auto& r : reused) std::fprintf(stderr, "  %s <- %s\n", r.to.c_str(), r.from.c_str());
}

}  // namespace

int campaign_expand(const CampaignArguments& args) {
  const io::Campaign c = io::load_campaign(args.campaign);
  const std::string dir = args.out.empty() ? c.output : args.out;
  if (args.dry_run) {
    std::printf("%zu runs in %s (axes:", c.runs.size(), dir.c_str());
    for (const auto& a : c.axes) std::printf(" %s", a.c_str());
    std::printf(")\n");
    for (const auto& r : c.runs) std::printf("  %s  %s seed %lld\n", r.name.c_str(), r.parameters.dump().c_str(), static_cast<long long>(r.seed));
    return 0;
  }
  fs::create_directories(fs::path(dir) / "configs");
  nlohmann::json manifest = {{"campaign", fs::absolute(args.campaign).string()}, {"axes", c.axes}, {"runs", nlohmann::json::array()}};
  for (const auto& r : c.runs) {
    nlohmann::json config = r.config;
    config["output"]["dir"] = "runs/" + r.name;
    write_if_changed(fs::path(dir) / "configs" / (r.name + ".json"), config.dump(2) + "\n");
    manifest["runs"].push_back({{"name", r.name}, {"point", r.point}, {"seed", r.seed}, {"parameters", r.parameters},
                                {"config", "configs/" + r.name + ".json"}});
  }
  write_if_changed(fs::path(dir) / "manifest.json", manifest.dump(2) + "\n");
  if (!args.quiet) std::fprintf(stderr, "lubdyn: %zu run configs and manifest.json in %s\n", c.runs.size(), dir.c_str());
  if (!args.reuse.empty()) copy_shared_runs(c, dir, args.reuse, args.quiet);
  return 0;
}

int campaign_aggregate(const CampaignArguments& args) {
  const auto result = analysis::aggregate_campaign(args.directory);
  const auto failed = result.at("failed").size();
  if (!args.quiet) {
    std::fprintf(stderr, "lubdyn: wrote %s/campaign.csv (%zu state points, %zu failed or missing runs)\n",
                 args.directory.c_str(), result.at("points").size(), failed);
    for (const auto& f : result.at("failed"))
      std::fprintf(stderr, "  %s: %s\n", f.at("run").get<std::string>().c_str(), f.at("error").get<std::string>().c_str());
  }
  return failed ? 3 : 0;
}

int campaign_run(const CampaignArguments& args) {
  // Validate and expand first: a bad campaign stops before any work.
  const io::Campaign c = io::load_campaign(args.campaign);
  CampaignArguments expand = args;
  expand.dry_run = false;
  expand.quiet = true;
  expand.reuse.clear();  // copied below, where the messages are not silenced
  const std::string dir = args.out.empty() ? c.output : args.out;
  expand.out = dir;
  campaign_expand(expand);
  if (!args.reuse.empty() && !args.dry_run) copy_shared_runs(c, dir, args.reuse, args.quiet);
  const fs::path snakefile = fs::path(LUBDYN_SOURCE_DIR) / "workflow" / "Snakefile";
  std::string command = "snakemake --snakefile " + quoted(snakefile.string()) + " --directory " + quoted(dir) +
                        " --cores " + std::to_string(args.jobs) +
                        " --keep-going --rerun-incomplete --nolock --quiet --config lubdyn=" + quoted(own_executable());
  if (args.dry_run) command += " --dry-run";
  if (!args.quiet) std::fprintf(stderr, "lubdyn: %s\n", command.c_str());
  const int status = std::system(command.c_str());
  if (status == -1 || (WIFEXITED(status) && WEXITSTATUS(status) == 127))
    throw std::runtime_error("snakemake not found: install Debian's snakemake (scripts/setup-debian.sh does)");
  if (args.dry_run) return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  CampaignArguments aggregate = args;
  aggregate.directory = dir;
  const int aggregated = campaign_aggregate(aggregate);
  const fs::path plots = fs::path(LUBDYN_SOURCE_DIR) / "scripts" / "plot_campaign.py";
  if (fs::exists(plots) && !c.axes.empty())
    if (std::system(("/usr/bin/python3 " + quoted(plots.string()) + " " + quoted(dir) + " > /dev/null").c_str()) != 0)
      std::fprintf(stderr, "lubdyn: warning: campaign plots not drawn (matplotlib?); the table is in %s\n", dir.c_str());
  return aggregated != 0 ? aggregated : (WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1);
}

}  // namespace lubdyn::cli
