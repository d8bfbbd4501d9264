#pragma once
// Steady-state detection for `run.warmup_strain = "auto"` (docs/model.md §7: the contacts per
// particle reach a plateau).
//
// Criterion: the signal is averaged over consecutive windows of width W in strain (each window
// also split into 10 sub-windows to estimate its noise). After window k ≥ 3, the run is steady
// when the means of windows k−2, k−1 and k differ pairwise by no more than
//   tol = max(relative · |m_k|, 3 · √(SE_a² + SE_b²)),
// SE being the standard error of a window mean from its 10 sub-window means. The strain at
// the end of window k is the steady-state strain.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace lubdyn::simulation {

class SteadyStateDetector {
 public:
  SteadyStateDetector(double start_strain, double window, double relative_tolerance);

  /// The signal had `value` over the strain interval [from, to] (to > from; the interval
  /// may not straddle a sub-window boundary by more than rounding: call at least once per
  /// sub-window, as a stepping loop does).
  void add(double from, double to, double value);
  /// Strain at which the criterion first held, if it has.
  std::optional<double> steady_at() const { return steady_at_; }
  const std::vector<double>& window_means() const { return means_; }
  double window() const { return window_; }

  nlohmann::json to_json() const;
  static SteadyStateDetector from_json(const nlohmann::json& j);

 private:
  void close_sub_window();
  void close_window();

  double start_, window_, relative_;
  static constexpr int kSubWindows = 10;
  double sub_integral_ = 0.0, sub_length_ = 0.0;
  std::vector<double> current_subs_;
  std::vector<double> means_, errors_;
  std::optional<double> steady_at_;
};

}  // namespace lubdyn::simulation
