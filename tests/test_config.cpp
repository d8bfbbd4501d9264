// Config validation (issue: every bad input names file, key and problem; nothing is written).
#include <gtest/gtest.h>

#include "cli_helpers.hpp"
#include <fstream>
#include <sstream>

#include "lubdyn/io/config_defaults.hpp"
#include "lubdyn/io/config_reader.hpp"
#include <cmath>
#include <numbers>

#include "lubdyn/io/run_config.hpp"

namespace lubdyn {
namespace {

using nlohmann::json;

json valid_run() {
  return json::parse(R"({
    "particles": {"volume_fraction": 0.3, "box_length": 12.0, "seed": 3},
    "contact": {"roughness": 0.002, "friction": 0.5},
    "integrator": {"kind": "ab4", "dt": 2e-4},
    "run": {"strain": 1.0, "sample_interval": 0.1}
  })");
}

/// The first error line of parsing `config`, or "" if it is valid.
std::string first_error(const json& config) {
  try {
    io::parse_run_config(config, "cfg.json");
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ValidConfigResolvesDefaults) {
  const io::RunConfig c = io::parse_run_config(valid_run(), "cfg.json");
  EXPECT_EQ(c.particles.count, io::particle_count_for(0.3, 12.0));
  EXPECT_EQ(c.model.solver.kind, mobility::SolverKind::cg);  // solver.kind "auto"
  EXPECT_DOUBLE_EQ(c.model.lubrication_cutoff, 0.5);
  EXPECT_DOUBLE_EQ(c.model.gap_floor, 1e-6);
  EXPECT_DOUBLE_EQ(c.model.contact.delta, 0.05 * 0.002);
  EXPECT_DOUBLE_EQ(c.resolved["lubrication"]["gap_floor"].get<double>(), 1e-6);
  EXPECT_EQ(io::particle_count_for(0.45, 20.0), 859);  // the paper's N
}

TEST(Config, UnknownKeyIsNamed) {
  json c = valid_run();
  c["contact"]["frction"] = 0.5;
  EXPECT_EQ(first_error(c).rfind("cfg.json: contact.frction: unknown key", 0), 0u) << first_error(c);
  json d = valid_run();
  d["contacts"] = json::object();
  EXPECT_NE(first_error(d).find("contacts: unknown section"), std::string::npos);
}

// run.shear_reversals: an ascending list of strains inside the run, on AB4's step grid, and
// only with a warm-up of fixed length; each mistake is named.
TEST(Config, ShearReversalsAreChecked) {
  const auto with = [](const json& list, const json& warmup = 0.0) {
    json c = valid_run();
    c["run"]["shear_reversals"] = list;
    c["run"]["warmup_strain"] = warmup;
    return first_error(c);
  };
  EXPECT_EQ(with({0.5}), "");
  EXPECT_EQ(io::parse_run_config([&] { json c = valid_run(); c["run"]["shear_reversals"] = {0.2, 0.6}; return c; }(),
                                 "cfg.json").run.shear_reversals,
            (std::vector<double>{0.2, 0.6}));
  EXPECT_NE(with(0.5).find("run.shear_reversals: must be an array of finite numbers, got a number"), std::string::npos);
  EXPECT_NE(with({0.6, 0.2}).find("ascending"), std::string::npos) << with({0.6, 0.2});
  EXPECT_NE(with({0.0}).find("after run.initial_strain"), std::string::npos);
  EXPECT_NE(with({1.5}).find("before the run's end"), std::string::npos);
  EXPECT_NE(with({0.50001}).find("whole number of integrator.dt steps"), std::string::npos);
  EXPECT_NE(with({0.5}, "auto").find("needs a fixed run.warmup_strain"), std::string::npos);
  EXPECT_NE(with({"a"}).find("element 0 is not"), std::string::npos);
}

TEST(Config, WrongTypeIsNamed) {
  json c = valid_run();
  c["contact"]["roughness"] = "0.002";
  EXPECT_EQ(first_error(c), "cfg.json: contact.roughness: must be a number, got a string");
  json d = valid_run();
  d["particles"]["seed"] = 1.5;
  EXPECT_NE(first_error(d).find("particles.seed: must be an integer"), std::string::npos);
}

TEST(Config, OutOfRangeValuesAreRefused) {
  const std::vector<std::pair<std::string, std::pair<std::string, double>>> cases = {
      {"particles.volume_fraction", {"particles", 0.7}},
      {"particles.volume_fraction", {"particles", 0.0}},
      {"contact.roughness", {"contact", 0.0}},
      {"contact.roughness", {"contact", -1e-3}},
      {"contact.friction", {"contact", -0.1}},
      {"integrator.dt", {"integrator", 0.0}},
      {"integrator.dt", {"integrator", 0.5}},
      {"run.strain", {"run", -1.0}},
  };
  for (const auto& [path, where] : cases) {
    json c = valid_run();
    const std::string key = path.substr(path.find('.') + 1);
    c[where.first][key] = where.second;
    const std::string e = first_error(c);
    EXPECT_EQ(e.rfind("cfg.json: " + path + ": must be", 0), 0u) << path << " → " << e;
  }
}

TEST(Config, AllProblemsAreListed) {
  json c = valid_run();
  c["contact"]["friction"] = -1;
  c["integrator"]["dtt"] = 1;
  c["particles"]["volume_fraction"] = 0.9;
  try {
    io::parse_run_config(c, "cfg.json");
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_EQ(e.lines().size(), 3u);
  }
}

TEST(Config, KeysOfTheOtherIntegratorOrSolverAreRefused) {
  json c = valid_run();
  c["integrator"]["rtol"] = 1e-6;
  EXPECT_NE(first_error(c).find("integrator.rtol: only used with integrator.kind = \"cvode\""), std::string::npos);
  json d = valid_run();
  d["solver"] = {{"kind", "cholmod"}, {"tolerance", 1e-8}};
  EXPECT_NE(first_error(d).find("solver.tolerance: only used with solver.kind = \"cg\""), std::string::npos);
  json e = valid_run();
  e["solver"] = {{"kind", "lu"}};
  EXPECT_NE(first_error(e).find("solver.kind: must be one of"), std::string::npos);
  json f = valid_run();
  f["solver"] = {{"kind", "klu"}, {"preconditioner", "near_contact"}};
  EXPECT_NE(first_error(f).find("solver.preconditioner: only used with solver.kind = \"cg\""), std::string::npos);
  json g = valid_run();
  g["solver"] = {{"kind", "cg"}, {"coupling_gap", 0.01}};
  EXPECT_NE(first_error(g).find("solver.coupling_gap: only used with solver.preconditioner = \"near_contact\""),
            std::string::npos);
  json h = valid_run();
  h["solver"] = {{"kind", "cg"}, {"preconditioner", "near_contact"}, {"coupling_gap", 0.0}};
  EXPECT_NE(first_error(h).find("solver.coupling_gap"), std::string::npos);
  json i = valid_run();
  i["solver"] = {{"kind", "cg"}, {"subdomain_size", 100}};
  EXPECT_NE(first_error(i).find("solver.subdomain_size: only used with solver.preconditioner = \"near_contact\""),
            std::string::npos);
  json j = valid_run();
  j["solver"] = {{"kind", "cg"}, {"preconditioner", "near_contact"}, {"subdomain_size", -1}};
  EXPECT_NE(first_error(j).find("solver.subdomain_size"), std::string::npos);
  json k = valid_run();
  k["solver"] = {{"kind", "cg"}, {"preconditioner", "near_contact"}, {"subdomain_size", 2.5}};
  EXPECT_NE(first_error(k).find("solver.subdomain_size"), std::string::npos);
  json l = valid_run();
  l["solver"] = {{"kind", "cg"}, {"preconditioner", "near_contact"}, {"schwarz", "multiplicative"}};
  EXPECT_NE(first_error(l).find("solver.schwarz: only used with solver.subdomain_size > 0"), std::string::npos);
  json m = valid_run();
  m["solver"] = {{"kind", "cg"}, {"preconditioner", "near_contact"}, {"subdomain_size", 100}, {"schwarz", "gauss"}};
  EXPECT_NE(first_error(m).find("solver.schwarz"), std::string::npos);
  json o = valid_run();
  o["solver"] = {{"kind", "cholmod"}, {"schwarz", "additive"}};
  EXPECT_NE(first_error(o).find("solver.schwarz: only used with solver.kind = \"cg\""), std::string::npos);
}

// solver.kind "auto" (the default): a many-body AB4 run gets the near-contact CG with
// subdomains and a CHOLMOD fallback; CVODE and pair collisions get CHOLMOD; the CG keys are
// refused with auto (they would be silently ignored otherwise). summary.json's
// solver_choice names what was chosen.
TEST(Config, AutoSolverChoosesByRunKind) {
  json c = valid_run();
  const io::RunConfig run = io::parse_run_config(c, "cfg.json");
  EXPECT_EQ(run.model.solver.kind, mobility::SolverKind::cg);
  EXPECT_EQ(run.model.solver.cg_preconditioner, mobility::CgPreconditioner::near_contact);
  EXPECT_DOUBLE_EQ(run.model.solver.cg_tolerance, 1e-6);
  EXPECT_EQ(run.model.solver.subdomain_size, 100);
  EXPECT_TRUE(run.model.solver.fallback_to_direct);
  EXPECT_EQ(run.solver_choice.at("requested"), "auto");
  EXPECT_EQ(run.solver_choice.at("kind"), "cg");
  EXPECT_EQ(run.solver_choice.at("subdomain_size"), 100);
  EXPECT_FALSE(run.solver_choice.at("reason").get<std::string>().empty());

  json cvode = valid_run();
  cvode["integrator"] = {{"kind", "cvode"}};
  EXPECT_EQ(io::parse_run_config(cvode, "cfg.json").model.solver.kind, mobility::SolverKind::cholmod);
  const io::PairConfig pair = io::parse_pair_config(json::parse(R"({"contact": {"roughness": 0.002, "friction": 0}})"), "p.json");
  EXPECT_EQ(pair.model.solver.kind, mobility::SolverKind::cholmod);
  EXPECT_EQ(pair.solver_choice.at("kind"), "cholmod");

  json refused = valid_run();
  refused["solver"] = {{"kind", "auto"}, {"tolerance", 1e-8}};
  EXPECT_NE(first_error(refused).find("solver.tolerance: solver.kind = \"auto\" chooses it"), std::string::npos)
      << first_error(refused);
  json explicit_choice = valid_run();
  explicit_choice["solver"] = {{"kind", "cholmod"}};
  const auto chosen = io::parse_run_config(explicit_choice, "cfg.json");
  EXPECT_EQ(chosen.model.solver.kind, mobility::SolverKind::cholmod);
  EXPECT_EQ(chosen.solver_choice.at("requested"), "cholmod");
  EXPECT_FALSE(chosen.solver_choice.contains("reason"));
}

// integrator.dt defaults by roughness to the validated AB4 steps; below the smallest ε
// validated there is no default, and the error names the key.
TEST(Config, StepDefaultsByRoughness) {
  json c = valid_run();
  c["integrator"].erase("dt");
  for (const auto& rule : io::defaults::ab4_step_rules()) {
    c["contact"]["roughness"] = rule.roughness_from;
    EXPECT_DOUBLE_EQ(io::parse_run_config(c, "cfg.json").integrator.dt, rule.dt) << rule.roughness_from;
  }
  const auto& rules = io::defaults::ab4_step_rules();
  ASSERT_GE(rules.size(), 2u);
  c["contact"]["roughness"] = 0.5 * (rules[0].roughness_from + rules[1].roughness_from);
  EXPECT_DOUBLE_EQ(io::parse_run_config(c, "cfg.json").integrator.dt, rules[0].dt);
  c["contact"]["roughness"] = 0.5 * rules[0].roughness_from;
  EXPECT_EQ(first_error(c).rfind("cfg.json: integrator.dt: no validated default step", 0), 0u) << first_error(c);
  c["integrator"]["dt"] = 1e-4;
  EXPECT_EQ(first_error(c), "");
}

/// The default column of configs/README.md for `section.key`, or "" if the row is missing.
std::string readme_default(const std::string& text, const std::string& section, const std::string& key) {
  std::istringstream in(text);
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) current = line;
    if (current.find("`" + section + "`") == std::string::npos || line.rfind("| `" + key + "` |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t from = 1;
    for (std::size_t bar; (bar = line.find(" | ", from)) != std::string::npos; from = bar + 3)
      cells.push_back(line.substr(from, bar - from));
    return cells.size() >= 3 ? cells[2] : "";
  }
  return "";
}

// The defaults that depend on the state point are stated once in code
// (io::defaults::documented_defaults, which the reader uses) and in configs/README.md's
// tables: the two must say the same, so a changed default fails here until the guide says so.
TEST(Config, PairRadiiAreReadAndChecked) {
  const json contact = {{"roughness", 0.002}, {"friction", 0.5}};
  const auto pair_error = [&](const json& pair) {
    try {
      io::parse_pair_config(json{{"contact", contact}, {"pair", pair}}, "pair.json");
    } catch (const io::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const io::PairConfig unit = io::parse_pair_config(json{{"contact", contact}}, "pair.json");
  EXPECT_EQ(unit.radii, (std::array<double, 2>{1.0, 1.0}));
  const io::PairConfig c = io::parse_pair_config(
      json{{"contact", contact}, {"pair", {{"radii", {1.0, 2.0}}, {"initial_separation", {-6.0, 0.45, 0.0}}}}},
      "pair.json");
  EXPECT_EQ(c.radii, (std::array<double, 2>{1.0, 2.0}));
  EXPECT_NE(pair_error({{"radii", {1.0, 0.0}}}).find("pair.radii: both radii must be > 0"), std::string::npos);
  EXPECT_NE(pair_error({{"radii", {1.0}}}).find("pair.radii: must be an array of 2"), std::string::npos);
  // |r| = 4.01 clears two unit spheres but not a_α + a_β = 3 + 1.5.
  EXPECT_NE(pair_error({{"radii", {3.0, 1.5}}, {"initial_separation", {-4.0, 0.3, 0.0}}})
                .find("pair.initial_separation: spheres overlap"),
            std::string::npos);
}

TEST(Config, ReadmeStatesTheDefaultsOfTheTable) {
  std::ifstream in(std::string(LUBDYN_SOURCE_DIR) + "/configs/README.md");
  ASSERT_TRUE(in) << "configs/README.md not found";
  std::stringstream text;
  text << in.rdbuf();
  for (const auto& d : io::defaults::documented_defaults())
    EXPECT_EQ(readme_default(text.str(), d.section, d.key), d.text) << d.section << "." << d.key;
  // And the reader resolves what the table says for a config that sets none of them.
  json c = valid_run();
  c["integrator"].erase("dt");
  const auto run = io::parse_run_config(c, "cfg.json");
  EXPECT_EQ(run.resolved.at("solver").at("kind"), "auto");
  EXPECT_EQ(run.resolved.at("integrator").at("kind"), "ab4");
}

TEST(Config, MissingRequiredKeyAndBothCountAndFraction) {
  json c = valid_run();
  c["contact"].erase("roughness");
  EXPECT_EQ(first_error(c).rfind("cfg.json: contact.roughness: missing required key", 0), 0u);
  json d = valid_run();
  d["particles"]["count"] = 100;
  EXPECT_NE(first_error(d).find("either volume_fraction or count"), std::string::npos);
}

// particles.radii: the distribution's own keys, nested paths in the messages, and N and φ
// from the radii (bidisperse 1 : 1.4, half the volume large: N_small = round(φL³/2 / v₁),
// N_large = round(φL³/2 / (1.4³ v₁)), v₁ = 4π/3).
TEST(Config, RadiiAreReadAndChecked) {
  json c = valid_run();
  c["particles"]["radii"] = {{"distribution", "bidisperse"}, {"ratio", 1.4}, {"large_volume_share", 0.5}};
  const io::RunConfig r = io::parse_run_config(c, "cfg.json");
  const double solid = 0.3 * 12.0 * 12.0 * 12.0, v1 = 4.0 * std::numbers::pi / 3.0;
  const long small = std::lround(0.5 * solid / v1), large = std::lround(0.5 * solid / (v1 * 1.4 * 1.4 * 1.4));
  EXPECT_EQ(r.particles.count, small + large);
  ASSERT_EQ(r.particles.radii.size(), static_cast<std::size_t>(small + large));
  EXPECT_EQ(r.particles.radii.front(), 1.4);  // largest first
  EXPECT_NEAR(r.particles.volume_fraction, 0.3, 0.01);
  EXPECT_EQ(r.resolved["particles"]["radii"]["ratio"], 1.4);
  const auto error_with = [&](const json& radii) {
    json d = valid_run();
    d["particles"]["radii"] = radii;
    return first_error(d);
  };
  EXPECT_EQ(error_with({{"distribution", "bidisperse"}, {"ratoi", 1.4}}).rfind("cfg.json: particles.radii.ratoi: unknown key", 0), 0u)
      << error_with({{"distribution", "bidisperse"}, {"ratoi", 1.4}});
  EXPECT_NE(error_with({{"distribution", "bidisperse"}, {"polydispersity", 0.1}}).find("particles.radii.polydispersity"),
            std::string::npos);
  EXPECT_NE(error_with({{"distribution", "uniform"}, {"polydispersity", 0.6}}).find("particles.radii.polydispersity"),
            std::string::npos);
  EXPECT_NE(error_with({{"distribution", "lognormal"}}).find("particles.radii.polydispersity: missing"), std::string::npos)
      << error_with({{"distribution", "lognormal"}});
  EXPECT_NE(error_with({{"distribution", "cubic"}}).find("particles.radii.distribution"), std::string::npos);
  EXPECT_NE(error_with(json::array({1, 2})).find("particles.radii: must be an object"), std::string::npos);
  EXPECT_NE(error_with({{"distribution", "bidisperse"}, {"ratio", 4.0}}).find("particles.box_length"), std::string::npos)
      << "a box of 12 cannot hold the list range of radius 4";
  json d = valid_run();
  d["particles"].erase("volume_fraction");
  d["particles"]["count"] = 50;
  d["particles"]["radii"] = {{"distribution", "lognormal"}, {"polydispersity", 0.1}};
  EXPECT_NE(first_error(d).find("not particles.count"), std::string::npos) << first_error(d);
  json e = valid_run();
  e["particles"]["radii"] = {{"distribution", "monodisperse"}};
  EXPECT_TRUE(io::parse_run_config(e, "cfg.json").particles.radii.empty());
}

TEST(Config, MissingAndMalformedFiles) {
  const auto dir = testing::scratch_directory("config-files");
  EXPECT_THROW(io::load_run_config((dir / "nope.json").string()), io::ConfigError);
  testing::write_text(dir / "bad.json", "{\"particles\": ");
  try {
    io::load_run_config((dir / "bad.json").string());
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON"), std::string::npos);
  }
}

// The CLI: exit status 2, the message first on stderr, and no output directory created.
TEST(ConfigCli, BadConfigExitsNonZeroAndWritesNothing) {
  const auto dir = testing::scratch_directory("config-cli");
  json c = valid_run();
  c["contact"]["frction"] = 0.5;
  c["output"] = {{"dir", (dir / "out").string()}};
  testing::write_text(dir / "c.json", c.dump());
  const auto r = testing::run_lubdyn("run " + (dir / "c.json").string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind((dir / "c.json").string() + ": contact.frction: unknown key", 0), 0u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));

  const auto missing = testing::run_lubdyn("run " + (dir / "absent.json").string(), dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("absent.json: cannot open file"), std::string::npos);
}

TEST(ConfigCli, NonEmptyOutputDirectoryIsRefusedAndKept) {
  const auto dir = testing::scratch_directory("config-outdir");
  std::filesystem::create_directories(dir / "out");
  testing::write_text(dir / "out" / "summary.json", "{\"earlier\": true}");
  json c = valid_run();
  c["output"] = {{"dir", (dir / "out").string()}};
  testing::write_text(dir / "c.json", c.dump());
  const auto r = testing::run_lubdyn("run " + (dir / "c.json").string(), dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("output directory is not empty"), std::string::npos);
  std::ifstream in(dir / "out" / "summary.json");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "{\"earlier\": true}");
}

}  // namespace
}  // namespace lubdyn
