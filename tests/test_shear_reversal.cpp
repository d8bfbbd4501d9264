// Shear reversal (docs/model.md §13). The reversed flow is the forward one mirrored in x, so the
// model must give mirrored velocities, spins, springs and stress for a mirrored configuration;
// without contacts Stokes flow is linear, so reversing the flow reverses every velocity; the
// integrators must forget their history at a reversal; and a run through reversals writes the
// Lees–Edwards offset of the signed strain, returns a contact-free suspension to its start, and
// resumes across a reversal bit for bit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "h5_helpers.hpp"
#include "lubdyn/geometry/shear_box.hpp"
#include "lubdyn/integrators/adams_bashforth4.hpp"
#include "lubdyn/integrators/cvode_adams.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/physics/stress.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/run_summary.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

namespace fs = std::filesystem;

// γ(t) runs with the flow: up to the first reversal, back down to the second, up again.
TEST(ShearReversal, LeesEdwardsStrainFollowsTheSignedShear) {
  const std::vector<double> reversals = {2.0, 5.0};
  const auto s0 = geometry::shear_segment_after(reversals, 0, 0.0);
  const auto s1 = geometry::shear_segment_after(reversals, 1, 0.0);
  const auto s2 = geometry::shear_segment_after(reversals, 2, 0.0);
  EXPECT_EQ(s0.rate, 1.0);
  EXPECT_EQ(s1.rate, -1.0);
  EXPECT_EQ(s2.rate, 1.0);
  EXPECT_EQ(s0.image_strain(1.25), 1.25);  // forward shear: γ = t exactly
  EXPECT_DOUBLE_EQ(s1.image_strain(2.0), 2.0);
  EXPECT_DOUBLE_EQ(s1.image_strain(5.0), -1.0);
  EXPECT_DOUBLE_EQ(s2.image_strain(5.0), -1.0);
  EXPECT_DOUBLE_EQ(s2.image_strain(6.5), 0.5);
  EXPECT_EQ(s1.velocity(Vec3(0, 3, 0)).x(), -3.0);
  EXPECT_EQ(s1.rotation().z(), 0.5);
  EXPECT_EQ(s1.strain_rate()(0, 1), -0.5);
  const auto later = geometry::shear_segment_after(reversals, 1, 1.0);  // a run from t = γ = 1
  EXPECT_DOUBLE_EQ(later.image_strain(3.0), 1.0);
}

/// x → −x.
std::vector<double> mirrored(std::vector<double> x) {
  for (std::size_t p = 0; p < x.size(); p += 3) x[p] = -x[p];
  return x;
}
Vec3 mirrored(Vec3 v) { return Vec3(-v.x(), v.y(), v.z()); }

