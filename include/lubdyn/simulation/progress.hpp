#pragma once
// Progress on stderr: on a terminal a live bar redrawn in place (strain, strain/s, ETA,
// phase, contacts per particle); otherwise a plain log line every 30 s. Quiet: nothing.
#include <chrono>
#include <string>

namespace lubdyn::simulation {

class ProgressReporter {
 public:
  /// `total`: strain the run will cover (0 if unknown); `done_before`: strain already
  /// covered by earlier segments of a resumed run (excluded from the rate).
  ProgressReporter(bool quiet, double total, double done_before = 0.0);
  void update(double done, const std::string& detail);
  /// The total became known (auto warm-up ended).
  void set_total(double total) { total_ = total; }
  void finish(double done, const std::string& detail);

 private:
  void print(double done, const std::string& detail, bool final);
  bool quiet_, terminal_;
  double total_, done_before_, interval_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace lubdyn::simulation
