#include "lubdyn/simulation/steady_state.hpp"

#include <algorithm>
#include <cmath>

namespace lubdyn::simulation {

SteadyStateDetector::SteadyStateDetector(double start_strain, double window, double relative_tolerance)
    : start_(start_strain), window_(window), relative_(relative_tolerance) {}

void SteadyStateDetector::add(double from, double to, double value) {
  const double sub = window_ / kSubWindows;
  while (from < to) {
    // End of the current sub-window.
    const double index = static_cast<double>(means_.size() * kSubWindows + current_subs_.size());
    const double sub_end = start_ + (index + 1) * sub;
    const double until = std::min(to, sub_end);
    sub_integral_ += value * (until - from);
    sub_length_ += until - from;
    from = until;
    if (sub_end - from <= 1e-9 * sub) close_sub_window();
  }
}

void SteadyStateDetector::close_sub_window() {
  current_subs_.push_back(sub_length_ > 0 ? sub_integral_ / sub_length_ : 0.0);
  sub_integral_ = sub_length_ = 0.0;
  if (static_cast<int>(current_subs_.size()) == kSubWindows) close_window();
}

void SteadyStateDetector::close_window() {
  double mean = 0.0;
  for (double v : current_subs_) mean += v / kSubWindows;
  double variance = 0.0;
  for (double v : current_subs_) variance += (v - mean) * (v - mean) / (kSubWindows - 1);
  means_.push_back(mean);
  errors_.push_back(std::sqrt(variance / kSubWindows));
  current_subs_.clear();
  const std::size_t k = means_.size();
  if (steady_at_ || k < 3) return;
  auto agree = [&](std::size_t a, std::size_t b) {
    const double tol = std::max(relative_ * std::abs(means_[k - 1]), 3.0 * std::hypot(errors_[a], errors_[b]));
    return std::abs(means_[a] - means_[b]) <= tol;
  };
  if (agree(k - 1, k - 2) && agree(k - 2, k - 3) && agree(k - 1, k - 3))
    steady_at_ = start_ + static_cast<double>(k) * window_;
}

nlohmann::json SteadyStateDetector::to_json() const {
  return {{"start", start_},   {"window", window_},        {"relative_tolerance", relative_},
          {"sub_integral", sub_integral_}, {"sub_length", sub_length_}, {"current_subs", current_subs_},
          {"means", means_},   {"errors", errors_},
          {"steady_at", steady_at_ ? nlohmann::json(*steady_at_) : nlohmann::json(nullptr)}};
}

SteadyStateDetector SteadyStateDetector::from_json(const nlohmann::json& j) {
  SteadyStateDetector d(j.at("start").get<double>(), j.at("window").get<double>(),
                        j.at("relative_tolerance").get<double>());
  d.sub_integral_ = j.at("sub_integral").get<double>();
  d.sub_length_ = j.at("sub_length").get<double>();
  d.current_subs_ = j.at("current_subs").get<std::vector<double>>();
  d.means_ = j.at("means").get<std::vector<double>>();
  d.errors_ = j.at("errors").get<std::vector<double>>();
  if (!j.at("steady_at").is_null()) d.steady_at_ = j.at("steady_at").get<double>();
  return d;
}

}  // namespace lubdyn::simulation
