// Validation of `lubdyn pair` against the paper's §3 (claims a–h of the pair-collision
// issue) and against an independent calculation of the same model (independent_pair.hpp).
// Each test states the claim, the paper's figure and how lubdyn's figure is measured; the
// measured figures are also written to pair_validation_results.json in the working
// directory (a copy is kept in validation/pair/results.json).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "independent_pair.hpp"
#include "lubdyn/io/run_config.hpp"
#include "lubdyn/simulation/pair_driver.hpp"

namespace lubdyn {
namespace {

using simulation::PairResult;
using simulation::PairRow;

struct Case {
  double roughness = 2e-3, friction = 0.0, delta_over_roughness = 0.05, m = 2.0 / 7.0;
  double y0 = 0.3, dt = 2e-4, output_interval = 0.0;  // 0: every step
  double cvode_rtol = 0.0;                             // > 0: CVODE at this rtol instead of AB4
};

PairResult run_case(const Case& c) {
  const nlohmann::json integrator =
      c.cvode_rtol > 0 ? nlohmann::json{{"kind", "cvode"}, {"rtol", c.cvode_rtol}, {"atol", 1e-12}}
                       : nlohmann::json{{"kind", "ab4"}, {"dt", c.dt}};
  nlohmann::json j = {
      {"contact",
       {{"roughness", c.roughness}, {"friction", c.friction},
        {"delta_over_roughness", c.delta_over_roughness}, {"tangential_stiffness_factor", c.m}}},
      {"integrator", integrator},
      {"pair",
       {{"initial_separation", {-4.0, c.y0, 0.0}},
        {"output_interval", c.output_interval > 0 ? c.output_interval : c.dt}}}};
  return simulation::run_pair(io::parse_pair_config(j, "validation"), {});
}

double number(const PairResult& r, const char* key) { return r.summary.at(key).get<double>(); }

/// Results recorded for the closing table: claim → {quantity → value}.
std::map<std::string, nlohmann::json>& results() {
  static std::map<std::string, nlohmann::json> r;
  return r;
}
void record(const std::string& claim, const std::string& key, const nlohmann::json& value) {
  results()[claim][key] = value;
  nlohmann::json all(results());
  std::ofstream("pair_validation_results.json") << all.dump(2) << '\n';
}

/// Linear interpolation of column `value` against θ over the rows in contact.
double at_theta(const std::vector<PairRow>& rows, double theta, double PairRow::*value) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const PairRow &a = rows[k - 1], &b = rows[k];
    if ((a.theta_deg - theta) * (b.theta_deg - theta) <= 0 && a.theta_deg != b.theta_deg)
      return a.*value + (b.*value - a.*value) * (theta - a.theta_deg) / (b.theta_deg - a.theta_deg);
  }
  return NAN;
}

std::vector<PairRow> contact_rows(const PairResult& r) {
  const double onset = number(r, "contact_onset_strain"), loss = number(r, "contact_loss_strain");
  std::vector<PairRow> out;
  for (const auto& row : r.rows)
    if (row.strain >= onset && row.strain <= loss) out.push_back(row);
  return out;
}

// (a) No contact (large y offset): the motion is reversible, final y = initial y to 1e-6.
// Paper: reversible trajectories give zero transverse offset (§3.1, trajectory 1 of Fig. 1a).
// The model is exactly reversible. Measured with CVODE at rtol 1e-9, which locates the jump
// of the lubrication at h = h_c as an event. The fixed-step AB4 at the paper's Δγ cannot
// resolve that jump and makes an O(Δγ) error whose size depends on where its steps fall:
// recorded, and bounded by claim h's 1e-4.
TEST(PairValidation, A_NoContactIsReversible) {
  Case c;
  c.y0 = 1.0;
  c.cvode_rtol = 1e-9;
  c.output_interval = 0.01;
  const PairResult adaptive = run_case(c);
  ASSERT_TRUE(adaptive.summary.at("contact_onset_strain").is_null());
  const double error_adaptive = std::abs(number(adaptive, "y_final") - 1.0);
  c.cvode_rtol = 0.0;
  const PairResult fixed = run_case(c);
  const double error_fixed = std::abs(number(fixed, "y_final") - 1.0);
  record("a", "y_final_error_cvode_rtol_1e-9", error_adaptive);
  record("a", "y_final_error_ab4_dt_2e-4", error_fixed);
  record("a", "h_min", number(adaptive, "h_min"));
  EXPECT_GT(number(adaptive, "h_min"), 2 * 2e-3);
  EXPECT_LT(error_adaptive, 1e-6);
  EXPECT_LT(error_fixed, 1e-4);
}

