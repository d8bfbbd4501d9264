#include "lubdyn/io/run_checkpoint_meta.hpp"

#include <cmath>
#include <string>

#include "lubdyn/io/checkpoint.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::io {

std::vector<std::string> segment_revisions(const RunProgress& p) {
  std::vector<std::string> all = p.revisions_before;
  all.emplace_back(revision());
  return all;
}

nlohmann::json checkpoint_meta_json(const RunCheckpointMeta& m, double segment_wall, double segment_cpu,
                                    const char* version) {
  const RunProgress& p = m.progress;
  const nlohmann::json progress = {
      {"steps", p.steps},
      {"next_frame", p.next_frame},
      {"frames", p.frames},
      {"production", p.production},
      {"production_start", p.production_start},
      {"contacts_integral", p.contacts_integral},
      {"min_gap_production", finite_or_null(p.min_gap_production)},
      {"next_checkpoint", p.next_checkpoint},
      {"wall_seconds", p.wall_before + segment_wall},
      {"cpu_seconds", finite_or_null(p.cpu_before + segment_cpu)},
      {"segments", p.segments},
      {"segment_revisions", segment_revisions(p)},
      {"reversals_done", p.reversals_done},
      {"stress_since_frame", p.stress_since_frame},
      {"strain_since_frame", p.strain_since_frame},
      {"stress_production", p.stress_production}};
  return {{"lubdyn_version", version},
          {"lubdyn_revision", revision()},
          {"config", m.config},
          {"N", m.start.particles},
          {"strain", p.strain},
          {"start_strain", m.start.start_strain},
          {"volume_fraction", m.start.volume_fraction},
          {"placement_radius", m.start.placement_radius},
          {"overlap_removal_sweeps", m.start.overlap_removal_sweeps},
          {"initial_min_gap", m.start.initial_min_gap},
          {"progress", progress},
          {"steady_state", m.steady_state}};
}

RunCheckpointMeta read_checkpoint_meta(const nlohmann::json& j, const std::string& path) {
  try {
    RunCheckpointMeta m;
    m.config = j.at("config");
    m.start.particles = j.at("N").get<int>();
    m.start.start_strain = j.at("start_strain").get<double>();
    m.start.volume_fraction = j.at("volume_fraction").get<double>();
    m.start.placement_radius = j.at("placement_radius").get<double>();
    m.start.overlap_removal_sweeps = j.at("overlap_removal_sweeps").get<int>();
    m.start.initial_min_gap = j.at("initial_min_gap").get<double>();
    const auto& p = j.at("progress");
    RunProgress& q = m.progress;
    q.strain = j.at("strain").get<double>();
    q.steps = p.at("steps").get<std::int64_t>();
    q.next_frame = p.at("next_frame").get<std::int64_t>();
    q.frames = p.at("frames").get<std::int64_t>();
    q.production = p.at("production").get<bool>();
    q.production_start = p.at("production_start").get<double>();
    q.contacts_integral = p.at("contacts_integral").get<double>();
    q.min_gap_production = p.at("min_gap_production").is_null() ? std::numeric_limits<double>::infinity()
                                                                 : p.at("min_gap_production").get<double>();
    q.next_checkpoint = p.at("next_checkpoint").get<double>();
    q.wall_before = p.at("wall_seconds").get<double>();
    // Absent before lubdyn counted CPU time, null once unknown: the total stays unknown.
    q.cpu_before = p.contains("cpu_seconds") && p.at("cpu_seconds").is_number() ? p.at("cpu_seconds").get<double>()
                                                                               : std::numeric_limits<double>::quiet_NaN();
    q.segments = p.at("segments").get<int>() + 1;
    q.revisions_before = p.contains("segment_revisions")
                             ? p.at("segment_revisions").get<std::vector<std::string>>()
                             : std::vector<std::string>(static_cast<std::size_t>(q.segments - 1), "unknown");
    q.reversals_done = p.value("reversals_done", std::int64_t{0});  // absent before reversals existed
    if (p.contains("stress_production")) {  // absent in checkpoints written before the stress
      q.stress_since_frame = p.at("stress_since_frame").get<std::vector<double>>();
      q.strain_since_frame = p.at("strain_since_frame").get<double>();
      q.stress_production = p.at("stress_production").get<std::vector<double>>();
      if (q.stress_since_frame.size() != 36 || q.stress_production.size() != 36)
        throw CheckpointError(path + ": stress integrals of the wrong size");
    }
    m.steady_state = j.at("steady_state");
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError(path + ": incomplete run record (" + e.what() + ")");
  }
}

}  // namespace lubdyn::io
