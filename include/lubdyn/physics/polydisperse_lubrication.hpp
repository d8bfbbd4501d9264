#pragma once
// Leading-order pairwise lubrication between spheres of radii a_α, a_β (docs/model.md §12):
// Jeffrey & Onishi's singular terms, rescaled to the row sphere's radius, in the gap variable
// ξ = 2h/(a_α + a_β). Same block layout and coordinate order as physics/lubrication.hpp,
// which is the case a_α = a_β = 1 (then ξ = h) and stays the model's path for equal spheres.
#include "lubdyn/geometry/vec3.hpp"
#include "lubdyn/physics/lubrication.hpp"

namespace lubdyn::physics {

/// The radii of a pair and its scaled gap.
struct PairRadii {
  double alpha = 1.0, beta = 1.0;
  double lambda() const { return beta / alpha; }
  /// ξ = 2h/(a_α + a_β): the gap lubrication is evaluated at (the gap guard applies to ξ).
  double scaled_gap(double h) const { return 2.0 * h / (alpha + beta); }
};

/// Every scalar of the table of docs/model.md §12 with its unit factor, for both rows:
/// index 11 = αα, 12 = αβ, 21 = βα, 22 = ββ (row first). X^C = 0.
struct PairLubricationScalars {
  double XA11, XA12, XA21, XA22;
  double YA11, YA12, YA21, YA22;
  double YB11, YB12, YB21, YB22;
  double YC11, YC12, YC21, YC22;
  double XG11, XG12, XG21, XG22;
  double YG11, YG12, YG21, YG22;
  double YH11, YH12, YH21, YH22;
};
/// At scaled gap ξ (the caller applies the gap guard).
PairLubricationScalars lubrication_scalars(double xi, const PairRadii& radii);

/// R_αβ of unequal spheres at scaled gap ξ along n (from α to β): the blocks of
/// lubrication_resistance, with (F_α, T_α, F_β, T_β) rows and (Ũ_α, Ω̃_α, Ũ_β, Ω̃_β) columns.
LubricationBlocks lubrication_resistance(const Vec3& n, double xi, const PairRadii& radii);
/// The same from scalars already evaluated (a pair's assembly needs them for the strain forces too).
LubricationBlocks lubrication_resistance(const Vec3& n, const PairLubricationScalars& s);
Eigen::Matrix<double, 12, 12> lubrication_resistance_dense(const Vec3& n, double xi, const PairRadii& radii);

/// R̂_αβ : E of unequal spheres (A9, A10 with the §12 scalars):
/// F_α = (X^G_αα + X^G_βα)(n·E·n) n + 2(Y^G_αα + Y^G_βα) P·E·n, T_α = 2(Y^H_αα + Y^H_βα) n × (E·n),
/// and for β the same with αα, βα → ββ, αβ.
Eigen::Matrix<double, 12, 1> lubrication_strain_forces(const Vec3& n, double xi, const PairRadii& radii,
                                                       const Mat3& E);
Eigen::Matrix<double, 12, 1> lubrication_strain_forces(const Vec3& n, const PairLubricationScalars& s,
                                                       const Mat3& E);

/// The lubrication stresslet of a pair of unequal spheres, both together (docs/model.md §11–12),
/// at scaled gap ξ, with disturbance velocities u = (Ũ_α, Ω̃_α, Ũ_β, Ω̃_β):
///   S = (3/2) ΣX^M (n·E·n) nn + 2 ΣY^M [sym(n, E·n) − (n·E·n) nn] + S_U(u),
/// ΣX^M, ΣY^M the sums of the four X^M, Y^M scalars of §12 (row β at 1/λ with a_β's unit factor),
/// and S_U minus the transpose of the strain forces above (S_U : E' = −u · (R̂ : E') for every E').
/// At λ = 1, a = 1 it is physics::lubrication_stresslet.
Mat3 lubrication_stresslet(const Vec3& n, double xi, const PairRadii& radii, const Mat3& E,
                           const Eigen::Matrix<double, 12, 1>& u);

}  // namespace lubdyn::physics
