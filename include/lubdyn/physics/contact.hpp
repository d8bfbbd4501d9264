#pragma once
// Hertzian normal contact between rough spheres and the Cundall–Strack tangential spring
// (docs/model.md §4, paper eqs. 2.6–2.15). Pure functions of a pair state; no I/O.
#include <cmath>

#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::physics {

/// Contact parameters derived from the user's ε, μ, δ/ε and m.
struct ContactLaw {
  double roughness;      // ε: contact while h ≤ 2ε
  double friction;       // μ (static = dynamic)
  double delta;          // δ = (δ/ε)·ε
  double normal_stiffness;      // k_n, from k_n (2δ)^{3/2} = 1 (2.7)
  double tangential_stiffness;  // k_t = m k_n √(2δ) (2.15)

  static ContactLaw from_parameters(double roughness, double friction, double delta_over_roughness,
                                    double tangential_stiffness_factor) {
    ContactLaw law{};
    law.roughness = roughness;
    law.friction = friction;
    law.delta = delta_over_roughness * roughness;
    law.normal_stiffness = std::pow(2.0 * law.delta, -1.5);
    law.tangential_stiffness =
        tangential_stiffness_factor * law.normal_stiffness * std::sqrt(2.0 * law.delta);
    return law;
  }

  /// The law of a pair of radii a, b (docs/model.md §12): contact while h ≤ ε(a + b), Hertz
  /// and spring stiffnesses times √(2a*), a* = ab/(a + b). At a = b = 1 it is this law, bit
  /// for bit (ε(1 + 1)/2 = ε and √(2 · 1/2) = 1 exactly).
  ContactLaw for_radii(double a, double b) const {
    ContactLaw pair = *this;
    pair.roughness = roughness * (a + b) / 2.0;  // so that contact_gap() = ε(a + b)
    const double scale = std::sqrt(2.0 * a * b / (a + b));
    pair.normal_stiffness = normal_stiffness * scale;
    pair.tangential_stiffness = tangential_stiffness * scale;
    return pair;
  }

  double contact_gap() const { return 2.0 * roughness; }
  bool in_contact(double h) const { return h <= contact_gap(); }

  /// |F_n| = k_n (2ε − h)^{3/2} for h ≤ 2ε, else 0 (2.6). Valid for overlaps (h < 0) too.
  double hertz_normal_force_magnitude(double h) const {
    const double compression = contact_gap() - h;
    return compression > 0.0 ? normal_stiffness * compression * std::sqrt(compression) : 0.0;
  }
  /// Normal force on α (on β it is the negative): −k_n (2ε − h)^{3/2} n.
  Vec3 hertz_normal_force_on_alpha(const Vec3& n, double h) const {
    return -hertz_normal_force_magnitude(h) * n;
  }
  /// Largest spring length the Coulomb cap allows: μ|F_n|/k_t (2.12).
  double spring_cap(double normal_force_magnitude) const {
    return friction * normal_force_magnitude / tangential_stiffness;
  }
};

/// Relative tangential surface velocity (2.9) with Lees–Edwards-safe relative velocity:
/// ΔU_t = P·[Ũ_β − Ũ_α + (s d_y, 0, 0) − (Ω_α + Ω_β) × n], where d = r_β − r_α is the minimum
/// image, Ũ the disturbance velocities, Ω the full angular velocities and s = ±1 the sense
/// of the imposed shear (docs/model.md §13).
/// For spheres of radii a_α, a_β (docs/model.md §12) the spin term is −(a_α Ω_α + a_β Ω_β) × n;
/// unit radii give the equal-sphere form exactly (1·x = x).
inline Vec3 relative_surface_velocity(const Vec3& n, const Vec3& d, const Vec3& disturbance_alpha,
                                      const Vec3& disturbance_beta, const Vec3& omega_alpha,
                                      const Vec3& omega_beta, double shear_rate = 1.0,
                                      double radius_alpha = 1.0, double radius_beta = 1.0) {
  const Vec3 relative = disturbance_beta - disturbance_alpha + Vec3(shear_rate * d.y(), 0.0, 0.0) -
                        (radius_alpha * omega_alpha + radius_beta * omega_beta).cross(n);
  return relative - n.dot(relative) * n;
}

enum class FrictionRegime { none, static_, dynamic };

struct SpringUpdate {
  Vec3 spring;
  FrictionRegime regime;
};

/// One Cundall–Strack step for a contact that persists (docs/model.md §4 steps 2–4):
/// ξ̃ = ξ + ΔU_t Δγ with ΔU_t and |F_n| from the start of the step; |ξ| = min(|ξ̃|, μ|F_n|/k_t);
/// then rotate into the tangent plane of the new normal keeping |ξ|.
/// Regime: static below the cap, dynamic at it (none when μ = 0 and ξ stays 0).
SpringUpdate update_tangential_spring(const ContactLaw& law, const Vec3& spring,
                                      const Vec3& surface_velocity, double normal_force_magnitude,
                                      double dstrain, const Vec3& new_normal);

}  // namespace lubdyn::physics
