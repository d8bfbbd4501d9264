#pragma once
// Strict reading of a JSON config: every key read is declared with its type, default and
// allowed range; whatever is left over is an unknown key. All problems are collected and
// reported together, one line each, as "FILE: section.key: problem".
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lubdyn::io {

/// A config file that cannot be used. what() is the first line; lines() lists all problems.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<std::string> lines)
      : std::runtime_error(lines.empty() ? "config error" : lines.front()), lines_(std::move(lines)) {}
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

/// Range of a number: lo < x (or lo ≤ x), x < hi (or ≤ hi); absent bounds are not checked.
struct Range {
  std::optional<double> lo, hi;
  bool lo_inclusive = true, hi_inclusive = true;
  static Range positive() { return {0.0, std::nullopt, false, true}; }
  static Range non_negative() { return {0.0, std::nullopt, true, true}; }
  static Range open(double lo, double hi) { return {lo, hi, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range any() { return {}; }
  bool contains(double x) const;
  std::string describe() const;
};

/// Parse a JSON file; missing files and syntax errors become ConfigError naming the file.
nlohmann::json read_json_file(const std::string& path);

class ConfigReader {
 public:
  ConfigReader(std::string file, const nlohmann::json& root);

  /// Sections are JSON objects at the top level. A missing section reads as empty.
  void declare_section(const std::string& section);
  bool has(const std::string& section, const std::string& key) const;

  double number(const std::string& section, const std::string& key, std::optional<double> fallback,
                Range range);
  std::int64_t integer(const std::string& section, const std::string& key,
                       std::optional<std::int64_t> fallback, Range range);
  bool boolean(const std::string& section, const std::string& key, std::optional<bool> fallback);
  std::string string(const std::string& section, const std::string& key,
                     std::optional<std::string> fallback);
  /// A string from a fixed set of choices.
  std::string choice(const std::string& section, const std::string& key,
                     std::optional<std::string> fallback, const std::vector<std::string>& choices);
  std::vector<double> number_array(const std::string& section, const std::string& key,
                                   std::size_t size, std::optional<std::vector<double>> fallback);
  /// A list of finite numbers of any length (empty when absent).
  std::vector<double> number_list(const std::string& section, const std::string& key);

  /// The object at section.key (e.g. particles.radii), for a reader of its own (make one on
  /// {"section.key": object}, then merge_nested): marks the key known; null when absent, and
  /// an error when it is not an object.
  const nlohmann::json* object(const std::string& section, const std::string& key);
  /// Take a nested reader's problems (its unknown keys included) and its resolved values, as
  /// section.key, into this one.
  void merge_nested(ConfigReader& nested, const std::string& section, const std::string& key);

  /// Record a problem with a key (for checks that involve several keys).
  void error(const std::string& key_path, const std::string& problem);
  /// Mark a key as forbidden in this context (e.g. a CVODE key with kind = "ab4").
  void reject_if_present(const std::string& section, const std::string& key,
                         const std::string& reason);

  /// Report unknown sections/keys; throws ConfigError if any problem was recorded.
  void finish();
  /// The config as read, with every default filled in.
  const nlohmann::json& resolved() const { return resolved_; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json* lookup(const std::string& section, const std::string& key);
  std::string path(const std::string& section, const std::string& key) const;

  std::string file_;
  const nlohmann::json& root_;
  nlohmann::json resolved_ = nlohmann::json::object();
  std::set<std::string> known_sections_;
  std::set<std::string> known_keys_;  // "section.key"
  std::vector<std::string> errors_;
};

}  // namespace lubdyn::io
