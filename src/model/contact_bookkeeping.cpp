// SuspensionModel's contacts at step boundaries (docs/model.md §4): the kinematics at the start
// of a step, the spring update, losses and onsets at its end, and the index from listed pairs to
// their contacts that the assembly reads the springs through.
//
// Contacts live in a hash map by pair key (contacts(), snapshots, the CVODE events). The loops
// here run over the listed pairs instead, through contact_of_pair_: with the full layout
// (assembly shared over threads) by runs of A's rows, as the assembly is (suspension_model.cpp,
// assemble_by_slabs), so that a contact's node is written at the step boundary by the thread
// whose assembly reads it, and no pair costs a hash lookup. Each contact's update depends on
// that contact alone, losses are erased and onsets added in one thread afterwards, onsets in
// list order as the one-thread loop over the list added them: the contacts, their springs and
// the map's order are the same on any thread count (tests/test_restart.cpp, Threads).
#include <omp.h>

#include <algorithm>
#include <limits>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/model/scoped_seconds.hpp"

namespace lubdyn::model {

void SuspensionModel::refresh_contact_index() {
  if (!contact_index_stale_ && contact_index_build_ == neighbours_.builds()) return;
  const auto& pairs = neighbours_.pairs();
  contact_of_pair_.assign(pairs.size(), nullptr);
  indexed_contacts_ = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto it = contacts_.find(geometry::pair_key(pairs[k].i, pairs[k].j));
    if (it == contacts_.end()) continue;
    contact_of_pair_[k] = &it->second;  // unordered_map nodes do not move until erased
    ++indexed_contacts_;
  }
  contact_index_build_ = neighbours_.builds();
  contact_index_stale_ = false;
}

template <class Body>
void SuspensionModel::for_each_pair_by_rows(Body body) {
  const int threads = resistance_.layout() == mobility::MatrixLayout::full ? omp_get_max_threads() : 1;
  if (static_cast<int>(found_by_thread_.size()) < threads) found_by_thread_.resize(static_cast<std::size_t>(threads));
  if (static_cast<int>(smallest_by_thread_.size()) < threads)
    smallest_by_thread_.resize(static_cast<std::size_t>(threads));
  if (threads == 1) {
    const std::size_t count = neighbours_.pairs().size();
    for (std::size_t k = 0; k < count; ++k) body(k, 0);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    // The assembly's runs of rows, each pair once, by its first row.
    const int thread = omp_get_thread_num();
    const auto [first, last] = rows_of_thread(thread, omp_get_num_threads());
    for (int row = first; row < last; ++row)
      for (std::size_t k : resistance_.pairs_with_first_row(row)) body(k, thread);
  }
}

void SuspensionModel::begin_step(double strain, const double* x, double* dxdt) {
  if (cutoff_switched_at_steps_ && !switches_valid_) set_lubrication_switches(strain, x);
  evaluate(strain, x, dxdt);  // its assembly refreshed the index
  {
    const ScopedSeconds timed(times_.contacts);
    sync_event_slots();
    if (all_contacts_indexed()) {
      for_each_pair_by_rows([&](std::size_t k, int) {
        if (Contact* c = contact_of_pair_[k]) update_kinematics(*c, strain, x);
      });
    } else {  // a contact outside the list (set_contact_spring): every contact, from the map
      for (auto& [key, c] : contacts_) update_kinematics(c, strain, x);
    }
  }
  // The stress of the step's start state, from its solve and springs (docs/model.md §11).
  if (box_.periodic()) {
    const ScopedSeconds timed(times_.stress);
    step_stress_ = particle_stress(strain, x);
  }
}

void SuspensionModel::update_kinematics(Contact& c, double strain, const double* x) const {
  const PairGeometry g = pair_geometry(c.i, c.j, x, strain);
  const Vec6 ua = solution_.segment<6>(6 * c.i);
  const Vec6 ub = solution_.segment<6>(6 * c.j);
  c.normal = g.normal();
  c.gap = g.gap;
  c.normal_force = contact_law(c.i, c.j).hertz_normal_force_magnitude(g.gap);
  const physics::PairRadii radii = pair_radii(c.i, c.j);
  c.surface_velocity = physics::relative_surface_velocity(
      c.normal, g.separation, ua.head<3>(), ub.head<3>(), shear_.rotation() + ua.tail<3>(),
      shear_.rotation() + ub.tail<3>(), shear_.rate, radii.alpha, radii.beta);
}

void SuspensionModel::update_spring(Contact& c, const PairGeometry& g, double dstrain) const {
  const physics::SpringUpdate update = physics::update_tangential_spring(
      contact_law(c.i, c.j), c.spring, c.surface_velocity, c.normal_force, dstrain, g.normal());
  c.spring = update.spring;
  c.regime = update.regime;
}

