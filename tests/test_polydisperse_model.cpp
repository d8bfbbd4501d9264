// SuspensionModel with per-particle radii (docs/model.md §12), against identities that do not
// come from the code under test: the scaling of Stokes flow with the sphere size, the
// invariance under renumbering the spheres, and the torque of a force acting at each
// sphere's contact point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "test_helpers.hpp"

using namespace lubdyn;

namespace {

std::vector<double> velocities_of(model::SuspensionModel& m, const std::vector<double>& x, double strain) {
  std::vector<double> v(x.size());
  m.velocities(strain, x.data(), v.data());
  return v;
}

double largest(const std::vector<double>& v) {
  double m = 0.0;
  for (double e : v) m = std::max(m, std::abs(e));
  return m;
}

}  // namespace

// All radii a (≠ 1, so that the unequal-sphere path runs) at positions a·x in a box a·L is the
// unit-radius suspension scaled by a: at the same scaled gaps ξ the resistances scale as
// (a, a², a³) for (F–U, F–Ω, T–Ω), the drag likewise, the strain forces as (a², a³), and the
// Hertz force with √(2a*) (ε(a_α + a_β) − h)^{3/2} as a². So Ũ scales as a, Ω̃ not at all, and
// σ_p (stresslets a³ over V ∝ a³) is unchanged. Frictionless, so that the spring (which scales
// differently, §12) plays no part; ε = 0.02 so that many pairs touch. The tolerance is
// rounding of a direct solve of a matrix with condition ~1/ξ_floor.
TEST(PolydisperseModel, EqualRadiiAreTheUnitSuspensionScaled) {
  const int n = 60;
  const double box = 10.0;  // φ = 0.25
  const auto params = lubdyn::testing::paper_parameters(0.02, 0.0);
  // Scale 0.995: some pairs overlap slightly, so that Hertz forces and the gap floor both act.
  auto x = simulation::random_sequential_placement(n, box, 0.995, 5).positions;
  const double strain = 0.0;  // the start's images: placement knows no later ones
  model::SuspensionModel unit(geometry::ShearBox::lees_edwards(box), n, params);
  const auto v1 = velocities_of(unit, x, strain);
  std::vector<double> omega1(3 * n);
  for (int p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) omega1[3 * p + c] = unit.angular_velocity(p)(c);
  const auto sigma1 = unit.particle_stress(strain, x.data());
  ASSERT_GT(unit.min_gap(), -0.02);  // overlapping within the asperities, not beyond
  for (const double a : {2.0, 0.7}) {
    std::vector<double> xa(x);
    for (double& e : xa) e *= a;
    model::SuspensionModel scaled(geometry::ShearBox::lees_edwards(a * box), n, params, std::vector<double>(n, a));
    ASSERT_TRUE(scaled.polydisperse());
    const auto va = velocities_of(scaled, xa, strain);
    const double scale = largest(v1);
    for (std::size_t k = 0; k < v1.size(); ++k)
      ASSERT_NEAR(va[k], a * v1[k], 1e-10 * a * scale) << "a " << a << " coordinate " << k;
    for (int p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(scaled.angular_velocity(p)(c), omega1[3 * p + c], 1e-10 * (1.0 + largest(omega1)))
            << "a " << a << " particle " << p;
    const auto sigma = scaled.particle_stress(strain, xa.data());
    EXPECT_LT((sigma.total() - sigma1.total()).norm(), 1e-9 * sigma1.total().norm()) << "a " << a;
    EXPECT_LT((sigma.contact_normal - sigma1.contact_normal).norm(), 1e-9 * sigma1.contact_normal.norm() + 1e-300);
    EXPECT_GT(sigma1.contact_normal.norm(), 0.0);  // contacts did take part
  }
}

// Renumbering the spheres of a bidisperse suspension permutes the velocities and changes no
// value beyond rounding: each pair's α and β rows (λ and 1/λ, §12) then trade places, so the
// rows of unequal spheres must be consistent with each other. With friction and springs.
TEST(PolydisperseModel, RenumberingTheSpheresPermutesTheVelocities) {
  const double box = 11.0;  // φ = 0.30
  std::vector<double> radii;
  for (int k = 0; k < 20; ++k) radii.push_back(1.4);
  for (int k = 0; k < 40; ++k) radii.push_back(1.0);
  auto x = simulation::random_sequential_placement(radii, box, 0.985, 9).positions;
  const int n = static_cast<int>(radii.size());
  const auto params = lubdyn::testing::paper_parameters(0.02, 0.5);
  std::vector<int> perm(n);
  for (int p = 0; p < n; ++p) perm[p] = (7 * p + 3) % n;  // 7 and 60 are coprime
  std::vector<double> xp(x.size()), rp(radii.size());
  for (int p = 0; p < n; ++p) {
    rp[perm[p]] = radii[p];
    for (int c = 0; c < 3; ++c) xp[3 * perm[p] + c] = x[3 * p + c];
  }
  model::SuspensionModel m(geometry::ShearBox::lees_edwards(box), n, params, radii);
  model::SuspensionModel mp(geometry::ShearBox::lees_edwards(box), n, params, rp);
  // The same springs on the same pairs (in contact: h ≤ ε(a_α + a_β)).
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0.0, 1e-3);
  int springs = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec3 d = geometry::ShearBox::lees_edwards(box).minimum_image(
          Vec3(x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]), 0.0);
      if (d.norm() - radii[i] - radii[j] > 0.02 * (radii[i] + radii[j])) continue;
      const Vec3 nrm = d.normalized();
      Vec3 s(g(rng), g(rng), g(rng));
      s -= nrm.dot(s) * nrm;
      m.set_contact_spring(i, j, s);
      // In the renumbered set the pair's ends may swap, and the spring is that of α → β.
      if (perm[i] < perm[j]) mp.set_contact_spring(perm[i], perm[j], s);
      else mp.set_contact_spring(perm[j], perm[i], -s);
      ++springs;
    }
  ASSERT_GT(springs, 5);
  const auto v = velocities_of(m, x, 0.0);
  const auto vp = velocities_of(mp, xp, 0.0);
  const double scale = largest(v);
  for (int p = 0; p < n; ++p) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(vp[3 * perm[p] + c], v[3 * p + c], 1e-10 * scale) << "particle " << p;
      ASSERT_NEAR(mp.angular_velocity(perm[p])(c), m.angular_velocity(p)(c), 1e-10 * scale) << "particle " << p;
    }
  }
}

