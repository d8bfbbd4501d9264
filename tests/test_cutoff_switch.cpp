// The lubrication cutoff as a switch when CVODE locates its crossings (docs/model.md §6,
// src/model/cutoff_switch.cpp): within a step a pair keeps the lubrication it had at the step
// start, on either side of h_c, and only a located crossing flips it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "lubdyn/model/suspension_model.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

/// The two spheres at gap h along the compressional axis, where lubrication slows their
/// approach: 0 at the origin, 1 at (2 + h) n.
std::array<double, 6> pair_at(double h) {
  const Vec3 r = (2.0 + h) * Vec3(-1.0, 1.0, 0.0).normalized();
  return {0.0, 0.0, 0.0, r.x(), r.y(), r.z()};
}

std::array<double, 6> velocities_at(model::SuspensionModel& m, double h) {
  std::array<double, 6> v{};
  m.velocities(0.0, pair_at(h).data(), v.data());
  return v;
}

void begin_step_at(model::SuspensionModel& m, double h) {
  std::array<double, 6> v{};
  m.begin_step(0.0, pair_at(h).data(), v.data());
}

// At h = 0.55, just beyond h_c = 0.5: a pair that started the step inside keeps its
// lubrication, which must then be exactly that of a model whose cutoff lies beyond 0.55 (the
// same formula); after the located rising crossing it is off, also at a trial state back
// inside (exactly as with a cutoff short of it); a model not asked for events (AB4) decides by
// the gap of every evaluation.
TEST(CutoffSwitch, HeldThroughTheStepAndFlippedAtTheLocatedCrossing) {
  const auto params = testing::paper_parameters(2e-3, 0.5);
  auto wider = params, narrower = params;
  wider.lubrication_cutoff = 0.6;
  narrower.lubrication_cutoff = 0.4;
  model::SuspensionModel by_gap(geometry::ShearBox::unbounded(), 2, params);
  model::SuspensionModel reaching(geometry::ShearBox::unbounded(), 2, wider);
  model::SuspensionModel short_of(geometry::ShearBox::unbounded(), 2, narrower);
  const auto off = velocities_at(by_gap, 0.55), on = velocities_at(reaching, 0.55);
  const auto off_inside = velocities_at(short_of, 0.45);
  ASSERT_GT(std::abs(off[3] - on[3]), 1e-3) << "lubrication at h = 0.55 must change the velocity";

  model::SuspensionModel switched(geometry::ShearBox::unbounded(), 2, params);
  begin_step_at(switched, 0.45);              // lists the pair
  const int events = switched.event_count();  // an integrator locating the crossings
  ASSERT_GE(events, 2);                       // slot 0: (contact root, cutoff root) of the pair
  begin_step_at(switched, 0.45);              // the first step of that integrator
  EXPECT_EQ(velocities_at(switched, 0.55), on) << "switched off inside the step";
  std::vector<int> found(static_cast<std::size_t>(events), 0);
  found[1] = 1;  // h − h_c rising through 0
  EXPECT_TRUE(switched.handle_events(0.0, nullptr, found)) << "the cutoff jump needs a restart";
  EXPECT_EQ(velocities_at(switched, 0.55), off);
  EXPECT_EQ(velocities_at(switched, 0.45), off_inside) << "switched back on without a crossing";
  found[1] = -1;  // and falling again
  switched.handle_events(0.0, nullptr, found);
  EXPECT_EQ(velocities_at(switched, 0.55), on);

  // By the gap, without events: off beyond h_c whatever the step started from.
  begin_step_at(by_gap, 0.45);
  EXPECT_EQ(velocities_at(by_gap, 0.55), off);
}

}  // namespace
}  // namespace lubdyn
