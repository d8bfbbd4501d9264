#pragma once
// The suspension's equation of motion: from positions to velocities by one mobility solve
// (docs/model.md §2), with lubrication (§3), Hertz contact and Cundall–Strack springs (§4) in a
// Lees–Edwards box or unbounded shear (§5). This is what the integrators see, through
// integrators::DynamicsModel.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/geometry/shear_box.hpp"
#include "lubdyn/integrators/dynamics_model.hpp"
#include "lubdyn/mobility/mobility_solver.hpp"
#include "lubdyn/mobility/resistance_matrix.hpp"
#include "lubdyn/physics/contact.hpp"
#include "lubdyn/physics/lubrication.hpp"
#include "lubdyn/physics/polydisperse_lubrication.hpp"

namespace lubdyn::model {

/// Which events the model exposes to an integrator that locates them (CVODE).
enum class EventSet {
  contacts_and_cutoff,  // h = 2ε and h = h_c of every listed pair (restart at h_c)
  contacts,             // h = 2ε only; the cutoff jump is left to the error control
  none,                 // contacts registered at step boundaries, as with AB4
};

struct ModelParameters {
  physics::ContactLaw contact{};
  double lubrication_cutoff = 0.5;  // h_c
  double gap_floor = 1e-6;          // lubrication evaluated at max(h, gap_floor)
  double neighbour_skin = 0.3;      // Verlet skin, in radii
  mobility::SolverOptions solver{};
  EventSet events = EventSet::contacts_and_cutoff;
};

/// A pair in contact (h ≤ 2ε at the last step boundary) and its spring. On cache lines of its
/// own: the step-boundary passes write each contact from the thread of its pair's first row,
/// and contacts of the two threads sharing a line made that line pass between the cores at
/// every write.
struct alignas(64) Contact {
  int i = 0, j = 0;
  Vec3 spring = Vec3::Zero();  // ξ_αβ
  physics::FrictionRegime regime = physics::FrictionRegime::none;
  // Kinematics at the start of the current step (filled by begin_step).
  Vec3 surface_velocity = Vec3::Zero();  // ΔU_t
  double normal_force = 0.0;             // |F_n|
  Vec3 normal = Vec3::Zero();
  double gap = 0.0;
};

/// The particle stress σ_p (docs/model.md §11) by part, in units of ηγ̇; total() is σ_p.
struct StressComponents {
  Mat3 einstein = Mat3::Zero();
  Mat3 hydrodynamic = Mat3::Zero();        // pair lubrication stresslets
  Mat3 contact_normal = Mat3::Zero();      // Hertz
  Mat3 contact_tangential = Mat3::Zero();  // friction springs
  Mat3 total() const { return einstein + hydrodynamic + contact_normal + contact_tangential; }
};

struct ModelCounters {
  std::int64_t mobility_solves = 0;
  std::int64_t gap_floor_uses = 0;  // pair evaluations that used the gap floor
  std::int64_t cg_iterations = 0;
  std::int64_t contact_onsets = 0;
  std::int64_t contact_losses = 0;
  std::int64_t cutoff_crossings = 0;  // located by events (CVODE)
  std::int64_t solver_fallbacks = 0;  // CG solves redone by CHOLMOD (solver.fallback)
  std::int64_t preconditioner_factorizations = 0;  // near-contact CG
  std::int64_t spring_loss_restarts = 0;  // CVODE restarts at the loss of a loaded spring
};

/// Wall seconds of the model's work since it was made (this process only; not checkpointed),
/// by part: what `summary.json`'s `time_breakdown` reports.
struct ModelTimes {
  double neighbour_list = 0.0;  // the list's displacement checks and rebuilds, A's pattern
  double assembly = 0.0;        // A and the right-hand side (docs/model.md §2–4)
  double mobility_solve = 0.0;  // the solve for the velocities, with its first guess
  double contacts = 0.0;        // step boundaries: kinematics, springs, onsets and losses (§4)
  double stress = 0.0;          // σ_p at each step's start (§11)
};

/// Everything of the model's state that is not in the integrator state (checkpoints).
struct ModelSnapshot {
  struct ContactRecord {
    int i, j;
    Vec3 spring;
    int regime;  // physics::FrictionRegime as int
  };
  std::vector<ContactRecord> contacts;  // sorted by (i, j)
  ModelCounters counters;
  std::vector<double> neighbour_reference;
  double neighbour_reference_strain = 0.0;
  std::int64_t neighbour_builds = 0;
  std::vector<double> last_solution;  // warm start of iterative solvers
};

/// NaN/Inf in the state or the solution: the run cannot go on. `particles()` lists those
/// involved (for the diagnostic file).
class NumericalFault : public std::runtime_error {
 public:
  NumericalFault(const std::string& what, std::vector<int> particles)
      : std::runtime_error(what), particles_(std::move(particles)) {}
  const std::vector<int>& particles() const { return particles_; }

