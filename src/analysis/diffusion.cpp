#include "lubdyn/analysis/diffusion.hpp"

#include <cmath>
#include <stdexcept>

namespace lubdyn::analysis {

MsdCurve mean_squared_displacement(const CoordinateSeries& s, double dt) {
  const std::size_t frames = s.frames(), n = static_cast<std::size_t>(s.particles);
  MsdCurve c;
  for (std::size_t k = 1; k <= frames / 2; ++k) {
    double sum = 0.0;
    for (std::size_t t = 0; t + k < frames; ++t) {
      const double* a = &s.values[t * n];
      const double* b = &s.values[(t + k) * n];
      for (std::size_t i = 0; i < n; ++i) {
        const double d = b[i] - a[i];
        sum += d * d;
      }
    }
    c.lag.push_back(static_cast<double>(k) * dt);
    c.msd.push_back(sum / (static_cast<double>(frames - k) * n));
  }
  return c;
}

DiffusivityFit fit_diffusivity(const MsdCurve& c) {
  if (c.lag.size() < 4) throw std::invalid_argument("diffusivity fit: fewer than 4 lags (trajectory too short)");
  DiffusivityFit fit;
  fit.lag_max = 0.5 * c.lag.back();  // lags go to half the trajectory: τ_max = T/4
  std::size_t last = 0;
  while (last + 1 < c.lag.size() && c.lag[last + 1] <= fit.lag_max) ++last;
  // Local slope d ln MSD / d ln τ over a factor of ~2 in lag (neighbouring lags would amplify
  // the noise of the long-lag MSD).
  auto slope = [&](std::size_t k) {
    return std::log(c.msd[2 * k + 1] / c.msd[k]) / std::log(c.lag[2 * k + 1] / c.lag[k]);
  };
  const std::size_t checks = (last >= 1) ? (last - 1) / 2 + 1 : 0;  // k with 2k + 1 ≤ last
  std::size_t start = last;
  for (std::size_t k = 0; k < checks; ++k) {
    bool settled = true;
    for (std::size_t m = k; m < checks && settled; ++m) {
      const double s = slope(m);
      settled = std::isfinite(s) && s >= 0.85 && s <= 1.15;
    }
    if (settled) {
      start = k;
      break;
    }
  }
  fit.diffusive = start < last;
  if (!fit.diffusive) start = last / 2;
  fit.gamma0 = c.lag[start];
  double num = 0.0, den = 0.0;
  for (std::size_t k = start; k <= last; ++k) {
    const double x = c.lag[k] - fit.gamma0, y = c.msd[k] - c.msd[start];
    num += x * y;
    den += x * x;
  }
  fit.diffusivity = den > 0 ? num / (2.0 * den) : 0.0;
  return fit;
}

MsdCurve autocorrelation(const CoordinateSeries& s, double dt) {
  const std::size_t frames = s.frames(), n = static_cast<std::size_t>(s.particles);
  MsdCurve c;
  double zero = 0.0;
  for (std::size_t k = 0; k <= frames / 2; ++k) {
    double sum = 0.0;
    for (std::size_t t = 0; t + k < frames; ++t)
      for (std::size_t i = 0; i < n; ++i) sum += s.values[t * n + i] * s.values[(t + k) * n + i];
    const double mean = sum / (static_cast<double>(frames - k) * n);
    if (k == 0) zero = mean;
    c.lag.push_back(static_cast<double>(k) * dt);
    c.msd.push_back(zero > 0 ? mean / zero : 0.0);
  }
  return c;
}

MeanAndError mean_and_standard_error(const std::vector<double>& v) {
  MeanAndError r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x / static_cast<double>(v.size());
  if (v.size() >= 2) {
    double var = 0.0;
    for (double x : v) var += (x - r.mean) * (x - r.mean) / static_cast<double>(v.size() - 1);
    r.stderr_ = std::sqrt(var / static_cast<double>(v.size()));
  }
  return r;
}

}  // namespace lubdyn::analysis
