#include "lubdyn/integrators/cvode_adams.hpp"

#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace lubdyn::integrators {

// C callbacks: never let a C++ exception cross CVODE; keep it and report failure instead.
struct CvodeCallbacks {
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<CvodeAdams*>(data);
    try {
      self->model_->velocities(t, N_VGetArrayPointer_Serial(y), N_VGetArrayPointer_Serial(ydot));
      return 0;
    } catch (...) {
      self->callback_error_ = std::current_exception();
      return -1;  // unrecoverable
    }
  }
  static int roots(realtype t, N_Vector y, realtype* g, void* data) {
    auto* self = static_cast<CvodeAdams*>(data);
    try {
      self->model_->event_functions(t, N_VGetArrayPointer_Serial(y), g);
      return 0;
    } catch (...) {
      self->callback_error_ = std::current_exception();
      return -1;
    }
  }
};

CvodeAdams::CvodeAdams(DynamicsModel& model, const StateVector& initial, double initial_strain,
                       const CvodeOptions& options, const SundialsContext& context)
    : model_(&model), options_(options), velocities_(initial.size(), context) {
  memory_ = CVodeCreate(CV_ADAMS, context.get());
  if (!memory_) throw std::runtime_error("CVodeCreate failed");
  check(CVodeInit(memory_, CvodeCallbacks::rhs, initial_strain, initial.get()), "CVodeInit");
  check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
  // rtol and atol as their names say: weights 1/(rtol |y_i| + atol). Positions are unwrapped,
  // so |x| grows with strain and the x tolerance loosens with it (configs/README.md).
  check(CVodeSStolerances(memory_, options.rtol, options.atol), "CVodeSStolerances");
  nonlinear_solver_ = SUNNonlinSol_FixedPoint(initial.get(), 0, context.get());
  if (!nonlinear_solver_) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
  check(CVodeSetNonlinearSolver(memory_, nonlinear_solver_), "CVodeSetNonlinearSolver");
  check(CVodeSetMaxOrd(memory_, options.max_order), "CVodeSetMaxOrd");
  if (options.max_step > 0.0) check(CVodeSetMaxStep(memory_, options.max_step), "CVodeSetMaxStep");
  check(CVodeSetMaxNumSteps(memory_, 100000), "CVodeSetMaxNumSteps");
  set_root_functions();
}

CvodeAdams::~CvodeAdams() {
  CVodeFree(&memory_);
  if (nonlinear_solver_) SUNNonlinSolFree(nonlinear_solver_);  // after CVodeFree (docs/building.md)
}

void CvodeAdams::check(int flag, const char* what) const {
  if (flag >= 0) return;
  if (callback_error_) std::rethrow_exception(callback_error_);
  throw std::runtime_error(std::string("CVODE: ") + what + " failed: " + CVodeGetReturnFlagName(flag));
}

void CvodeAdams::set_root_functions() {
  root_count_ = model_->event_count();
  roots_found_.assign(static_cast<std::size_t>(root_count_), 0);
  check(CVodeRootInit(memory_, root_count_, root_count_ > 0 ? CvodeCallbacks::roots : nullptr),
        "CVodeRootInit");
  if (root_count_ > 0) check(CVodeSetNoInactiveRootWarn(memory_), "CVodeSetNoInactiveRootWarn");
}