 private:
  std::vector<int> particles_;
};

class SuspensionModel final : public integrators::DynamicsModel {
 public:
  /// `radii`: one per particle, in units of the reference radius (docs/model.md §12); empty,
  /// or all exactly 1, is the monodisperse model and takes its code path (the same bits).
  SuspensionModel(geometry::ShearBox box, int particles, ModelParameters parameters,
                  std::vector<double> radii = {});
  /// From this many particles the assembly is shared over the threads (when there are
  /// several) and A is numbered by slabs (on any thread count, so that the answer does not
  /// depend on it); below it, A keeps the particles' numbering.
  static constexpr int kSharedAssemblyFrom = 256;

  std::size_t state_size() const override { return 3 * static_cast<std::size_t>(particles_); }
  void velocities(double strain, const double* x, double* dxdt) override;
  void begin_step(double strain, const double* x, double* dxdt) override;
  void end_step(double strain_old, double strain_new, const double* x_new) override;

  /// Events for CVODE: per neighbour-list pair h − 2ε (contact onset/loss) and h − h_c (the
  /// lubrication cutoff, where the resistance matrix jumps), as ModelParameters::events says. Pairs keep their slot while
  /// they stay listed; free slots read +1, so (re)assigning a slot never fakes a sign change.
  int event_count() override;
  void event_functions(double strain, const double* x, double* g) override;
  bool event_layout_changed() override;
  bool handle_events(double strain, const double* x, std::span<const int> found) override;

  /// Register every pair in contact at (strain, x) with a zero spring (start of a run).
  void initialize_contacts(double strain, const double* x);
  ModelSnapshot snapshot() const;
  /// Make the next solves independent of earlier ones besides the last solution
  /// (MobilitySolver::forget_history, and the extrapolated first guess restarts from the
  /// last solution alone). Called by the run driver at every checkpoint and frame, so that
  /// a run resumed there repeats the uninterrupted one bit for bit.
  void forget_solver_history() {
    solver_->forget_history();
    solution_strain_ = earlier_strain_ = std::numeric_limits<double>::quiet_NaN();
  }
  /// Restore a snapshot taken from a model with the same box, N and parameters. The next
  /// evaluation then reproduces the original run bit for bit (direct solvers and CG).
  void restore(const ModelSnapshot& snapshot);

  /// The imposed shear from here on (docs/model.md §13): its sense and the Lees–Edwards strain
  /// it carries on from. The run driver sets it at each reversal (and on resuming, from the
  /// reversals already made); the default is forward shear with γ = t. Forgets the solver's
  /// history: the velocities jump at a reversal, so the extrapolated first guess would be wrong.
  void set_shear(const geometry::ShearSegment& shear) {
    shear_ = shear;
    strain_rate_ = shear.strain_rate();
    forget_solver_history();
  }
  const geometry::ShearSegment& shear() const { return shear_; }

  /// Set the spring of contact (i, j), registering it if needed (restart; tests).
  void set_contact_spring(int i, int j, const Vec3& spring);

  int particles() const { return particles_; }
  /// Whether the model has radii other than 1 (docs/model.md §12).
  bool polydisperse() const { return !radii_.empty(); }
  const geometry::ShearBox& box() const { return box_; }
  const ModelParameters& parameters() const { return parameters_; }
  const geometry::NeighbourList& neighbour_list() const { return neighbours_; }

