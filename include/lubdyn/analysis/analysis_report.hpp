#pragma once
// Combining per-run analyses (means and standard errors over runs, as the paper) and
// writing analysis.json plus the CSV tables that the plotting script reads.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lubdyn/analysis/trajectory_analysis.hpp"

namespace lubdyn::analysis {

/// analysis.json content: D_yy, D_yy_stderr, D_zz, D_zz_stderr, gamma0, S_max, N_c,
/// sigma2_Omega, sigma2_Uy, n_runs (null where the inputs cannot give a value) and per-run
/// details. Standard errors: over runs when there are ≥ 2, else over the 4 blocks of the
/// single run ("stderr_method").
nlohmann::json combine_runs(const std::vector<RunAnalysis>& runs);

/// Write analysis.json and msd.csv, structure_factor.csv, pair_correlation.csv,
/// omega_histogram.csv, velocity_autocorrelation.csv, slip_map.csv (those with data).
/// Returns the names of the files written.
std::vector<std::string> write_report(const std::string& dir, const std::vector<RunAnalysis>& runs,
                                      const nlohmann::json& summary);

}  // namespace lubdyn::analysis
