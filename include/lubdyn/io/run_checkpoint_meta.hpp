#pragma once
// What `lubdyn run` keeps of its own progress in a checkpoint (besides positions, model and
// integrator state): the start of the run and how far it got, as checkpoint.h5's meta JSON.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lubdyn::io {

/// v, or null where it is not finite (JSON has no infinity: e.g. no production gap seen yet).
inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// How the run started (fixed after the first segment).
struct RunStart {
  int particles = 0;
  double start_strain = 0.0;
  double volume_fraction = 0.0;
  double placement_radius = 1.0;
  int overlap_removal_sweeps = 0;
  double initial_min_gap = 0.0;
};

/// How far the run got.
struct RunProgress {
  double strain = 0.0;
  std::int64_t steps = 0;
  std::int64_t next_frame = 0;
  std::int64_t frames = 0;
  bool production = false;
  double production_start = 0.0;
  double contacts_integral = 0.0;  // ∫ N_c dγ over production
  double min_gap_production = std::numeric_limits<double>::infinity();
  double next_checkpoint = 0.0;
  double wall_before = 0.0;  // wall seconds of earlier segments
  // CPU seconds (all threads) of earlier segments; NaN when a segment's were not recorded
  // (checkpoints written before lubdyn counted them).
  double cpu_before = 0.0;
  int segments = 1;          // this segment's number
  // lubdyn_revision of each earlier segment's binary ("unknown" for segments written before
  // lubdyn recorded it), so that a run resumed by another build says so.
  std::vector<std::string> revisions_before;
  std::int64_t reversals_done = 0;  // of run.shear_reversals
  // ∫ σ_p dγ by part (4 parts × 9 components, row-major): since the last frame, and over
  // production (docs/model.md §11); in the checkpoint, so that a resumed run continues them.
  std::vector<double> stress_since_frame = std::vector<double>(36, 0.0);
  double strain_since_frame = 0.0;
  std::vector<double> stress_production = std::vector<double>(36, 0.0);
};

struct RunCheckpointMeta {
  nlohmann::json config;        // the resolved config the run was started with
  RunStart start;
  RunProgress progress;
  nlohmann::json steady_state;  // SteadyStateDetector's own record
};

/// The meta JSON of a checkpoint taken `segment_wall` seconds (and `segment_cpu` CPU seconds)
/// into the current segment.
nlohmann::json checkpoint_meta_json(const RunCheckpointMeta& meta, double segment_wall, double segment_cpu,
                                    const char* version);
/// The revisions of the run's segments so far: the earlier ones and this binary's.
std::vector<std::string> segment_revisions(const RunProgress& progress);

/// Read it back; the progress is that of the next segment (segments + 1, wall and CPU seconds
/// so far in wall_before, cpu_before). Throws CheckpointError naming a missing or mistyped key.
RunCheckpointMeta read_checkpoint_meta(const nlohmann::json& meta, const std::string& path);

}  // namespace lubdyn::io
