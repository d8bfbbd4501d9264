#pragma once
// An independent calculation of a collision of two unequal spheres (radii a_α, a_β) in the
// shear plane, for comparison with `lubdyn pair` with `pair.radii` (docs/model.md §12).
// It is written from §12's table of leading-order scalars directly in the pair's own frame
// (n, t = ẑ × n, ẑ), not through the 12×12 blocks, the sparse solver or AB4/CVODE: the six
// planar unknowns y = (Ũ_α·n, Ũ_α·t, Ũ_β·n, Ũ_β·t, Ω̃_α,z, Ω̃_β,z) solve the dense 6×6 system
//   (D + R) y = F_contact + F_strain,
// with, for spheres γ, δ (n-parts X^A, t-parts Y^A, spin-spin Y^C):
//   F_γ·t ← −Y^B_δγ Ω̃_δ,   T_γ,z ← −Y^B_γδ Ũ_δ·t        (B·U = Y^B U × n, U × n = −U·t ẑ),
//   strain force on γ:  (X^G_γγ + X^G_δγ) e n + 2 (Y^G_γγ + Y^G_δγ) g t,
//   strain torque on γ: 2 (Y^H_γγ + Y^H_δγ) g ẑ,            e = n·E∞·n, g = t·E∞·n.
// Contact: Hertz ∓F_n n with F_n = k_n √(2a*) (ε(a_α + a_β) − h)^{3/2}, friction ±k_t ξ t with
// torque a_γ k_t ξ ẑ on each sphere, k_t = m k_n √(2δ) √(2a*). At a_α = a_β = 1 this is the
// closed-form IndependentPair (a test checks that); the integration is the same RK4.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "independent_pair.hpp"

namespace lubdyn::validation {

struct IndependentUnequalPairParameters {
  double radius_alpha = 1.0, radius_beta = 1.0;
  double roughness = 2e-3, friction = 0.0, delta_over_roughness = 0.05, m = 2.0 / 7.0;
  double cutoff = 0.5, gap_floor = 1e-6;  // both on ξ = 2h/(a_α + a_β)
};

class IndependentUnequalPair {
 public:
  explicit IndependentUnequalPair(IndependentUnequalPairParameters p) : p_(p) {
    const double delta = p.delta_over_roughness * p.roughness;
    const double reduced = p.radius_alpha * p.radius_beta / (p.radius_alpha + p.radius_beta);
    kn_ = std::pow(2 * delta, -1.5) * std::sqrt(2 * reduced);
    kt_ = p.m * std::pow(2 * delta, -1.5) * std::sqrt(2 * delta) * std::sqrt(2 * reduced);
  }

  struct Rates {
    double dx, dy, sliding, normal_force;
  };

  /// The §12 scalars of row sphere a (partner b) at ξ: self (aa) and mutual (ab) values,
  /// unit factors included; `row_beta` flips B and G as §12 says for row β.
  struct RowScalars {
    double xa_self, xa_mutual, ya_self, ya_mutual, yb_self, yb_mutual, yc_self, yc_mutual;
    double xg_self, xg_mutual, yg_self, yg_mutual, yh_self, yh_mutual;
  };
  static RowScalars row_scalars(double a, double b, double xi, bool row_beta) {
    const double l = b / a, L = std::log(1.0 / xi), s = row_beta ? -1.0 : 1.0;
    const double p1 = 1 + l, p2 = p1 * p1, p3 = p2 * p1;
    const double ya = a * 4 * l * (2 + l + 2 * l * l) / (15 * p3) * L;
    const double yb = (2.0 / 3.0) * a * a * l * (4 + l) / (5 * p2) * L;
    const double xg = (2.0 / 3.0) * a * a * 3 * l * l / (p3 * xi);
    const double yg = (2.0 / 3.0) * a * a * l * (4 - l + 7 * l * l) / (10 * p3) * L;
    const double xa = a * 2 * l * l / (p3 * xi);
    return {xa, -xa, ya, -ya, -s * yb, s * yb,
            (4.0 / 3.0) * a * a * a * 2 * l / (5 * p1) * L, (4.0 / 3.0) * a * a * a * l * l / (10 * p1) * L,
            s * xg, -s * xg, s * yg, -s * yg,
            (4.0 / 3.0) * a * a * a * l * (2 - l) / (10 * p2) * L,
            (4.0 / 3.0) * a * a * a * l * l * (1 + 7 * l) / (20 * p2) * L};
  }

