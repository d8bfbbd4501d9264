#include "lubdyn/physics/lubrication.hpp"

#include <cmath>

namespace lubdyn::physics {

LubricationScalars lubrication_scalars(double h) {
  const double x = 1.0 / (4.0 * h);
  const double l = std::log(1.0 / h);
  LubricationScalars s{};
  s.XA11 = x;
  s.XA12 = -x;
  s.YA11 = l / 6.0;
  s.YA12 = -l / 6.0;
  s.YB11 = -l / 6.0;
  s.YB22 = l / 6.0;
  s.YB12 = l / 6.0;
  s.YB21 = -l / 6.0;
  s.YC11 = 4.0 * l / 15.0;
  s.YC12 = l / 15.0;
  s.XG11 = x;
  s.XG22 = -x;
  s.XG12 = -x;
  s.XG21 = x;
  s.YG11 = l / 12.0;
  s.YG22 = -l / 12.0;
  s.YG12 = -l / 12.0;
  s.YG21 = l / 12.0;
  s.YH11 = l / 30.0;
  s.YH12 = 2.0 * l / 15.0;
  return s;
}

LubricationBlocks lubrication_resistance(const Vec3& n, double h) {
  const LubricationScalars s = lubrication_scalars(h);
  const Mat3 nn = n * n.transpose();
  const Mat3 p = Mat3::Identity() - nn;
  const Mat3 cross = cross_right(n);

  // A^(γδ) = X^A nn + Y^A P (A6); B^(γδ) = Y^B ε·n (A7); C^(γδ) = Y^C P since X^C = 0 (A8).
  const Mat3 a11 = s.XA11 * nn + s.YA11 * p;
  const Mat3 a12 = s.XA12 * nn + s.YA12 * p;
  const Mat3 b11 = s.YB11 * cross, b22 = s.YB22 * cross;
  const Mat3 b12 = s.YB12 * cross, b21 = s.YB21 * cross;
  const Mat3 c11 = s.YC11 * p;
  const Mat3 c12 = s.YC12 * p;

  // Rows (F, T) of one particle, columns (Ũ, Ω̃) of another. The force-from-rotation
  // blocks are B̃^(γδ) = (B^(δγ))ᵀ (A1, A4), which makes R_αβ symmetric.
  LubricationBlocks r;
  r.aa << a11, b11.transpose(), b11, c11;
  r.ab << a12, b21.transpose(), b12, c12;
  r.bb << a11, b22.transpose(), b22, c11;
  r.ba = r.ab.transpose();
  return r;
}

Eigen::Matrix<double, 12, 12> lubrication_resistance_dense(const Vec3& n, double h) {
  const LubricationBlocks b = lubrication_resistance(n, h);
  Eigen::Matrix<double, 12, 12> r;
  r << b.aa, b.ab, b.ba, b.bb;
  return r;
}

Eigen::Matrix<double, 12, 1> lubrication_strain_forces(const Vec3& n, double h, const Mat3& E) {
  // Contraction of A9/A10 with the table: X^G_αα + X^G_βα = 1/(2h), Y^G_αα + Y^G_βα = L/6,
  // Y^H_αα + Y^H_βα = L/6 (the tensors are summed over the partner before contracting).
  const double l = std::log(1.0 / h);
  const Vec3 en = E * n;
  const double nen = n.dot(en);
  const Vec3 force_alpha = (nen / (2.0 * h)) * n + (l / 3.0) * (en - nen * n);
  const Vec3 torque = (l / 3.0) * n.cross(en);
  Eigen::Matrix<double, 12, 1> f;
  f << force_alpha, torque, -force_alpha, torque;
  return f;
}

}  // namespace lubdyn::physics
