#include "lubdyn/integrators/adams_bashforth4.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lubdyn::integrators {

AdamsBashforth4::AdamsBashforth4(double dt, std::size_t size, const SundialsContext& context)
    : dt_(dt),
      stage_state_(size, context),
      stage_derivative_(size, context),
      stage_sum_(size, context) {
  if (!(dt > 0.0)) throw std::invalid_argument("AB4: dt must be positive");
  for (auto& h : history_) h = std::make_unique<StateVector>(size, context);
}

double AdamsBashforth4::step(DynamicsModel& model, double strain, StateVector& state,
                             double target) {
  // A fixed-step method cannot shorten a step without corrupting its history: the caller
  // schedules output and run length in whole steps.
  if (strain + dt_ > target + 1e-6 * dt_)  // slack for rounding accumulated over many steps
    throw std::logic_error("AB4: step would pass the target strain");

  // Shift the history and evaluate f_n at the accepted state (this also records the start-of-
  // step kinematics for the spring update).
  std::rotate(history_.rbegin(), history_.rbegin() + 1, history_.rend());
  model.begin_step(strain, state.data(), history_[0]->data());
  ++stats_.rhs_evaluations;
  notify_step_start(strain, state.data(), history_[0]->data());
  if (history_length_ < 4) ++history_length_;

  if (history_length_ < 4) {
    runge_kutta4_step(model, strain, state, dt_);
  } else {
    static constexpr double kCoefficients[4] = {55.0 / 24.0, -59.0 / 24.0, 37.0 / 24.0, -9.0 / 24.0};
    N_Vector vectors[5] = {state.get(), history_[0]->get(), history_[1]->get(),
                           history_[2]->get(), history_[3]->get()};
    double weights[5] = {1.0, dt_ * kCoefficients[0], dt_ * kCoefficients[1],
                         dt_ * kCoefficients[2], dt_ * kCoefficients[3]};
    if (N_VLinearCombination(5, weights, vectors, state.get()) != 0)
      throw std::runtime_error("N_VLinearCombination failed");
  }
  // Strain as origin + n·Δγ, not a running sum, so that long runs land on their output
  // strains exactly (a sum of 10⁶ steps drifts by ~1e-10).
  if (stats_.steps == 0 || std::abs(strain - (origin_ + stats_.steps * dt_)) > 1e-6 * dt_)
    origin_ = strain - stats_.steps * dt_;
  const double new_strain = origin_ + (stats_.steps + 1) * dt_;
  model.end_step(strain, new_strain, state.data());
  ++stats_.steps;
  return new_strain;
}

IntegratorSnapshot AdamsBashforth4::snapshot() const {
  IntegratorSnapshot s;
  s.kind = name();
  for (int k = 0; k < history_length_; ++k) {
    const auto span = history_[static_cast<std::size_t>(k)]->span();
    s.vectors.emplace_back(span.begin(), span.end());
  }
  s.reals = {dt_, origin_};
  s.integers = {history_length_, stats_.steps, stats_.rhs_evaluations};
  return s;
}

void AdamsBashforth4::restore(const IntegratorSnapshot& s) {
  if (s.kind != name() || s.reals.size() != 2 || s.integers.size() != 3)
    throw std::invalid_argument("AB4: checkpoint was not written by AB4");
  if (s.reals[0] != dt_) throw std::invalid_argument("AB4: checkpoint has a different dt");
  const int length = static_cast<int>(s.integers[0]);
  if (length < 0 || length > 4 || static_cast<int>(s.vectors.size()) != length)
    throw std::invalid_argument("AB4: checkpoint history is malformed");
  for (int k = 0; k < length; ++k) {
    auto& target = *history_[static_cast<std::size_t>(k)];
    if (s.vectors[static_cast<std::size_t>(k)].size() != target.size())
      throw std::invalid_argument("AB4: checkpoint history has the wrong size");
    std::copy(s.vectors[static_cast<std::size_t>(k)].begin(), s.vectors[static_cast<std::size_t>(k)].end(), target.data());
  }
  history_length_ = length;
  origin_ = s.reals[1];
  stats_.steps = s.integers[1];
  stats_.rhs_evaluations = s.integers[2];
}

void AdamsBashforth4::runge_kutta4_step(DynamicsModel& model, double strain, StateVector& state,
                                        double dt) {
  // k1 = history_[0] (already evaluated). sum accumulates k1 + 2k2 + 2k3 + k4.
  const N_Vector x = state.get(), k1 = history_[0]->get();
  const N_Vector stage = stage_state_.get(), k = stage_derivative_.get(), sum = stage_sum_.get();
  N_VScale(1.0, k1, sum);
  N_VLinearSum(1.0, x, 0.5 * dt, k1, stage);
  model.velocities(strain + 0.5 * dt, stage_state_.data(), stage_derivative_.data());
  N_VLinearSum(1.0, sum, 2.0, k, sum);
  N_VLinearSum(1.0, x, 0.5 * dt, k, stage);
  model.velocities(strain + 0.5 * dt, stage_state_.data(), stage_derivative_.data());
  N_VLinearSum(1.0, sum, 2.0, k, sum);
  N_VLinearSum(1.0, x, dt, k, stage);
  model.velocities(strain + dt, stage_state_.data(), stage_derivative_.data());
  N_VLinearSum(1.0, sum, 1.0, k, sum);
  N_VLinearSum(1.0, x, dt / 6.0, sum, x);
  stats_.rhs_evaluations += 3;
}

}  // namespace lubdyn::integrators
