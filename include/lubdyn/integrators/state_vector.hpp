#pragma once
// RAII owner of a SUNDIALS context and serial N_Vectors: the particle state lives in an
// N_Vector so the fixed-step and the adaptive (CVODE) integrators share one representation.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstddef>
#include <span>
#include <stdexcept>

namespace lubdyn::integrators {

class SundialsContext {
 public:
  SundialsContext() {
    if (SUNContext_Create(nullptr, &context_) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~SundialsContext() { SUNContext_Free(&context_); }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

class StateVector {
 public:
  StateVector(std::size_t size, const SundialsContext& context)
      : vector_(N_VNew_Serial(static_cast<sunindextype>(size), context.get())) {
    if (!vector_) throw std::runtime_error("N_VNew_Serial failed");
    N_VConst(0.0, vector_);
  }
  ~StateVector() {
    if (vector_) N_VDestroy(vector_);
  }
  StateVector(const StateVector&) = delete;
  StateVector& operator=(const StateVector&) = delete;
  StateVector(StateVector&& other) noexcept : vector_(other.vector_) { other.vector_ = nullptr; }
  StateVector& operator=(StateVector&& other) noexcept {
    std::swap(vector_, other.vector_);
    return *this;
  }

  N_Vector get() const { return vector_; }
  std::size_t size() const { return static_cast<std::size_t>(N_VGetLength_Serial(vector_)); }
  double* data() { return N_VGetArrayPointer_Serial(vector_); }
  const double* data() const { return N_VGetArrayPointer_Serial(vector_); }
  std::span<double> span() { return {data(), size()}; }
  std::span<const double> span() const { return {data(), size()}; }

 private:
  N_Vector vector_;
};

}  // namespace lubdyn::integrators
