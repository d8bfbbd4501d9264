#pragma once
// The defaults of the settings that depend on the state point, in one place: the config
// reader resolves them from here, and configs/README.md states them (tests/test_config.cpp
// checks that its default column says what `documented_defaults()` says).
#include <optional>
#include <string>
#include <vector>

#include "lubdyn/mobility/mobility_solver.hpp"

namespace lubdyn::io::defaults {

/// AB4 step Δγ by roughness ε, as validated (validation/paper/timestep/README.md): the stiffer
/// the springs (k_t ∝ 1/ε, docs/model.md §6), the smaller the step. Below the smallest ε
/// validated there is no default (the user must set integrator.dt).
struct StepRule {
  double roughness_from;  // applies for ε ≥ this
  double dt;
};
const std::vector<StepRule>& ab4_step_rules();  // ascending in roughness_from
std::optional<double> ab4_step_for(double roughness);

/// `solver.kind = "auto"`: the fastest validated solve. Many-body AB4 runs: near-contact CG
/// with subdomains, CHOLMOD for a solve CG cannot finish; CVODE runs and pair collisions:
/// CHOLMOD (CVODE's error test needs a right-hand side exact beyond CG's tolerance).
mobility::SolverOptions auto_solver(bool many_body_ab4);
/// One line saying why auto chose what it chose (summary.json's `solver_choice.reason`).
std::string auto_solver_reason(bool many_body_ab4);

/// A default as configs/README.md's tables state it: section, key, the default column's text.
struct DocumentedDefault {
  std::string section, key, text;
};
std::vector<DocumentedDefault> documented_defaults();

}  // namespace lubdyn::io::defaults
