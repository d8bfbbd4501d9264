#pragma once
// Mean-squared displacement and the diffusivity fit of the paper's eq. 4.1.
//
// MSD(τ) = ⟨[y_α(t + τ) − y_α(t)]²⟩ averaged over particles α and over every frame t as a
// time origin, for lags τ = kΔ (Δ the frame spacing) up to half the trajectory.
// Fit (eq. 4.1): MSD(τ) − MSD(γ₀) = 2D(τ − γ₀) by least squares over γ₀ ≤ τ ≤ τ_max, with
//   γ₀ = the smallest lag from which the local slope d ln MSD / d ln τ stays within 0.85–1.15
//        (ballistic or caged motion has ended), and
//   τ_max = a quarter of the trajectory (beyond it few independent origins remain).
// If the slope never settles before τ_max, γ₀ = τ_max / 2 and `diffusive` is false.
#include <optional>
#include <vector>

namespace lubdyn::analysis {

/// Positions of one coordinate for every frame: frames × N, row-major.
struct CoordinateSeries {
  int particles = 0;
  std::vector<double> values;
  std::size_t frames() const { return particles ? values.size() / particles : 0; }
};

struct MsdCurve {
  std::vector<double> lag;
  std::vector<double> msd;
};

/// Requires uniformly spaced frames (spacing `dt`); lags 1 … frames/2.
MsdCurve mean_squared_displacement(const CoordinateSeries& series, double dt);

struct DiffusivityFit {
  double diffusivity = 0.0;
  double gamma0 = 0.0;
  double lag_max = 0.0;
  bool diffusive = false;
};

DiffusivityFit fit_diffusivity(const MsdCurve& curve);

/// Normalised autocorrelation C(τ) = ⟨u(t)u(t+τ)⟩ / ⟨u²⟩ over particles and time origins,
/// lags 0 … frames/2.
MsdCurve autocorrelation(const CoordinateSeries& series, double dt);

/// Mean and standard error (sample standard deviation / √n) of per-run values; the error is
/// absent for fewer than two values.
struct MeanAndError {
  double mean = 0.0;
  std::optional<double> stderr_;
};
MeanAndError mean_and_standard_error(const std::vector<double>& values);

}  // namespace lubdyn::analysis
