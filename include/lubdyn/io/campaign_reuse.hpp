#pragma once
// Runs shared between campaigns: a state point of one campaign that another has already run
// (fig3b's φ = 0.45 points are fig9a's) is copied, not run again.
#include <string>
#include <vector>

#include "lubdyn/io/campaign.hpp"

namespace lubdyn::io {

struct ReusedRun {
  std::string from;  // run name in the other campaign
  std::string to;    // run name in this one
};

/// The same run: equal configs once output.dir is set aside (each campaign names its own),
/// with the output keys compared as the run reads them (an absent key is its default).
bool same_run_config(const nlohmann::json& a, const nlohmann::json& b);

/// Copies into `dir`/runs/ every finished run (summary.json present) of the campaign directory
/// `other` whose config (`other`/configs/NAME.json, as its manifest lists them) is the same
/// run as one of `campaign`'s that `dir` has not started. Each copy goes to a temporary name
/// first and is renamed when complete, so an interrupted copy is never taken for a finished
/// run. Throws ConfigError naming the file when `other` is not a campaign directory.
std::vector<ReusedRun> reuse_finished_runs(const Campaign& campaign, const std::string& dir, const std::string& other);

}  // namespace lubdyn::io
