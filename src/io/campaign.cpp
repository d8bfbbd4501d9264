#include "lubdyn/io/campaign.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>

#include "lubdyn/io/config_reader.hpp"
#include "lubdyn/io/run_config.hpp"

namespace lubdyn::io {
namespace {

/// The run-name part of a key: its last component ("friction" of "contact.friction",
/// "ratio" of "particles.radii.ratio").
std::string leaf(const std::string& dotted) { return dotted.substr(dotted.rfind('.') + 1); }

/// A swept value as it appears in run names, which are also directory names and words in the
/// workflow's shell commands: numbers as %g; the initial-state file by its stem (".../start-3.csv"
/// → "start-3"); in any other text each run of characters outside [A-Za-z0-9.+-] becomes one '_'.
std::string format_value(const std::string& key, const nlohmann::json& v) {
  if (v.is_number()) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v.get<double>());
    return text;
  }
  std::string text = v.is_string() ? v.get<std::string>() : v.dump();
  if (v.is_string() && leaf(key) == "initial_state") text = std::filesystem::path(text).stem().string();
  std::string safe;
  for (const char ch : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '+' || ch == '-';
    if (keep) safe += ch;
    else if (safe.empty() || safe.back() != '_') safe += '_';
  }
  while (!safe.empty() && safe.back() == '_') safe.pop_back();
  if (!safe.empty() && safe.front() == '_') safe.erase(0, 1);
  return safe.empty() ? "_" : safe;
}

}  // namespace

void set_config_key(nlohmann::json& config, const std::string& dotted, const nlohmann::json& value) {
  if (dotted.find('.') == std::string::npos) throw std::invalid_argument(dotted + ": not \"section.key\"");
  nlohmann::json* node = &config;
  std::size_t start = 0;
  for (auto dot = dotted.find('.'); dot != std::string::npos; start = dot + 1, dot = dotted.find('.', start)) {
    nlohmann::json& child = (*node)[dotted.substr(start, dot - start)];
    if (!child.is_null() && !child.is_object())
      throw std::invalid_argument(dotted.substr(0, dot) + " is not a section (an object) in the base config");
    node = &child;
  }
  (*node)[dotted.substr(start)] = value;
}

