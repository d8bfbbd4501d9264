#pragma once
// The subcommands behind src/cli/main.cpp.
#include <optional>
#include <string>
#include <vector>

namespace lubdyn::cli {

struct RunArguments {
  std::string config;
  std::string out;
  bool resume = false;
  bool force = false;
  bool quiet = false;
  bool check = false;
  int threads = 1;
};

struct PairArguments {
  std::string config;
  std::string out;
  bool force = false;
  bool quiet = false;
  bool check = false;
};

struct AnalyzeArguments {
  std::vector<std::string> inputs;
  std::string out;
  bool force = false;
  bool quiet = false;
  bool no_plots = false;
  double skip_strain = 0.0;
  std::optional<double> length_strain;
};

struct CampaignArguments {
  std::string campaign;   // CAMPAIGN.json (front end and expand)
  std::string directory;  // aggregate
  std::string out;
  std::string reuse;      // another campaign directory whose finished runs are copied
  int jobs = 1;
  bool dry_run = false;
  bool quiet = false;
};

int run_command(const RunArguments& args);
int campaign_run(const CampaignArguments& args);
int campaign_expand(const CampaignArguments& args);
int campaign_aggregate(const CampaignArguments& args);
int analyze_command(const AnalyzeArguments& args);
int pair_command(const PairArguments& args);

}  // namespace lubdyn::cli
