#include "lubdyn/io/run_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/io/config_defaults.hpp"
#include "lubdyn/io/config_reader.hpp"

namespace lubdyn::io {
namespace {

bool is_whole_multiple(double value, double step) {
  const double ratio = value / step;
  return std::abs(ratio - std::round(ratio)) <= 1e-6 * std::max(1.0, ratio);
}

/// run.shear_reversals: ascending, inside the run, on AB4's step grid, and with a warm-up of
/// fixed length (the automatic one watches N_c settle, which a reversal upsets).
void check_shear_reversals(ConfigReader& r, const RunPhaseConfig& run, const IntegratorConfig& integrator) {
  const auto& list = run.shear_reversals;
  if (list.empty()) return;
  const std::string key = "run.shear_reversals";
  if (run.auto_warmup)
    r.error(key, "needs a fixed run.warmup_strain (the automatic warm-up watches N_c settle, which a reversal upsets)");
  const double end = run.initial_strain + run.warmup_strain + run.strain;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string which = "element " + std::to_string(k) + " (" + std::to_string(list[k]) + ")";
    if (!(list[k] > run.initial_strain)) {
      r.error(key, which + " must lie after run.initial_strain = " + std::to_string(run.initial_strain));
      return;
    }
    if (k > 0 && !(list[k] > list[k - 1])) {
      r.error(key, which + " must exceed the one before: the list is ascending");
      return;
    }
    if (!run.auto_warmup && !(list[k] < end)) {
      r.error(key, which + " must lie before the run's end, initial_strain + warmup_strain + strain = " +
                       std::to_string(end));
      return;
    }
    if (integrator.kind == IntegratorKind::ab4 && integrator.dt > 0.0 &&
        !is_whole_multiple(list[k] - run.initial_strain, integrator.dt)) {
      r.error(key, which + " must lie a whole number of integrator.dt steps after run.initial_strain");
      return;
    }
  }
}

/// What `solver.kind = "auto"` resolved to, for summary.json.
nlohmann::json describe_solver_choice(const mobility::SolverOptions& s, bool automatic, const std::string& reason) {
  nlohmann::json j = {{"requested", automatic ? "auto" : mobility::to_string(s.kind)}, {"kind", mobility::to_string(s.kind)}};
  if (s.kind == mobility::SolverKind::cg) {
    const bool near = s.cg_preconditioner == mobility::CgPreconditioner::near_contact;
    j["preconditioner"] = near ? "near_contact" : "block_jacobi";
    j["tolerance"] = s.cg_tolerance;
    j["fallback"] = s.fallback_to_direct ? "cholmod" : "none";
    if (near) {
      j["coupling_gap"] = s.coupling_gap;
      j["subdomain_size"] = s.subdomain_size;
      if (s.subdomain_size > 0)
        j["schwarz"] = s.schwarz == mobility::SchwarzSweep::multiplicative ? "multiplicative" : "additive";
    }
  }
  if (automatic) j["reason"] = reason;
  return j;
}

/// Sections shared by `run` and `pair`: contact, lubrication, neighbour_list, integrator,
/// solver, output. `many_body`: a `run` (the automatic solver choice differs for pairs).
void read_common(ConfigReader& r, CommonConfig& c, const std::string& default_output_dir, bool many_body) {
  for (const char* s : {"contact", "lubrication", "neighbour_list", "integrator", "solver", "output"})
    r.declare_section(s);

  const double roughness = r.number("contact", "roughness", std::nullopt, Range::open(0.0, 0.25));
  const double friction = r.number("contact", "friction", std::nullopt, Range::non_negative());
  c.delta_over_roughness = r.number("contact", "delta_over_roughness", 0.05, Range::open(0.0, 1.0));
  c.tangential_stiffness_factor =
      r.number("contact", "tangential_stiffness_factor", 2.0 / 7.0, Range::positive());
  c.model.contact = physics::ContactLaw::from_parameters(roughness, friction, c.delta_over_roughness,
                                                         c.tangential_stiffness_factor);

  // ln(1/h) must stay positive inside the cutoff for R_αβ to be positive semi-definite.
  c.model.lubrication_cutoff = r.number("lubrication", "cutoff", 0.5, Range::open(0.0, 1.0));
  c.model.gap_floor = r.number("lubrication", "gap_floor", 1e-6, Range::open(0.0, 0.1));
  c.max_overlap = r.number("lubrication", "max_overlap", 0.05, Range::open(0.0, 1.0));
  if (2.0 * roughness >= c.model.lubrication_cutoff)
    r.error("contact.roughness", "2ε must be below lubrication.cutoff (contacts must lie inside "
                                 "the lubrication range)");
  if (c.model.gap_floor >= c.model.lubrication_cutoff)
    r.error("lubrication.gap_floor", "must be below lubrication.cutoff");

  c.model.neighbour_skin = r.number("neighbour_list", "skin", 0.3, {0.0, 2.0, false, true});

  const std::string integrator = r.choice("integrator", "kind", "ab4", {"ab4", "cvode"});
  if (integrator == "cvode") {
    c.integrator.kind = IntegratorKind::cvode;
    c.integrator.rtol = r.number("integrator", "rtol", 1e-8, Range::open(0.0, 1.0));
    c.integrator.atol = r.number("integrator", "atol", 1e-8, Range::open(0.0, 1.0));
    c.integrator.max_order = static_cast<int>(r.integer("integrator", "max_order", 12, Range::closed(1, 12)));
    c.integrator.max_step = r.number("integrator", "max_step", 0.0, Range::non_negative());
    const std::string events =
        r.choice("integrator", "events", "contacts_and_cutoff", {"contacts_and_cutoff", "contacts", "none"});
    c.model.events = events == "contacts"   ? model::EventSet::contacts
                     : events == "none"     ? model::EventSet::none
                                            : model::EventSet::contacts_and_cutoff;
    r.reject_if_present("integrator", "dt", "only used with integrator.kind = \"ab4\"");
  } else {
    c.integrator.kind = IntegratorKind::ab4;
    const auto validated_dt = defaults::ab4_step_for(roughness);
    if (!validated_dt && !r.has("integrator", "dt"))
      r.error("integrator.dt", "no validated default step below contact.roughness = " +
                                   std::to_string(defaults::ab4_step_rules().front().roughness_from) +
                                   " (stiffer springs need a smaller step): set integrator.dt");
    c.integrator.dt = r.number("integrator", "dt", validated_dt.value_or(1e-4), {0.0, 0.1, false, true});
    c.model.events = model::EventSet::none;
    for (const char* k : {"rtol", "atol", "max_order", "max_step", "events"})
      r.reject_if_present("integrator", k, "only used with integrator.kind = \"cvode\"");
  }

  const std::string solver = r.choice("solver", "kind", "auto", {"auto", "cholmod", "klu", "cg"});
  const bool many_body_ab4 = many_body && integrator == "ab4";
  if (solver == "auto") {
    c.model.solver = defaults::auto_solver(many_body_ab4);
    for (const char* k : {"tolerance", "max_iterations", "fallback", "preconditioner", "coupling_gap", "subdomain_size", "schwarz"})
      r.reject_if_present("solver", k, "solver.kind = \"auto\" chooses it; set solver.kind to choose it yourself");
  } else if (solver == "cg") {
    c.model.solver.kind = mobility::SolverKind::cg;
    c.model.solver.cg_tolerance = r.number("solver", "tolerance", 1e-10, Range::open(0.0, 1.0));
    c.model.solver.cg_max_iterations =
        static_cast<int>(r.integer("solver", "max_iterations", 20000, Range::closed(1, 1e9)));
    c.model.solver.fallback_to_direct = r.choice("solver", "fallback", "none", {"none", "cholmod"}) == "cholmod";
    const bool near_contact =
        r.choice("solver", "preconditioner", "block_jacobi", {"block_jacobi", "near_contact"}) == "near_contact";
    c.model.solver.cg_preconditioner =
        near_contact ? mobility::CgPreconditioner::near_contact : mobility::CgPreconditioner::block_jacobi;
    if (near_contact) {
      c.model.solver.coupling_gap = r.number("solver", "coupling_gap", 0.02, Range::open(0.0, 1.0));
      c.model.solver.subdomain_size =
          static_cast<int>(r.integer("solver", "subdomain_size", 0, Range::closed(0, 1e9)));
      if (c.model.solver.subdomain_size > 0)
        c.model.solver.schwarz = r.choice("solver", "schwarz", "additive", {"additive", "multiplicative"}) == "multiplicative"
                                     ? mobility::SchwarzSweep::multiplicative
                                     : mobility::SchwarzSweep::additive;
      else
        r.reject_if_present("solver", "schwarz", "only used with solver.subdomain_size > 0");
    } else {
      for (const char* k : {"coupling_gap", "subdomain_size", "schwarz"})
        r.reject_if_present("solver", k, "only used with solver.preconditioner = \"near_contact\"");
    }
  } else {
    c.model.solver.kind = solver == "klu" ? mobility::SolverKind::klu : mobility::SolverKind::cholmod;
    for (const char* k : {"tolerance", "max_iterations", "fallback", "preconditioner", "coupling_gap", "subdomain_size", "schwarz"})
      r.reject_if_present("solver", k, "only used with solver.kind = \"cg\"");
  }

  c.solver_choice = describe_solver_choice(c.model.solver, solver == "auto", defaults::auto_solver_reason(many_body_ab4));

  c.output.dir = r.string("output", "dir", default_output_dir);
  if (c.output.dir.empty()) r.error("output.dir", "must not be empty");
  c.output.velocities = r.boolean("output", "velocities", true);
  c.output.contacts = r.boolean("output", "contacts", false);
}

/// particles.radii (docs/model.md §12): the distribution and its parameters; for random
/// placement the radii themselves, which then set N and φ (φ as given, to rounding of N).
void read_radii(ConfigReader& r, RunConfig& c) {
  auto& p = c.particles;
  const nlohmann::json* given = r.object("particles", "radii");
  const nlohmann::json wrapped = {{"particles.radii", given ? *given : nlohmann::json::object()}};
  const std::string section = "particles.radii";
  ConfigReader sub(r.file(), wrapped);
  sub.declare_section(section);
  const std::string kind =
      sub.choice(section, "distribution", "monodisperse", {"monodisperse", "bidisperse", "lognormal", "uniform"});
  auto& spec = p.radii_spec;
  if (kind == "bidisperse") {
    spec.distribution = simulation::RadiiDistribution::bidisperse;
    spec.ratio = sub.number(section, "ratio", 1.4, Range{1.0, std::nullopt, false, true});  // large / small
    spec.large_volume_share = sub.number(section, "large_volume_share", 0.5, Range::closed(0.0, 1.0));
    sub.reject_if_present(section, "polydispersity", "only for \"lognormal\" and \"uniform\"");
  } else if (kind == "lognormal" || kind == "uniform") {
    spec.distribution = kind == "lognormal" ? simulation::RadiiDistribution::lognormal
                                            : simulation::RadiiDistribution::uniform;
    const Range range = kind == "uniform" ? Range{0.0, 1.0 / std::sqrt(3.0), true, false} : Range::non_negative();
    spec.polydispersity = sub.number(section, "polydispersity", std::nullopt, range);
    sub.reject_if_present(section, "ratio", "only for \"bidisperse\"");
    sub.reject_if_present(section, "large_volume_share", "only for \"bidisperse\"");
  } else {
    for (const char* key : {"ratio", "large_volume_share", "polydispersity"})
      sub.reject_if_present(section, key, "not used with \"monodisperse\"");
  }
  if (given) r.merge_nested(sub, "particles", "radii");  // absent stays absent: older checkpoints still resume
  if (spec.distribution == simulation::RadiiDistribution::monodisperse) return;
  if (!p.initial_state.empty()) {
    r.error("particles.radii", "not used with particles.initial_state: give the radii as its fourth column r");
    return;
  }
  if (r.has("particles", "count")) {
    r.error("particles.radii", "give particles.volume_fraction, not particles.count: N follows from the radii");
    return;
  }
  if (!(p.volume_fraction > 0.0)) return;  // already reported
  try {
    p.radii = simulation::radii_for_volume_fraction(spec, p.volume_fraction, p.box_length, p.seed);
  } catch (const std::invalid_argument& e) {
    r.error("particles.radii", e.what());
    return;
  }
  p.count = static_cast<int>(p.radii.size());
  p.volume_fraction = simulation::volume_fraction_of(p.radii, p.box_length);
  if (p.count > 1000000) r.error("particles.radii", "gives more than 10⁶ particles");
  if (!(p.volume_fraction < 0.64))
    r.error("particles.radii", "gives volume fraction " + std::to_string(p.volume_fraction) +
                                   ", above random close packing (0.64)");
}

}  // namespace

