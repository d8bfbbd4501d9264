#pragma once
// An independent calculation of a two-sphere collision in the shear plane, written from the
// closed forms of docs/model.md §9 (identities 5, 6, 7) instead of the 12×12 resistance matrix,
// the sparse solver and the AB4 code that `lubdyn pair` uses. The relative position r =
// r_β − r_α = d n obeys
//   dr/dγ = (y, 0) + 2s n + 2u t,   t = ẑ × n,
//   s = (2h_l F_c − e)/(1 + 2h_l),  u = −(4Lg + 12F_t)/(12 + 7L)      (inside h ≤ h_c),
// with e = n·E∞·n, g = t·E∞·n, h_l = max(h, h_floor), L = ln(1/h_l), F_c the Hertz force and
// F_t = k_t ξ the spring force; the spin is Ω_z = −½ + (3Lg + 9F_t)/(12 + 7L), and the sliding
// speed ΔU_t·t = 2u − y n_y + 1 − 2(Ω_z + ½). Outside h_c every disturbance vanishes.
// The spring follows the same step-boundary rule (docs/model.md §4), which in the plane is a
// scalar along t: ξ ← clamp(ξ + ΔU_t Δγ, ±μF_n/k_t). Integration: classical RK4.
#include <algorithm>
#include <cmath>

namespace lubdyn::validation {

struct IndependentPairParameters {
  double roughness = 2e-3, friction = 0.0, delta_over_roughness = 0.05, m = 2.0 / 7.0;
  double cutoff = 0.5, gap_floor = 1e-6;
};

struct IndependentPairResult {
  double y_final = 0, h_min = 1e300, onset = -1, loss = -1, theta_loss_deg = -1, strain = 0;
};

inline double pair_theta_deg(double x, double y) {
  return std::acos(std::clamp(-x / std::hypot(x, y), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

/// Classical RK4 of r = (x, y) from (x0, y0) until x ≥ −x0, with the spring held over each
/// step and updated at its end from the start-of-step sliding speed and normal force.
/// `Pair` gives rates(x, y, spring) → {dx, dy, sliding, normal_force}, gap(x, y),
/// contact_gap() and spring_cap(normal_force).
template <class Pair>
IndependentPairResult integrate_pair_rk4(const Pair& pair, double x0, double y0, double dt,
                                         double max_strain) {
  IndependentPairResult r;
  double x = x0, y = y0, spring = 0.0, t = 0.0;
  bool in_contact = false;
  const double gap_c = pair.contact_gap();
  double h_prev = pair.gap(x, y), theta_prev = pair_theta_deg(x, y);
  while (x < -x0 && t < max_strain) {
    const auto k1 = pair.rates(x, y, spring);
    const auto k2 = pair.rates(x + 0.5 * dt * k1.dx, y + 0.5 * dt * k1.dy, spring);
    const auto k3 = pair.rates(x + 0.5 * dt * k2.dx, y + 0.5 * dt * k2.dy, spring);
    const auto k4 = pair.rates(x + dt * k3.dx, y + dt * k3.dy, spring);
    x += dt / 6 * (k1.dx + 2 * k2.dx + 2 * k3.dx + k4.dx);
    y += dt / 6 * (k1.dy + 2 * k2.dy + 2 * k3.dy + k4.dy);
    t += dt;
    // Spring: start-of-step sliding and normal force; onset ξ = 0; loss forgets it.
    const double h = pair.gap(x, y);
    if (in_contact) {
      const double cap = pair.spring_cap(k1.normal_force);
      spring = std::clamp(spring + k1.sliding * dt, -cap, cap);
    }
    const bool now = h <= gap_c;
    if (now && !in_contact) {
      spring = 0.0;
      if (r.onset < 0) r.onset = t - dt + dt * (gap_c - h_prev) / (h - h_prev);
    }
    if (!now && in_contact) {
      spring = 0.0;
      r.loss = t - dt + dt * (gap_c - h_prev) / (h - h_prev);
      const double th = pair_theta_deg(x, y);
      r.theta_loss_deg = theta_prev + (th - theta_prev) * (gap_c - h_prev) / (h - h_prev);
    }
    in_contact = now;
    r.h_min = std::min(r.h_min, h);
    h_prev = h;
    theta_prev = pair_theta_deg(x, y);
  }
  r.y_final = y;
  r.strain = t;
  return r;
}

class IndependentPair {
 public:
  explicit IndependentPair(IndependentPairParameters p) : p_(p) {
    const double delta = p.delta_over_roughness * p.roughness;
    kn_ = std::pow(2 * delta, -1.5);
    kt_ = p.m * kn_ * std::sqrt(2 * delta);
  }

  struct Rates {
    double dx, dy, sliding, normal_force;
  };

  Rates rates(double x, double y, double spring) const {
    const double d = std::hypot(x, y), h = d - 2.0;
    const double nx = x / d, ny = y / d;
    if (h > p_.cutoff) return {y, 0.0, 1.0 - y * ny, 0.0};
    const double hl = std::max(h, p_.gap_floor), l = std::log(1.0 / hl);
    const double e = nx * ny, g = 0.5 * (nx * nx - ny * ny);
    const bool contact = h <= 2 * p_.roughness;
    const double fc = contact ? kn_ * std::pow(2 * p_.roughness - h, 1.5) : 0.0;
    const double ft = contact ? kt_ * spring : 0.0;
    const double s = (2 * hl * fc - e) / (1 + 2 * hl);
    const double u = -(4 * l * g + 12 * ft) / (12 + 7 * l);
    const double w = (3 * l * g + 9 * ft) / (12 + 7 * l);
    const double tx = -ny, ty = nx;
    return {y + 2 * s * nx + 2 * u * tx, 2 * s * ny + 2 * u * ty, 2 * u - y * ny + 1 - 2 * w, fc};
  }

  double contact_gap() const { return 2 * p_.roughness; }
  double gap(double x, double y) const { return std::hypot(x, y) - 2.0; }
  double spring_cap(double normal_force) const { return p_.friction * normal_force / kt_; }

  /// Run from r = (x0, y0) until x ≥ −x0 (β passed α by the same distance).
  IndependentPairResult run(double x0, double y0, double dt, double max_strain = 200) const {
    return integrate_pair_rk4(*this, x0, y0, dt, max_strain);
  }

 private:
  IndependentPairParameters p_;
  double kn_, kt_;
};

}  // namespace lubdyn::validation