// Mirror symmetry: the reversed shear at Lees–Edwards strain γ on a configuration is the
// forward shear at −γ on its mirror image (x → −x). Velocities are vectors (U_x changes sign),
// spins pseudovectors (Ω_y, Ω_z change sign), springs vectors, and the stress a tensor, which
// in_forward_shear_frame maps back onto the forward one. 38 spheres at φ ≈ 0.17 with one
// contact carrying a loaded spring: lubrication, Hertz and friction all enter. Exact in exact
// arithmetic; the two CHOLMOD solves of the mirrored matrices round differently, by ~1e-13
// relative: the bound is 1e-9.
TEST(ShearReversal, ReversedShearIsTheMirrorImageOfForwardShear) {
  const double box = 10.0;
  auto placement = simulation::random_sequential_placement(38, box, 1.0, 7);
  std::vector<double> x = placement.positions;
  std::mt19937_64 rng(3);
  const Vec3 n = testing::random_unit_vector(rng);
  for (int a = 0; a < 3; ++a) x[3 + a] = x[a] + (2.0 + 0.01) * n[a];  // sphere 1 touches sphere 0 (ε = 0.02)
  const auto parameters = testing::paper_parameters(2e-2, 0.5);
  const int count = static_cast<int>(x.size() / 3);
  model::SuspensionModel reversed(geometry::ShearBox::lees_edwards(box), count, parameters);
  model::SuspensionModel forward(geometry::ShearBox::lees_edwards(box), count, parameters);
  reversed.set_shear({0.0, 0.3, -1.0});
  forward.set_shear({0.0, -0.3, 1.0});
  const std::vector<double> xm = mirrored(x);
  reversed.initialize_contacts(0.0, x.data());
  forward.initialize_contacts(0.0, xm.data());
  ASSERT_FALSE(reversed.contacts().empty());
  ASSERT_EQ(reversed.contacts().size(), forward.contacts().size());
  const Vec3 spring = 0.003 * n.cross(Vec3(0.2, 0.9, -0.4)).normalized();
  reversed.set_contact_spring(0, 1, spring);
  forward.set_contact_spring(0, 1, mirrored(spring));

  std::vector<double> ur(x.size()), uf(x.size());
  reversed.begin_step(0.0, x.data(), ur.data());
  forward.begin_step(0.0, xm.data(), uf.data());
  double scale = 0.0;
  for (double v : ur) scale = std::max(scale, std::abs(v));
  const double tolerance = 1e-9 * scale;
  for (int p = 0; p < count; ++p) {
    EXPECT_NEAR(ur[3 * p], -uf[3 * p], tolerance) << "U_x of " << p;
    EXPECT_NEAR(ur[3 * p + 1], uf[3 * p + 1], tolerance) << "U_y of " << p;
    EXPECT_NEAR(ur[3 * p + 2], uf[3 * p + 2], tolerance) << "U_z of " << p;
    const Vec3 wr = reversed.angular_velocity(p), wf = forward.angular_velocity(p);
    EXPECT_NEAR(wr.x(), wf.x(), tolerance) << "Ω_x of " << p;
    EXPECT_NEAR(wr.y(), -wf.y(), tolerance) << "Ω_y of " << p;
    EXPECT_NEAR(wr.z(), -wf.z(), tolerance) << "Ω_z of " << p;
  }
  const auto sr = simulation::in_forward_shear_frame(reversed.step_stress(), -1.0);
  const auto sf = forward.step_stress();
  const double stress_scale = sf.total().norm();
  EXPECT_LT((sr.einstein - sf.einstein).norm(), 1e-12 * stress_scale);
  EXPECT_LT((sr.hydrodynamic - sf.hydrodynamic).norm(), 1e-9 * stress_scale);
  EXPECT_LT((sr.contact_normal - sf.contact_normal).norm(), 1e-12 * stress_scale);
  EXPECT_LT((sr.contact_tangential - sf.contact_tangential).norm(), 1e-12 * stress_scale);
  EXPECT_GT(sf.contact_tangential.norm(), 0.0);

  // One step on: the springs, grown by the relative surface velocity, stay mirror images.
  const double dt = 1e-3;
  std::vector<double> xr_new(x), xf_new(xm);
  for (std::size_t k = 0; k < x.size(); ++k) {
    xr_new[k] += dt * ur[k];
    xf_new[k] += dt * uf[k];
  }
  reversed.end_step(0.0, dt, xr_new.data());
  forward.end_step(0.0, dt, xf_new.data());
  const auto& cr = reversed.contacts(), &cf = forward.contacts();
  ASSERT_EQ(cr.size(), cf.size());
  for (const auto& [key, c] : cr) {
    const auto other = cf.find(key);
    ASSERT_NE(other, cf.end());
    EXPECT_LT((c.spring - mirrored(other->second.spring)).norm(), 1e-9 * (spring.norm() + 1e-6)) << c.i << "-" << c.j;
  }
  EXPECT_GT((cr.at(geometry::pair_key(0, 1)).spring - spring).norm(), 0.0) << "the spring did not grow";
}

