#pragma once
// The integrator named by the config, with its statistics for summary.json.
#include <memory>

#include <nlohmann/json.hpp>

#include "lubdyn/integrators/integrator.hpp"
#include "lubdyn/io/run_config.hpp"

namespace lubdyn::simulation {

std::unique_ptr<integrators::Integrator> make_integrator(const io::IntegratorConfig& config,
                                                         integrators::DynamicsModel& model,
                                                         const integrators::StateVector& initial,
                                                         double initial_strain,
                                                         const integrators::SundialsContext& context);

/// The last strain a run towards `target` can reach: AB4 only in whole steps from `start`.
double reachable_target(const io::IntegratorConfig& config, double start, double target);

/// Integrator statistics (steps, right-hand sides, and for CVODE events, re-initialisations,
/// error-test and convergence failures).
nlohmann::json integrator_statistics(const integrators::Integrator& integrator);

}  // namespace lubdyn::simulation
