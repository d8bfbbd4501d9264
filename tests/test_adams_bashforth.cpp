// AB4 with its RK4 start-up: fourth-order global convergence on smooth problems.
#include <gtest/gtest.h>

#include <cmath>

#include "lubdyn/integrators/adams_bashforth4.hpp"

namespace lubdyn {
namespace {

/// x' = cos(t) x (exact x = x0 exp(sin t)) and a rotation y' = (−y2, y1): smooth, non-autonomous.
class SmoothTestProblem final : public integrators::DynamicsModel {
 public:
  std::size_t state_size() const override { return 3; }
  void velocities(double t, const double* x, double* dxdt) override {
    dxdt[0] = std::cos(t) * x[0];
    dxdt[1] = -x[2];
    dxdt[2] = x[1];
    ++evaluations;
  }
  void begin_step(double t, const double* x, double* dxdt) override {
    velocities(t, x, dxdt);
    ++begins;
  }
  void end_step(double, double, const double*) override { ++ends; }
  int evaluations = 0, begins = 0, ends = 0;
};

double error_at_end(double dt, double t_end) {
  integrators::SundialsContext context;
  SmoothTestProblem problem;
  integrators::StateVector x(3, context);
  x.data()[0] = 1.0;
  x.data()[1] = 1.0;
  x.data()[2] = 0.0;
  integrators::AdamsBashforth4 ab4(dt, 3, context);
  double t = 0.0;
  const long steps = std::lround(t_end / dt);
  for (long k = 0; k < steps; ++k) t = ab4.step(problem, t, x, (k + 1) * dt);
  EXPECT_EQ(problem.begins, steps);
  EXPECT_EQ(problem.ends, steps);
  const double e0 = x.data()[0] - std::exp(std::sin(t));
  const double e1 = x.data()[1] - std::cos(t), e2 = x.data()[2] - std::sin(t);
  return std::sqrt(e0 * e0 + e1 * e1 + e2 * e2);
}

// Halving Δγ must divide the error by 2⁴ = 16: observed orders within [3.7, 4.3] (the
// asymptotic regime is reached at these steps; a 2nd/3rd-order start would show ≤ 3).
TEST(AdamsBashforth4, FourthOrderConvergence) {
  const double t_end = 2.0;
  double previous = error_at_end(0.04, t_end);
  for (double dt : {0.02, 0.01, 0.005}) {
    const double e = error_at_end(dt, t_end);
    const double order = std::log2(previous / e);
    EXPECT_GT(order, 3.7) << "dt " << dt;
    EXPECT_LT(order, 4.3) << "dt " << dt;
    previous = e;
  }
}

TEST(AdamsBashforth4, StartUpUsesRungeKuttaThenOneEvaluationPerStep) {
  integrators::SundialsContext context;
  SmoothTestProblem problem;
  integrators::StateVector x(3, context);
  integrators::AdamsBashforth4 ab4(0.01, 3, context);
  double t = 0.0;
  for (int k = 0; k < 10; ++k) t = ab4.step(problem, t, x, 1.0);
  // 3 RK4 steps × 4 evaluations + 7 AB4 steps × 1.
  EXPECT_EQ(problem.evaluations, 3 * 4 + 7);
  EXPECT_EQ(ab4.stats().rhs_evaluations, 19);
  EXPECT_THROW(ab4.step(problem, t, x, t + 0.001), std::logic_error);
}

}  // namespace
}  // namespace lubdyn