// Without contacts the mobility problem is linear in the imposed flow: turning it reverses
// every velocity, to rounding (the same matrix, the right-hand side negated).
TEST(ShearReversal, WithoutContactsReversingTheFlowReversesEveryVelocity) {
  const double box = 10.0;
  const auto placement = simulation::random_sequential_placement(30, box, 1.05, 5);  // gaps ≥ 0.1 > 2ε
  const auto parameters = testing::paper_parameters(2e-3, 0.5);
  model::SuspensionModel model(geometry::ShearBox::lees_edwards(box), 30, parameters);
  std::vector<double> forward(90), reversed(90);
  model.set_shear({0.0, 0.0, 1.0});  // γ = 0: the placement's images (another γ may overlap them)
  model.velocities(0.0, placement.positions.data(), forward.data());
  model.set_shear({0.0, 0.0, -1.0});
  model.velocities(0.0, placement.positions.data(), reversed.data());
  ASSERT_GT(model.min_gap(), 2.0 * parameters.contact.roughness) << "spheres touch: not a contact-free test";
  double scale = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < forward.size(); ++k) {
    scale = std::max(scale, std::abs(forward[k]));
    worst = std::max(worst, std::abs(forward[k] + reversed[k]));
  }
  EXPECT_LT(worst, 1e-12 * scale);
}

/// x' = s x: reversible, so integrating forward over T and back over T returns to x0.
class ReversibleProblem final : public integrators::DynamicsModel {
 public:
  std::size_t state_size() const override { return 1; }
  void velocities(double, const double* x, double* dxdt) override { dxdt[0] = rate * x[0]; }
  void begin_step(double t, const double* x, double* dxdt) override { velocities(t, x, dxdt); }
  void end_step(double, double, const double*) override {}
  double rate = 1.0;
};

/// |x(2T) − x0| for x' = s x with s = +1 up to T = 1 and −1 after, restarting the history at T or not.
double return_error(integrators::Integrator& method, integrators::StateVector& x, ReversibleProblem& problem,
                    bool restart) {
  double t = 0.0;
  while (t < 1.0 - 1e-12) t = method.step(problem, t, x, 1.0);
  problem.rate = -1.0;
  if (restart) method.restart_history(t, x);
  while (t < 2.0 - 1e-12) t = method.step(problem, t, x, 2.0);
  return std::abs(x.data()[0] - 1.0);
}

// AB4 at Δt = 0.01: restarted, the return error is AB4/RK4's global error (~1e-9 measured);
// not restarted, the first steps after the reversal mix +x and −x derivatives, an O(Δt) error
// (~1e-2). The bounds sit two decades from each.
TEST(ShearReversal, Ab4RestartsItsHistoryAtAReversal) {
  integrators::SundialsContext context;
  for (const bool restart : {true, false}) {
    ReversibleProblem problem;
    integrators::StateVector x(1, context);
    x.data()[0] = 1.0;
    integrators::AdamsBashforth4 ab4(0.01, 1, context);
    const double error = return_error(ab4, x, problem, restart);
    if (restart)
      EXPECT_LT(error, 1e-7);
    else
      EXPECT_GT(error, 1e-4);
  }
}

// CVODE at rtol = atol = 1e-10 returns to within 1e-7 when re-initialised at the reversal.
TEST(ShearReversal, CvodeRestartsAtAReversal) {
  integrators::SundialsContext context;
  ReversibleProblem problem;
  integrators::StateVector x(1, context);
  x.data()[0] = 1.0;
  integrators::CvodeOptions options;
  options.rtol = options.atol = 1e-10;
  integrators::CvodeAdams cvode(problem, x, 0.0, options, context);
  EXPECT_LT(return_error(cvode, x, problem, true), 1e-7);
  EXPECT_EQ(cvode.cvode_stats().reinitializations, 1);
}

/// Two sphere pairs passing each other in a big box (φ ≈ 0.002): they come within lubrication
/// range of each other but never touch.
fs::path write_passing_pairs(const fs::path& dir) {
  const fs::path csv = dir / "pairs.csv";
  std::ofstream(csv) << "x,y,z\n10,10,10\n6,11.2,10\n10,4,4\n13,2.6,4.6\n";
  return csv;
}

