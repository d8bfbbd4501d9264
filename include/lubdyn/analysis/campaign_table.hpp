#pragma once
// `lubdyn campaign aggregate`: one row per state point with its parameters and the analysis
// keys as mean and standard error over the seeds that finished; failed or missing runs are
// listed with the last line of their log.
#include <string>

#include <nlohmann/json.hpp>

namespace lubdyn::analysis {

/// Reads DIR/manifest.json and every DIR/runs/NAME/{summary.json, analysis/analysis.json,
/// run.log}; writes DIR/campaign.csv and DIR/campaign.json and returns the latter.
nlohmann::json aggregate_campaign(const std::string& dir);

}  // namespace lubdyn::analysis
