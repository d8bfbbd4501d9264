#include "lubdyn/simulation/progress.hpp"

#include <cstdio>

namespace lubdyn::simulation {

ProgressReporter::ProgressReporter(bool quiet, double total_strain, double interval_seconds)
    : quiet_(quiet),
      total_(total_strain),
      interval_(interval_seconds),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressReporter::update(double done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  print(done, detail);
}

void ProgressReporter::finish(double done, const std::string& detail) {
  if (!quiet_) print(done, detail);
}

void ProgressReporter::print(double done, const std::string& detail) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double left = rate > 0.0 ? (total_ - done) / rate : 0.0;
  std::fprintf(stderr, "lubdyn: strain %.4g / %.4g (%.1f%%)  %.3g strain/s  ETA %.0f s  %s\n", done,
               total_, total_ > 0 ? 100.0 * done / total_ : 100.0, rate, left, detail.c_str());
}

}  // namespace lubdyn::simulation
