#include "lubdyn/simulation/pair_driver.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "lubdyn/simulation/integrator_factory.hpp"
#include "lubdyn/io/output_files.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::simulation {
namespace {

const char* regime_name(physics::FrictionRegime r) {
  switch (r) {
    case physics::FrictionRegime::static_: return "static";
    case physics::FrictionRegime::dynamic: return "dynamic";
    case physics::FrictionRegime::none: break;
  }
  return "none";
}

/// Row at the current state; `model` has just evaluated velocities at (strain, x).
PairRow make_row(const model::SuspensionModel& model, double strain, const double* x,
                 const double* v) {
  const Vec3 d(x[3] - x[0], x[4] - x[1], x[5] - x[2]);
  const double distance = d.norm();
  const Vec3 n = d / distance;
  const Vec6 ua = model.disturbance().segment<6>(0);
  const Vec6 ub = model.disturbance().segment<6>(6);
  const Vec3 wa = model.angular_velocity(0), wb = model.angular_velocity(1);
  const physics::ContactLaw law = model.contact_law(0, 1);
  const physics::PairRadii radii = model.pair_radii(0, 1);
  PairRow row{};
  row.strain = strain;
  row.x = d.x();
  row.y = d.y();
  row.z = d.z();
  row.h = distance - model.contact_distance(0, 1);
  row.theta_deg = std::acos(std::clamp(-d.x() / distance, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  row.dUt = physics::relative_surface_velocity(n, d, ua.head<3>(), ub.head<3>(), wa, wb, 1.0,
                                               radii.alpha, radii.beta).norm();
  row.rel_speed = Vec3(v[3] - v[0], v[4] - v[1], v[5] - v[2]).norm();
  row.omega_r = wa.z() + wb.z() - 2.0 * geometry::imposed_rotation().z();
  row.mu_fn = law.friction * law.hertz_normal_force_magnitude(row.h);
  row.kt_xi = 0.0;
  row.regime = "none";
  const model::StressComponents stress = model.stresslet_sums(strain, x);
  row.sxy_hydrodynamic = stress.hydrodynamic(0, 1);
  row.sxy_contact_normal = stress.contact_normal(0, 1);
  row.sxy_contact_tangential = stress.contact_tangential(0, 1);
  const Mat3 excess = stress.hydrodynamic + stress.contact_normal + stress.contact_tangential;
  row.s_n1 = excess(0, 0) - excess(1, 1);
  row.s_n2 = excess(1, 1) - excess(2, 2);
  row.s_pressure = -excess.trace() / 3.0;
  const auto it = model.contacts().find(geometry::pair_key(0, 1));
  if (it != model.contacts().end()) {
    row.kt_xi = law.tangential_stiffness * it->second.spring.norm();
    row.regime = regime_name(it->second.regime);
  }
  return row;
}

/// s at which the linear interpolant of q between (s0, q0) and (s1, q1) reaches `level`.
double crossing(double s0, double q0, double s1, double q1, double level) {
  return q1 == q0 ? s1 : s0 + (s1 - s0) * (level - q0) / (q1 - q0);
}

void write_csv(const std::string& path, const std::vector<PairRow>& rows) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw io::OutputError(temporary + ": cannot open for writing");
    out << "strain,x,y,z,h,theta_deg,dUt,rel_speed,Omega_r,kt_xi,mu_Fn,regime,"
           "Sxy_hydrodynamic,Sxy_contact_normal,Sxy_contact_tangential,S_N1,S_N2,S_pressure\n";
    out.precision(12);
    for (const auto& r : rows)
      out << r.strain << ',' << r.x << ',' << r.y << ',' << r.z << ',' << r.h << ',' << r.theta_deg
          << ',' << r.dUt << ',' << r.rel_speed << ',' << r.omega_r << ',' << r.kt_xi << ','
          << r.mu_fn << ',' << r.regime << ',' << r.sxy_hydrodynamic << ',' << r.sxy_contact_normal << ','
          << r.sxy_contact_tangential << ',' << r.s_n1 << ',' << r.s_n2 << ',' << r.s_pressure << '\n';
    if (!out) throw io::OutputError(temporary + ": write failed");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace

PairResult run_pair(const io::PairConfig& config, const PairOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  model::SuspensionModel model(geometry::ShearBox::unbounded(), 2, config.model,
                               {config.radii[0], config.radii[1]});
  integrators::SundialsContext context;
  integrators::StateVector state(6, context);
  const auto& s = config.initial_separation;
  // Centred on the origin, where U∞ = 0, so the pair's centre stays put.
  for (int a = 0; a < 3; ++a) {
    state.data()[a] = -0.5 * s[a];
    state.data()[3 + a] = 0.5 * s[a];
  }
  const physics::ContactLaw law = model.contact_law(0, 1);  // this pair's radii (§12)
  const double contact_gap = law.contact_gap();
  const double x_start = s[0];

  PairResult result;
  double strain = 0.0;
  model.initialize_contacts(strain, state.data());
  auto integrator = make_integrator(config.integrator, model, state, strain, context);
  const double final_target = reachable_target(config.integrator, 0.0, config.max_strain);
  const double output_interval = config.output_interval;
  double next_output = 0.0;
  double h_min = std::numeric_limits<double>::infinity();
  nlohmann::json onset = nullptr, loss = nullptr, theta_onset = nullptr, theta_loss = nullptr;
  int contact_episodes = 0;
  PairRow previous{};
  bool have_previous = false;
  std::string stopped_by = "max_strain";

  // ∫ σ_xy dγ of the pair's stresslet by part, each step weighted by its start state (as the
  // run's stress integrals): the collision's contribution to the viscosity.
  double integral[3] = {0.0, 0.0, 0.0}, integral_strain = 0.0;
  PairRow step_start{};
  bool have_step_start = false;
  bool stop = false;
  // Rows are taken at the start of each step, where the model has just solved for the
  // velocities of the accepted state (no extra solve).
  integrator->set_step_observer([&](double at, const double* x, const double* v) {
    PairRow row = make_row(model, at, x, v);
    if (have_step_start) {
      const double dgamma = at - step_start.strain;
      integral[0] += dgamma * step_start.sxy_hydrodynamic;
      integral[1] += dgamma * step_start.sxy_contact_normal;
      integral[2] += dgamma * step_start.sxy_contact_tangential;
      integral_strain += dgamma;
    }
    step_start = row;
    have_step_start = true;
    h_min = std::min(h_min, row.h);
    bool event = false;
    if (have_previous) {
      if (previous.h > contact_gap && row.h <= contact_gap) {
        const double when = crossing(previous.strain, previous.h, row.strain, row.h, contact_gap);
        if (onset.is_null()) {
          onset = when;
          theta_onset = crossing(previous.theta_deg, previous.h, row.theta_deg, row.h, contact_gap);
        }
        ++contact_episodes;
        event = true;
      } else if (previous.h <= contact_gap && row.h > contact_gap) {
        loss = crossing(previous.strain, previous.h, row.strain, row.h, contact_gap);
        theta_loss = crossing(previous.theta_deg, previous.h, row.theta_deg, row.h, contact_gap);
        event = true;
      }
    }
    const bool passed = row.x / x_start <= -1.0;
    if (passed) stopped_by = "passed";
    if (event || at >= next_output - 1e-12 || passed) {
      result.rows.push_back(row);
      while (next_output <= at + 1e-12) next_output += output_interval;
    }
    previous = row;
    have_previous = true;
    stop = passed;
  });
  while (!stop && strain < final_target - 1e-12)
    strain = integrator->step(model, strain, state, final_target);
  if (!stop) {  // max_strain reached: the final row at the last state
    double v[6];
    model.begin_step(strain, state.data(), v);
    result.rows.push_back(make_row(model, strain, state.data(), v));
  }

  const PairRow& last = result.rows.back();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  auto& summary = result.summary;
  summary = {
      {"lubdyn_version", kVersion},
      {"lubdyn_revision", revision()},
      {"radii", {config.radii[0], config.radii[1]}},
      {"y_initial", s[1]},
      {"y_final", last.y},
      {"final_strain", last.strain},
      {"stopped_by", stopped_by},
      {"contact_onset_strain", onset},
      {"contact_loss_strain", loss},
      {"contact_duration", (onset.is_null() || loss.is_null()) ? nlohmann::json(nullptr)
                                                                : nlohmann::json(loss.get<double>() - onset.get<double>())},
      {"contact_episodes", contact_episodes},
      {"theta_onset_deg", theta_onset},
      {"theta_loss_deg", theta_loss},
      {"h_min", h_min},
      {"roughness", config.model.contact.roughness},  // ε; the pair touches at h = ε(a_α + a_β)
      {"contact_gap", contact_gap},
      {"delta", law.delta},
      {"friction", law.friction},
      {"normal_stiffness", law.normal_stiffness},
      {"tangential_stiffness", law.tangential_stiffness},
      {"integrator", integrator->name()},
      {"integrator_statistics", integrator_statistics(*integrator)},
      {"integrator_config", config.resolved.at("integrator")},
      {"solver_choice", config.solver_choice},
      {"steps", integrator->stats().steps},
      {"mobility_solves", model.counters().mobility_solves},
      {"gap_floor_uses", model.counters().gap_floor_uses},
      {"stresslet_xy_integral", {{"hydrodynamic", integral[0]}, {"contact_normal", integral[1]},
                                 {"contact_tangential", integral[2]},
                                 {"total", integral[0] + integral[1] + integral[2]},
                                 {"strain", integral_strain}}},
      {"wall_seconds", wall},
  };
  if (!options.output_dir.empty()) {
    const std::filesystem::path dir(options.output_dir);
    write_csv((dir / "pair.csv").string(), result.rows);
    io::write_json_atomically((dir / "summary.json").string(), summary);
  }
  return result;
}

}  // namespace lubdyn::simulation