  /// The steps of one velocity evaluation, exposed for the benchmarks (bench/): build the
  /// resistance matrix and the force/strain right-hand side at (strain, x) — neighbour list
  /// included — then solve it (velocities() does both and converts to full velocities).
  void assemble(double strain, const double* x);
  void solve_mobility(double strain);
  const mobility::ResistanceMatrix& resistance() const { return resistance_; }
  /// The right-hand side of A U = b, in A's numbering (ResistanceMatrix::order).
  const Eigen::VectorXd& right_hand_side() const { return rhs_; }

  /// Disturbance velocities (Ũ, Ω̃) per particle from the most recent solve (6N).
  const Eigen::VectorXd& disturbance() const { return solution_; }
  /// Full angular velocity Ω∞ + Ω̃ of particle i from the most recent solve.
  Vec3 angular_velocity(int i) const;
  /// σ_p at (strain, x) from the most recent solve's disturbance velocities and assembly (call
  /// velocities() at that state first: the pair geometry, gap floor included, is the
  /// assembly's), and the springs of the registered contacts. Lees–Edwards boxes only (V = L³).
  StressComponents particle_stress(double strain, const double* x) const;
  /// The sums in the brackets of σ_p before the factor 6π/V: stresslets in units of 6πηγ̇a³,
  /// by part (any box; `lubdyn pair` reports them for its two spheres).
  StressComponents stresslet_sums(double strain, const double* x) const;
  /// σ_p at the start of the current step (begin_step computes it; Lees–Edwards boxes only).
  const StressComponents& step_stress() const { return step_stress_; }
  /// Smallest gap among neighbour pairs at (strain, x), without a solve.
  double minimum_gap(double strain, const double* x);
  /// Smallest gap among neighbour pairs at the latest state seen — the end of the last step
  /// (end_step), or a later evaluation — and that pair.
  double min_gap() const { return min_gap_; }
  std::pair<int, int> min_gap_pair() const { return min_gap_pair_; }
  /// Contacts registered at the last step boundary.
  const std::unordered_map<std::uint64_t, Contact>& contacts() const { return contacts_; }
  /// The registered contacts sorted by (i, j), with gap, normal and ΔU_t evaluated at
  /// (strain, x) from the most recent solve (call velocities() at that state first).
  std::vector<Contact> contact_list(double strain, const double* x) const;
  const ModelCounters& counters() const { return counters_; }
  const ModelTimes& times() const { return times_; }

  /// a_α + a_β: the distance at which the surfaces touch (h = 0).
  double contact_distance(int i, int j) const {
    return radii_.empty() ? 2.0 : radii_[static_cast<std::size_t>(i)] + radii_[static_cast<std::size_t>(j)];
  }
  /// The pair's radii (both 1 for the monodisperse model).
  physics::PairRadii pair_radii(int i, int j) const {
    if (radii_.empty()) return {};
    return {radii_[static_cast<std::size_t>(i)], radii_[static_cast<std::size_t>(j)]};
  }
  /// The contact law of pair (i, j): ContactLaw::for_radii of the pair's radii (§12), or the
  /// model's law itself for equal spheres.
  physics::ContactLaw contact_law(int i, int j) const {
    if (radii_.empty()) return parameters_.contact;
    return parameters_.contact.for_radii(radii_[static_cast<std::size_t>(i)], radii_[static_cast<std::size_t>(j)]);
  }

