#pragma once
// Small fixed-size vector and matrix types used throughout lubdyn.
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace lubdyn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// Particle i's position in a flat array of three coordinates per particle (the state vector,
/// trajectory frames).
inline Vec3 position_of(const double* x, std::ptrdiff_t i) { return Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }

}  // namespace lubdyn
