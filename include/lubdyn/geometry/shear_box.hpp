#pragma once
// The simulation domain: a cubic Lees–Edwards box (MODEL.md §5) or unbounded simple shear.
//
// Positions are stored unwrapped in all three directions. An unwrapped trajectory moving with
// U = U∞(r) + Ũ is exactly one member of the Lees–Edwards image lattice (the image j boxes up
// in y sits j·γ·L further in x and moves j·L faster), so the minimum-image rule of MODEL.md §5
// applies to unwrapped coordinates directly and no velocity jump ever appears in the state.
#include <cmath>

#include "lubdyn/geometry/vec3.hpp"

namespace lubdyn::geometry {

class ShearBox {
 public:
  /// Unbounded simple shear: no periodic images (pair collisions).
  static ShearBox unbounded() { return ShearBox(0.0, false); }
  /// Cubic Lees–Edwards box of side `length`.
  static ShearBox lees_edwards(double length) { return ShearBox(length, true); }

  bool periodic() const { return periodic_; }
  double length() const { return length_; }
  double volume() const { return length_ * length_ * length_; }

  /// Minimum image of d = r_β − r_α at strain γ (MODEL.md §5, applied in this order).
  Vec3 minimum_image(Vec3 d, double strain) const {
    if (!periodic_) return d;
    const double k = std::round(d.y() / length_);
    d.x() -= k * strain * length_;
    d.y() -= k * length_;
    d.x() -= length_ * std::round(d.x() / length_);
    d.z() -= length_ * std::round(d.z() / length_);
    return d;
  }

  /// Position of r folded into the primary cell [0, L)³ at strain γ (for cell lists and
  /// output only; the state stays unwrapped). Crossing the y boundary shifts x by γL.
  Vec3 wrap(Vec3 r, double strain) const {
    if (!periodic_) return r;
    const double jy = std::floor(r.y() / length_);
    r.y() -= jy * length_;
    r.x() -= jy * strain * length_;
    r.x() -= length_ * std::floor(r.x() / length_);
    r.z() -= length_ * std::floor(r.z() / length_);
    // Guard against r == L after rounding.
    for (int a = 0; a < 3; ++a)
      if (r[a] >= length_) r[a] -= length_;
    return r;
  }

 private:
  ShearBox(double length, bool periodic) : length_(length), periodic_(periodic) {}
  double length_;
  bool periodic_;
};

/// Imposed simple shear, MODEL.md §1: U∞(r) = (y, 0, 0), Ω∞ = (0, 0, −½), E_xy = E_yx = ½.
inline Vec3 imposed_velocity(const Vec3& r) { return Vec3(r.y(), 0.0, 0.0); }
inline Vec3 imposed_rotation() { return Vec3(0.0, 0.0, -0.5); }
inline Mat3 imposed_strain_rate() {
  Mat3 e = Mat3::Zero();
  e(0, 1) = e(1, 0) = 0.5;
  return e;
}

}  // namespace lubdyn::geometry
