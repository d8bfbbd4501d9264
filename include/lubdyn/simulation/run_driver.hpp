#pragma once
// `lubdyn run`: initial state → shear with the chosen integrator → trajectory and summary.
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "lubdyn/io/run_config.hpp"

namespace lubdyn::simulation {

/// The run stopped because particles overlap deeper than lubrication.max_overlap.
class OverlapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string output_dir;  // already prepared
  bool quiet = false;
  int threads = 1;
};

/// Run the simulation; writes DIR/trajectory.h5 and returns the summary (also written to
/// DIR/summary.json, last, as the completion marker of the run).
nlohmann::json run_simulation(const io::RunConfig& config, const RunOptions& options);

}  // namespace lubdyn::simulation
