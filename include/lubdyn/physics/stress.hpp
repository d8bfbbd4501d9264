#pragma once
// The particle stress of docs/model.md §11, piece by piece (stresslets in units of 6πηγ̇a³;
// the suspension's σ_p is (6π/V) times their sum over spheres, pairs and contacts).
#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::physics {

/// sym(a, b) = (abᵀ + baᵀ)/2.
inline Mat3 symmetric_product(const Vec3& a, const Vec3& b) { return 0.5 * (a * b.transpose() + b * a.transpose()); }

/// Einstein term: one sphere's own stresslet (20/3)πηa³E∞ = (10/9) E in these units.
inline Mat3 einstein_stresslet(const Mat3& E) { return (10.0 / 9.0) * E; }

/// The lubrication stresslet of a pair, both spheres together, at gap h (the caller applies
/// the gap guard), n from α to β, with the disturbance velocities u = (Ũ_α, Ω̃_α, Ũ_β, Ω̃_β)
/// (the order of lubrication.hpp). Its velocity part is minus the transpose of the pair's
/// strain forces (S_U : E = −u · R̂:E), its E part the leading X^M, Y^M terms.
Mat3 lubrication_stresslet(const Vec3& n, double h, const Mat3& E, const Eigen::Matrix<double, 12, 1>& u);

/// The same stresslet from ΔŨ = Ũ_α − Ũ_β, w = Ω̃_α + Ω̃_β and ln(1/h) already known, written as
/// S = c nn + sym(n, v): a few dozen flops, so that the model's stress at every step stays a
/// small part of the step (inline: called once per lubricated pair).
inline Mat3 lubrication_stresslet(const Vec3& n, double h, double log_gap, const Mat3& E, const Vec3& relative,
                                  const Vec3& spin) {
  const Vec3 En = E * n;
  const double nEn = n.dot(En), nU = n.dot(relative);
  const double c = (nEn - 0.5 * nU) / h + log_gap * (nU - 2.0 * nEn) / 3.0;
  const Vec3 v = (log_gap / 3.0) * (2.0 * En - relative - spin.cross(n));
  return c * (n * n.transpose()) + 0.5 * (n * v.transpose() + v * n.transpose());
}

/// A contact's stresslet −sym(r_αβ, F_β), F_β the force on β from α (Hertz along +n for a
/// repulsive contact, friction −k_t ξ): repulsion gives a positive particle pressure.
inline Mat3 contact_stresslet(const Vec3& separation, const Vec3& force_on_beta) {
  return -symmetric_product(separation, force_on_beta);
}

/// σ seen in the frame where the shear of sense s = ±1 runs forward: for s = −1 the flow is the
/// forward one mirrored in x (x → −x), so σ_xy and σ_xz change sign and the rest stay; then
/// rheology_of below holds on either side of a reversal (docs/model.md §13).
inline Mat3 in_forward_shear_frame(Mat3 stress, double shear_rate) {
  if (shear_rate < 0.0) {
    stress(0, 1) = -stress(0, 1);
    stress(1, 0) = -stress(1, 0);
    stress(0, 2) = -stress(0, 2);
    stress(2, 0) = -stress(2, 0);
  }
  return stress;
}

/// What rheologists report of σ = 2E∞ + σ_p in simple shear (docs/model.md §11).
struct Rheology {
  double relative_viscosity;   // η_r = σ_xy = 1 + σ_p,xy
  double first_normal_stress;  // N1 = σ_xx − σ_yy
  double second_normal_stress; // N2 = σ_yy − σ_zz
  double particle_pressure;    // Π = −tr(σ_p)/3
};
Rheology rheology_of(const Mat3& particle_stress);

}  // namespace lubdyn::physics
