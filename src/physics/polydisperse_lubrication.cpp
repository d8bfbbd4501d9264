#include "lubdyn/physics/polydisperse_lubrication.hpp"

#include <cmath>
#include <utility>

namespace lubdyn::physics {
namespace {

/// Row α's singular coefficients at λ = a_β/a_α without unit factors (docs/model.md §12):
/// X terms multiply 1/ξ, Y terms ln(1/ξ).
struct RowCoefficients {
  double xa11, ya11, yb11, yc11, yc12, xg11, yg11, yh11, yh12;
};

RowCoefficients row_coefficients(double l) {
  const double p1 = 1.0 + l, p2 = p1 * p1, p3 = p2 * p1;
  return {2.0 * l * l / p3,
          4.0 * l * (2.0 + l + 2.0 * l * l) / (15.0 * p3),
          -l * (4.0 + l) / (5.0 * p2),
          2.0 * l / (5.0 * p1),
          l * l / (10.0 * p1),
          3.0 * l * l / p3,
          l * (4.0 - l + 7.0 * l * l) / (10.0 * p3),
          l * (2.0 - l) / (10.0 * p2),
          l * l * (1.0 + 7.0 * l) / (20.0 * p2)};
}

}  // namespace

PairLubricationScalars lubrication_scalars(double xi, const PairRadii& radii) {
  const double x = 1.0 / xi, log_gap = std::log(1.0 / xi);
  const double a = radii.alpha, b = radii.beta;
  // Row α at λ with a_α's unit factors; row β the same functions at 1/λ with a_β's, B and G
  // changing sign (the pair seen from β: n reversed).
  const RowCoefficients ca = row_coefficients(b / a), cb = row_coefficients(a / b);
  PairLubricationScalars s{};
  s.XA11 = a * ca.xa11 * x;
  s.XA12 = -s.XA11;
  s.XA22 = b * cb.xa11 * x;
  s.XA21 = -s.XA22;
  s.YA11 = a * ca.ya11 * log_gap;
  s.YA12 = -s.YA11;
  s.YA22 = b * cb.ya11 * log_gap;
  s.YA21 = -s.YA22;
  s.YB11 = (2.0 / 3.0) * a * a * ca.yb11 * log_gap;
  s.YB12 = -s.YB11;
  s.YB22 = -(2.0 / 3.0) * b * b * cb.yb11 * log_gap;
  s.YB21 = -s.YB22;
  s.YC11 = (4.0 / 3.0) * a * a * a * ca.yc11 * log_gap;
  s.YC12 = (4.0 / 3.0) * a * a * a * ca.yc12 * log_gap;
  s.YC22 = (4.0 / 3.0) * b * b * b * cb.yc11 * log_gap;
  s.YC21 = (4.0 / 3.0) * b * b * b * cb.yc12 * log_gap;
  s.XG11 = (2.0 / 3.0) * a * a * ca.xg11 * x;
  s.XG12 = -s.XG11;
  s.XG22 = -(2.0 / 3.0) * b * b * cb.xg11 * x;
  s.XG21 = -s.XG22;
  s.YG11 = (2.0 / 3.0) * a * a * ca.yg11 * log_gap;
  s.YG12 = -s.YG11;
  s.YG22 = -(2.0 / 3.0) * b * b * cb.yg11 * log_gap;
  s.YG21 = -s.YG22;
  s.YH11 = (4.0 / 3.0) * a * a * a * ca.yh11 * log_gap;
  s.YH12 = (4.0 / 3.0) * a * a * a * ca.yh12 * log_gap;
  s.YH22 = (4.0 / 3.0) * b * b * b * cb.yh11 * log_gap;
  s.YH21 = (4.0 / 3.0) * b * b * b * cb.yh12 * log_gap;
  return s;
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
  // X^M and Y^M of both rows (docs/model.md §12): unit factor (10/9)a³, no sign change for β.
  const auto m_sums = [&](double a, double l) {
    const double p1 = 1.0 + l, p3 = p1 * p1 * p1, unit = (10.0 / 9.0) * a * a * a;
    const double xm = unit * (6.0 * l * l / (5.0 * p3) + 6.0 * l * l * l / (5.0 * p3)) * x;
    const double ym = unit * (6.0 * l * (1.0 - l + 4.0 * l * l) / (25.0 * p3) +
                              3.0 * l * l * (7.0 - 10.0 * l + 7.0 * l * l) / (50.0 * p3)) * log_gap;
    return std::pair{xm, ym};
  };
  const auto [xm_a, ym_a] = m_sums(radii.alpha, radii.lambda());
  const auto [xm_b, ym_b] = m_sums(radii.beta, 1.0 / radii.lambda());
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