 private:
  struct PairGeometry {
    Vec3 separation;  // minimum image r_β − r_α
    double distance;
    double gap;
    /// The unit normal α → β. Computed where it is used, not with the gap: most listed pairs
    /// lie beyond lubrication and contact, and need their gap alone.
    Vec3 normal() const { return separation / distance; }
  };
  /// Inline: the assembly and every step-boundary pass call it once per listed pair. The
  /// difference is taken coordinate by coordinate, not as position_of(x, j) − position_of(x, i):
  /// the same bits, but GCC 12 compiles the Vec3 difference into slower code (a whole run
  /// 1.047× slower).
  /// `strain` is the accumulated strain t; the images sit at the Lees–Edwards strain γ(t).
  PairGeometry pair_geometry(int i, int j, const double* x, double strain) const {
    const Vec3 d = box_.minimum_image(
        Vec3(x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]),
        shear_.image_strain(strain));
    const double distance = d.norm();
    return {d, distance, distance - contact_distance(i, j)};
  }
  /// Gap, normal, |F_n| and ΔU_t of contact c at (strain, x) from the latest solve.
  void update_kinematics(Contact& c, double strain, const double* x) const;
  void ensure_neighbour_list(double strain, const double* x);
  /// The matrix pattern and A's numbering, from the neighbour list.
  void set_resistance_pattern();
  /// What one thread's share of the assembly found: the smallest gap (first pair in list
  /// order on ties), the first coincident pair, and the lubrication gaps floored.
  struct PairScan {
    double smallest_gap = std::numeric_limits<double>::infinity();
    std::size_t smallest_pair = ~std::size_t{0};
    std::size_t coincident = ~std::size_t{0};
    std::int64_t floored = 0;
    void see(std::size_t k, double gap);  // pair k's gap: smallest, or coincident
    void take_if_smaller(std::size_t k, double gap) {
      if (gap < smallest_gap || (gap == smallest_gap && k < smallest_pair)) {
        smallest_gap = gap;
        smallest_pair = k;
      }
    }
    void merge(const PairScan& o) {
      take_if_smaller(o.smallest_pair, o.smallest_gap);
      coincident = std::min(coincident, o.coincident);
      floored += o.floored;
    }
  };
  /// Evaluate what pair k = (α, β) adds to A and the right-hand side at (strain, x)
  /// (docs/model.md §2–4, §12) and hand it to `sink`: lubrication(blocks, strain forces, gap
  /// evaluated at (h, or ξ for unequal spheres), floored), normal_force(Hertz force on α),
  /// spring_force(friction on α, torque on α, torque on β). Returns the gap (−∞: coincident,
  /// and nothing was handed on).
  /// What the stress needs of a listed pair, kept by the assembly (particle_stress reads it).
  struct PairStressTerms {
    Vec3 normal = Vec3::Zero();
    double distance = 0.0;
    double lubrication_gap = 0.0;  // max(h, floor); of ξ for unequal spheres (§12)
    double log_gap = 0.0;          // ln(1/that) (equal spheres)
    double hertz = 0.0;            // |F_n|, 0 out of contact
    bool lubricated = false;
  };
  /// `record`: where to keep the pair's stress terms (null when another visit keeps them).
  template <class Sink>
  double visit_pair_terms(std::size_t k, double strain, const double* x, Sink& sink,
                          PairStressTerms* record = nullptr) const;
  /// The full layout's assembly, shared over the threads by runs of A's rows (assemble()).
  void assemble_by_slabs(double strain, const double* x, PairScan& total);
  /// The run [first, last) of A's rows that thread `thread` of a team of `team` takes in the
  /// assembly and in the step-boundary contact loops: the same runs, so that each thread
  /// writes the contacts its assembly reads.
  std::pair<int, int> rows_of_thread(int thread, int team) const;
  void evaluate(double strain, const double* x, double* dxdt);
  /// Add every listed pair with h ≤ 2ε that is not yet a contact, with ξ = 0. Returns how many.
  int register_new_contacts(double strain, const double* x);
  /// min_gap_ and its pair at (strain, x), over the listed pairs.
  void record_min_gap(double strain, const double* x);
  /// Add contacts with ξ = 0 for these listed pairs (sorted here, added in list order).
  int add_contacts(std::vector<std::size_t>& listed);
  /// The spring update of docs/model.md §4 steps 2–4 for contact c at the step's end (geometry g).
  void update_spring(Contact& c, const PairGeometry& g, double dstrain) const;
  /// contact_of_pair_ for the current list and map (a no-op when it is up to date).
  void refresh_contact_index();
  /// Every contact has a listed pair in the (fresh) index; false after set_contact_spring for
  /// an unlisted pair, when the step-boundary loops fall back to the map.
  bool all_contacts_indexed() const { return indexed_contacts_ == contacts_.size(); }
  /// body(k, thread) for every listed pair k: with the full layout by runs of A's rows over
  /// the threads, as the assembly shares its pairs; in list order on this thread otherwise.
  template <class Body>
  void for_each_pair_by_rows(Body body);
  /// Give every listed pair an event slot (at step boundaries only).
  void sync_event_slots();
  int events_per_slot() const;

