#pragma once
// The one interface through which integrators see the physical model.
//
// The state is a flat array (a SUNDIALS serial N_Vector's data): here the unwrapped particle
// positions, 3 per particle. Strain plays the role of time (docs/model.md §1).
#include <cstddef>
#include <span>

namespace lubdyn::integrators {

class DynamicsModel {
 public:
  virtual ~DynamicsModel() = default;

  virtual std::size_t state_size() const = 0;

  /// dx/dγ at (strain, x) — one mobility solve. Friction springs are held fixed.
  virtual void velocities(double strain, const double* x, double* dxdt) = 0;

  /// Same as velocities() at the accepted state that starts a step. The model keeps what the
  /// spring update of end_step() needs from this evaluation (ΔU_t, |F_n|: docs/model.md §4 2–3).
  virtual void begin_step(double strain, const double* x, double* dxdt) = 0;

  /// The step from strain_old to strain_new has been accepted with state x_new: update the
  /// friction springs with Δγ = strain_new − strain_old and register contact onset and loss.
  virtual void end_step(double strain_old, double strain_new, const double* x_new) = 0;

  // --- Events, for integrators that locate them (CVODE root finding). ---------------------
  /// Number of event functions; calling it makes the current layout the one in use. It stays
  /// valid until event_layout_changed() returns true. A model may then leave switches of its
  /// right-hand side (the lubrication cutoff) to handle_events, so that it is smooth in a step.
  virtual int event_count() { return 0; }
  /// Event functions at (strain, x): a sign change marks an event (e.g. h − 2ε of a pair).
  virtual void event_functions(double /*strain*/, const double* /*x*/, double* /*g*/) {}
  /// True when the layout grew since the last event_count() call (then call it again).
  virtual bool event_layout_changed() { return false; }
  /// The integrator stopped at events `found` (CVODE's rootsfound: +1 rising, −1 falling, 0
  /// none) after end_step() at that strain. Returns true if the right-hand side jumps there,
  /// so that the integrator must re-initialise its history.
  virtual bool handle_events(double /*strain*/, const double* /*x*/, std::span<const int> /*found*/) {
    return false;
  }
};

}  // namespace lubdyn::integrators
