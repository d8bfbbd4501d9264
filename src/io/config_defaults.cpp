#include "lubdyn/io/config_defaults.hpp"

#include <cstdio>

namespace lubdyn::io::defaults {
namespace {

constexpr double kAutoCgTolerance = 1e-6;  // trajectories as CHOLMOD's to 5e-5 over 2 strain
constexpr int kAutoSubdomainSize = 100;    // the fastest measured at every N from 250 to 4000

std::string format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

const std::vector<StepRule>& ab4_step_rules() {
  // The largest steps whose N_c, σ_U², σ_Ω² and D_yy match those at the paper's steps
  // (2e-4, 5e-4) within one seed's error at φ = 0.45, μ = 0 to 1:
  // validation/paper/timestep/README.md. 4× and 2× the paper's.
  static const std::vector<StepRule> rules = {{0.002, 8e-4}, {0.02, 1e-3}};
  return rules;
}

std::optional<double> ab4_step_for(double roughness) {
  std::optional<double> dt;
  for (const auto& rule : ab4_step_rules())
    if (roughness >= rule.roughness_from * (1.0 - 1e-12)) dt = rule.dt;
  return dt;
}

mobility::SolverOptions auto_solver(bool many_body_ab4) {
  mobility::SolverOptions s;
  if (!many_body_ab4) {
    s.kind = mobility::SolverKind::cholmod;
    return s;
  }
  s.kind = mobility::SolverKind::cg;
  s.cg_preconditioner = mobility::CgPreconditioner::near_contact;
  s.cg_tolerance = kAutoCgTolerance;
  s.subdomain_size = kAutoSubdomainSize;
  s.schwarz = mobility::SchwarzSweep::additive;
  s.fallback_to_direct = true;
  return s;
}

std::string auto_solver_reason(bool many_body_ab4) {
  return many_body_ab4 ? "AB4 many-body run: near-contact CG at 1e-6 with subdomains of " +
                             std::to_string(kAutoSubdomainSize) +
                             ", the fastest validated solve at every N measured (CHOLMOD redoes a failed solve)"
                       : "CVODE or a pair collision: CHOLMOD, exact to rounding (CVODE's error test needs it)";
}

std::vector<DocumentedDefault> documented_defaults() {
  std::string steps;
  const auto& rules = ab4_step_rules();
  for (std::size_t k = 0; k < rules.size(); ++k) {
    steps += format(rules[k].dt) + " for ε ≥ " + format(rules[k].roughness_from);
    if (k + 1 < rules.size()) steps += " (< " + format(rules[k + 1].roughness_from) + "), ";
  }
  return {
      {"integrator", "kind", "`\"ab4\"`"},
      {"integrator", "dt", "by ε: " + steps + "; none below ε = " + format(rules.front().roughness_from)},
      {"solver", "kind", "`\"auto\"`"},
      {"solver", "tolerance", "1e-10 (`auto`: " + format(kAutoCgTolerance) + ")"},
      {"solver", "fallback", "`\"none\"` (`auto`: `\"cholmod\"`)"},
      {"solver", "preconditioner", "`\"block_jacobi\"` (`auto`: `\"near_contact\"`)"},
      {"solver", "subdomain_size", "0 (`auto`: " + std::to_string(kAutoSubdomainSize) + ")"},
  };
}

}  // namespace lubdyn::io::defaults
