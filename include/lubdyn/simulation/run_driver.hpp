#pragma once
// `lubdyn run`: initial state (or checkpoint) → warm-up → production with frames and
// checkpoints → summary. summary.json is written last and marks a finished run.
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

/// The run stopped on a numerical fault (NaN/Inf, a solve that failed); see failure.json.
class NumericalStop : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The run stopped on SIGTERM/SIGINT after writing a checkpoint; `signal()` is the number.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

struct RunOptions {
  std::string output_dir;  // already prepared
  bool quiet = false;
  bool resume = false;     // continue from output_dir/checkpoint.h5
  int threads = 1;
};

/// Run the simulation; writes DIR/trajectory.h5, DIR/checkpoint.h5 and returns the summary
/// (also written to DIR/summary.json, last).
nlohmann::json run_simulation(const io::RunConfig& config, const RunOptions& options);

}  // namespace lubdyn::simulation