// (b) With contact: y_final is the same for several initial offsets (to 1e-4) and grows
// with ε. Paper: "the offset ... depends on roughness but not on the initial conditions"
// (trajectories 2, 3 of Fig. 1a). Asserted with CVODE at rtol 1e-9 (the model's answer);
// the spread of AB4 at the paper's Δγ (5e-4 for ε = 2e-2) is recorded beside it: its
// cutoff-crossing error (claim a) grows with Δγ.
TEST(PairValidation, B_OffsetIndependentOfInitialOffsetAndGrowsWithRoughness) {
  for (double roughness : {2e-3, 2e-2}) {
    const std::string key = roughness < 2e-2 ? "eps_2e-3" : "eps_2e-2";
    for (bool adaptive : {true, false}) {
      std::vector<double> finals;
      for (double y0 : {0.05, 0.1, 0.2, 0.3}) {
        Case c;
        c.roughness = roughness;
        c.y0 = y0;
        c.dt = roughness < 2e-2 ? 2e-4 : 5e-4;
        c.cvode_rtol = adaptive ? 1e-9 : 0.0;
        c.output_interval = 0.01;
        const PairResult r = run_case(c);
        ASSERT_FALSE(r.summary.at("contact_onset_strain").is_null()) << "no contact at y0 " << y0;
        finals.push_back(number(r, "y_final"));
      }
      const auto [lo, hi] = std::minmax_element(finals.begin(), finals.end());
      const std::string method = adaptive ? "_cvode" : "_ab4";
      record("b", key + method + "_y_final", finals);
      record("b", key + method + "_spread", *hi - *lo);
      if (adaptive) {
        EXPECT_LT(*hi - *lo, 1e-4) << key;
      }
    }
  }
  EXPECT_GT(results()["b"]["eps_2e-2_cvode_y_final"][0].get<double>(),
            results()["b"]["eps_2e-3_cvode_y_final"][0].get<double>());
}

// (c) Contact is lost at θ within a few degrees of 90° and h_min ≈ 2(ε − δ). Paper §3.1:
// "escape the contact region ... at approximately the same θ ≈ 90°", "h_min ≈ 2(ε − δ)".
// Measured: θ at the interpolated crossing h = 2ε; |θ − 90°| < 5°. The peak Hertz force of a
// free collision is O(1) (it is exactly 1 at 2(ε − δ)), so the compression 2ε − h_min must be
// within a factor 2 of 2δ: δ ≤ 2ε − h_min ≤ 4δ.
TEST(PairValidation, C_ContactLossNear90DegreesAndClosestApproach) {
  for (double roughness : {2e-3, 2e-2}) {
    Case c;
    c.roughness = roughness;
    c.dt = roughness < 2e-2 ? 2e-4 : 5e-4;
    c.output_interval = 0.01;
    const PairResult r = run_case(c);
    const double theta = number(r, "theta_loss_deg");
    const double delta = 0.05 * roughness;
    const double compression = 2 * roughness - number(r, "h_min");
    const std::string key = roughness < 2e-2 ? "eps_2e-3" : "eps_2e-2";
    record("c", key + "_theta_loss_deg", theta);
    record("c", key + "_h_min", number(r, "h_min"));
    record("c", key + "_2(eps-delta)", 2 * (roughness - delta));
    EXPECT_NEAR(theta, 90.0, 5.0) << key;
    EXPECT_GE(compression, delta) << key;
    EXPECT_LE(compression, 4 * delta) << key;
  }
}

// (d) δ/ε from 0.01 to 0.15 changes y_final by well under 1%. Paper: "less than 0.5%".
TEST(PairValidation, D_NormalStiffnessBarelyChangesOffset) {
  std::vector<double> finals;
  for (double ratio : {0.01, 0.05, 0.15}) {
    Case c;
    c.delta_over_roughness = ratio;
    c.output_interval = 0.01;
    finals.push_back(number(run_case(c), "y_final"));
  }
  const auto [lo, hi] = std::minmax_element(finals.begin(), finals.end());
  const double change = (*hi - *lo) / *lo;
  record("d", "y_final_for_delta_over_eps_0.01_0.05_0.15", finals);
  record("d", "relative_change", change);
  EXPECT_LT(change, 0.01);
}