// A tangential force F acting at the contact point of sphere α, r_α + a_α n, exerts the
// torque a_α n × F on it, and −F at r_β − a_β n exerts a_β n × F on β (§12). Two spheres of
// radii 1.4 and 0.6 in contact, out of lubrication range (h_c tiny), so the right-hand side is
// the contact's alone; the Hertz force lies along n and adds no torque.
TEST(PolydisperseModel, FrictionTorqueActsAtEachSpheresContactPoint) {
  auto params = lubdyn::testing::paper_parameters(0.02, 0.5);
  params.lubrication_cutoff = 1e-4;
  const double a = 1.4, b = 0.6, h = 0.01;  // contact while h ≤ 0.02 (a + b) = 0.04
  const Vec3 n = Vec3(1.0, 2.0, -0.5).normalized();
  const std::vector<double> x = {0.0, 0.0, 0.0, (a + b + h) * n.x(), (a + b + h) * n.y(), (a + b + h) * n.z()};
  model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params, {a, b});
  const Vec3 spring = Vec3(0.3, -0.1, 0.2).cross(n) * 1e-3;
  m.set_contact_spring(0, 1, spring);
  m.assemble(0.0, x.data());
  const Eigen::VectorXd& rhs = m.right_hand_side();
  const Vec3 f_alpha = rhs.segment<3>(0), t_alpha = rhs.segment<3>(3);
  const Vec3 f_beta = rhs.segment<3>(6), t_beta = rhs.segment<3>(9);
  ASSERT_GT((f_alpha - n.dot(f_alpha) * n).norm(), 0.0);
  const double scale = f_alpha.norm();
  EXPECT_LT((t_alpha - a * n.cross(f_alpha)).norm(), 1e-14 * scale);
  EXPECT_LT((t_beta - (-b * n).cross(f_beta)).norm(), 1e-14 * scale);
  EXPECT_LT((f_alpha + f_beta).norm(), 1e-14 * scale);
  // The spring stiffness of the pair: k_t √(2a*) (§12), the force tangential part k_t ξ.
  const auto law = params.contact.for_radii(a, b);
  EXPECT_LT(((f_alpha - n.dot(f_alpha) * n) - law.tangential_stiffness * spring).norm(), 1e-14 * scale);
}

