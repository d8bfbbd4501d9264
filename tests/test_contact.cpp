// Hertz contact and the Cundall–Strack spring (docs/model.md §4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/physics/contact.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

using physics::ContactLaw;
using physics::FrictionRegime;

TEST(Contact, StiffnessesFromDeltaAndM) {
  const ContactLaw law = ContactLaw::from_parameters(2e-3, 0.5, 0.05, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(law.delta, 1e-4);
  // (2.7): k_n (2δ)^{3/2} = 1; (2.15): k_t = m k_n √(2δ) = m / (2δ).
  EXPECT_NEAR(law.normal_stiffness * std::pow(2e-4, 1.5), 1.0, 1e-14);
  EXPECT_NEAR(law.tangential_stiffness, (2.0 / 7.0) / 2e-4, 1e-9);
}

TEST(Contact, HertzForceLaw) {
  const ContactLaw law = ContactLaw::from_parameters(2e-3, 0.0, 0.05, 2.0 / 7.0);
  // Balance point of eq. 2.7: |F| = 1 at h = 2(ε − δ).
  EXPECT_NEAR(law.hertz_normal_force_magnitude(2 * (2e-3 - 1e-4)), 1.0, 1e-12);
  EXPECT_EQ(law.hertz_normal_force_magnitude(4.0001e-3), 0.0);
  EXPECT_EQ(law.hertz_normal_force_magnitude(4e-3), 0.0);
  // 3/2 power: doubling the compression multiplies the force by 2^{3/2}.
  const double f1 = law.hertz_normal_force_magnitude(4e-3 - 1e-4);
  const double f2 = law.hertz_normal_force_magnitude(4e-3 - 2e-4);
  EXPECT_NEAR(f2 / f1, std::pow(2.0, 1.5), 1e-12);
  // Direction: on α along −n (pushed away from β).
  const Vec3 n(0, 1, 0);
  EXPECT_LT(law.hertz_normal_force_on_alpha(n, 3e-3).y(), 0.0);
  // Overlap (h < 0) still gives a finite repulsion.
  EXPECT_TRUE(std::isfinite(law.hertz_normal_force_magnitude(-0.3)));
}

// Unequal spheres (docs/model.md §12): the pair law at a = b = 1 is the law itself, bit for bit;
// otherwise contact starts at h = ε(a + b) and the force is k_n √(2a*)(ε(a + b) − h)^{3/2},
// a* = ab/(a + b), evaluated here directly from the formula.
TEST(Contact, PairLawOfUnequalSpheres) {
  const ContactLaw law = ContactLaw::from_parameters(2e-2, 0.5, 0.05, 2.0 / 7.0);
  const ContactLaw same = law.for_radii(1.0, 1.0);
  EXPECT_EQ(same.roughness, law.roughness);
  EXPECT_EQ(same.normal_stiffness, law.normal_stiffness);
  EXPECT_EQ(same.tangential_stiffness, law.tangential_stiffness);
  for (const auto& [a, b] : {std::pair{1.0, 1.4}, std::pair{0.5, 2.0}, std::pair{1.3, 0.7}}) {
    const ContactLaw pair = law.for_radii(a, b);
    const double reduced = a * b / (a + b), onset = 2e-2 * (a + b);
    EXPECT_TRUE(pair.in_contact(onset));
    EXPECT_FALSE(pair.in_contact(onset * (1.0 + 1e-12)));
    for (const double h : {0.5 * onset, 0.9 * onset, -0.01}) {
      const double expected = law.normal_stiffness * std::sqrt(2.0 * reduced) * std::pow(onset - h, 1.5);
      EXPECT_NEAR(pair.hertz_normal_force_magnitude(h), expected, 1e-12 * expected) << a << " " << b << " h " << h;
    }
    EXPECT_NEAR(pair.tangential_stiffness, law.tangential_stiffness * std::sqrt(2.0 * reduced), 1e-12 * law.tangential_stiffness);
  }
}

// ΔU_t of unequal spheres is the tangential part of the velocity difference of the two contact
// points, r_α + a_α n and r_β − a_β n, each moving with its sphere's full velocity (disturbance
// plus the imposed shear of sense s at its centre) and spin.
TEST(Contact, SurfaceVelocityOfUnequalSpheresIsThatOfTheContactPoints) {
  std::mt19937_64 rng(31);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = 0.5 + std::abs(g(rng)), b = 0.5 + std::abs(g(rng)), s = trial % 2 ? 1.0 : -1.0;
    const Vec3 n = testing::random_unit_vector(rng);
    const Vec3 d = (a + b + 0.003) * n;  // r_α = 0, r_β = d
    const Vec3 ua(g(rng), g(rng), g(rng)), ub(g(rng), g(rng), g(rng));
    const Vec3 wa(g(rng), g(rng), g(rng)), wb(g(rng), g(rng), g(rng));
    const Vec3 point_a = ua + wa.cross(a * n);
    const Vec3 point_b = ub + Vec3(s * d.y(), 0.0, 0.0) + wb.cross(-b * n);
    const Vec3 relative = point_b - point_a;
    const Vec3 expected = relative - n.dot(relative) * n;
    const Vec3 got = physics::relative_surface_velocity(n, d, ua, ub, wa, wb, s, a, b);
    EXPECT_LT((got - expected).norm(), 1e-13 * (1.0 + expected.norm())) << "trial " << trial;
  }
  // Unit radii (the defaults): the equal-sphere form (2.9), −(Ω_α + Ω_β) × n, bit for bit.
  const Vec3 n(0.6, 0.8, 0.0), d = 2.01 * n, u(0.1, -0.2, 0.3), w(0.4, 0.5, -0.6);
  const Vec3 relative = -u - u + Vec3(-d.y(), 0.0, 0.0) - (w + 2.0 * w).cross(n);
  EXPECT_EQ(physics::relative_surface_velocity(n, d, u, -u, w, 2.0 * w, -1.0), relative - n.dot(relative) * n);
}

