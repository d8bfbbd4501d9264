#include "lubdyn/simulation/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace lubdyn::simulation {

ProgressReporter::ProgressReporter(bool quiet, double total, double done_before)
    : quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) == 1),
      total_(total),
      done_before_(done_before),
      interval_(terminal_ ? 0.5 : 30.0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressReporter::update(double done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  print(done, detail, false);
}

void ProgressReporter::finish(double done, const std::string& detail) {
  if (!quiet_) print(done, detail, true);
}

void ProgressReporter::print(double done, const std::string& detail, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? (done - done_before_) / elapsed : 0.0;
  const double left = rate > 0.0 && total_ > done ? (total_ - done) / rate : 0.0;
  const double fraction = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 0.0;
  if (total_ <= 0.0) {  // auto warm-up: the length is not known yet
    std::fprintf(stderr, terminal_ ? "\rstrain %.4g  %.3g strain/s  %s   %s" : "lubdyn: strain %.4g  %.3g strain/s  %s%s\n",
                 done, rate, detail.c_str(), terminal_ && final ? "\n" : "");
  } else if (terminal_) {
    constexpr int kWidth = 28;
    char bar[kWidth + 1];
    const int filled = static_cast<int>(fraction * kWidth);
    for (int k = 0; k < kWidth; ++k) bar[k] = k < filled ? '#' : '-';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] strain %.4g/%.4g  %.3g strain/s  ETA %.0f s  %s   %s", bar, done, total_, rate,
                 left, detail.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(stderr, "lubdyn: strain %.4g / %.4g (%.1f%%)  %.3g strain/s  ETA %.0f s  %s\n", done, total_,
                 100.0 * fraction, rate, left, detail.c_str());
  }
  std::fflush(stderr);
}

}  // namespace lubdyn::simulation
