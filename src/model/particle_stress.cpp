// SuspensionModel::particle_stress: σ_p = (6π/V)[Σ_α (10/9)E∞ + Σ_pairs S_αβ + Σ_contacts
// (−sym(r_αβ, F_β))] (docs/model.md §11), over the listed pairs with the geometry and gap
// floor the last assembly kept (suspension_model.cpp, visit_pair_terms).
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/physics/stress.hpp"

namespace lubdyn::model {

StressComponents SuspensionModel::particle_stress(double strain, const double* x) const {
  if (!box_.periodic()) throw std::logic_error("particle_stress: needs a Lees-Edwards box (V = L^3)");
  StressComponents s = stresslet_sums(strain, x);
  const double scale = 6.0 * std::numbers::pi / (box_.length() * box_.length() * box_.length());
  s.einstein *= scale;
  s.hydrodynamic *= scale;
  s.contact_normal *= scale;
  s.contact_tangential *= scale;
  return s;
}

StressComponents SuspensionModel::stresslet_sums(double strain, const double* x) const {
  const Mat3& E = strain_rate_;
  StressComponents s;
  s.einstein = radius_cubes_ * physics::einstein_stresslet(E);  // (10/9)a³ E∞ per sphere (§11–12)
  // Each pair's stresslet from the geometry, gap and ln(1/h) the assembly kept
  // (tests/test_stress.cpp checks the sum against the solve's power balance).
  Mat3 hydrodynamic = Mat3::Zero(), normal = Mat3::Zero();
  const auto& pairs = neighbours_.pairs();
  for (std::size_t k = 0; k < pairs.size() && k < stress_terms_.size(); ++k) {
    const PairStressTerms& t = stress_terms_[k];
    const Vec3& n = t.normal;
    if (t.lubricated && !radii_.empty()) {  // unequal spheres: the full stresslet at ξ (§12)
      Eigen::Matrix<double, 12, 1> u;
      u << solution_.segment<6>(6 * pairs[k].i), solution_.segment<6>(6 * pairs[k].j);
      hydrodynamic.noalias() +=
          physics::lubrication_stresslet(n, t.lubrication_gap, pair_radii(pairs[k].i, pairs[k].j), E, u);
    } else if (t.lubricated) {
      const Vec3 relative = solution_.segment<3>(6 * pairs[k].i) - solution_.segment<3>(6 * pairs[k].j);  // ΔŨ
      const Vec3 spin = solution_.segment<3>(6 * pairs[k].i + 3) + solution_.segment<3>(6 * pairs[k].j + 3);  // w
      hydrodynamic.noalias() += physics::lubrication_stresslet(n, t.lubrication_gap, t.log_gap, E, relative, spin);
    }
    // Hertz on β: +|F_n| n; its stresslet −sym(r, F_β) = −|F_n| distance nn.
    if (t.hertz > 0.0) normal.noalias() -= (t.hertz * t.distance) * (n * n.transpose());
  }
  s.hydrodynamic = hydrodynamic;
  s.contact_normal = normal;
  // Friction on β: −k_t ξ. Summed in the list's order (or sorted), never the map's: its order
  // depends on its history, and a run restored from a checkpoint must round as the original.
  const auto add_friction = [&](const Contact& c) {
    const PairGeometry g = pair_geometry(c.i, c.j, x, strain);
    s.contact_tangential +=
        physics::contact_stresslet(g.separation, -contact_law(c.i, c.j).tangential_stiffness * c.spring);
  };
  const bool index_fresh = !contact_index_stale_ && contact_index_build_ == neighbours_.builds();
  if (index_fresh && all_contacts_indexed() && contact_of_pair_.size() == pairs.size()) {
    for (const Contact* c : contact_of_pair_)
      if (c) add_friction(*c);
  } else {
    std::vector<std::uint64_t> keys;
    for (const auto& [key, c] : contacts_) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    for (std::uint64_t key : keys) add_friction(contacts_.at(key));
  }
  return s;
}

}  // namespace lubdyn::model