  geometry::ShearBox box_;
  geometry::ShearSegment shear_;
  Mat3 strain_rate_ = shear_.strain_rate();  // E∞ of shear_, once rather than per pair
  int particles_;
  ModelParameters parameters_;
  std::vector<double> radii_;  // by particle; empty: the monodisperse model
  double radius_cubes_ = 0.0;  // Σ a³ (the Einstein stress): N for unit spheres
  physics::GapGuard gap_guard_;
  geometry::NeighbourList neighbours_;
  mobility::ResistanceMatrix resistance_;
  std::unique_ptr<mobility::MobilitySolver> solver_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd solution_;
  // The solution before solution_ and the strains both were solved at (NaN: none), for the
  // extrapolated first guess of the iterative solve (solve_mobility).
  Eigen::VectorXd earlier_solution_, scratch_solution_;
  Eigen::VectorXd solve_solution_;  // the first guess, then the solution, in A's numbering
  double solution_strain_ = std::numeric_limits<double>::quiet_NaN();
  double earlier_strain_ = std::numeric_limits<double>::quiet_NaN();
  std::unordered_map<std::uint64_t, Contact> contacts_;
  // Each listed pair's contact (by index into neighbours_.pairs()), or null: pointers to the
  // map's nodes, which stay put until erased. Made afresh after a rebuild of the list or a
  // change of the map elsewhere (contact_index_stale_), kept in step by end_step; the
  // assembly and the step-boundary loops read the springs through it (contact_bookkeeping.cpp).
  std::vector<Contact*> contact_of_pair_;
  std::size_t indexed_contacts_ = 0;  // non-null entries; fewer than contacts_: some unlisted
  std::int64_t contact_index_build_ = -1;
  bool contact_index_stale_ = true;
  std::vector<std::vector<std::size_t>> found_by_thread_;  // losses and onsets, per thread
  std::vector<std::pair<double, std::size_t>> smallest_by_thread_;  // end_step: (gap, listed pair)
  StressComponents step_stress_;
  mutable std::vector<PairStressTerms> stress_terms_;  // by listed pair, from the last assembly
  double min_gap_ = 0.0;
  std::pair<int, int> min_gap_pair_{-1, -1};
  std::unique_ptr<mobility::MobilitySolver> fallback_solver_;  // CHOLMOD when CG fails
  ModelCounters counters_;
  ModelTimes times_;
  static constexpr std::uint64_t kFreeSlot = ~std::uint64_t{0};
  std::vector<std::uint64_t> slot_pair_;                 // pair key per slot, or kFreeSlot
  std::unordered_map<std::uint64_t, int> slot_of_pair_;
  std::int64_t slots_synced_for_build_ = -1;
  std::size_t published_slots_ = 0;  // slots the integrator knows about
  bool layout_changed_ = false;
  // The lubrication switch at h_c (cutoff_switch.cpp). Once an integrator takes the cutoff
  // among its events, each pair's lubrication is on or off as at the last accepted step end
  // (or as the located crossing made it), not by the gap of each trial state.
  bool cutoff_switched_at_steps_ = false;
  bool switches_valid_ = false;  // false: set from the gaps at the next step
  // On or off, by pair key, for the pairs listed at the last step end. A pair listed since
  // (a long step, the list rebuilt at one of its trial states) goes by its gap until the next.
  std::unordered_map<std::uint64_t, bool> lubrication_switch_;
  /// Whether pair (i, j) at scaled gap ξ is lubricated: by the gap, or by its switch once the
  /// crossings are located. Inline: the assembly asks it of every listed pair at every solve.
  bool lubrication_on(int i, int j, double scaled_gap) const {
    return cutoff_switched_at_steps_ ? switched_lubrication_on(i, j, scaled_gap) : inside_lubrication_cutoff(scaled_gap);
  }
  bool inside_lubrication_cutoff(double scaled_gap) const { return scaled_gap <= parameters_.lubrication_cutoff; }
  bool switched_lubrication_on(int i, int j, double scaled_gap) const;
  void set_lubrication_switches(double strain, const double* x);
  void switch_at_located_crossings(std::span<const int> found);
};

}  // namespace lubdyn::model
