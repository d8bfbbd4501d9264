#pragma once
// Output directory policy, atomic small-file writes, and reading them back.
#include <optional>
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

/// A result file that exists but cannot be read as JSON (truncated, edited by hand, ...).
class CorruptFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Read a result file (summary.json, analysis.json, manifest.json): nullopt when it does not
/// exist; CorruptFileError, naming the file and the parse error, when it exists but does not
/// parse — a corrupt result is never read as a missing one.
std::optional<nlohmann::json> read_result_json(const std::string& path);

}  // namespace lubdyn::io