TEST(Contact, SpringGrowsStaticallyBelowCap) {
  const ContactLaw law = ContactLaw::from_parameters(2e-3, 0.5, 0.05, 2.0 / 7.0);
  const Vec3 n(0, 1, 0), du(0.01, 0, 0);
  const auto u = physics::update_tangential_spring(law, Vec3::Zero(), du, 1.0, 2e-4, n);
  EXPECT_EQ(u.regime, FrictionRegime::static_);
  EXPECT_NEAR((u.spring - du * 2e-4).norm(), 0.0, 1e-18);
}

TEST(Contact, SpringIsCappedAtCoulombLimit) {
  const ContactLaw law = ContactLaw::from_parameters(2e-3, 0.5, 0.05, 2.0 / 7.0);
  const Vec3 n(0, 1, 0), du(3.0, 0, 1.0);
  const double fn = 2.0;
  const auto u = physics::update_tangential_spring(law, Vec3(1e-3, 0, 0), du, fn, 2e-4, n);
  EXPECT_EQ(u.regime, FrictionRegime::dynamic);
  EXPECT_NEAR(law.tangential_stiffness * u.spring.norm(), law.friction * fn, 1e-12);
  const Vec3 trial = Vec3(1e-3, 0, 0) + du * 2e-4;
  EXPECT_NEAR(u.spring.normalized().dot(trial.normalized()), 1.0, 1e-12);  // direction kept
}

TEST(Contact, SpringReorientedIntoNewTangentPlaneKeepingLength) {
  const ContactLaw law = ContactLaw::from_parameters(2e-3, 0.5, 0.05, 2.0 / 7.0);
  const Vec3 spring(1e-4, 0, 0);
  const Vec3 new_normal = Vec3(0.2, 1.0, 0.0).normalized();
  const auto u = physics::update_tangential_spring(law, spring, Vec3::Zero(), 10.0, 2e-4, new_normal);
  EXPECT_NEAR(u.spring.norm(), 1e-4, 1e-16);
  EXPECT_NEAR(u.spring.dot(new_normal), 0.0, 1e-18);
  // Zero friction: no spring at all.
  const ContactLaw frictionless = ContactLaw::from_parameters(2e-3, 0.0, 0.05, 2.0 / 7.0);
  const auto z = physics::update_tangential_spring(frictionless, Vec3::Zero(), Vec3(1, 0, 0), 10.0, 2e-4, new_normal);
  EXPECT_EQ(z.spring.norm(), 0.0);
  EXPECT_EQ(z.regime, FrictionRegime::none);
}

