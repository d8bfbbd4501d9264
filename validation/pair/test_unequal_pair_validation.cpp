// Collisions of unequal spheres (docs/model.md §12): `lubdyn pair` with `pair.radii` against
// the independent planar calculation of independent_unequal_pair.hpp, and the table of the
// final offset y∞ against the size ratio λ = a_β/a_α at ε = 2×10⁻³, μ ∈ {0, 0.5}. The
// figures are written to unequal_pair_results.json in the working directory (a copy is kept
// in validation/pair/unequal_results.json).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "independent_unequal_pair.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/simulation/pair_driver.hpp"

namespace lubdyn {
namespace {

using simulation::PairResult;

// The equal-sphere start (x0, y0) = (−4, 0.3) scaled by (a_α + a_β)/2.
double start_x(double a, double b) { return -2.0 * (a + b); }
double start_y(double a, double b) { return 0.15 * (a + b); }

PairResult run_lubdyn(double a, double b, double friction, bool converged) {
  const nlohmann::json integrator = converged
                                        ? nlohmann::json{{"kind", "cvode"}, {"rtol", 1e-10}, {"atol", 1e-12}}
                                        : nlohmann::json{{"kind", "ab4"}, {"dt", 2e-4}};
  const nlohmann::json j = {
      {"contact", {{"roughness", 2e-3}, {"friction", friction}}},
      {"integrator", integrator},
      {"pair",
       {{"radii", {a, b}},
        {"initial_separation", {start_x(a, b), start_y(a, b), 0.0}},
        {"max_strain", 400.0},
        {"output_interval", 0.01}}}};
  return simulation::run_pair(io::parse_pair_config(j, "validation"), {});
}

validation::IndependentUnequalPair independent(double a, double b, double friction) {
  validation::IndependentUnequalPairParameters p;
  p.radius_alpha = a;
  p.radius_beta = b;
  p.friction = friction;
  return validation::IndependentUnequalPair(p);
}

double number(const PairResult& r, const char* key) { return r.summary.at(key).get<double>(); }

nlohmann::json& results() {
  static nlohmann::json r = nlohmann::json::object();
  return r;
}
void save() { std::ofstream("unequal_pair_results.json") << results().dump(2) << '\n'; }

// The planar 6×6 calculation at equal unit radii is the closed-form one of
// independent_pair.hpp (identities 5–7), in and out of contact and with a loaded spring:
// two derivations of the same equations agree to rounding (1e-12 relative).
TEST(UnequalPairValidation, PlanarSolveAtEqualRadiiIsTheClosedForm) {
  validation::IndependentPairParameters closed_parameters;
  closed_parameters.friction = 0.5;
  const validation::IndependentPair closed(closed_parameters);
  const auto planar = independent(1.0, 1.0, 0.5);
  for (const auto& [x, y, spring] : std::vector<std::tuple<double, double, double>>{
           {-2.2, 0.3, 0.0}, {-1.5, 1.35, 0.0}, {-1.42, 1.4096, 1e-5}, {0.3, 2.0005, -2e-5}}) {
    const auto p = planar.rates(x, y, spring);
    const auto c = closed.rates(x, y, spring);
    const double scale = std::abs(c.dx) + std::abs(c.dy) + std::abs(c.sliding);
    EXPECT_NEAR(p.dx, c.dx, 1e-12 * scale) << x << ", " << y;
    EXPECT_NEAR(p.dy, c.dy, 1e-12 * scale) << x << ", " << y;
    EXPECT_NEAR(p.sliding, c.sliding, 1e-12 * scale) << x << ", " << y;
    EXPECT_DOUBLE_EQ(p.normal_force, c.normal_force) << x << ", " << y;
  }
}

// lubdyn against the independent calculation for λ ∈ {1, 1.4, 2, 4} (a_α = 1), ε = 2×10⁻³,
// μ ∈ {0, 0.5}, with the two comparisons and tolerances of the equal-sphere
// PairValidation.AgreesWithIndependentCalculation: the same discrete model (AB4 and RK4 at
// Δγ = 2×10⁻⁴; y∞ 5e-5, duration 2Δγ, θ_loss 0.05°, h_min 1e-7) and the converged model
// (CVODE rtol 1e-10 against RK4 at Δγ = 1e-5; y∞ 1e-5, duration 1e-4, θ_loss 0.01°,
// h_min 1e-8). The fixed-step y∞ tolerance is scaled by (a_α + a_β)/2: its source, the
// O(Δγ) error of each method where the lubrication jumps at ξ = h_c, grows with the pair's
// size and offset (AB4 against CVODE: 1e-5 at λ = 1.4, 4.7e-5 at λ = 4). The converged y∞
// form the table y∞(λ).
TEST(UnequalPairValidation, AgreesWithIndependentCalculation) {
  for (double lambda : {1.0, 1.4, 2.0, 4.0}) {
    for (double friction : {0.0, 0.5}) {
      for (bool converged : {false, true}) {
        const PairResult r = run_lubdyn(1.0, lambda, friction, converged);
        ASSERT_FALSE(r.summary.at("contact_onset_strain").is_null()) << lambda;
        const auto ref = independent(1.0, lambda, friction)
                             .run(start_x(1.0, lambda), start_y(1.0, lambda), converged ? 1e-5 : 2e-4);
        const double tol_y = converged ? 1e-5 : 5e-5 * (1.0 + lambda) / 2.0;
        const double tol_duration = converged ? 1e-4 : 4e-4;
        const double tol_theta = converged ? 0.01 : 0.05, tol_h = converged ? 1e-8 : 1e-7;
        results()["cases"].push_back(
            {{"lambda", lambda}, {"radii", {1.0, lambda}}, {"eps", 2e-3}, {"mu", friction},
             {"y_initial", start_y(1.0, lambda)},
             {"lubdyn", converged ? "cvode rtol 1e-10" : "ab4 dt 2e-4"},
             {"independent", converged ? "rk4 dt 1e-5" : "rk4 dt 2e-4"},
             {"lubdyn_y_final", number(r, "y_final")}, {"independent_y_final", ref.y_final},
             {"lubdyn_duration", number(r, "contact_duration")}, {"independent_duration", ref.loss - ref.onset},
             {"lubdyn_theta_loss", number(r, "theta_loss_deg")}, {"independent_theta_loss", ref.theta_loss_deg},
             {"lubdyn_h_min", number(r, "h_min")}, {"independent_h_min", ref.h_min}});
        save();
        const std::string key = "lambda " + std::to_string(lambda) + " mu " + std::to_string(friction) +
                                (converged ? " converged" : " ab4");
        EXPECT_NEAR(number(r, "y_final"), ref.y_final, tol_y) << key;
        EXPECT_NEAR(number(r, "contact_duration"), ref.loss - ref.onset, tol_duration) << key;
        EXPECT_NEAR(number(r, "theta_loss_deg"), ref.theta_loss_deg, tol_theta) << key;
        EXPECT_NEAR(number(r, "h_min"), ref.h_min, tol_h) << key;
      }
    }
  }
}

// Exchanging the spheres (radii (λ, 1) instead of (1, λ)) is the same collision seen from the
// other sphere, so y∞ is the same (§12's exchange identity, here through the whole
// integration): CVODE at rtol 1e-10, to 1e-6 (its error on y∞ at this rtol is ~1e-7, claim a
// of the equal-sphere validation).
TEST(UnequalPairValidation, ExchangingTheSpheresKeepsTheOffset) {
  for (double friction : {0.0, 0.5}) {
    const double forward = number(run_lubdyn(1.0, 2.0, friction, true), "y_final");
    const double exchanged = number(run_lubdyn(2.0, 1.0, friction, true), "y_final");
    results()["exchange"].push_back({{"mu", friction}, {"y_final_radii_1_2", forward},
                                     {"y_final_radii_2_1", exchanged}});
    save();
    EXPECT_NEAR(forward, exchanged, 1e-6) << friction;
  }
}

}  // namespace
}  // namespace lubdyn
