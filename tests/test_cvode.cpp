// CVODE Adams adapter: expected behaviour on a problem without events (order rises, steps
// grow, error follows the tolerance), event location, and statistics across re-initialisation.
#include <gtest/gtest.h>

#include <cmath>

#include "lubdyn/integrators/cvode_adams.hpp"

namespace lubdyn {
namespace {

/// x' = cos(t) x (x = exp(sin t)), y'' = −y as a first-order pair; optional event x − level.
class SmoothProblem final : public integrators::DynamicsModel {
 public:
  explicit SmoothProblem(double level = -1.0) : level_(level) {}
  std::size_t state_size() const override { return 3; }
  void velocities(double t, const double* x, double* dxdt) override {
    dxdt[0] = std::cos(t) * x[0];
    dxdt[1] = -x[2];
    dxdt[2] = x[1];
  }
  void begin_step(double t, const double* x, double* dxdt) override { velocities(t, x, dxdt); }
  void end_step(double, double, const double*) override { ++steps; }
  int event_count() override { return level_ > 0 ? 1 : 0; }
  void event_functions(double, const double* x, double* g) override { g[0] = x[0] - level_; }
  bool handle_events(double t, const double* x, std::span<const int> found) override {
    event_strain = t;
    event_value = x[0];
    direction = found[0];
    return restart_on_event;
  }
  int steps = 0;
  double event_strain = -1, event_value = 0;
  int direction = 0;
  bool restart_on_event = false;

 private:
  double level_;
};

double run_to(double t_end, double rtol, SmoothProblem& problem, int* max_order = nullptr,
              double* max_step = nullptr) {
  integrators::SundialsContext context;
  integrators::StateVector x(3, context);
  x.data()[0] = 1.0;
  x.data()[1] = 1.0;
  x.data()[2] = 0.0;
  integrators::CvodeOptions options;
  options.rtol = rtol;
  options.atol = rtol;  // y = cos t and sin t pass through 0, where only atol bounds the error
  integrators::CvodeAdams cvode(problem, x, 0.0, options, context);
  double t = 0.0;
  int order = 0;
  double step = 0.0;
  while (t < t_end) {
    t = cvode.step(problem, t, x, t_end);
    order = std::max(order, cvode.last_order());
    step = std::max(step, cvode.last_step_size());
  }
  if (max_order) *max_order = order;
  if (max_step) *max_step = step;
  const double e0 = x.data()[0] - std::exp(std::sin(t)), e1 = x.data()[1] - std::cos(t);
  return std::hypot(e0, e1);
}

// Without events Adams raises its order well above 1 and its step well above the initial
// one; the global error decreases with the tolerance (tolerance proportionality within a
// factor 30 of rtol, a loose but standard check for a variable-order method).
TEST(Cvode, AdamsBehaviourWithoutEvents) {
  int order = 0;
  double step = 0;
  SmoothProblem p;
  const double e6 = run_to(10.0, 1e-6, p, &order, &step);
  EXPECT_GE(order, 5);
  EXPECT_GT(step, 0.05);
  SmoothProblem q;
  const double e9 = run_to(10.0, 1e-9, q);
  EXPECT_LT(e6, 30 * 1e-6 * 10);
  EXPECT_LT(e9, 30 * 1e-9 * 10);
  EXPECT_LT(e9, e6 / 50);
}

// An event x = 2 (x = exp(sin t) reaches 2 at t = asin(ln 2)) is located to the tolerance,
// with its direction, and the step ends exactly there.
TEST(Cvode, EventIsLocatedAndReported) {
  SmoothProblem p(2.0);
  integrators::SundialsContext context;
  integrators::StateVector x(3, context);
  x.data()[0] = 1.0;
  x.data()[1] = 1.0;
  x.data()[2] = 0.0;
  integrators::CvodeOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  integrators::CvodeAdams cvode(p, x, 0.0, options, context);
  p.restart_on_event = true;
  double t = 0.0;
  while (t < 1.5) t = cvode.step(p, t, x, 1.5);
  EXPECT_NEAR(p.event_strain, std::asin(std::log(2.0)), 1e-8);
  EXPECT_NEAR(p.event_value, 2.0, 1e-8);
  EXPECT_EQ(p.direction, 1);
  const auto stats = cvode.cvode_stats();
  EXPECT_EQ(stats.events, 1);
  EXPECT_EQ(stats.reinitializations, 1);
  EXPECT_GT(stats.steps, 10);  // accumulated across the re-initialisation
  EXPECT_EQ(p.steps, stats.steps);  // end_step once per CVODE step
  EXPECT_NEAR(x.data()[0], std::exp(std::sin(1.5)), 1e-7);
}

/// y' = 0: the state keeps its values, so CVODE's error weights are known exactly.
class ConstantProblem final : public integrators::DynamicsModel {
 public:
  std::size_t state_size() const override { return 3; }
  void velocities(double, const double*, double* dxdt) override { dxdt[0] = dxdt[1] = dxdt[2] = 0.0; }
  void begin_step(double t, const double* x, double* dxdt) override { velocities(t, x, dxdt); }
  void end_step(double, double, const double*) override {}
  int event_count() override { return 0; }
  void event_functions(double, const double*, double*) override {}
  bool handle_events(double, const double*, std::span<const int>) override { return false; }
};

// integrator.rtol and atol are relative and absolute as their names say: CVODE's weight of
// coordinate i is 1/(rtol |y_i| + atol). (They were added into one weight 1/(rtol + atol)
// whatever |y_i|, which fails here for the coordinates 100 and 0.)
TEST(Cvode, ToleranceIsRelativeAndAbsolutePerCoordinate) {
  ConstantProblem p;
  integrators::SundialsContext context;
  integrators::StateVector x(3, context), weights(3, context);
  const double y[3] = {100.0, -1.0, 0.0};
  std::copy(y, y + 3, x.data());
  integrators::CvodeOptions options;
  options.rtol = 1e-3;
  options.atol = 1e-6;
  integrators::CvodeAdams cvode(p, x, 0.0, options, context);
  cvode.step(p, 0.0, x, 1.0);
  cvode.error_weights(weights);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(weights.data()[i], 1.0 / (options.rtol * std::abs(y[i]) + options.atol),
                1e-12 / (options.rtol * std::abs(y[i]) + options.atol)) << i;
}

}  // namespace
}  // namespace lubdyn
