// SuspensionModel::particle_stress: σ_p = (6π/V)[Σ_α (10/9)E∞ + Σ_pairs S_αβ + Σ_contacts
// (−sym(r_αβ, F_β))] (docs/model.md §11), over the listed pairs with the geometry and gap
// floor of the assembly (suspension_model.cpp, visit_pair_terms).
#include <numbers>
#include <stdexcept>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/physics/stress.hpp"

namespace lubdyn::model {

StressComponents SuspensionModel::particle_stress(double strain, const double* x) const {
  if (!box_.periodic()) throw std::logic_error("particle_stress: needs a Lees-Edwards box (V = L^3)");
  const Mat3 E = geometry::imposed_strain_rate();
  const auto& law = parameters_.contact;
  StressComponents s;
  s.einstein = particles_ * physics::einstein_stresslet(E);
  Eigen::Matrix<double, 12, 1> u;
  for (const auto& pr : neighbours_.pairs()) {
    const PairGeometry g = pair_geometry(pr.i, pr.j, x, strain);
    const bool lubricated = g.gap <= parameters_.lubrication_cutoff, touching = law.in_contact(g.gap);
    if (!lubricated && !touching) continue;
    const Vec3 n = g.normal();
    if (lubricated) {
      u.head<6>() = solution_.segment<6>(6 * pr.i);
      u.tail<6>() = solution_.segment<6>(6 * pr.j);
      s.hydrodynamic += physics::lubrication_stresslet(n, gap_guard_.effective_gap(g.gap), E, u);
    }
    // Hertz on β: +k_n(2ε − h)^{3/2} n (the negative of the force on α).
    if (touching) s.contact_normal += physics::contact_stresslet(g.separation, -law.hertz_normal_force_on_alpha(n, g.gap));
  }
  for (const auto& [key, c] : contacts_) {  // friction on β: −k_t ξ
    const PairGeometry g = pair_geometry(c.i, c.j, x, strain);
    s.contact_tangential += physics::contact_stresslet(g.separation, -law.tangential_stiffness * c.spring);
  }
  const double scale = 6.0 * std::numbers::pi / (box_.length() * box_.length() * box_.length());
  s.einstein *= scale;
  s.hydrodynamic *= scale;
  s.contact_normal *= scale;
  s.contact_tangential *= scale;
  return s;
}

}  // namespace lubdyn::model