int particle_count_for(double volume_fraction, double box_length) {
  return static_cast<int>(
      std::lround(volume_fraction * box_length * box_length * box_length / (4.0 * std::numbers::pi / 3.0)));
}

double volume_fraction_for(int count, double box_length) {
  return count * (4.0 * std::numbers::pi / 3.0) / (box_length * box_length * box_length);
}

RunConfig parse_run_config(const nlohmann::json& root, const std::string& file) {
  ConfigReader r(file, root);
  RunConfig c;
  c.file = file;
  read_common(r, c, "out/run", true);
  r.declare_section("particles");
  r.declare_section("run");

  auto& p = c.particles;
  p.box_length = r.number("particles", "box_length", 20.0, Range::positive());
  p.seed = static_cast<std::uint64_t>(r.integer("particles", "seed", 1, Range::closed(0, 9.0e18)));
  p.initial_state = r.string("particles", "initial_state", "");
  const bool has_phi = r.has("particles", "volume_fraction");
  const bool has_count = r.has("particles", "count");
  if (!p.initial_state.empty()) {
    if (has_phi || has_count)
      r.error("particles.initial_state", "N and φ follow from the initial state; remove "
                                         "particles.volume_fraction / particles.count");
    r.reject_if_present("particles", "volume_fraction", "not used with particles.initial_state");
    r.reject_if_present("particles", "count", "not used with particles.initial_state");
    if (!std::filesystem::is_regular_file(p.initial_state))
      r.error("particles.initial_state", "file not found: " + p.initial_state);
  } else if (has_phi && has_count) {
    r.error("particles", "give either volume_fraction or count, not both");
    r.reject_if_present("particles", "volume_fraction", "");
    r.reject_if_present("particles", "count", "");
  } else if (has_count) {
    p.count = static_cast<int>(r.integer("particles", "count", std::nullopt, Range::closed(2, 1e6)));
    p.volume_fraction = volume_fraction_for(p.count, p.box_length);
    if (!(p.volume_fraction < 0.64))
      r.error("particles.count", "gives volume fraction " + std::to_string(p.volume_fraction) +
                                     ", above random close packing (0.64)");
  } else {
    // Random close packing (~0.64) bounds what a non-overlapping suspension can reach.
    p.volume_fraction = r.number("particles", "volume_fraction", std::nullopt, Range::open(0.0, 0.64));
    p.count = particle_count_for(p.volume_fraction, p.box_length);
    if (p.count < 2 && has_phi)
      r.error("particles.volume_fraction", "gives fewer than 2 particles in this box");
    if (p.count > 1000000) r.error("particles.volume_fraction", "gives more than 10⁶ particles");
  }
  read_radii(r, c);
  // The neighbour list reaches a_max (2 + h_c) + skin (suspension_model.cpp); an initial
  // state's radii are checked when it is read (run_driver.cpp).
  const double largest = p.radii.empty() ? 1.0 : *std::max_element(p.radii.begin(), p.radii.end());
  const double list_cutoff = geometry::lubrication_reach(largest, c.model.lubrication_cutoff) + c.model.neighbour_skin;
  if (!(p.box_length > 2.0 * list_cutoff))
    r.error("particles.box_length", "must exceed 2 × (a_max (2 + lubrication.cutoff) + neighbour_list.skin) = " +
                                        std::to_string(2.0 * list_cutoff) + " for a unique minimum image");

  auto& run = c.run;
  if (r.has("run", "warmup_strain") && root.at("run").at("warmup_strain").is_string()) {
    const std::string value = root.at("run").at("warmup_strain").get<std::string>();
    r.string("run", "warmup_strain", "auto");
    if (value != "auto") r.error("run.warmup_strain", "must be a number or \"auto\", got \"" + value + "\"");
    run.auto_warmup = true;
  } else {
    run.warmup_strain = r.number("run", "warmup_strain", 0.0, Range::non_negative());
  }
  run.steady_state_window = r.number("run", "steady_state_window", 5.0, Range::positive());
  run.steady_state_tolerance = r.number("run", "steady_state_tolerance", 0.02, Range::open(0.0, 1.0));
  run.max_warmup_strain = r.number("run", "max_warmup_strain", 200.0, Range::positive());
  run.strain = r.number("run", "strain", std::nullopt, Range::positive());
  run.sample_interval = r.number("run", "sample_interval", 0.1, Range::positive());
  run.checkpoint_interval = r.number("run", "checkpoint_interval", 5.0, Range::positive());
  run.initial_strain = r.number("run", "initial_strain", 0.0, Range::any());
  run.shear_reversals = r.number_list("run", "shear_reversals");
  check_shear_reversals(r, run, c.integrator);
  if (c.integrator.kind == IntegratorKind::ab4 && c.integrator.dt > 0.0) {
    const double dt = c.integrator.dt;
    if (run.sample_interval > 0.0 && !is_whole_multiple(run.sample_interval, dt))
      r.error("run.sample_interval", "must be a whole number of integrator.dt steps");
    if (run.strain > 0.0 && !is_whole_multiple(run.strain, dt))
      r.error("run.strain", "must be a whole number of integrator.dt steps");
    if (!run.auto_warmup && !is_whole_multiple(run.warmup_strain, dt))
      r.error("run.warmup_strain", "must be a whole number of integrator.dt steps");
  }

  r.finish();
  c.resolved = r.resolved();
  return c;
}

