#include "lubdyn/io/campaign_reuse.hpp"

#include <filesystem>

#include "lubdyn/io/config_reader.hpp"
#include "lubdyn/io/run_config.hpp"

namespace lubdyn::io {

namespace fs = std::filesystem;

bool same_run_config(const nlohmann::json& a, const nlohmann::json& b) {
  nlohmann::json x = a, y = b;
  x.erase("output");
  y.erase("output");
  if (x != y) return false;
  const OutputConfig oa = parse_run_config(a, "reused run").output, ob = parse_run_config(b, "reused run").output;
  return oa.velocities == ob.velocities && oa.contacts == ob.contacts;
}

std::vector<ReusedRun> reuse_finished_runs(const Campaign& campaign, const std::string& dir, const std::string& other) {
  const fs::path from_dir(other), to_dir(dir);
  const nlohmann::json manifest = read_json_file((from_dir / "manifest.json").string());
  // The other campaign's finished runs and their configs.
  std::vector<std::pair<std::string, nlohmann::json>> finished;
  for (const auto& run : manifest.at("runs")) {
    const std::string name = run.at("name").get<std::string>();
    if (!fs::exists(from_dir / "runs" / name / "summary.json")) continue;
    const fs::path file = from_dir / run.at("config").get<std::string>();
    finished.emplace_back(name, read_json_file(file.string()));
    parse_run_config(finished.back().second, file.string());  // a config this lubdyn cannot read is named here
  }
  std::vector<ReusedRun> reused;
  for (const auto& run : campaign.runs) {
    const fs::path target = to_dir / "runs" / run.name;
    if (fs::exists(target)) continue;  // finished, or started here: never overwritten
    for (const auto& [name, config] : finished) {
      if (!same_run_config(run.config, config)) continue;
      const fs::path partial = to_dir / "runs" / (run.name + ".partial");
      fs::remove_all(partial);
      fs::create_directories(partial.parent_path());
      fs::copy(from_dir / "runs" / name, partial, fs::copy_options::recursive);
      fs::rename(partial, target);
      reused.push_back({name, run.name});
      break;
    }
  }
  return reused;
}

}  // namespace lubdyn::io
