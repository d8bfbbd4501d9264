#pragma once
// Shared helpers for the unit tests: seeded random geometry and small model builders.
#include <random>

#include "lubdyn/geometry/vec3.hpp"
#include "lubdyn/model/suspension_model.hpp"

namespace lubdyn::testing {

inline Vec3 random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vec3 v(normal(rng), normal(rng), normal(rng));
  return v / v.norm();
}

/// A random symmetric traceless 3×3 matrix.
inline Mat3 random_symmetric_traceless(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Mat3 m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = normal(rng);
  m = 0.5 * (m + m.transpose()).eval();
  m -= (m.trace() / 3.0) * Mat3::Identity();
  return m;
}

/// Model parameters of the paper's smooth, frictional case unless changed by the caller.
inline model::ModelParameters paper_parameters(double roughness = 2e-3, double friction = 0.5) {
  model::ModelParameters p;
  p.contact = physics::ContactLaw::from_parameters(roughness, friction, 0.05, 2.0 / 7.0);
  p.lubrication_cutoff = 0.5;
  p.gap_floor = 1e-6;
  p.neighbour_skin = 0.3;
  return p;
}

/// A : B.
inline double contract(const Mat3& a, const Mat3& b) { return (a.array() * b.array()).sum(); }

/// One solve of the model at (strain, x) with what the power-balance identity (docs/model.md §11,
/// identity 10) compares: σ_p and xᵀ(D + ΣR)x from the assembled matrix and the solve's
/// disturbance velocities x.
struct SolvedPower {
  model::StressComponents stress;
  double dissipated;
};
inline SolvedPower solve_for_power(model::SuspensionModel& m, const std::vector<double>& x, double strain) {
  std::vector<double> v(x.size());
  m.velocities(strain, x.data(), v.data());
  Eigen::VectorXd rows, product(6 * m.particles());
  m.resistance().to_rows(m.disturbance(), rows);
  m.resistance().multiply(rows, product);
  return {m.particle_stress(strain, x.data()), rows.dot(product)};
}

/// Relative difference |a − b| / max(|b|, floor).
inline double relative_difference(double a, double b, double floor = 1e-300) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

}  // namespace lubdyn::testing