  Rates rates(double x, double y, double spring) const {
    const double aa = p_.radius_alpha, ab = p_.radius_beta;
    const double d = std::hypot(x, y), h = d - aa - ab, xi = 2 * h / (aa + ab);
    const double nx = x / d, ny = y / d, tx = -ny, ty = nx;
    const bool contact = h <= contact_gap();
    const double fc = contact ? kn_ * std::pow(contact_gap() - h, 1.5) : 0.0;
    const double ft = contact ? kt_ * spring : 0.0;

    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    m(0, 0) = m(1, 1) = aa;
    m(2, 2) = m(3, 3) = ab;
    m(4, 4) = 4.0 / 3.0 * aa * aa * aa;
    m(5, 5) = 4.0 / 3.0 * ab * ab * ab;
    // Contact on α: −F_n n + F_t t, torque a_α F_t; on β the opposite force, torque a_β F_t.
    Eigen::Matrix<double, 6, 1> rhs;
    rhs << -fc, ft, fc, -ft, aa * ft, ab * ft;
    if (xi <= p_.cutoff) {
      const double xl = std::max(xi, p_.gap_floor);
      const RowScalars A = row_scalars(aa, ab, xl, false), B = row_scalars(ab, aa, xl, true);
      const double e = nx * ny, g = 0.5 * (nx * nx - ny * ny);
      m(0, 0) += A.xa_self, m(0, 2) += A.xa_mutual, m(2, 2) += B.xa_self, m(2, 0) += B.xa_mutual;
      m(1, 1) += A.ya_self, m(1, 3) += A.ya_mutual, m(3, 3) += B.ya_self, m(3, 1) += B.ya_mutual;
      m(4, 4) += A.yc_self, m(4, 5) += A.yc_mutual, m(5, 5) += B.yc_self, m(5, 4) += B.yc_mutual;
      // Y^B_γδ couples T_γ to Ũ_δ·t and, transposed, F_δ·t to Ω̃_γ.
      m(4, 1) = m(1, 4) = -A.yb_self;
      m(4, 3) = m(3, 4) = -A.yb_mutual;
      m(5, 1) = m(1, 5) = -B.yb_mutual;
      m(5, 3) = m(3, 5) = -B.yb_self;
      rhs(0) += (A.xg_self + B.xg_mutual) * e;
      rhs(1) += 2 * (A.yg_self + B.yg_mutual) * g;
      rhs(2) += (B.xg_self + A.xg_mutual) * e;
      rhs(3) += 2 * (B.yg_self + A.yg_mutual) * g;
      rhs(4) += 2 * (A.yh_self + B.yh_mutual) * g;
      rhs(5) += 2 * (B.yh_self + A.yh_mutual) * g;
    }
    const Eigen::Matrix<double, 6, 1> u = m.partialPivLu().solve(rhs);
    const double dun = u(2) - u(0), dut = u(3) - u(1);
    // ΔU_t·t = (Ũ_β − Ũ_α)·t − y n_y − (a_α Ω_α + a_β Ω_β), with Ω = −½ + Ω̃.
    const double sliding = dut - y * ny - (aa * (u(4) - 0.5) + ab * (u(5) - 0.5));
    return {y + dun * nx + dut * tx, dun * ny + dut * ty, sliding, fc};
  }

  double contact_gap() const { return p_.roughness * (p_.radius_alpha + p_.radius_beta); }
  double gap(double x, double y) const { return std::hypot(x, y) - p_.radius_alpha - p_.radius_beta; }
  double spring_cap(double normal_force) const { return p_.friction * normal_force / kt_; }

  IndependentPairResult run(double x0, double y0, double dt, double max_strain = 400) const {
    return integrate_pair_rk4(*this, x0, y0, dt, max_strain);
  }

 private:
  IndependentUnequalPairParameters p_;
  double kn_, kt_;
};

}  // namespace lubdyn::validation
