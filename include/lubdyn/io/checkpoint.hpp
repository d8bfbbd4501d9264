#pragma once
// Checkpoint files: the full state of a run (positions, contacts and springs, integrator
// history, counters, neighbour-list reference, driver progress) in one HDF5 file, written
// atomically: to PATH.tmp, the previous checkpoint renamed to PATH.prev, then PATH.tmp
// renamed to PATH. A reader therefore always finds a complete file at PATH or PATH.prev.
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lubdyn/integrators/integrator.hpp"
#include "lubdyn/model/suspension_model.hpp"

namespace lubdyn::io {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  nlohmann::json meta;             // driver progress, resolved config, version
  std::vector<double> positions;   // the integrator state (3N)
  std::vector<double> radii;       // by particle (empty: all 1; absent in older checkpoints)
  model::ModelSnapshot model;
  integrators::IntegratorSnapshot integrator;
};

void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);
/// Throws CheckpointError naming the file and what is missing or malformed.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace lubdyn::io
