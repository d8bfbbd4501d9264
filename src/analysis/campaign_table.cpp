#include "lubdyn/analysis/campaign_table.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "lubdyn/analysis/diffusion.hpp"
#include "lubdyn/io/output_files.hpp"

namespace lubdyn::analysis {
namespace {

namespace fs = std::filesystem;

const char* const kAnalysisKeys[] = {"D_yy", "D_zz", "S_max", "N_c", "sigma2_Omega", "sigma2_Uy",
                                     "eta_r", "N1", "N2", "particle_pressure"};
const char* const kSummaryKeys[] = {"strain_per_second", "cpu_seconds", "steady_state_strain",
                                    "contacts_per_particle_mean"};

std::optional<nlohmann::json> read_json(const fs::path& p) { return io::read_result_json(p.string()); }

std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

nlohmann::json aggregate_campaign(const std::string& dir) {
  const auto manifest = read_json(fs::path(dir) / "manifest.json");
  if (!manifest) throw std::runtime_error(dir + "/manifest.json: missing (run `lubdyn campaign expand` first)");
  const auto& axes = manifest->at("axes");

  struct Point {
    nlohmann::json parameters;
    std::vector<std::int64_t> seeds;
    std::map<std::string, std::vector<double>> values;
    int finished = 0;
  };
  std::map<std::string, Point> points;
  std::vector<std::string> order;
  nlohmann::json failed = nlohmann::json::array();
  std::set<std::string> species_keys;
  for (const auto& run : manifest->at("runs")) {
    const std::string name = run.at("name"), point = run.at("point");
    if (!points.count(point)) order.push_back(point);
    Point& p = points[point];
    p.parameters = run.at("parameters");
    p.seeds.push_back(run.at("seed").get<std::int64_t>());
    const fs::path run_dir = fs::path(dir) / "runs" / name;
    std::optional<nlohmann::json> summary, analysis;
    try {
      summary = read_json(run_dir / "summary.json");
      analysis = read_json(run_dir / "analysis" / "analysis.json");
    } catch (const io::CorruptFileError& e) {  // reported as such, not as a run still missing
      failed.push_back({{"run", name}, {"error", std::string("corrupt result: ") + e.what()}});
      continue;
    }
    if (!summary || !analysis) {
      std::string why = last_line(run_dir / "run.log");
      if (why.empty()) why = fs::exists(run_dir / "checkpoint.h5") ? "unfinished (checkpoint present)" : "not run";
      else if (summary && !analysis) why = "analysis missing: " + why;
      failed.push_back({{"run", name}, {"error", why}});
      continue;
    }
    ++p.finished;
    for (const char* key : kAnalysisKeys)
      if (analysis->contains(key) && analysis->at(key).is_number()) p.values[key].push_back(analysis->at(key).get<double>());
    for (const char* key : kSummaryKeys)
      if (summary->contains(key) && summary->at(key).is_number()) p.values[key].push_back(summary->at(key).get<double>());
    // Runs of several sizes (docs/model.md §12): each species' D_yy and D_zz as columns of their own.
    if (analysis->contains("species") && analysis->at("species").is_object())
      for (const auto& [species, d] : analysis->at("species").items())
        for (const char* key : {"D_yy", "D_zz"})
          if (d.contains(key) && d.at(key).is_number()) {
            const std::string column = std::string(key) + "_species_" + species;
            p.values[column].push_back(d.at(key).get<double>());
            species_keys.insert(column);
          }
  }

  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> value_keys(std::begin(kAnalysisKeys), std::end(kAnalysisKeys));
  value_keys.insert(value_keys.end(), std::begin(kSummaryKeys), std::end(kSummaryKeys));
  value_keys.insert(value_keys.end(), species_keys.begin(), species_keys.end());
  for (const auto& name : order) {
    const Point& p = points.at(name);
    nlohmann::json row = {{"point", name}, {"parameters", p.parameters}, {"seeds", p.seeds.size()}, {"finished", p.finished}};
    for (const auto& key : value_keys) {
      const auto it = p.values.find(key);
      // A mean only when every finished seed has the value; the error needs two.
      if (it == p.values.end() || static_cast<int>(it->second.size()) != p.finished || p.finished == 0) {
        row[key] = nullptr;
        row[key + "_stderr"] = nullptr;
        continue;
      }
      const auto m = mean_and_standard_error(it->second);
      row[key] = m.mean;
      row[key + "_stderr"] = m.stderr_ ? nlohmann::json(*m.stderr_) : nlohmann::json(nullptr);
    }
    rows.push_back(row);
  }
  nlohmann::json result = {{"campaign", manifest->at("campaign")}, {"axes", axes}, {"points", rows}, {"failed", failed}};

  const std::string csv_path = (fs::path(dir) / "campaign.csv").string();
  {
    std::ofstream out(csv_path + ".tmp");
    out << "point";
    for (const auto& a : axes) out << ',' << a.get<std::string>();
    out << ",seeds,finished";
    for (const auto& key : value_keys) out << ',' << key << ',' << key << "_stderr";
    out << '\n';
    out.precision(10);
    for (const auto& row : rows) {
      out << row.at("point").get<std::string>();
      for (const auto& a : axes) out << ',' << csv_cell(row.at("parameters").value(a.get<std::string>(), nlohmann::json()));
      out << ',' << row.at("seeds") << ',' << row.at("finished");
      for (const auto& key : value_keys) out << ',' << csv_cell(row.at(key)) << ',' << csv_cell(row.at(key + "_stderr"));
      out << '\n';
    }
    if (!out) throw io::OutputError(csv_path + ": write failed");
  }
  fs::rename(csv_path + ".tmp", csv_path);
  io::write_json_atomically((fs::path(dir) / "campaign.json").string(), result);
  return result;
}

}  // namespace lubdyn::analysis
