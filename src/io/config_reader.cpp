#include "lubdyn/io/config_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace lubdyn::io {
namespace {

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string type_name(const nlohmann::json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  if (v.is_null()) return "null";
  return "an unknown value";
}

}  // namespace

bool Range::contains(double x) const {
  if (lo && (lo_inclusive ? x < *lo : x <= *lo)) return false;
  if (hi && (hi_inclusive ? x > *hi : x >= *hi)) return false;
  return true;
}

std::string Range::describe() const {
  if (lo && hi)
    return std::string("in ") + (lo_inclusive ? "[" : "(") + format_number(*lo) + ", " +
           format_number(*hi) + (hi_inclusive ? "]" : ")");
  if (lo) return std::string(lo_inclusive ? "≥ " : "> ") + format_number(*lo);
  if (hi) return std::string(hi_inclusive ? "≤ " : "< ") + format_number(*hi);
  return "any number";
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError({path + ": cannot open file"});
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow alike
    throw ConfigError({path + ": not valid JSON: " + e.what()});
  }
}

ConfigReader::ConfigReader(std::string file, const nlohmann::json& root)
    : file_(std::move(file)), root_(root) {
  if (!root_.is_object()) errors_.push_back(file_ + ": the config must be a JSON object");
}

std::string ConfigReader::path(const std::string& section, const std::string& key) const {
  return section.empty() ? key : section + "." + key;
}

void ConfigReader::declare_section(const std::string& section) {
  known_sections_.insert(section);
  if (!root_.is_object() || !root_.contains(section)) return;
  if (!root_.at(section).is_object())
    errors_.push_back(file_ + ": " + section + ": must be an object, got " +
                      type_name(root_.at(section)));
}

bool ConfigReader::has(const std::string& section, const std::string& key) const {
  if (!root_.is_object() || !root_.contains(section)) return false;
  const auto& s = root_.at(section);
  return s.is_object() && s.contains(key);
}

const nlohmann::json* ConfigReader::lookup(const std::string& section, const std::string& key) {
  known_sections_.insert(section);
  known_keys_.insert(path(section, key));
  if (!has(section, key)) return nullptr;
  return &root_.at(section).at(key);
}

void ConfigReader::error(const std::string& key_path, const std::string& problem) {
  errors_.push_back(file_ + ": " + key_path + ": " + problem);
}

double ConfigReader::number(const std::string& section, const std::string& key,
                            std::optional<double> fallback, Range range) {
  const nlohmann::json* v = lookup(section, key);
  double x = fallback.value_or(0.0);
  if (!v) {
    if (!fallback) error(path(section, key), "missing required key (a number " + range.describe() + ")");
  } else if (!v->is_number()) {
    error(path(section, key), "must be a number, got " + type_name(*v));
  } else {
    x = v->get<double>();
    if (!std::isfinite(x))
      error(path(section, key), "must be finite, got " + format_number(x));
    else if (!range.contains(x))
      error(path(section, key), "must be " + range.describe() + ", got " + format_number(x));
  }
  resolved_[section][key] = x;
  return x;
}

std::int64_t ConfigReader::integer(const std::string& section, const std::string& key,
                                   std::optional<std::int64_t> fallback, Range range) {
  const nlohmann::json* v = lookup(section, key);
  std::int64_t x = fallback.value_or(0);
  if (!v) {
    if (!fallback) error(path(section, key), "missing required key (an integer " + range.describe() + ")");
  } else if (!v->is_number_integer()) {
    error(path(section, key), "must be an integer, got " + type_name(*v) +
                                  (v->is_number() ? " with a fractional part" : ""));
  } else {
    x = v->get<std::int64_t>();
    if (!range.contains(static_cast<double>(x)))
      error(path(section, key), "must be " + range.describe() + ", got " + std::to_string(x));
  }
  resolved_[section][key] = x;
  return x;
}

bool ConfigReader::boolean(const std::string& section, const std::string& key,
                           std::optional<bool> fallback) {
  const nlohmann::json* v = lookup(section, key);
  bool x = fallback.value_or(false);
  if (!v) {
    if (!fallback) error(path(section, key), "missing required key (true or false)");
  } else if (!v->is_boolean()) {
    error(path(section, key), "must be true or false, got " + type_name(*v));
  } else {
    x = v->get<bool>();
  }
  resolved_[section][key] = x;
  return x;
}

