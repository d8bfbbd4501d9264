#pragma once
// Plain progress lines on stderr: strain, rate and estimated time left, at most every few
// seconds.
#include <chrono>
#include <string>

namespace lubdyn::simulation {

class ProgressReporter {
 public:
  ProgressReporter(bool quiet, double total_strain, double interval_seconds = 5.0);
  /// `done`: strain covered so far out of the total; `detail`: extra text for the line.
  void update(double done, const std::string& detail);
  void finish(double done, const std::string& detail);

 private:
  void print(double done, const std::string& detail);
  bool quiet_;
  double total_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace lubdyn::simulation
