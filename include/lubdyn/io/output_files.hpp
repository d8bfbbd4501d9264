#pragma once
// Output directory policy and atomic small-file writes.
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace lubdyn::io {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Create `dir` (and parents). An existing non-empty directory is refused unless `force`
/// (then its files are left in place and overwritten one by one as the run writes them).
void prepare_output_directory(const std::string& dir, bool force);

/// Write JSON to `path` through a temporary file and rename(), so a reader never sees a
/// half-written file and an earlier version survives a failed write.
void write_json_atomically(const std::string& path, const nlohmann::json& value);

}  // namespace lubdyn::io