Campaign load_campaign(const std::string& path) {
  const nlohmann::json root = read_json_file(path);
  std::vector<std::string> errors;
  auto error = [&](const std::string& key, const std::string& what) { errors.push_back(path + ": " + key + ": " + what); };
  if (!root.is_object()) throw ConfigError({path + ": a campaign must be a JSON object"});
  for (const auto& [key, value] : root.items())
    if (!std::set<std::string>{"comment", "base", "product", "zip", "seeds", "output"}.count(key))
      error(key, "unknown key (known: comment, base, product, zip, seeds, output)");

  Campaign c;
  c.file = path;
  nlohmann::json base;
  if (!root.contains("base")) {
    error("base", "missing required key (a config object or the path of a config file)");
  } else if (root["base"].is_string()) {
    std::filesystem::path base_path = root["base"].get<std::string>();
    if (base_path.is_relative() && !std::filesystem::exists(base_path))
      base_path = std::filesystem::path(path).parent_path() / base_path;  // relative to the campaign file
    try {
      base = read_json_file(base_path.string());
    } catch (const ConfigError& e) {
      error("base", e.what());
    }
  } else if (root["base"].is_object()) {
    base = root["base"];
  } else {
    error("base", "must be a config object or a file path");
  }
  if (base.is_object()) base.erase("comment");

  // Axes: each product key is its own axis; all zip keys form one axis of tuples.
  std::vector<std::vector<std::pair<std::string, nlohmann::json>>> axes;  // per axis: list of settings
  std::vector<std::vector<std::vector<std::pair<std::string, nlohmann::json>>>> choices;
  if (root.contains("product")) {
    if (!root["product"].is_object()) error("product", "must be an object of \"section.key\": [values]");
    else
      for (const auto& [key, values] : root["product"].items()) {
        if (key.find('.') == std::string::npos) error("product." + key, "must be \"section.key\"");
        if (!values.is_array() || values.empty()) {
          error("product." + key, "must be a non-empty array of values");
          continue;
        }
        std::vector<std::vector<std::pair<std::string, nlohmann::json>>> options;
        for (const auto& v : values) options.push_back({{key, v}});
        choices.push_back(options);
        c.axes.push_back(key);
      }
  }
  if (root.contains("zip")) {
    if (!root["zip"].is_object() || root["zip"].empty()) error("zip", "must be an object of \"section.key\": [values]");
    else {
      std::size_t length = 0;
      bool ok = true;
      for (const auto& [key, values] : root["zip"].items()) {
        if (key.find('.') == std::string::npos) error("zip." + key, "must be \"section.key\"");
        if (!values.is_array() || values.empty()) {
          error("zip." + key, "must be a non-empty array of values");
          ok = false;
        } else if (length && values.size() != length) {
          error("zip." + key, "has " + std::to_string(values.size()) + " values, the other zip lists " + std::to_string(length));
          ok = false;
        } else {
          length = values.size();
        }
        c.axes.push_back(key);
      }
      if (ok) {
        std::vector<std::vector<std::pair<std::string, nlohmann::json>>> options(length);
        for (const auto& [key, values] : root["zip"].items())
          for (std::size_t k = 0; k < length; ++k) options[k].push_back({key, values[k]});
        choices.push_back(options);
      }
    }
  }
  std::vector<std::int64_t> seeds;
  if (!root.contains("seeds")) {
    seeds = {1};
  } else if (root["seeds"].is_number_integer() && root["seeds"].get<std::int64_t>() >= 1) {
    for (std::int64_t s = 1; s <= root["seeds"].get<std::int64_t>(); ++s) seeds.push_back(s);
  } else if (root["seeds"].is_array() && !root["seeds"].empty()) {
    for (const auto& s : root["seeds"])
      if (s.is_number_integer() && s.get<std::int64_t>() >= 0) seeds.push_back(s.get<std::int64_t>());
      else error("seeds", "list entries must be integers ≥ 0");
    if (std::set<std::int64_t>(seeds.begin(), seeds.end()).size() != seeds.size()) error("seeds", "seeds repeat");
  } else {
    error("seeds", "must be a count ≥ 1 or a list of integers");
  }
  if (root.contains("output") && !root["output"].is_string()) error("output", "must be a directory path");
  c.output = root.value("output", std::string("out/campaign"));
  if (!errors.empty()) throw ConfigError(errors);

  // Cartesian product over the axes (the last axis varies fastest), then seeds.
  std::vector<std::size_t> index(choices.size(), 0);
  for (bool done = false; !done;) {
    nlohmann::json point_config = base;
    nlohmann::json parameters = nlohmann::json::object();
    std::string point;
    for (std::size_t a = 0; a < choices.size(); ++a)
      for (const auto& [key, value] : choices[a][index[a]]) {
        try {
          set_config_key(point_config, key, value);
        } catch (const std::invalid_argument& e) {
          const std::string line = path + ": " + key + ": " + e.what();
          if (std::find(errors.begin(), errors.end(), line) == errors.end()) errors.push_back(line);
        }
        parameters[key] = value;
        if (!point.empty()) point += '_';
        point += leaf(key);
        point += '-';
        point += format_value(key, value);
      }
    if (point.empty()) point = "base";
    // A relative initial-state file is found next to the campaign file: the runs execute in
    // their campaign directory, not in the folder the campaign was written for.
    if (point_config.contains("particles") && point_config["particles"].is_object() &&
        point_config["particles"].contains("initial_state") && point_config["particles"]["initial_state"].is_string()) {
      const std::filesystem::path file = point_config["particles"]["initial_state"].get<std::string>();
      if (file.is_relative())
        point_config["particles"]["initial_state"] =
            (std::filesystem::absolute(path).parent_path() / file).lexically_normal().string();
    }
    for (const auto seed : seeds) {
      CampaignRun run;
      run.point = point;
      run.seed = seed;
      run.name = point + "_seed-" + std::to_string(seed);
      run.parameters = parameters;
      run.config = point_config;
      set_config_key(run.config, "particles.seed", seed);
      // The campaign gives each run its own output.dir; the base's other output keys
      // (velocities, contacts) are the runs' own and stay.
      if (run.config.contains("output") && run.config["output"].is_object()) {
        run.config["output"].erase("dir");
        if (run.config["output"].empty()) run.config.erase("output");
      }
      try {
        parse_run_config(run.config, path + " (run " + run.name + ")");
      } catch (const ConfigError& e) {
        for (const auto& line : e.lines()) errors.push_back(line);
      }
      c.runs.push_back(std::move(run));
    }
    // Advance the mixed-radix counter.
    done = true;
    for (std::size_t a = choices.size(); a-- > 0;) {
      if (++index[a] < choices[a].size()) {
        done = false;
        break;
      }
      index[a] = 0;
    }
  }
  std::set<std::string> names;
  for (const auto& r : c.runs)
    if (!names.insert(r.name).second) errors.push_back(path + ": two runs share the name " + r.name +
                       " (repeated sweep values, or files of the same name in different folders?)");
  if (!errors.empty()) throw ConfigError(errors);
  return c;
}

}  // namespace lubdyn::io
