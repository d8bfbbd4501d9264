#pragma once
// Leading-order pairwise lubrication between equal spheres (docs/model.md §3, corrected table).
//
// Ordering of the 12 generalised coordinates used everywhere in lubdyn (per particle, so it
// maps directly onto the 6N mobility system): (Ũ_α, Ω̃_α, Ũ_β, Ω̃_β) for velocities and
// (F_α, T_α, F_β, T_β) for forces. docs/model.md writes the same matrix in the order
// (α, β translations, then α, β rotations); the entries are identical.
#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::physics {

/// The scalar functions of the table in docs/model.md §3 at gap h (X = g/h, Y = g·ln(1/h)).
/// Index 11 = αα, 22 = ββ, 12 = αβ, 21 = βα.
struct LubricationScalars {
  double XA11, XA12;            // X^A_ββ = X^A_αα, X^A_βα = X^A_αβ
  double YA11, YA12;            // likewise
  double YB11, YB22, YB12, YB21;
  double YC11, YC12;            // X^C = 0
  double XG11, XG22, XG12, XG21;
  double YG11, YG22, YG12, YG21;
  double YH11, YH12;            // Y^H_ββ = Y^H_αα, Y^H_βα = Y^H_αβ
};
LubricationScalars lubrication_scalars(double h);

/// Matrix of the map u ↦ ε_ijk u_j n_k = u × n (so B = Y^B · cross_right(n), A7).
inline Mat3 cross_right(const Vec3& n) {
  Mat3 m;
  m << 0.0, n.z(), -n.y(),
      -n.z(), 0.0, n.x(),
      n.y(), -n.x(), 0.0;
  return m;
}

/// The four 6×6 blocks of the pair resistance R_αβ (A1–A8). ba = abᵀ.
struct LubricationBlocks {
  Mat6 aa, ab, ba, bb;
};

/// R_αβ at gap h along unit vector n (from α to β). The caller applies the gap guard.
LubricationBlocks lubrication_resistance(const Vec3& n, double h);

/// Same matrix as one dense 12×12 block in the order (α: U, Ω; β: U, Ω), for tests.
Eigen::Matrix<double, 12, 12> lubrication_resistance_dense(const Vec3& n, double h);

/// Forces and torques R̂_αβ : E on the pair from a symmetric traceless rate of strain E
/// (A9, A10 with the table), in the order (F_α, T_α, F_β, T_β). Compact form:
/// F_α = (1/2h)(n·E·n) n + (L/3) P·E·n = −F_β, T_α = T_β = (L/3) n × (E·n).
Eigen::Matrix<double, 12, 1> lubrication_strain_forces(const Vec3& n, double h, const Mat3& E);

/// Lubrication is evaluated at max(h, floor) so that touching or overlapping surfaces never
/// give an infinite or negative resistance (docs/model.md §3, gap guard).
struct GapGuard {
  double floor;
  double effective_gap(double h) const { return h > floor ? h : floor; }
  bool floored(double h) const { return h <= floor; }
};

}  // namespace lubdyn::physics
