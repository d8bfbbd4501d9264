#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/model/scoped_seconds.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#ifdef LUBDYN_TRACE_CG
#include <cstdio>
#endif

#include "lubdyn/geometry/spatial_order.hpp"
#include "lubdyn/mobility/threading.hpp"

namespace lubdyn::model {
namespace {

// What SuspensionModel::visit_pair_terms hands on, written into A and the right-hand side
// (rows of A's numbering, resistance_matrix.hpp). Scan: SuspensionModel::PairScan.

/// Both particles' terms of pair k, at their rows i, j.
template <class Scan>
struct BothParticles {
  mobility::ResistanceMatrix& a;
  Eigen::VectorXd& rhs;
  Scan& scan;
  std::size_t k;
  int i, j;
  void lubrication(const physics::LubricationBlocks& b, const Eigen::Matrix<double, 12, 1>& f, double h, bool floored) {
    a.add_pair(k, b.aa, b.ab, b.bb, h);
    rhs.segment<6>(6 * i) += f.head<6>();
    rhs.segment<6>(6 * j) += f.tail<6>();
    if (floored) ++scan.floored;
  }
  void normal_force(const Vec3& f) {
    rhs.segment<3>(6 * i) += f;
    rhs.segment<3>(6 * j) -= f;
  }
  void spring_force(const Vec3& f, const Vec3& torque_alpha, const Vec3& torque_beta) {
    rhs.segment<3>(6 * i) += f;
    rhs.segment<3>(6 * j) -= f;
    rhs.segment<3>(6 * i + 3) += torque_alpha;
    rhs.segment<3>(6 * j + 3) += torque_beta;
  }
};

/// One particle p's side of pair k: its diagonal block, the pair's block in its column, its
/// force. `records` sets the pair's gap and counts a floored gap (one side of each pair).
template <class Scan>
struct OneParticle {
  mobility::ResistanceMatrix& a;
  Eigen::Map<Vec6> force;
  Scan& scan;
  std::size_t k;
  int p;
  bool alpha;  // p is the pair's α (the model's i)
  bool records;
  void lubrication(const physics::LubricationBlocks& b, const Eigen::Matrix<double, 12, 1>& f, double h, bool floored) {
    a.add_diagonal(p, alpha ? b.aa : b.bb);
    // α's column holds the block of β's rows: abᵀ, as ResistanceMatrix::add_pair writes it,
    // not b.ba, which for unequal spheres comes from row β's scalars and differs by rounding.
    if (alpha) a.add_pair_block_in_column(k, p, b.ab.transpose());
    else a.add_pair_block_in_column(k, p, b.ab);
    if (alpha) force += f.head<6>(); else force += f.tail<6>();
    if (records) {
      a.set_pair_gap(k, h);
      if (floored) ++scan.floored;
    }
  }
  void normal_force(const Vec3& f) {
    if (alpha) force.head<3>() += f; else force.head<3>() -= f;
  }
  void spring_force(const Vec3& f, const Vec3& torque_alpha, const Vec3& torque_beta) {
    if (alpha) force.head<3>() += f; else force.head<3>() -= f;
    force.tail<3>() += alpha ? torque_alpha : torque_beta;
  }
};

}  // namespace

namespace {

/// Radii all exactly 1 are the monodisperse model: dropped, so that it takes its own path.
std::vector<double> unless_all_unit(std::vector<double> radii, int particles) {
  if (!radii.empty() && radii.size() != static_cast<std::size_t>(particles))
    throw std::invalid_argument("SuspensionModel: " + std::to_string(radii.size()) + " radii for " +
                                std::to_string(particles) + " particles");
  for (double a : radii)
    if (!(a > 0.0) || !std::isfinite(a)) throw std::invalid_argument("SuspensionModel: a radius is not positive");
  if (std::all_of(radii.begin(), radii.end(), [](double a) { return a == 1.0; })) radii.clear();
  return radii;
}

/// The neighbour list's range: lubrication reaches h = h_c (a_α + a_β)/2, so |r| ≤
/// (a_α + a_β)(1 + h_c/2) ≤ a_max (2 + h_c); 2 + h_c for equal spheres.
double list_cutoff(const std::vector<double>& radii, double lubrication_cutoff) {
  const double largest = radii.empty() ? 1.0 : *std::max_element(radii.begin(), radii.end());
  return geometry::lubrication_reach(largest, lubrication_cutoff);
}

}  // namespace

SuspensionModel::SuspensionModel(geometry::ShearBox box, int particles, ModelParameters parameters,
                                 std::vector<double> radii)
    : box_(box),
      particles_(particles),
      parameters_(parameters),
      radii_(unless_all_unit(std::move(radii), particles)),
      gap_guard_{parameters.gap_floor},
      neighbours_(list_cutoff(radii_, parameters.lubrication_cutoff), parameters.neighbour_skin),
      solver_(mobility::make_mobility_solver(parameters.solver)),
      rhs_(Eigen::VectorXd::Zero(6 * particles)),
      solution_(Eigen::VectorXd::Zero(6 * particles)) {
  radius_cubes_ = radii_.empty() ? particles : 0.0;
  for (double a : radii_) radius_cubes_ += a * a * a;
  resistance_.set_radii(radii_);
  neighbours_.set_radii(radii_);
}

Vec3 SuspensionModel::angular_velocity(int i) const {
  return shear_.rotation() + solution_.segment<3>(6 * i + 3);
}

void SuspensionModel::ensure_neighbour_list(double strain, const double* x) {
  const ScopedSeconds timed(times_.neighbour_list);
  const std::span<const double> positions(x, state_size());
  const double image_strain = shear_.image_strain(strain);  // the list works in image space
  if (!neighbours_.needs_rebuild(positions, image_strain)) return;
  neighbours_.build(box_, positions, image_strain);
  set_resistance_pattern();
}

void SuspensionModel::set_resistance_pattern() {
  const auto& pairs = neighbours_.pairs();
  // Both triangles when the assembly and the products are shared over threads, each
  // thread then writing and reading its own block columns; one block per pair otherwise
  // (resistance_matrix.hpp). Fixed here, with the pattern, so that assemble() below matches.
  const bool large = particles_ >= kSharedAssemblyFrom;
  const bool shared = mobility::available_threads() > 1 && large;
  // A numbered by slabs of the box (geometry/spatial_order.hpp), so that each thread's share
  // of the solve's loops is one slab; from the reference positions of the neighbour list, so
  // that a run restored from a snapshot (which rebuilds the list from them) numbers A the
  // same. On every thread count alike: the answer must not depend on it.
  std::vector<int> order;
  if (large)
    order = geometry::slab_order(box_, neighbours_.reference_positions(), neighbours_.reference_strain(),
                                 neighbours_.list_cutoff());
  stress_terms_.assign(pairs.size(), PairStressTerms{});
  resistance_.set_pattern(particles_, pairs, shared ? mobility::MatrixLayout::full : mobility::MatrixLayout::upper,
                          order);
}

template <class Sink>
double SuspensionModel::visit_pair_terms(std::size_t k, double strain, const double* x, Sink& sink,
                                         PairStressTerms* record) const {
  const int i = neighbours_.pairs()[k].i, j = neighbours_.pairs()[k].j;
  const PairGeometry g = pair_geometry(i, j, x, strain);
  if (record) *record = PairStressTerms{};
  if (!(g.gap > -contact_distance(i, j)))  // coincident: the caller stops the assembly
    return -std::numeric_limits<double>::infinity();
  const bool equal = radii_.empty();
  const physics::PairRadii radii = pair_radii(i, j);
  const physics::ContactLaw law = contact_law(i, j);
  // Lubrication in the scaled gap ξ = 2h/(a_α + a_β), which is h for equal spheres (§12).
  const double xi = equal ? g.gap : radii.scaled_gap(g.gap);
  const bool lubricated = lubrication_on(i, j, xi), touching = law.in_contact(g.gap);
  if (!lubricated && !touching) return g.gap;
  const Vec3 normal = g.normal();
  if (lubricated && equal) {
    const double h = gap_guard_.effective_gap(g.gap);
    const physics::LubricationBlocks blocks = physics::lubrication_resistance(normal, h);
    // ln(1/h) from the block: tr A^αα = X^A + 2Y^A = 1/(4h) + L/3 (docs/model.md §3).
    if (record)
      *record = {normal, g.distance, h, 3.0 * (blocks.aa.topLeftCorner<3, 3>().trace() - 0.25 / h), 0.0, true};
    sink.lubrication(blocks, physics::lubrication_strain_forces(normal, h, strain_rate_), h,
                     gap_guard_.floored(g.gap));
  } else if (lubricated) {
    const double xi_used = gap_guard_.effective_gap(xi);
    if (record) *record = {normal, g.distance, xi_used, 0.0, 0.0, true};
    const physics::PairLubricationScalars scalars = physics::lubrication_scalars(xi_used, radii);
    sink.lubrication(physics::lubrication_resistance(normal, scalars),
                     physics::lubrication_strain_forces(normal, scalars, strain_rate_), xi_used,
                     gap_guard_.floored(xi));
  }
  if (touching) {
    // Hertz (2.6): −k_n(2ε−h)^{3/2} n on α, the opposite on β.
    sink.normal_force(law.hertz_normal_force_on_alpha(normal, g.gap));
    if (record) {
      record->normal = normal;
      record->distance = g.distance;
      record->hertz = law.hertz_normal_force_magnitude(g.gap);
    }
    if (const Contact* c = contact_of_pair_[k]) {
      // Friction (2.10): +k_t ξ on α, −k_t ξ on β, torque a n × k_t ξ on each (§12; a = 1
      // for equal spheres, and 1·x = x).
      const Vec3 friction = law.tangential_stiffness * c->spring;
      const Vec3 lever = normal.cross(friction);
      sink.spring_force(friction, radii.alpha * lever, radii.beta * lever);
    }
  }
  return g.gap;
}

void SuspensionModel::PairScan::see(std::size_t k, double gap) {
  if (!(gap > -std::numeric_limits<double>::infinity())) coincident = std::min(coincident, k);
  take_if_smaller(k, gap);
}

void SuspensionModel::assemble(double strain, const double* x) {
  for (std::size_t k = 0; k < state_size(); ++k)
    if (!std::isfinite(x[k]))
      throw NumericalFault("non-finite position of particle " + std::to_string(k / 3) +
                               " at strain " + std::to_string(strain),
                           {static_cast<int>(k / 3)});
  ensure_neighbour_list(strain, x);
  const ScopedSeconds timed(times_.assembly);
  refresh_contact_index();  // the springs, by pair (contact_bookkeeping.cpp)
  const auto& pairs = neighbours_.pairs();
  PairScan total;
  if (resistance_.layout() == mobility::MatrixLayout::upper) {
    // Pair by pair: each pair evaluated once, its terms added to both particles
    // (docs/model.md §2–4).
    // Each pair block is cleared just before its pair adds to it, so that A's values are
    // written in one pass in storage order, not zeroed in a pass of their own first.
    for (int p = 0; p < particles_; ++p) resistance_.reset_diagonal_to_drag(p);
    rhs_.setZero();
#ifdef LUBDYN_TRACE_CG
    // Diagnostics build: the pairs that crossed h = h_c since the last assembly (a jump of A,
    // docs/model.md §2), −1 after a new neighbour list; validation/bench/cg_start_residual.sh.
    int crossings = 0;
#endif
    for (std::size_t k : resistance_.pairs_in_storage_order()) {
      if (total.coincident < pairs.size()) break;
#ifdef LUBDYN_TRACE_CG
      const bool was_inside = std::isfinite(resistance_.pair_gap(k));
#endif
      resistance_.clear_pair(k);
      BothParticles<PairScan> sink{resistance_, rhs_, total, k, resistance_.position(pairs[k].i),
                                   resistance_.position(pairs[k].j)};
      total.see(k, visit_pair_terms(k, strain, x, sink, &stress_terms_[k]));
#ifdef LUBDYN_TRACE_CG
      crossings += was_inside != std::isfinite(resistance_.pair_gap(k));
#endif
    }
#ifdef LUBDYN_TRACE_CG
    // The pattern the previous assembly's gaps belong to (one model per process, as in `lubdyn run`).
    static std::int64_t traced_pattern = -1;
    std::fprintf(stderr, "lubrication-crossings %d\n", resistance_.pattern_version() == traced_pattern ? crossings : -1);
    traced_pattern = resistance_.pattern_version();
#endif
  } else {
    assemble_by_slabs(strain, x, total);
  }
  if (total.coincident < pairs.size()) {
    // The pair loop stopped there, leaving the later pairs' blocks of the previous assembly:
    // leave A as the drag alone rather than half assembled.
    resistance_.reset_to_drag();
    const int i = pairs[total.coincident].i, j = pairs[total.coincident].j;
    throw NumericalFault("particles " + std::to_string(i) + " and " + std::to_string(j) +
                             " coincide at strain " + std::to_string(strain),
                         {i, j});
  }
  counters_.gap_floor_uses += total.floored;
  min_gap_ = total.smallest_gap;
  if (total.smallest_pair < pairs.size()) min_gap_pair_ = {pairs[total.smallest_pair].i, pairs[total.smallest_pair].j};
}

std::pair<int, int> SuspensionModel::rows_of_thread(int thread, int team) const {
  return {static_cast<int>(static_cast<long>(particles_) * thread / team),
          static_cast<int>(static_cast<long>(particles_) * (thread + 1) / team)};
}

void SuspensionModel::assemble_by_slabs(double strain, const double* x, PairScan& total) {
  // Each thread one run of A's rows, [first, last): with A numbered by slabs, one slab of the
  // box. It resets its rows' block columns and forces, then adds, for each of its rows in
  // ascending order, the pairs (row, t) that start there: both particles' terms when t is
  // its own too (most pairs, evaluated once), the row's side alone when t is another
  // thread's. The pairs (s, row) from rows s before `first` it evaluates again, for the row's
  // side, before all that, since they come first in the row's sums. So every diagonal block,
  // block column and force of a row receives its terms in A's storage order, as in the pair
  // loop on one thread — the same sums, bit for bit, whatever the thread count
  // (tests/test_restart.cpp, Threads) — and each thread writes only its own rows' values.
  const auto& pairs = neighbours_.pairs();
  const auto a_pairs = resistance_.pairs();
  const std::span<const int> order = resistance_.order();
#pragma omp parallel
  {
    PairScan scan;
    const auto [first, last] = rows_of_thread(omp_get_thread_num(), omp_get_num_threads());
    const auto force_of = [this](int row) { return Eigen::Map<Vec6>(rhs_.data() + 6 * static_cast<Eigen::Index>(row)); };
    for (int row = first; row < last; ++row) {
      resistance_.reset_block_column_to_drag(order[static_cast<std::size_t>(row)]);
      force_of(row).setZero();
    }
    for (int row = first; row < last; ++row) {
      const int p = order[static_cast<std::size_t>(row)];
      for (std::size_t k : resistance_.pairs_with_second_row(row)) {
        if (a_pairs[k].i >= first) break;  // ascending first rows: the rest start in this run
        OneParticle<PairScan> sink{resistance_, force_of(row), scan, k, p, pairs[k].i == p, false};
        visit_pair_terms(k, strain, x, sink);  // a coincident pair is seen by its first row's thread
      }
    }
    for (int row = first; row < last; ++row) {
      const int p = order[static_cast<std::size_t>(row)];
      for (std::size_t k : resistance_.pairs_with_first_row(row)) {
        resistance_.set_pair_gap(k, std::numeric_limits<double>::infinity());
        double gap;
        if (a_pairs[k].j < last) {
          BothParticles<PairScan> sink{resistance_, rhs_, scan, k, resistance_.position(pairs[k].i),
                                       resistance_.position(pairs[k].j)};
          gap = visit_pair_terms(k, strain, x, sink, &stress_terms_[k]);  // each pair once, here
        } else {
          OneParticle<PairScan> sink{resistance_, force_of(row), scan, k, p, pairs[k].i == p, true};
          gap = visit_pair_terms(k, strain, x, sink, &stress_terms_[k]);
        }
        scan.see(k, gap);
      }
    }
#pragma omp critical(lubdyn_assembly_scan)
    total.merge(scan);
  }
}

void SuspensionModel::solve_mobility(double strain) {
  const ScopedSeconds timed(times_.mobility_solve);
  mobility::SolveStats stats;
  // First guess for CG (the direct solvers ignore it): the last two solutions extrapolated
  // linearly in strain to this one, when this solve lies ahead of them by at most twice their
  // spacing (AB4's steps, CVODE's forward evaluations; RK4's repeated stages and CVODE's
  // retried steps keep the last solution). At the paper's Δγ it cuts near-contact CG from 5.9
  // to 4.1 iterations per solve (docs/performance.md); any guess converges to the same tolerance.
  scratch_solution_ = solution_;
  if (strain > solution_strain_ && solution_strain_ > earlier_strain_ &&
      strain - solution_strain_ <= 2.0 * (solution_strain_ - earlier_strain_))
    solution_ += ((strain - solution_strain_) / (solution_strain_ - earlier_strain_)) * (solution_ - earlier_solution_);
  // The solvers work in A's numbering (resistance_matrix.hpp), the model in the particles'.
  resistance_.to_rows(solution_, solve_solution_);
  try {
    stats = solver_->solve(resistance_, rhs_, solve_solution_);
  } catch (const mobility::SolveError& e) {
    if (!parameters_.solver.fallback_to_direct) throw;
    // solver.fallback = "cholmod": a solve CG could not finish is redone directly.
    if (!fallback_solver_) fallback_solver_ = mobility::make_mobility_solver({});
    fallback_solver_->solve(resistance_, rhs_, solve_solution_);
    ++counters_.solver_fallbacks;
  }
  resistance_.to_particles(solve_solution_, solution_);
  earlier_solution_.swap(scratch_solution_);
  earlier_strain_ = solution_strain_;
  solution_strain_ = strain;
  ++counters_.mobility_solves;
  counters_.cg_iterations += stats.iterations;
  counters_.preconditioner_factorizations += stats.preconditioner_factorizations;
  if (!solution_.allFinite()) {
    std::vector<int> bad;
    for (int p = 0; p < particles_; ++p)
      if (!solution_.segment<6>(6 * p).allFinite()) bad.push_back(p);
    throw NumericalFault("mobility solve returned a non-finite velocity at strain " + std::to_string(strain), bad);
  }
}

void SuspensionModel::evaluate(double strain, const double* x, double* dxdt) {
  assemble(strain, x);
  solve_mobility(strain);
  for (int p = 0; p < particles_; ++p) {
    const Vec3 u = shear_.velocity(position_of(x, p)) + solution_.segment<3>(6 * p);
    dxdt[3 * p] = u.x();
    dxdt[3 * p + 1] = u.y();
    dxdt[3 * p + 2] = u.z();
  }
}

void SuspensionModel::velocities(double strain, const double* x, double* dxdt) {
  evaluate(strain, x, dxdt);
}

void SuspensionModel::sync_event_slots() {
  if (slots_synced_for_build_ == neighbours_.builds()) return;
  slots_synced_for_build_ = neighbours_.builds();
  const auto& pairs = neighbours_.pairs();
  std::unordered_map<std::uint64_t, int> kept;
  kept.reserve(pairs.size());
  for (const auto& pr : pairs) {
    const std::uint64_t key = geometry::pair_key(pr.i, pr.j);
    const auto it = slot_of_pair_.find(key);
    if (it != slot_of_pair_.end()) kept.emplace(key, it->second);
  }
  std::vector<int> free_slots;
  for (std::size_t s = 0; s < slot_pair_.size(); ++s)
    if (slot_pair_[s] == kFreeSlot || !kept.count(slot_pair_[s])) {
      slot_pair_[s] = kFreeSlot;
      free_slots.push_back(static_cast<int>(s));
    }
  std::size_t next_free = 0;
  bool grew = false;
  for (const auto& pr : pairs) {
    const std::uint64_t key = geometry::pair_key(pr.i, pr.j);
    if (kept.count(key)) continue;
    int slot;
    if (next_free < free_slots.size()) {
      slot = free_slots[next_free++];
    } else {
      slot = static_cast<int>(slot_pair_.size());
      slot_pair_.push_back(kFreeSlot);
      grew = true;
    }
    slot_pair_[static_cast<std::size_t>(slot)] = key;
    kept.emplace(key, slot);
  }
  slot_of_pair_ = std::move(kept);
  if (grew && slot_pair_.size() > published_slots_) {
    // Grow with headroom so that re-initialisations for new root counts stay rare.
    slot_pair_.resize(slot_pair_.size() + slot_pair_.size() / 4 + 8, kFreeSlot);
    layout_changed_ = true;
  }
}

int SuspensionModel::event_count() {
  if (parameters_.events == EventSet::contacts_and_cutoff && !cutoff_switched_at_steps_) {
    cutoff_switched_at_steps_ = true;  // from now on the switch moves at step ends (cutoff_switch.cpp)
    switches_valid_ = false;
  }
  sync_event_slots();
  published_slots_ = slot_pair_.size();
  layout_changed_ = false;
  return events_per_slot() * static_cast<int>(published_slots_);
}

int SuspensionModel::events_per_slot() const {
  switch (parameters_.events) {
    case EventSet::contacts_and_cutoff: return 2;
    case EventSet::contacts: return 1;
    case EventSet::none: break;
  }
  return 0;
}

bool SuspensionModel::event_layout_changed() { return layout_changed_; }

void SuspensionModel::event_functions(double strain, const double* x, double* g) {
  const int per_slot = events_per_slot();
  for (std::size_t s = 0; s < published_slots_; ++s) {
    double* gs = g + per_slot * s;
    const std::uint64_t key = s < slot_pair_.size() ? slot_pair_[s] : kFreeSlot;
    if (key == kFreeSlot) {
      for (int k = 0; k < per_slot; ++k) gs[k] = 1.0;
      continue;
    }
    const int i = static_cast<int>(key >> 32), j = static_cast<int>(key & 0xffffffffu);
    // h = ε(a_α + a_β) and ξ = h_c (§12); for equal unit spheres 2ε and h_c exactly.
    const double h = pair_geometry(i, j, x, strain).gap;
    gs[0] = h - contact_law(i, j).contact_gap();
    if (per_slot == 2) gs[1] = h - 0.5 * contact_distance(i, j) * parameters_.lubrication_cutoff;
  }
}

bool SuspensionModel::handle_events(double /*strain*/, const double* /*x*/, std::span<const int> found) {
  const int per_slot = events_per_slot();
  bool jump = false;
  for (std::size_t s = 0; s < published_slots_ && per_slot * (s + 1) <= found.size(); ++s) {
    const std::uint64_t key = slot_pair_[s];
    if (key == kFreeSlot) continue;
    const int contact_root = found[per_slot * s];
    if (contact_root < 0 && !contacts_.count(key)) {  // h falling through 2ε: onset, ξ = 0
      Contact c;
      c.i = static_cast<int>(key >> 32);
      c.j = static_cast<int>(key & 0xffffffffu);
      contacts_.emplace(key, c);
      contact_index_stale_ = true;
      ++counters_.contact_onsets;
    } else if (const auto lost = contact_root > 0 ? contacts_.find(key) : contacts_.end(); lost != contacts_.end()) {
      // Rising: loss, spring forgotten. The Hertz force vanishes at h = 2ε, but the spring
      // keeps the length capped at the start of the step, so dropping k_t ξ ≠ 0 is a jump of
      // the right-hand side: CVODE's history must restart there.
      if (lost->second.spring.squaredNorm() > 0.0) {
        jump = true;
        ++counters_.spring_loss_restarts;
      }
      contacts_.erase(lost);
      contact_index_stale_ = true;
      ++counters_.contact_losses;
    }
    // Onsets need no restart (ξ = 0 and the Hertz force starts from 0). The lubrication
    // cutoff does: R jumps from its value at h_c to 0.
    if (per_slot == 2 && found[per_slot * s + 1] != 0) {
      jump = true;
      ++counters_.cutoff_crossings;
    }
  }
  if (per_slot == 2) switch_at_located_crossings(found);
  return jump;
}

double SuspensionModel::minimum_gap(double strain, const double* x) {
  ensure_neighbour_list(strain, x);
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& pr : neighbours_.pairs())
    smallest = std::min(smallest, pair_geometry(pr.i, pr.j, x, strain).gap);
  return smallest;
}

