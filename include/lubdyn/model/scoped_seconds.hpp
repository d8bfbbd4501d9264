#pragma once
// Adds the wall seconds of a scope to a total: the model's parts (ModelTimes) and the run
// driver's output, for summary.json's time_breakdown. A steady_clock read costs ~25 ns here
// (vDSO); a step makes about ten.
#include <chrono>

namespace lubdyn::model {

class ScopedSeconds {
 public:
  explicit ScopedSeconds(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedSeconds() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedSeconds(const ScopedSeconds&) = delete;
  ScopedSeconds& operator=(const ScopedSeconds&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lubdyn::model