// (e) μ = 0.5 against μ = 0 at ε = 2e-3. Paper §3.2: offset negligibly changed; contact
// extended by < 5%; relative translational velocity reduced by "typically less than 7%";
// relative rotational velocity increased by "approximately 30%". Measured at equal θ over
// the frictional contact (θ from 61° to 92°, where Ω_r of the frictionless pair stays away
// from zero): the largest relative drop of |U_β − U_α| and the largest relative rise of
// |Ω_r|. Bounds: "about 7%" → < 8%, "about 30%" → within [20%, 35%].
TEST(PairValidation, E_FrictionChangesRotationNotTranslation) {
  Case frictionless, frictional;
  frictional.friction = 0.5;
  const PairResult a = run_case(frictionless), b = run_case(frictional);
  const double y_change = std::abs(number(b, "y_final") - number(a, "y_final")) / number(a, "y_final");
  const double longer = number(b, "contact_duration") / number(a, "contact_duration") - 1.0;
  const auto rows_a = contact_rows(a), rows_b = contact_rows(b);
  double worst_drop = 0.0, largest_rise = 0.0;
  for (const auto& row : rows_b) {
    const double v0 = at_theta(rows_a, row.theta_deg, &PairRow::rel_speed);
    const double w0 = at_theta(rows_a, row.theta_deg, &PairRow::omega_r);
    if (std::isfinite(v0)) worst_drop = std::max(worst_drop, (v0 - row.rel_speed) / v0);
    if (std::isfinite(w0)) largest_rise = std::max(largest_rise, std::abs(row.omega_r) / std::abs(w0) - 1.0);
  }
  record("e", "y_final_relative_change", y_change);
  record("e", "contact_longer_by", longer);
  record("e", "max_relative_speed_drop_at_equal_theta", worst_drop);
  record("e", "max_abs_Omega_r_rise_at_equal_theta", largest_rise);
  EXPECT_LT(y_change, 0.01);
  EXPECT_GE(longer, 0.0);
  EXPECT_LT(longer, 0.05);
  EXPECT_GT(worst_drop, 0.0);
  EXPECT_LT(worst_drop, 0.08);
  EXPECT_GT(largest_rise, 0.20);
  EXPECT_LT(largest_rise, 0.35);
}

// (f) m ∈ {0.01, 2/7, 2}: contact duration within 1%; the static-regime sliding speed
// scales like 1/k_t. Paper §3.2 and Fig. 2(d). Measured: mean |ΔU_t| over the rows in the
// static regime, times k_t, must agree within 25% between m = 2/7 and m = 2. At m = 0.01
// (k_t = 50) the spring takes most of the static phase to load (Fig. 2d), so its slip is not
// in the 1/k_t regime; its product is recorded, not asserted.
TEST(PairValidation, F_TangentialStiffnessChangesOnlyTheStaticSlip) {
  std::vector<double> durations;
  std::map<double, double> slip_times_kt;
  for (double m : {0.01, 2.0 / 7.0, 2.0}) {
    Case c;
    c.friction = 0.5;
    c.m = m;
    const PairResult r = run_case(c);
    durations.push_back(number(r, "contact_duration"));
    double sum = 0.0;
    int count = 0;
    for (const auto& row : r.rows)
      if (row.regime == "static") {
        sum += row.dUt;
        ++count;
      }
    const double kt = number(r, "tangential_stiffness");
    record("f", "static_rows_m_" + std::to_string(m), count);
    if (count > 0) {
      slip_times_kt[m] = kt * sum / count;
      record("f", "kt_times_mean_static_slip_m_" + std::to_string(m), slip_times_kt[m]);
    }
  }
  const auto [lo, hi] = std::minmax_element(durations.begin(), durations.end());
  record("f", "contact_durations_m_0.01_0.286_2", durations);
  record("f", "duration_spread_relative", (*hi - *lo) / *lo);
  EXPECT_LT((*hi - *lo) / *lo, 0.01);
  ASSERT_TRUE(slip_times_kt.count(2.0 / 7.0) && slip_times_kt.count(2.0));
  const double ratio = slip_times_kt[2.0] / slip_times_kt[2.0 / 7.0];
  record("f", "kt_times_static_slip_ratio_m2_over_m2/7", ratio);
  EXPECT_NEAR(ratio, 1.0, 0.25);
}

// (g) ε = 2e-3, μ = 0.5: the regime runs dynamic → static → dynamic → loss (paper Fig. 2:
// A–B dynamic, B–C static, C–D dynamic).
TEST(PairValidation, G_FrictionRegimeSequence) {
  Case c;
  c.friction = 0.5;
  const PairResult r = run_case(c);
  std::vector<std::string> sequence;
  for (const auto& row : contact_rows(r))
    if (row.regime != "none" && (sequence.empty() || sequence.back() != row.regime))
      sequence.push_back(row.regime);
  record("g", "regime_sequence", sequence);
  EXPECT_EQ(sequence, (std::vector<std::string>{"dynamic", "static", "dynamic"}));
  EXPECT_GT(number(r, "contact_loss_strain"), 0.0);
}