PairConfig parse_pair_config(const nlohmann::json& root, const std::string& file) {
  ConfigReader r(file, root);
  PairConfig c;
  c.file = file;
  read_common(r, c, "out/pair", false);
  r.declare_section("pair");
  const auto sep = r.number_array("pair", "initial_separation", 3, std::vector<double>{-4.0, 0.3, 0.0});
  std::copy(sep.begin(), sep.end(), c.initial_separation.begin());
  const auto radii = r.number_array("pair", "radii", 2, std::vector<double>{1.0, 1.0});
  const bool radii_valid = radii[0] > 0.0 && radii[1] > 0.0;
  if (!radii_valid) r.error("pair.radii", "both radii must be > 0");
  std::copy(radii.begin(), radii.end(), c.radii.begin());
  const double distance = std::sqrt(sep[0] * sep[0] + sep[1] * sep[1] + sep[2] * sep[2]);
  if (radii_valid && distance <= radii[0] + radii[1])
    r.error("pair.initial_separation", "spheres overlap at the start (|r| ≤ a_α + a_β = " +
                                           std::to_string(radii[0] + radii[1]) + ")");
  // β approaches α only from upstream: relative flow is (y, 0, 0), so x and y need opposite signs.
  if (!(sep[0] * sep[1] < 0.0))
    r.error("pair.initial_separation", "x and y must have opposite signs (β starts upstream of α)");
  c.max_strain = r.number("pair", "max_strain", 200.0, Range::positive());
  c.output_interval = r.number("pair", "output_interval", 0.002, Range::positive());
  r.finish();
  c.resolved = r.resolved();
  return c;
}

RunConfig load_run_config(const std::string& path) { return parse_run_config(read_json_file(path), path); }
PairConfig load_pair_config(const std::string& path) { return parse_pair_config(read_json_file(path), path); }

}  // namespace lubdyn::io