// A sphere alone in shear has no disturbance; two far apart (beyond the list) none either;
// and the drag of a radius-a sphere pushed by a force F gives U = F/a: checked through the
// matrix's diagonal block.
TEST(PolydisperseModel, DragScalesWithTheRadius) {
  const auto params = lubdyn::testing::paper_parameters(0.002, 0.0);
  model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params, {0.5, 3.0});
  const std::vector<double> x = {0.0, 0.0, 0.0, 20.0, 0.0, 0.0};
  m.assemble(0.0, x.data());
  for (int p = 0; p < 2; ++p) {
    const double radius = p == 0 ? 0.5 : 3.0;
    const Mat6 d = m.resistance().diagonal_block(m.resistance().position(p));
    Mat6 expected = Mat6::Zero();
    expected.topLeftCorner<3, 3>() = radius * Mat3::Identity();
    expected.bottomRightCorner<3, 3>() = 4.0 / 3.0 * radius * radius * radius * Mat3::Identity();
    EXPECT_LT((d - expected).norm(), 1e-15 * expected.norm()) << "particle " << p;
  }
  EXPECT_EQ(m.neighbour_list().pairs().size(), 0u);  // 20 > 3 (2 + h_c) + skin
}

// The model hands each pair's radii to the unequal-sphere lubrication in its order (α the
// lower index, row α with a_α): A is the drag plus physics::lubrication_resistance(n, ξ,
// {a_α, a_β}) (whose values tests/test_polydisperse_lubrication.cpp checks against the table
// of §12) and b is its strain forces. The exchange identity cannot see a swap of the radii
// (it maps the swapped pair onto itself), so this pins the wiring: with the radii swapped the
// ββ rotation block differs by a factor of ~(b/a)³.
TEST(PolydisperseModel, PairBlocksAreThoseOfTheUnequalSpherePair) {
  const auto params = lubdyn::testing::paper_parameters(0.002, 0.0);
  const double a = 0.6, b = 1.5, h = 0.1;
  const Vec3 n = Vec3(0.3, -0.8, 0.5).normalized();
  const std::vector<double> x = {0.0, 0.0, 0.0, (a + b + h) * n.x(), (a + b + h) * n.y(), (a + b + h) * n.z()};
  model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params, {a, b});
  m.assemble(0.0, x.data());
  const double xi = 2.0 * h / (a + b);
  const physics::PairRadii radii{a, b};
  const auto blocks = physics::lubrication_resistance(n, xi, radii);
  Mat6 drag_a = Mat6::Zero(), drag_b = Mat6::Zero();
  drag_a.diagonal() << a, a, a, 4.0 / 3.0 * a * a * a, 4.0 / 3.0 * a * a * a, 4.0 / 3.0 * a * a * a;
  drag_b.diagonal() << b, b, b, 4.0 / 3.0 * b * b * b, 4.0 / 3.0 * b * b * b, 4.0 / 3.0 * b * b * b;
  const auto& r = m.resistance();
  const double scale = blocks.aa.norm() + blocks.bb.norm();
  EXPECT_LT((r.diagonal_block(r.position(0)) - drag_a - blocks.aa).norm(), 1e-14 * scale);
  EXPECT_LT((r.diagonal_block(r.position(1)) - drag_b - blocks.bb).norm(), 1e-14 * scale);
  ASSERT_EQ(r.pairs().size(), 1u);
  EXPECT_LT((r.lower_pair_block(0) - blocks.ba).norm(), 1e-14 * scale);
  const auto forces = physics::lubrication_strain_forces(n, xi, radii, geometry::ShearSegment{}.strain_rate());
  EXPECT_LT((m.right_hand_side() - forces).norm(), 1e-14 * forces.norm());
}