// (h) Time-step convergence: y_final at Δγ and Δγ/2 agree to 1e-4 (both ε, with friction).
TEST(PairValidation, H_TimeStepConvergence) {
  for (double roughness : {2e-3, 2e-2}) {
    Case c;
    c.roughness = roughness;
    c.friction = 0.5;
    c.dt = roughness < 2e-2 ? 2e-4 : 5e-4;
    c.output_interval = 0.01;
    const double y1 = number(run_case(c), "y_final");
    c.dt /= 2;
    const double y2 = number(run_case(c), "y_final");
    const std::string key = roughness < 2e-2 ? "eps_2e-3" : "eps_2e-2";
    record("h", key + "_y_final_dt_and_dt/2", {y1, y2});
    EXPECT_LT(std::abs(y1 - y2), 1e-4) << key;
  }
}

// Done-when: lubdyn's y_final, contact duration, θ at loss and h_min agree with the
// independent calculation of the same model (closed-form pair mobility instead of the
// assembled matrix and sparse solve; RK4 instead of AB4/CVODE). Two comparisons:
// 1. The same discrete model: AB4 and the independent RK4 both at Δγ = 2e-4 with the same
//    step-boundary spring rule. Tolerances: y_final 5e-5 (each fixed-step method makes an
//    O(Δγ) error up to ~2e-5 at the lubrication cutoff, claim a), duration 2Δγ (contacts
//    are registered at step boundaries), θ_loss 0.05°, h_min 1e-7.
// 2. The converged model: CVODE at rtol 1e-10 against the independent RK4 at Δγ = 1e-5.
//    Tolerances: y_final 1e-5 (the spring rule's O(Δγ) error at these steps, measured
//    ≤ 3e-6), duration 1e-4, θ_loss 0.01°, h_min 1e-8.
TEST(PairValidation, AgreesWithIndependentCalculation) {
  int index = 0;
  for (const auto& [roughness, friction, y0] : std::vector<std::tuple<double, double, double>>{
           {2e-3, 0.0, 0.3}, {2e-3, 0.5, 0.3}, {2e-2, 0.5, 0.2}, {2e-3, 1.0, 0.1}}) {
    for (bool converged : {false, true}) {
      Case c;
      c.roughness = roughness;
      c.friction = friction;
      c.y0 = y0;
      c.dt = 2e-4;
      c.cvode_rtol = converged ? 1e-10 : 0.0;
      c.output_interval = 0.01;
      const PairResult r = run_case(c);
      validation::IndependentPairParameters p;
      p.roughness = roughness;
      p.friction = friction;
      const auto ref = validation::IndependentPair(p).run(-4.0, y0, converged ? 1e-5 : c.dt);
      const std::string key = "case_" + std::to_string(index++);
      record("independent", key,
             {{"eps", roughness}, {"mu", friction}, {"y0", y0}, {"lubdyn", converged ? "cvode rtol 1e-10" : "ab4 dt 2e-4"},
              {"independent", converged ? "rk4 dt 1e-5" : "rk4 dt 2e-4"},
              {"lubdyn_y_final", number(r, "y_final")}, {"independent_y_final", ref.y_final},
              {"lubdyn_duration", number(r, "contact_duration")}, {"independent_duration", ref.loss - ref.onset},
              {"lubdyn_theta_loss", number(r, "theta_loss_deg")}, {"independent_theta_loss", ref.theta_loss_deg},
              {"lubdyn_h_min", number(r, "h_min")}, {"independent_h_min", ref.h_min},
              {"lubdyn_mobility_solves", number(r, "mobility_solves")}});
      EXPECT_NEAR(number(r, "y_final"), ref.y_final, converged ? 1e-5 : 5e-5) << key;
      EXPECT_NEAR(number(r, "contact_duration"), ref.loss - ref.onset, converged ? 1e-4 : 2 * c.dt) << key;
      EXPECT_NEAR(number(r, "theta_loss_deg"), ref.theta_loss_deg, converged ? 0.01 : 0.05) << key;
      EXPECT_NEAR(number(r, "h_min"), ref.h_min, converged ? 1e-8 : 1e-7) << key;
    }
  }
}

}  // namespace
}  // namespace lubdyn
