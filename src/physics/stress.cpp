#include "lubdyn/physics/stress.hpp"

#include <cmath>

namespace lubdyn::physics {

Mat3 lubrication_stresslet(const Vec3& n, double h, const Mat3& E, const Eigen::Matrix<double, 12, 1>& u) {
  const Vec3 relative = u.segment<3>(0) - u.segment<3>(6);  // ΔŨ = Ũ_α − Ũ_β
  const Vec3 spin = u.segment<3>(3) + u.segment<3>(9);      // w = Ω̃_α + Ω̃_β
  const double log_gap = std::log(1.0 / h);
  const Vec3 En = E * n;
  const double nEn = n.dot(En), nU = n.dot(relative);
  const Mat3 nn = n * n.transpose();
  return (nEn / h - nU / (2.0 * h)) * nn +
         log_gap * ((2.0 / 3.0) * (symmetric_product(n, En) - nEn * nn) -
                    (1.0 / 3.0) * (symmetric_product(n, relative) - nU * nn) -
                    (1.0 / 3.0) * symmetric_product(n, spin.cross(n)));
}

Rheology rheology_of(const Mat3& s) {
  return {1.0 + s(0, 1), s(0, 0) - s(1, 1), s(1, 1) - s(2, 2), -s.trace() / 3.0};
}

}  // namespace lubdyn::physics
