#pragma once
// summary.json of `lubdyn run` (written last: its presence marks a finished run) and the
// time_breakdown it carries.
#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "lubdyn/integrators/integrator.hpp"
#include "lubdyn/io/run_checkpoint_meta.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/steady_state.hpp"

namespace lubdyn::simulation {

struct RunSummaryInputs {
  const io::RunConfig& config;
  io::RunStart start;
  const io::RunProgress& progress;
  const SteadyStateDetector& detector;
  const integrators::Integrator& integrator;
  const model::SuspensionModel& model;
  std::int64_t frames;
  int threads;
  double total_wall;              // all segments
  double total_cpu;               // CPU seconds of all segments, all threads (NaN: not known)
  nlohmann::json time_breakdown;  // this segment (segment_time_breakdown)
};

nlohmann::json run_summary(const RunSummaryInputs& in);

/// Each part of s in the frame of forward shear (physics::in_forward_shear_frame).
model::StressComponents in_forward_shear_frame(const model::StressComponents& s, double shear_rate);
/// integral += weight × (the four parts of s), 4 × 9 row-major (io::RunProgress's layout).
void add_stress(std::vector<double>& integral, const model::StressComponents& s, double weight);
/// A trajectory frame's stress series (total, then the four parts) from an integral over
/// `strain` (its mean), or from one state (strain = 0: the integral holds s itself).
std::array<std::array<double, 9>, 5> stress_frame(const std::vector<double>& integral, double strain);
std::array<std::array<double, 9>, 5> stress_frame(const model::StressComponents& s);

/// Where this process's wall seconds went (not earlier segments of a resumed run): setup
/// (placement or the checkpoint read, and what the model did meanwhile), the model's parts
/// after it (ModelTimes), the trajectory and checkpoint writes, and the rest (the
/// integrator's own updates, CVODE's event functions, the frames' contact lists, the loop).
nlohmann::json segment_time_breakdown(const model::ModelTimes& now, const model::ModelTimes& at_setup,
                                      double setup_seconds, double output_seconds, double wall);

}  // namespace lubdyn::simulation