nlohmann::json reversal_config(const fs::path& out, const fs::path& csv, const nlohmann::json& integrator) {
  return {{"particles", {{"initial_state", csv.string()}, {"box_length", 20.0}}},
          {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
          {"integrator", integrator},
          {"run", {{"warmup_strain", 0}, {"strain", 8}, {"sample_interval", 0.5}, {"checkpoint_interval", 1},
                   {"shear_reversals", {4}}}},
          {"output", {{"dir", out.string()}}}};
}

/// Largest |x(8) − x(0)| of the passing pairs sheared by 4 and back by 4 with CVODE at rtol =
/// atol = `tolerance`; checks the run's frames on the way.
double return_error(const fs::path& dir, double tolerance) {
  const fs::path out = dir / ("out-" + std::to_string(std::lround(-std::log10(tolerance))));
  testing::write_text(dir / "c.json", reversal_config(out, write_passing_pairs(dir),
                                                      {{"kind", "cvode"}, {"rtol", tolerance}, {"atol", tolerance}})
                                          .dump());
  const auto r = testing::run_lubdyn("run --quiet " + (dir / "c.json").string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary.at("contact_onsets").get<int>(), 0) << "the pairs touched: not a contact-free test";
  EXPECT_NEAR(summary.at("strain").get<double>(), 8.0, 1e-9);
  EXPECT_EQ(summary.at("shear_reversals_made"), nlohmann::json::array({4.0}));
  const auto traj = out / "trajectory.h5";
  const auto x = testing::read_all(traj, "/particles/all/position/value");
  const auto direction = testing::read_all(traj, "/observables/shear_direction/value");
  const auto offset = testing::read_all(traj, "/observables/lees_edwards_offset/value");
  EXPECT_EQ(direction.size(), 17u);
  EXPECT_EQ(x.size(), 17u * 12u);
  if (x.size() != 17u * 12u || direction.size() != 17u) return INFINITY;
  for (std::size_t k = 0; k < 17; ++k) {
    const double t = 0.5 * static_cast<double>(k);
    EXPECT_EQ(direction[k], t <= 4.0 ? 1.0 : -1.0) << "frame " << k;  // the sense over the steps before it
    EXPECT_NEAR(offset[k], 20.0 * (t <= 4.0 ? t : 8.0 - t), 1e-9) << "frame " << k;
  }
  // The first pair's spheres at the reversal: pushed apart in y by the lubrication between
  // them (0.32 measured), so that the return below says something about the hydrodynamics.
  const std::size_t middle = 8 * 12;
  EXPECT_GT(std::abs((x[middle + 4] - x[middle + 1]) - (x[4] - x[1])), 0.1);
  double returned = 0.0;
  for (std::size_t k = 0; k < 12; ++k) returned = std::max(returned, std::abs(x[16 * 12 + k] - x[k]));
  return returned;
}

// Stokes flow is reversible: a contact-free suspension sheared by 4 and back by 4 returns to
// its start, up to the integrator's error, which must shrink with its tolerance: measured
// 2.3e-7 at rtol 1e-9 and 6e-10 to 9e-10 at 1e-12 (CVODE restarting at each of the six
// lubrication cutoff crossings), alike with three BLAS kernels under CHOLMOD. A sign left
// forward after the reversal leaves an O(1) error at any tolerance. The tight bound also
// holds the cutoff switch to step ends (cutoff_switch.cpp): switched by the gap of each trial
// state, the error at 1e-12 was 7e-9 to 1.1e-7, by the BLAS kernel's rounding.
// The Lees–Edwards offset runs back to 0 with the flow.
TEST(ShearReversalRun, ContactFreeSuspensionReturnsToItsStart) {
  const fs::path dir = testing::scratch_directory("reversal-return");
  const double loose = return_error(dir, 1e-9), tight = return_error(dir, 1e-12);
  EXPECT_LT(tight, 5e-9);
  EXPECT_LT(tight, loose / 50.0) << "the return error does not shrink with the tolerance";
}

// A run killed past a reversal and resumed gives the uninterrupted frames bit for bit (AB4,
// near-contact CG): the checkpoint records the reversals made, and the resumed run restarts
// the history where the uninterrupted one did. 107 spheres (φ = 0.45, L = 10), reversals at
// 0.1 and 0.16; the kill lands before step 600 (strain 0.12), so the run resumes from the
// checkpoint at 0.1, written before the reversal there was made, and passes 0.16 after.
TEST(ShearReversalRun, ResumedAcrossAReversalIsBitwiseIdentical) {
  const fs::path dir = testing::scratch_directory("reversal-resume");
  const auto config = [&](const fs::path& out) {
    return nlohmann::json{{"particles", {{"volume_fraction", 0.45}, {"box_length", 10.0}, {"seed", 4}}},
                          {"contact", {{"roughness", 0.02}, {"friction", 0.5}}},
                          {"integrator", {{"kind", "ab4"}, {"dt", 2e-4}}},
                          {"run", {{"warmup_strain", 0.05}, {"strain", 0.2}, {"sample_interval", 0.01},
                                   {"checkpoint_interval", 0.05}, {"shear_reversals", {0.1, 0.16}}}},
                          {"output", {{"dir", out.string()}, {"contacts", true}}}};
  };
  testing::write_text(dir / "whole.json", config(dir / "whole").dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (dir / "whole.json").string(), dir).status, 0);
  testing::write_text(dir / "part.json", config(dir / "part").dump());
  setenv("LUBDYN_FAULT_INJECTION", "kill@600", 1);
  const auto killed = testing::run_lubdyn("run --quiet " + (dir / "part.json").string(), dir);
  unsetenv("LUBDYN_FAULT_INJECTION");
  ASSERT_NE(killed.status, 0);
  ASSERT_FALSE(fs::exists(dir / "part" / "summary.json"));
  const auto r = testing::run_lubdyn("run --quiet --resume " + (dir / "part.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* set : {"/particles/all/position/value", "/particles/all/velocity/value",
                          "/particles/all/angular_velocity/value", "/observables/stress/value",
                          "/observables/shear_direction/value", "/observables/lees_edwards_offset/value",
                          "/contacts/spring"}) {
    const auto a = testing::read_all(dir / "whole" / "trajectory.h5", set);
    const auto b = testing::read_all(dir / "part" / "trajectory.h5", set);
    ASSERT_EQ(a.size(), b.size()) << set;
    EXPECT_TRUE(a == b) << set;
  }
  const auto direction = testing::read_all(dir / "whole" / "trajectory.h5", "/observables/shear_direction/value");
  ASSERT_EQ(direction.size(), 21u);
  EXPECT_EQ(direction[5], 1.0);   // strain 0.10: the steps before the first reversal
  EXPECT_EQ(direction[6], -1.0);
  EXPECT_EQ(direction[11], -1.0);  // 0.16
  EXPECT_EQ(direction[12], 1.0);
  // The resumed run's summary lists the reversals made, as the uninterrupted one does.
  for (const char* run : {"whole", "part"}) {
    std::ifstream summary_file(dir / run / "summary.json");
    EXPECT_EQ(nlohmann::json::parse(summary_file).at("shear_reversals_made"), nlohmann::json::array({0.1, 0.16})) << run;
  }

  // analyze's rheology.csv: one row per frame after frame 0, with that frame's strain and
  // sense, and the mean of its η_r is analysis.json's.
  const auto a = testing::run_lubdyn("analyze --quiet --no-plots " + (dir / "whole").string() + " --out " +
                                         (dir / "analysis").string(), dir);
  ASSERT_EQ(a.status, 0) << a.err;
  std::ifstream csv(dir / "analysis" / "rheology.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "run,strain,shear_direction,eta_r,N1,N2,particle_pressure");
  std::vector<std::array<double, 3>> rows;  // strain, direction, η_r
  while (std::getline(csv, line)) {
    std::array<double, 7> v{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]), 7)
        << line;
    rows.push_back({v[1], v[2], v[3]});
  }
  ASSERT_EQ(rows.size(), 20u);
  double mean = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(rows[k][0], 0.05 + 0.01 * static_cast<double>(k + 1), 1e-9);
    EXPECT_EQ(rows[k][1], direction[k + 1]) << "row " << k;
    mean += rows[k][2] / static_cast<double>(rows.size());
  }
  std::ifstream in(dir / "analysis" / "analysis.json");
  EXPECT_NEAR(nlohmann::json::parse(in).at("eta_r").get<double>(), mean, 1e-6 * mean);
}

}  // namespace
}  // namespace lubdyn
