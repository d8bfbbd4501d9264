#include "lubdyn/physics/contact.hpp"

namespace lubdyn::physics {

SpringUpdate update_tangential_spring(const ContactLaw& law, const Vec3& spring,
                                      const Vec3& surface_velocity, double normal_force_magnitude,
                                      double dstrain, const Vec3& new_normal) {
  const Vec3 trial = spring + surface_velocity * dstrain;  // 2.11
  const double trial_length = trial.norm();
  const double cap = law.spring_cap(normal_force_magnitude);
  // 2.12: static while the trial spring is below the Coulomb cap, dynamic when capped.
  double length = trial_length;
  FrictionRegime regime = FrictionRegime::static_;
  if (trial_length >= cap) {
    length = cap;
    regime = FrictionRegime::dynamic;
  }
  if (law.friction == 0.0) regime = FrictionRegime::none;
  // 2.13–2.14: reorient into the new tangent plane, |ξ| kept.
  const Vec3 projected = trial - new_normal.dot(trial) * new_normal;
  const double projected_length = projected.norm();
  if (projected_length == 0.0 || length == 0.0) return {Vec3::Zero(), regime};
  return {(length / projected_length) * projected, regime};
}

}  // namespace lubdyn::physics
