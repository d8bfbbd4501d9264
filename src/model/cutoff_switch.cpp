// The lubrication cutoff as a switch (docs/model.md §6). By the gap alone, A jumps wherever a
// trial state of a step crosses h_c: a step that straddles the crossing fits its polynomial to
// values from both sides, and CVODE's interpolant, from which it locates the root and from
// which the run restarts, is then off by far more than the tolerance (10⁻⁸ against rtol 10⁻¹²
// in ShearReversalRun.ContactFreeSuspensionReturnsToItsStart). So with the crossings located
// (events "contacts_and_cutoff") each pair keeps its lubrication on or off through a step, as
// it was at the last accepted step end, and only the located crossing flips it: the
// right-hand side is smooth inside every step, and jumps only where CVODE restarts. A pair
// that joined the list inside a step has no switch yet: it goes by its gap, as before.
#include "lubdyn/model/suspension_model.hpp"

namespace lubdyn::model {

bool SuspensionModel::switched_lubrication_on(int i, int j, double scaled_gap) const {
  const auto it = lubrication_switch_.find(geometry::pair_key(i, j));
  return it != lubrication_switch_.end() ? it->second : inside_lubrication_cutoff(scaled_gap);
}

void SuspensionModel::set_lubrication_switches(double strain, const double* x) {
  ensure_neighbour_list(strain, x);
  // Between step ends no listed gap crosses h_c unseen (the crossing would be a root), so at
  // an end that is not a root this keeps every switch as it was.
  lubrication_switch_.clear();
  for (const auto& pr : neighbours_.pairs()) {
    const double gap = pair_geometry(pr.i, pr.j, x, strain).gap;
    const double xi = radii_.empty() ? gap : pair_radii(pr.i, pr.j).scaled_gap(gap);
    lubrication_switch_.emplace(geometry::pair_key(pr.i, pr.j), inside_lubrication_cutoff(xi));
  }
  switches_valid_ = true;
}

void SuspensionModel::switch_at_located_crossings(std::span<const int> found) {
  // By the root's direction, not the gap at the root: CVODE stops where h − h_c has its new
  // sign or is exactly 0, and at 0 a pair leaving must still go off.
  for (std::size_t s = 0; s < published_slots_ && 2 * (s + 1) <= found.size(); ++s) {
    const std::uint64_t key = slot_pair_[s];
    if (key == kFreeSlot) continue;
    if (found[2 * s + 1] != 0) lubrication_switch_[key] = found[2 * s + 1] < 0;  // < 0: h falling
  }
}

}  // namespace lubdyn::model