void SuspensionModel::end_step(double strain_old, double strain_new, const double* x_new) {
  const double dstrain = strain_new - strain_old;
  // The list for the onsets at x_new first (the spring update does not depend on it).
  ensure_neighbour_list(strain_new, x_new);
  const ScopedSeconds timed(times_.contacts);
  refresh_contact_index();
  const auto& pairs = neighbours_.pairs();
  bool gap_recorded = false;
  if (!all_contacts_indexed()) {
    // A contact outside the list (set by hand, or beyond the range after a rebuild): the
    // persisting contacts from the map, as below, then the onsets.
    for (auto it = contacts_.begin(); it != contacts_.end();) {
      const PairGeometry g = pair_geometry(it->second.i, it->second.j, x_new, strain_new);
      if (!contact_law(it->second.i, it->second.j).in_contact(g.gap)) {
        it = contacts_.erase(it);
        ++counters_.contact_losses;
        continue;
      }
      update_spring(it->second, g, dstrain);
      ++it;
    }
    contact_index_stale_ = true;
    counters_.contact_onsets += register_new_contacts(strain_new, x_new);
  } else {
    // One pass over the listed pairs. Persisting contacts: spring update (docs/model.md §4 steps
    // 2–4); losses (step 5) and onsets (step 1, ξ = 0) noted for the pass after.
    for (auto& found : found_by_thread_) found.clear();
    for (auto& smallest : smallest_by_thread_) smallest = {std::numeric_limits<double>::infinity(), pairs.size()};
    std::vector<std::size_t> lost;
    for_each_pair_by_rows([&](std::size_t k, int thread) {
      const PairGeometry g = pair_geometry(pairs[k].i, pairs[k].j, x_new, strain_new);
      auto& smallest = smallest_by_thread_[static_cast<std::size_t>(thread)];
      if (g.gap < smallest.first || (g.gap == smallest.first && k < smallest.second)) smallest = {g.gap, k};
      Contact* c = contact_of_pair_[k];
      const bool touching = contact_law(pairs[k].i, pairs[k].j).in_contact(g.gap);
      if (c && touching)
        update_spring(*c, g, dstrain);
      else if (c || touching)  // lost, or new: the erasures and onsets are told apart below
        found_by_thread_[static_cast<std::size_t>(thread)].push_back(k);
    });
    std::vector<std::size_t> onsets;
    for (const auto& found : found_by_thread_)
      for (std::size_t k : found) (contact_of_pair_[k] ? lost : onsets).push_back(k);
    for (std::size_t k : lost) {
      contacts_.erase(geometry::pair_key(pairs[k].i, pairs[k].j));
      contact_of_pair_[k] = nullptr;
      --indexed_contacts_;
      ++counters_.contact_losses;
    }
    counters_.contact_onsets += add_contacts(onsets);
    // The overlap check reads the gap of the state just reached, not of the last assembly
    // (x_n): the smallest over the threads, ties to the first listed pair, as on one thread.
    std::pair<double, std::size_t> smallest{std::numeric_limits<double>::infinity(), pairs.size()};
    for (const auto& s : smallest_by_thread_)
      if (s.first < smallest.first || (s.first == smallest.first && s.second < smallest.second)) smallest = s;
    if (smallest.second < pairs.size()) {
      min_gap_ = smallest.first;
      min_gap_pair_ = {pairs[smallest.second].i, pairs[smallest.second].j};
      gap_recorded = true;
    }
  }
  if (!gap_recorded) record_min_gap(strain_new, x_new);
  if (cutoff_switched_at_steps_) set_lubrication_switches(strain_new, x_new);
  sync_event_slots();
}

void SuspensionModel::record_min_gap(double strain, const double* x) {
  min_gap_ = std::numeric_limits<double>::infinity();
  min_gap_pair_ = {-1, -1};
  for (const auto& pr : neighbours_.pairs()) {
    const double gap = pair_geometry(pr.i, pr.j, x, strain).gap;
    if (gap < min_gap_) {
      min_gap_ = gap;
      min_gap_pair_ = {pr.i, pr.j};
    }
  }
}

int SuspensionModel::add_contacts(std::vector<std::size_t>& listed) {
  // In list order, as a loop over the list adds them: the map then holds its nodes in the same
  // order on any thread count.
  std::sort(listed.begin(), listed.end());
  const auto& pairs = neighbours_.pairs();
  for (std::size_t k : listed) {
    Contact c;
    c.i = pairs[k].i;
    c.j = pairs[k].j;
    contact_of_pair_[k] = &contacts_.emplace(geometry::pair_key(c.i, c.j), c).first->second;
    ++indexed_contacts_;
  }
  return static_cast<int>(listed.size());
}

int SuspensionModel::register_new_contacts(double strain, const double* x) {
  ensure_neighbour_list(strain, x);
  refresh_contact_index();
  for (auto& found : found_by_thread_) found.clear();
  for_each_pair_by_rows([&](std::size_t k, int thread) {
    const auto& pr = neighbours_.pairs()[k];
    if (!contact_of_pair_[k] && contact_law(pr.i, pr.j).in_contact(pair_geometry(pr.i, pr.j, x, strain).gap))
      found_by_thread_[static_cast<std::size_t>(thread)].push_back(k);
  });
  std::vector<std::size_t> onsets;
  for (const auto& found : found_by_thread_) onsets.insert(onsets.end(), found.begin(), found.end());
  return add_contacts(onsets);
}

std::vector<Contact> SuspensionModel::contact_list(double strain, const double* x) const {
  std::vector<Contact> list;
  list.reserve(contacts_.size());
  for (const auto& [key, stored] : contacts_) {
    list.push_back(stored);
    update_kinematics(list.back(), strain, x);
  }
  std::sort(list.begin(), list.end(), [](const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return list;
}

void SuspensionModel::set_contact_spring(int i, int j, const Vec3& spring) {
  if (i > j) std::swap(i, j);
  Contact& c = contacts_[geometry::pair_key(i, j)];
  c.i = i;
  c.j = j;
  c.spring = spring;
  contact_index_stale_ = true;
}

void SuspensionModel::initialize_contacts(double strain, const double* x) {
  contacts_.clear();
  contact_index_stale_ = true;
  register_new_contacts(strain, x);
}

}  // namespace lubdyn::model
