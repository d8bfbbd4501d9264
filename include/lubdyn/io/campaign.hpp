#pragma once
// Campaign files: a base config, sweep axes (a cartesian product, and zipped lists that vary
// together) over any config key ("section.key"), and seeds. Expansion gives one resolved run
// config per (state point, seed) with deterministic, readable names.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lubdyn::io {

struct CampaignRun {
  std::string name;        // e.g. "volume_fraction-0.3_friction-0.5_seed-2"
  std::string point;       // the same without the seed
  std::int64_t seed = 1;
  nlohmann::json parameters;  // swept key → value
  nlohmann::json config;      // the full run config
};

struct Campaign {
  std::string file;
  std::string output;  // campaign directory (campaign "output"), overridable by --out
  std::vector<std::string> axes;  // swept keys, in naming order
  std::vector<CampaignRun> runs;
};

/// Read, expand and validate (every run config through the run-config validator); throws
/// ConfigError listing every problem, naming the campaign file, the key and the run.
Campaign load_campaign(const std::string& path);

/// Set "section.key", or a nested "section.sub.key", in a config object (creating what is
/// missing); std::invalid_argument if a component on the way is not an object.
void set_config_key(nlohmann::json& config, const std::string& dotted, const nlohmann::json& value);

}  // namespace lubdyn::io