// CVODE's event functions for unequal spheres (§12) are zero where the pair touches, h =
// ε(a_α + a_β), and where its lubrication ends, ξ = h_c, i.e. h = h_c (a_α + a_β)/2. The
// four gaps lie inside the contact, between the two levels (two of them) and beyond both; the
// equal-sphere levels 2ε and h_c would give other values (h_c (a_α + a_β)/2 = 0.9 here, not 0.5).
TEST(PolydisperseModel, EventsSitAtThePairsContactAndCutoffGaps) {
  const auto params = lubdyn::testing::paper_parameters(0.002, 0.5);
  const double a = 1.0, b = 2.6;
  const Vec3 n = Vec3(-0.6, 0.8, 0.0);
  for (const double h : {5e-3, 0.3, 0.7, 1.0}) {
    std::vector<double> x = {0.0, 0.0, 0.0, (a + b + h) * n.x(), (a + b + h) * n.y(), 0.0};
    model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params, {a, b});
    std::vector<double> v(6);
    m.initialize_contacts(0.0, x.data());
    m.begin_step(0.0, x.data(), v.data());
    ASSERT_GE(m.event_count(), 2) << h;  // the pair is listed: (a + b)(1 + h_c/2) + skin = 4.8
    std::vector<double> g(static_cast<std::size_t>(m.event_count()));
    m.event_functions(0.0, x.data(), g.data());
    // Slot 0 is the one pair: (contact, cutoff).
    EXPECT_NEAR(g[0], h - 0.002 * (a + b), 1e-12) << h;
    EXPECT_NEAR(g[1], h - 0.5 * 0.5 * (a + b), 1e-12) << h;
  }
}

// The power balance (docs/model.md §11 identity 10) for a bidisperse suspension without
// contacts: (V/6π) σ_hydro : E∞ = Σ_pairs S_E(E∞):E∞ − xᵀ(D + ΣR)x, with x the direct solve's
// disturbance velocities, S_E the unequal-sphere stresslet at u = 0 evaluated here with the
// radii {a_α, a_β} of each pair, and the Einstein part (6π/V)(10/9)Σa³ E∞. The velocity part
// of the model's stresslets must be minus the transpose of the strain forces its solve used,
// pair by pair with the right radii (a swap of them there breaks this; renumbering cannot see
// it). N = 300, so that A is numbered by slabs, as in production runs.
TEST(PolydisperseModel, StressBalancesThePowerOfTheSolve) {
  std::vector<double> radii(100, 1.4);
  radii.insert(radii.end(), 200, 1.0);
  const int n = static_cast<int>(radii.size());
  const double l = 18.8;  // φ ≈ 0.30
  auto x = simulation::random_sequential_placement(radii, l, 1.003, 7).positions;
  auto params = lubdyn::testing::paper_parameters(1e-3, 0.0);  // contact below h = 0.001 (a + b)
  params.solver.kind = mobility::SolverKind::cholmod;
  model::SuspensionModel m(geometry::ShearBox::lees_edwards(l), n, params, radii);
  const double strain = 2.0;  // a whole strain: the images of the placement
  m.initialize_contacts(strain, x.data());
  ASSERT_TRUE(m.contacts().empty());
  const auto [s, dissipated] = lubdyn::testing::solve_for_power(m, x, strain);
  const Mat3 E = geometry::imposed_strain_rate();
  const double scale = 6.0 * std::numbers::pi / (l * l * l);
  double strain_part = 0.0, cubes = 0.0;
  int lubricated = 0, unequal = 0;
  for (double a : radii) cubes += a * a * a;
  for (const auto& pr : m.neighbour_list().pairs()) {
    const Vec3 d = m.box().minimum_image(position_of(x.data(), pr.j) - position_of(x.data(), pr.i), strain);
    const physics::PairRadii pair{radii[pr.i], radii[pr.j]};
    const double xi = pair.scaled_gap(d.norm() - pair.alpha - pair.beta);
    if (xi > params.lubrication_cutoff) continue;
    ++lubricated;
    unequal += pair.alpha != pair.beta;
    strain_part += lubdyn::testing::contract(physics::lubrication_stresslet(d.normalized(), std::max(xi, params.gap_floor), pair, E,
                                                           Eigen::Matrix<double, 12, 1>::Zero()), E);
  }
  ASSERT_GT(unequal, 20);
  ASSERT_GT(lubricated, unequal);
  const double lhs = lubdyn::testing::contract(s.hydrodynamic, E) / scale, rhs = strain_part - dissipated;
  EXPECT_NEAR(lhs, rhs, 1e-9 * (std::abs(strain_part) + dissipated)) << lhs << " " << rhs;
  EXPECT_LT((s.einstein - scale * cubes * (10.0 / 9.0) * E).norm(), 1e-15);
  EXPECT_EQ(s.contact_normal.norm(), 0.0);
}
