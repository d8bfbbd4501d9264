#include "lubdyn/simulation/integrator_factory.hpp"

#include <cmath>

#include "lubdyn/integrators/adams_bashforth4.hpp"
#include "lubdyn/integrators/cvode_adams.hpp"

namespace lubdyn::simulation {

std::unique_ptr<integrators::Integrator> make_integrator(const io::IntegratorConfig& config,
                                                         integrators::DynamicsModel& model,
                                                         const integrators::StateVector& initial,
                                                         double initial_strain,
                                                         const integrators::SundialsContext& context) {
  if (config.kind == io::IntegratorKind::ab4)
    return std::make_unique<integrators::AdamsBashforth4>(config.dt, initial.size(), context);
  integrators::CvodeOptions options;
  options.rtol = config.rtol;
  options.atol = config.atol;
  options.max_order = config.max_order;
  options.max_step = config.max_step;
  return std::make_unique<integrators::CvodeAdams>(model, initial, initial_strain, options, context);
}

double reachable_target(const io::IntegratorConfig& config, double start, double target) {
  if (config.kind != io::IntegratorKind::ab4) return target;
  return start + std::floor((target - start) / config.dt + 1e-9) * config.dt;
}

nlohmann::json integrator_statistics(const integrators::Integrator& integrator) {
  const auto basic = integrator.stats();
  nlohmann::json j = {{"steps", basic.steps}, {"rhs_evaluations", basic.rhs_evaluations}};
  if (const auto* cvode = dynamic_cast<const integrators::CvodeAdams*>(&integrator)) {
    const auto s = cvode->cvode_stats();
    j["cvode_rhs_evaluations"] = s.rhs_evaluations;
    j["step_start_evaluations"] = s.step_start_evaluations;
    j["events"] = s.events;
    j["reinitializations"] = s.reinitializations;
    j["error_test_failures"] = s.error_test_failures;
    j["convergence_failures"] = s.convergence_failures;
    j["root_function_evaluations"] = s.root_evaluations;
  }
  return j;
}

}  // namespace lubdyn::simulation
