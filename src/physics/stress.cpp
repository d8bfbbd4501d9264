#include "lubdyn/physics/stress.hpp"

#include <cmath>

namespace lubdyn::physics {

Mat3 lubrication_stresslet(const Vec3& n, double h, const Mat3& E, const Eigen::Matrix<double, 12, 1>& u) {
  return lubrication_stresslet(n, h, std::log(1.0 / h), E, u.segment<3>(0) - u.segment<3>(6),
                               u.segment<3>(3) + u.segment<3>(9));
}

Rheology rheology_of(const Mat3& s) {
  return {1.0 + s(0, 1), s(0, 0) - s(1, 1), s(1, 1) - s(2, 2), -s.trace() / 3.0};
}

}  // namespace lubdyn::physics