void CvodeAdams::harvest_counters() {
  long steps = 0, rhs = 0, etf = 0, ncf = 0, ge = 0;
  check(CVodeGetNumSteps(memory_, &steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(memory_, &rhs), "CVodeGetNumRhsEvals");
  check(CVodeGetNumErrTestFails(memory_, &etf), "CVodeGetNumErrTestFails");
  check(CVodeGetNumNonlinSolvConvFails(memory_, &ncf), "CVodeGetNumNonlinSolvConvFails");
  check(CVodeGetNumGEvals(memory_, &ge), "CVodeGetNumGEvals");
  since_init_.steps = steps;
  since_init_.rhs_evaluations = rhs;
  since_init_.error_test_failures = etf;
  since_init_.convergence_failures = ncf;
  since_init_.root_evaluations = ge;
}

void CvodeAdams::reinitialize(double strain, const StateVector& state) {
  // CVodeReInit zeroes CVODE's counters: bank them first (docs/building.md).
  harvest_counters();
  totals_.steps += since_init_.steps;
  totals_.rhs_evaluations += since_init_.rhs_evaluations;
  totals_.error_test_failures += since_init_.error_test_failures;
  totals_.convergence_failures += since_init_.convergence_failures;
  totals_.root_evaluations += since_init_.root_evaluations;
  since_init_ = {};
  check(CVodeReInit(memory_, strain, state.get()), "CVodeReInit");
  ++totals_.reinitializations;
}

double CvodeAdams::step(DynamicsModel& model, double strain, StateVector& state, double target) {
  model_ = &model;
  if (!(target > strain)) throw std::logic_error("CVODE: target strain must lie ahead");
  model.begin_step(strain, state.data(), velocities_.data());
  ++totals_.step_start_evaluations;
  notify_step_start(strain, state.data(), velocities_.data());

  check(CVodeSetStopTime(memory_, target), "CVodeSetStopTime");
  realtype reached = strain;
  const int flag = CVode(memory_, target, state.get(), &reached, CV_ONE_STEP);
  check(flag, "CVode");
  model.end_step(strain, reached, state.data());

  bool restart = false;
  if (flag == CV_ROOT_RETURN) {
    ++totals_.events;
    check(CVodeGetRootInfo(memory_, roots_found_.data()), "CVodeGetRootInfo");
    restart = model.handle_events(reached, state.data(), roots_found_);
  }
  if (model.event_layout_changed()) {
    set_root_functions();
    restart = true;  // a new root count needs a re-initialisation (docs/building.md: spurious roots)
  }
  if (restart) reinitialize(reached, state);
  return reached;
}

CvodeStats CvodeAdams::cvode_stats() const {
  const_cast<CvodeAdams*>(this)->harvest_counters();
  CvodeStats s = totals_;
  s.steps += since_init_.steps;
  s.rhs_evaluations += since_init_.rhs_evaluations;
  s.error_test_failures += since_init_.error_test_failures;
  s.convergence_failures += since_init_.convergence_failures;
  s.root_evaluations += since_init_.root_evaluations;
  return s;
}

IntegratorSnapshot CvodeAdams::snapshot() const {
  const CvodeStats s = cvode_stats();
  return {name(), {}, {}, {s.steps, s.rhs_evaluations, s.step_start_evaluations, s.error_test_failures,
                           s.convergence_failures, s.root_evaluations, s.events, s.reinitializations}};
}

void CvodeAdams::restore(const IntegratorSnapshot& s) {
  if (s.kind != name() || s.integers.size() != 8)
    throw std::invalid_argument("CVODE: checkpoint was not written by CVODE");
  totals_ = {s.integers[0], s.integers[1], s.integers[2], s.integers[3],
             s.integers[4], s.integers[5], s.integers[6], s.integers[7]};
  since_init_ = {};
}

IntegratorStats CvodeAdams::stats() const {
  const CvodeStats s = cvode_stats();
  return {s.steps, s.rhs_evaluations + s.step_start_evaluations};
}

double CvodeAdams::last_step_size() const {
  realtype h = 0;
  check(CVodeGetLastStep(memory_, &h), "CVodeGetLastStep");
  return h;
}

int CvodeAdams::last_order() const {
  int q = 0;
  check(CVodeGetLastOrder(memory_, &q), "CVodeGetLastOrder");
  return q;
}

void CvodeAdams::error_weights(StateVector& weights) const {
  check(CVodeGetErrWeights(memory_, weights.get()), "CVodeGetErrWeights");
}

}  // namespace lubdyn::integrators
