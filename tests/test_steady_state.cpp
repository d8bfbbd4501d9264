// Steady-state detection on synthetic series with known behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <random>

#include "lubdyn/simulation/steady_state.hpp"

namespace lubdyn {
namespace {

/// Feed f(γ) + noise in steps of 0.01 until detection or γ = 200.
std::optional<double> detect(const std::function<double(double)>& f, double noise, std::uint64_t seed) {
  simulation::SteadyStateDetector d(0.0, 2.0, 0.02);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  for (double g = 0.0; g < 200.0 && !d.steady_at(); g += 0.01) d.add(g, g + 0.01, f(g) + n(rng));
  return d.steady_at();
}

TEST(SteadyState, ConstantSignalIsSteadyAfterThreeWindows) {
  const auto at = detect([](double) { return 3.0; }, 0.2, 1);
  ASSERT_TRUE(at);
  EXPECT_NEAR(*at, 6.0, 1e-9);
}

// N_c = 3 − 2 exp(−γ/τ). The expected detection strain follows from the documented
// criterion applied to the exact window means, 3 − 2τ(e^{−a/τ} − e^{−b/τ})/W over [a, b]:
// the first window end where the last three means agree pairwise within 2%. With noise
// (σ = 0.1 per 0.01 of strain, so SE ≈ 0.007 per window) detection may shift by a window.
TEST(SteadyState, ExponentialApproachIsDetectedAtThePlateau) {
  for (double tau : {5.0, 10.0}) {
    auto mean = [tau](int k) {  // window k covers [2k, 2k + 2]
      const double a = 2.0 * k, b = a + 2.0;
      return 3.0 - 2.0 * tau * (std::exp(-a / tau) - std::exp(-b / tau)) / 2.0;
    };
    double expected = -1;
    for (int k = 2; expected < 0; ++k) {
      const double tol = 0.02 * mean(k);
      if (std::abs(mean(k) - mean(k - 1)) <= tol && std::abs(mean(k - 1) - mean(k - 2)) <= tol &&
          std::abs(mean(k) - mean(k - 2)) <= tol)
        expected = 2.0 * (k + 1);
    }
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto at = detect([tau](double g) { return 3.0 - 2.0 * std::exp(-g / tau); }, 0.1, seed);
      ASSERT_TRUE(at) << tau;
      EXPECT_NEAR(*at, expected, 2.0 + 1e-9) << "tau " << tau << " seed " << seed;
    }
  }
}

TEST(SteadyState, DriftingSignalIsNeverSteady) {
  // 3% growth per unit strain: successive windows always differ by ~6% > 2%.
  EXPECT_FALSE(detect([](double g) { return std::exp(0.03 * g); }, 0.01, 4));
}

TEST(SteadyState, StateSurvivesJsonRoundTrip) {
  simulation::SteadyStateDetector d(1.0, 2.0, 0.02);
  for (double g = 1.0; g < 4.3; g += 0.01) d.add(g, g + 0.01, std::sin(g));
  auto e = simulation::SteadyStateDetector::from_json(d.to_json());
  for (double g = 4.3; g < 12.0; g += 0.01) {
    d.add(g, g + 0.01, 2.0);
    e.add(g, g + 0.01, 2.0);
  }
  EXPECT_EQ(d.window_means(), e.window_means());
  EXPECT_EQ(d.steady_at(), e.steady_at());
}

}  // namespace
}  // namespace lubdyn
