#pragma once
// Angles in the rcssserver field frame: degrees, positive = clockwise on screen (from +x towards
// +y, y pointing down), normalised to [-180, 180). Facing direction d, an angle d + a with a > 0
// is on the player's right-hand side.
#include <cmath>

#include "gliders/core/vec2.h"

namespace gliders {

/// `deg` reduced to [-180, 180). Values already in range are returned unchanged (bit for bit),
/// so normalisation is idempotent. NaN and infinities come back as NaN.
inline double normalize_deg(double deg) {
  if (deg >= -180.0 && deg < 180.0) return deg;
  double r = std::fmod(deg + 180.0, 360.0);  // (-360, 360); NaN for inf/NaN
  if (r < 0.0) r += 360.0;
  r -= 180.0;
  if (r >= 180.0) r -= 360.0;  // rounding of r + 360 for tiny negative r
  if (r < -180.0) r = -180.0;
  return r;
}

/// rcssserver's `normalize_angle` in radians, reproduced exactly: fmod by 2*pi only when
/// |a| > 2*pi, then one correction into [-pi, pi]. Note both -pi and +pi are kept. Use this
/// where the simulator must match the server bit for bit; elsewhere prefer AngleDeg.
inline double server_normalize_rad(double a) {
  constexpr double two_pi = 2.0 * kPi;
  if (std::fabs(a) > two_pi) a = std::fmod(a, two_pi);
  if (a < -kPi) a += two_pi;
  if (a > kPi) a -= two_pi;
  return a;
}

inline constexpr double deg2rad(double deg) { return deg * kDeg2Rad; }
inline constexpr double rad2deg(double rad) { return rad * kRad2Deg; }  // = rcssserver Rad2Deg

/// A direction in degrees, always normalised to [-180, 180).
class AngleDeg {
 public:
  constexpr AngleDeg() = default;
  explicit AngleDeg(double deg) : deg_(normalize_deg(deg)) {}
  static AngleDeg from_rad(double rad) { return AngleDeg(rad * kRad2Deg); }
  /// Direction of `v`; the zero vector has direction 0 (as in rcssserver).
  static AngleDeg of(Vec2 v) { return AngleDeg(v.th()); }

  constexpr double deg() const { return deg_; }
  double rad() const { return deg_ * kDeg2Rad; }
  constexpr double abs() const { return deg_ < 0.0 ? -deg_ : deg_; }
  /// Exact (0, +-1) at multiples of 90 degrees, so axis-parallel lines stay axis-parallel.
  double cos() const {
    if (deg_ == 90.0 || deg_ == -90.0) return 0.0;
    return deg_ == -180.0 ? -1.0 : std::cos(rad());
  }
  double sin() const {
    if (deg_ == -180.0) return 0.0;
    return std::sin(rad());  // exact at 0 and +-90 already
  }
  /// Unit vector pointing this way.
  Vec2 unit() const { return {cos(), sin()}; }

  AngleDeg operator+(AngleDeg o) const { return AngleDeg(deg_ + o.deg_); }
  AngleDeg operator-(AngleDeg o) const { return AngleDeg(deg_ - o.deg_); }
  AngleDeg operator+(double d) const { return AngleDeg(deg_ + d); }
  AngleDeg operator-(double d) const { return AngleDeg(deg_ - d); }
  AngleDeg operator-() const { return AngleDeg(-deg_); }
  AngleDeg& operator+=(AngleDeg o) { return *this = *this + o; }
  AngleDeg& operator-=(AngleDeg o) { return *this = *this - o; }
  AngleDeg& operator+=(double d) { return *this = *this + d; }
  AngleDeg& operator-=(double d) { return *this = *this - d; }
  constexpr bool operator==(const AngleDeg&) const = default;

  /// Smallest absolute difference to `o`, in [0, 180].
  double dist(AngleDeg o) const {
    const double d = std::fabs(deg_ - o.deg_);  // symmetric by construction
    return d > 180.0 ? 360.0 - d : d;
  }
  /// True if this direction is clockwise (to the right, on screen) of `o` by less than 180.
  bool is_right_of(AngleDeg o) const { return (*this - o).deg_ > 0.0; }
  /// True if this direction is counter-clockwise (left) of `o` by less than or exactly 180.
  bool is_left_of(AngleDeg o) const { return (*this - o).deg_ < 0.0; }
  /// True if this direction lies on the arc swept clockwise from `from` to `to` (ends
  /// included). The arc from a to a is the single direction a.
  bool is_within(AngleDeg from, AngleDeg to) const {
    const double span = arc_cw(from, to);
    const double off = arc_cw(from, *this);
    return off <= span;
  }
  /// Clockwise sweep from `from` to `to`, in [0, 360).
  static double arc_cw(AngleDeg from, AngleDeg to) {
    const double d = to.deg_ - from.deg_;
    return d < 0.0 ? d + 360.0 : d;
  }
  /// Middle of the arc swept clockwise from `from` to `to`.
  static AngleDeg bisect_cw(AngleDeg from, AngleDeg to) { return from + arc_cw(from, to) * 0.5; }

 private:
  double deg_ = 0.0;
};

/// `v` rotated by `a` (clockwise on screen for positive angles).
inline Vec2 rotate(Vec2 v, AngleDeg a) {
  const double c = a.cos(), s = a.sin();
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}

/// Vector of length `r` pointing along `a`.
inline Vec2 polar(double r, AngleDeg a) { return a.unit() * r; }

/// Direction from `from` to `to`.
inline AngleDeg direction(Vec2 from, Vec2 to) { return AngleDeg::of(to - from); }

}  // namespace gliders
