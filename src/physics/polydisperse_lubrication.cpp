#include "lubdyn/physics/polydisperse_lubrication.hpp"

#include <cmath>
#include <utility>

namespace lubdyn::physics {
namespace {

/// One row's scalars of the table of docs/model.md §12: sphere γ of radius a at λ = a_δ/a_γ,
/// with γ's unit factors (a, (2/3)a², (4/3)a³) and the gap functions (X terms 1/ξ, Y terms
/// ln(1/ξ)). `self` is the γγ entry; A, B and G have −self as γδ entry, C and H their own
/// `partner` entry. sign = −1 for row β: B and G change sign with n (the pair seen from β).
struct RowScalars {
  double xa, ya, yb, yc_self, yc_partner, xg, yg, yh_self, yh_partner;
};

RowScalars row_scalars(double a, double l, double x, double log_gap, double sign) {
  const double p1 = 1.0 + l, p2 = p1 * p1, p3 = p2 * p1;
  const double unit2 = (2.0 / 3.0) * a * a, unit3 = (4.0 / 3.0) * a * a * a;
  return {a * (2.0 * l * l / p3) * x,
          a * (4.0 * l * (2.0 + l + 2.0 * l * l) / (15.0 * p3)) * log_gap,
          sign * (unit2 * (-l * (4.0 + l) / (5.0 * p2)) * log_gap),
          unit3 * (2.0 * l / (5.0 * p1)) * log_gap,
          unit3 * (l * l / (10.0 * p1)) * log_gap,
          sign * (unit2 * (3.0 * l * l / p3) * x),
          sign * (unit2 * (l * (4.0 - l + 7.0 * l * l) / (10.0 * p3)) * log_gap),
          unit3 * (l * (2.0 - l) / (10.0 * p2)) * log_gap,
          unit3 * (l * l * (1.0 + 7.0 * l) / (20.0 * p2)) * log_gap};
}

/// Row γ's X^M and Y^M of docs/model.md §12 (the stresslet's own scalars, αα and αβ summed):
/// unit factor (10/9)a³, and no sign change for row β.
std::pair<double, double> row_stresslet_scalars(double a, double l, double x, double log_gap) {
  const double p1 = 1.0 + l, p3 = p1 * p1 * p1, unit = (10.0 / 9.0) * a * a * a;
  const double xm = unit * (6.0 * l * l / (5.0 * p3) + 6.0 * l * l * l / (5.0 * p3)) * x;
  const double ym = unit * (6.0 * l * (1.0 - l + 4.0 * l * l) / (25.0 * p3) +
                            3.0 * l * l * (7.0 - 10.0 * l + 7.0 * l * l) / (50.0 * p3)) * log_gap;
  return {xm, ym};
}

}  // namespace

PairLubricationScalars lubrication_scalars(double xi, const PairRadii& radii) {
  const double x = 1.0 / xi, log_gap = std::log(1.0 / xi);
  const double a = radii.alpha, b = radii.beta;
  const RowScalars ra = row_scalars(a, b / a, x, log_gap, 1.0), rb = row_scalars(b, a / b, x, log_gap, -1.0);
  // Index 11 = αα, 12 = αβ (row α), 22 = ββ, 21 = βα (row β).
  return {.XA11 = ra.xa, .XA12 = -ra.xa, .XA21 = -rb.xa, .XA22 = rb.xa,
          .YA11 = ra.ya, .YA12 = -ra.ya, .YA21 = -rb.ya, .YA22 = rb.ya,
          .YB11 = ra.yb, .YB12 = -ra.yb, .YB21 = -rb.yb, .YB22 = rb.yb,
          .YC11 = ra.yc_self, .YC12 = ra.yc_partner, .YC21 = rb.yc_partner, .YC22 = rb.yc_self,
          .XG11 = ra.xg, .XG12 = -ra.xg, .XG21 = -rb.xg, .XG22 = rb.xg,
          .YG11 = ra.yg, .YG12 = -ra.yg, .YG21 = -rb.yg, .YG22 = rb.yg,
          .YH11 = ra.yh_self, .YH12 = ra.yh_partner, .YH21 = rb.yh_partner, .YH22 = rb.yh_self};
}

LubricationBlocks lubrication_resistance(const Vec3& n, double xi, const PairRadii& radii) {
  return lubrication_resistance(n, lubrication_scalars(xi, radii));
}

LubricationBlocks lubrication_resistance(const Vec3& n, const PairLubricationScalars& s) {
  const Mat3 nn = n * n.transpose();
  const Mat3 p = Mat3::Identity() - nn;
  const Mat3 cross = cross_right(n);
  // A^(γδ) = X^A nn + Y^A P, B^(γδ) = Y^B ε·n, C^(γδ) = Y^C P (A6–A8); rows (F, T) of γ,
  // columns (Ũ, Ω̃) of δ; the force-from-rotation block is B̃^(γδ) = (B^(δγ))ᵀ (A1, A4).
  const Mat3 a11 = s.XA11 * nn + s.YA11 * p, a12 = s.XA12 * nn + s.YA12 * p;
  const Mat3 a21 = s.XA21 * nn + s.YA21 * p, a22 = s.XA22 * nn + s.YA22 * p;
  const Mat3 b11 = s.YB11 * cross, b12 = s.YB12 * cross, b21 = s.YB21 * cross, b22 = s.YB22 * cross;
  LubricationBlocks r;
  r.aa << a11, b11.transpose(), b11, s.YC11 * p;
  r.ab << a12, b21.transpose(), b12, s.YC12 * p;
  r.ba << a21, b12.transpose(), b21, s.YC21 * p;
  r.bb << a22, b22.transpose(), b22, s.YC22 * p;
  return r;
}

Eigen::Matrix<double, 12, 12> lubrication_resistance_dense(const Vec3& n, double xi, const PairRadii& radii) {
  const LubricationBlocks b = lubrication_resistance(n, xi, radii);
  Eigen::Matrix<double, 12, 12> r;
  r << b.aa, b.ab, b.ba, b.bb;
  return r;
}

Eigen::Matrix<double, 12, 1> lubrication_strain_forces(const Vec3& n, double xi, const PairRadii& radii,
                                                       const Mat3& E) {
  return lubrication_strain_forces(n, lubrication_scalars(xi, radii), E);
}

Eigen::Matrix<double, 12, 1> lubrication_strain_forces(const Vec3& n, const PairLubricationScalars& s,
                                                       const Mat3& E) {
  // G̃^(γδ) and H̃^(γδ) carry the scalars of δγ (A9, A10): the force on α sums αα and βα.
  const Vec3 en = E * n;
  const double nen = n.dot(en);
  const Vec3 pen = en - nen * n, nxen = n.cross(en);
  Eigen::Matrix<double, 12, 1> f;
  f << (s.XG11 + s.XG21) * nen * n + 2.0 * (s.YG11 + s.YG21) * pen, 2.0 * (s.YH11 + s.YH21) * nxen,
      (s.XG22 + s.XG12) * nen * n + 2.0 * (s.YG22 + s.YG12) * pen, 2.0 * (s.YH22 + s.YH12) * nxen;
  return f;
}

Mat3 lubrication_stresslet(const Vec3& n, double xi, const PairRadii& radii, const Mat3& E,
                           const Eigen::Matrix<double, 12, 1>& u) {
  const double x = 1.0 / xi, log_gap = std::log(1.0 / xi);
  const auto [xm_a, ym_a] = row_stresslet_scalars(radii.alpha, radii.lambda(), x, log_gap);
  const auto [xm_b, ym_b] = row_stresslet_scalars(radii.beta, 1.0 / radii.lambda(), x, log_gap);
  const Mat3 nn = n * n.transpose();
  const Vec3 en = E * n;
  const double nen = n.dot(en);
  const auto sym = [](const Vec3& p, const Vec3& q) -> Mat3 { return 0.5 * (p * q.transpose() + q * p.transpose()); };
  Mat3 s = 1.5 * (xm_a + xm_b) * nen * nn + 2.0 * (ym_a + ym_b) * (sym(n, en) - nen * nn);
  // Velocity part: −(the strain forces' coefficients) contracted with each sphere's motion.
  const PairLubricationScalars c = lubrication_scalars(xi, radii);
  const double force_x[2] = {c.XG11 + c.XG21, c.XG22 + c.XG12}, force_y[2] = {c.YG11 + c.YG21, c.YG22 + c.YG12};
  const double torque[2] = {c.YH11 + c.YH21, c.YH22 + c.YH12};
  for (int sphere = 0; sphere < 2; ++sphere) {
    const Vec3 velocity = u.segment<3>(6 * sphere), spin = u.segment<3>(6 * sphere + 3);
    const double along = n.dot(velocity);
    s -= force_x[sphere] * along * nn + 2.0 * force_y[sphere] * sym(velocity - along * n, n) +
         2.0 * torque[sphere] * sym(spin.cross(n), n);
  }
  return s;
}

}  // namespace lubdyn::physics