ModelSnapshot SuspensionModel::snapshot() const {
  ModelSnapshot s;
  for (const auto& [key, c] : contacts_) s.contacts.push_back({c.i, c.j, c.spring, static_cast<int>(c.regime)});
  std::sort(s.contacts.begin(), s.contacts.end(),
            [](const auto& a, const auto& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  s.counters = counters_;
  s.neighbour_reference = neighbours_.reference_positions();
  s.neighbour_reference_strain = neighbours_.reference_strain();
  s.neighbour_builds = neighbours_.builds();
  s.last_solution.assign(solution_.data(), solution_.data() + solution_.size());
  return s;
}

void SuspensionModel::restore(const ModelSnapshot& s) {
  if (s.last_solution.size() != static_cast<std::size_t>(solution_.size()) ||
      s.neighbour_reference.size() != state_size())
    throw std::invalid_argument("model snapshot does not match this model's particle count");
  contacts_.clear();
  for (const auto& r : s.contacts) {
    Contact c;
    c.i = r.i;
    c.j = r.j;
    c.spring = r.spring;
    c.regime = static_cast<physics::FrictionRegime>(r.regime);
    contacts_.emplace(geometry::pair_key(r.i, r.j), c);
  }
  contact_index_stale_ = true;
  counters_ = s.counters;
  neighbours_.restore(box_, s.neighbour_reference, s.neighbour_reference_strain, s.neighbour_builds);
  set_resistance_pattern();
  solution_ = Eigen::Map<const Eigen::VectorXd>(s.last_solution.data(), solution_.size());
  forget_solver_history();  // the snapshot holds the last solution only (as at a checkpoint)
  slots_synced_for_build_ = -1;
  switches_valid_ = false;  // set from the restored state's gaps, as they were at that step end
}

}  // namespace lubdyn::model