// The model registers a contact at onset with ξ = 0, updates it at step boundaries and
// forgets it (ξ = 0) when the gap opens beyond 2ε.
TEST(Contact, ModelResetsSpringAtContactLoss) {
  auto params = testing::paper_parameters(2e-3, 0.5);
  model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params);
  const Vec3 n = Vec3(-1.0, 1.0, 0.0).normalized();  // compressional quadrant
  double x[6];
  auto place = [&](double h) {
    const Vec3 rb = (2.0 + h) * n;
    x[0] = x[1] = x[2] = 0.0;
    x[3] = rb.x();
    x[4] = rb.y();
    x[5] = rb.z();
  };
  double v[6];
  place(5e-3);
  m.initialize_contacts(0.0, x);
  EXPECT_TRUE(m.contacts().empty());
  m.begin_step(0.0, x, v);
  place(3.5e-3);
  m.end_step(0.0, 2e-4, x);  // onset
  ASSERT_EQ(m.contacts().size(), 1u);
  EXPECT_EQ(m.contacts().begin()->second.spring.norm(), 0.0);
  m.begin_step(2e-4, x, v);
  m.end_step(2e-4, 4e-4, x);  // persisting: spring grows with ΔU_t Δγ
  ASSERT_EQ(m.contacts().size(), 1u);
  const Vec3 xi = m.contacts().begin()->second.spring;
  EXPECT_GT(xi.norm(), 0.0);
  EXPECT_NEAR(xi.dot(n), 0.0, 1e-15);
  m.begin_step(4e-4, x, v);
  place(4.5e-3);
  m.end_step(4e-4, 6e-4, x);  // loss
  EXPECT_TRUE(m.contacts().empty());
  EXPECT_EQ(m.counters().contact_onsets, 1);
  EXPECT_EQ(m.counters().contact_losses, 1);
}

// CVODE: a contact lost while its spring is loaded (k_t|ξ| ≠ 0: the cap was applied with
// F_n at the start of the step) drops a finite force, a jump of the right-hand side, so
// handle_events must ask for a restart; an unloaded spring's loss is continuous and must not.
TEST(Contact, LossOfALoadedSpringRestartsCvode) {
  for (const double spring : {1e-4, 0.0}) {
    auto params = testing::paper_parameters(2e-3, 0.5);
    model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params);
    const Vec3 n = Vec3(-1.0, 1.0, 0.0).normalized();
    double x[6] = {0, 0, 0, 0, 0, 0}, v[6];
    const Vec3 rb = (2.0 + 3e-3) * n;  // in contact (h ≤ 2ε = 4e-3)
    x[3] = rb.x();
    x[4] = rb.y();
    m.initialize_contacts(0.0, x);
    ASSERT_EQ(m.contacts().size(), 1u);
    m.set_contact_spring(0, 1, spring * Vec3(0, 0, 1));
    m.begin_step(0.0, x, v);
    // Slots of (contact root, cutoff root) per listed pair, with spare slots: the one pair is slot 0.
    ASSERT_GE(m.event_count(), 2);
    std::vector<int> rising_contact_root(static_cast<std::size_t>(m.event_count()), 0);
    rising_contact_root[0] = 1;
    EXPECT_EQ(m.handle_events(0.0, x, rising_contact_root), spring > 0.0) << spring;
    EXPECT_TRUE(m.contacts().empty());
    EXPECT_EQ(m.counters().spring_loss_restarts, spring > 0.0 ? 1 : 0);
  }
}

// The run's overlap check reads min_gap() after each step: it must be the gap of the state
// the step reached, not of the step's assembly at x_n (a step that moves a pair into a deep
// overlap would otherwise pass the check, and on the last step never be seen).
TEST(Contact, MinGapIsThatOfTheStateTheStepReached) {
  auto params = testing::paper_parameters(2e-3, 0.5);
  model::SuspensionModel m(geometry::ShearBox::unbounded(), 2, params);
  const Vec3 n = Vec3(-1.0, 1.0, 0.0).normalized();
  double x[6] = {0, 0, 0, 0, 0, 0}, v[6];
  auto place = [&](double h) {
    const Vec3 rb = (2.0 + h) * n;
    x[3] = rb.x();
    x[4] = rb.y();
    x[5] = rb.z();
  };
  place(0.1);
  m.initialize_contacts(0.0, x);
  m.begin_step(0.0, x, v);
  EXPECT_NEAR(m.min_gap(), 0.1, 1e-12);
  place(-0.2);
  m.end_step(0.0, 2e-4, x);
  EXPECT_NEAR(m.min_gap(), -0.2, 1e-12);
  EXPECT_EQ(m.min_gap_pair(), std::make_pair(0, 1));
}

}  // namespace
}  // namespace lubdyn
