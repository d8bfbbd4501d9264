#pragma once
// Small fixed-size vector and matrix types used throughout lubdyn.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace lubdyn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

}  // namespace lubdyn