std::string ConfigReader::string(const std::string& section, const std::string& key,
                                 std::optional<std::string> fallback) {
  const nlohmann::json* v = lookup(section, key);
  std::string x = fallback.value_or("");
  if (!v) {
    if (!fallback) error(path(section, key), "missing required key (a string)");
  } else if (!v->is_string()) {
    error(path(section, key), "must be a string, got " + type_name(*v));
  } else {
    x = v->get<std::string>();
  }
  resolved_[section][key] = x;
  return x;
}

std::string ConfigReader::choice(const std::string& section, const std::string& key,
                                 std::optional<std::string> fallback,
                                 const std::vector<std::string>& choices) {
  const std::size_t before = errors_.size();
  std::string x = string(section, key, fallback);
  if (errors_.size() != before) return x;
  bool ok = false;
  std::string list;
  for (const auto& c : choices) {
    ok = ok || c == x;
    list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  }
  if (!ok) error(path(section, key), "must be one of " + list + ", got \"" + x + "\"");
  return x;
}

std::vector<double> ConfigReader::number_array(const std::string& section, const std::string& key,
                                               std::size_t size,
                                               std::optional<std::vector<double>> fallback) {
  const nlohmann::json* v = lookup(section, key);
  std::vector<double> x = fallback.value_or(std::vector<double>(size, 0.0));
  const std::string expected = "an array of " + std::to_string(size) + " finite numbers";
  if (!v) {
    if (!fallback) error(path(section, key), "missing required key (" + expected + ")");
  } else if (!v->is_array() || v->size() != size) {
    error(path(section, key), "must be " + expected + ", got " + type_name(*v));
  } else {
    for (std::size_t k = 0; k < size; ++k) {
      const auto& e = (*v)[k];
      if (!e.is_number() || !std::isfinite(e.get<double>())) {
        error(path(section, key), "must be " + expected + " (element " + std::to_string(k) + " is not)");
        break;
      }
      x[k] = e.get<double>();
    }
  }
  resolved_[section][key] = x;
  return x;
}

std::vector<double> ConfigReader::number_list(const std::string& section, const std::string& key) {
  const nlohmann::json* v = lookup(section, key);
  std::vector<double> x;
  if (v && !v->is_array()) {
    error(path(section, key), "must be an array of finite numbers, got " + type_name(*v));
  } else if (v) {
    for (std::size_t k = 0; k < v->size(); ++k) {
      const auto& e = (*v)[k];
      if (!e.is_number() || !std::isfinite(e.get<double>())) {
        error(path(section, key), "must be an array of finite numbers (element " + std::to_string(k) + " is not)");
        break;
      }
      x.push_back(e.get<double>());
    }
  }
  resolved_[section][key] = x;
  return x;
}

const nlohmann::json* ConfigReader::object(const std::string& section, const std::string& key) {
  const nlohmann::json* v = lookup(section, key);
  if (v && !v->is_object()) {
    error(path(section, key), "must be an object, got " + type_name(*v));
    return nullptr;
  }
  return v;
}

void ConfigReader::merge_nested(ConfigReader& nested, const std::string& section, const std::string& key) {
  try {
    nested.finish();
  } catch (const ConfigError& e) {
    errors_.insert(errors_.end(), e.lines().begin(), e.lines().end());
  }
  const std::string name = path(section, key);
  resolved_[section][key] = nested.resolved().contains(name) ? nested.resolved().at(name) : nlohmann::json::object();
}

void ConfigReader::reject_if_present(const std::string& section, const std::string& key,
                                     const std::string& reason) {
  known_keys_.insert(path(section, key));
  if (has(section, key)) error(path(section, key), reason);
}

void ConfigReader::finish() {
  if (root_.is_object()) {
    for (const auto& [section, value] : root_.items()) {
      if (section == "comment" && value.is_string()) continue;  // free text, documented
      if (!known_sections_.count(section)) {
        std::string list;
        for (const auto& s : known_sections_) list += (list.empty() ? "" : ", ") + s;
        error(section, "unknown section (known: " + list + ")");
        continue;
      }
      if (!value.is_object()) continue;
      for (const auto& [key, unused] : value.items())
        if (!known_keys_.count(path(section, key))) {
          std::string list;
          for (const auto& k : known_keys_)
            if (k.rfind(section + ".", 0) == 0) list += (list.empty() ? "" : ", ") + k.substr(section.size() + 1);
          error(path(section, key), "unknown key (known in " + section + ": " + list + ")");
        }
    }
  }
  if (!errors_.empty()) throw ConfigError(errors_);
}

}  // namespace lubdyn::io
