#pragma once
// 2D vector in the rcssserver field frame: x to the right (towards the right goal),
// y down (towards the bottom touch line), angles in degrees, positive clockwise on screen.
#include <cmath>

namespace gliders {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg2Rad = kPi / 180.0;
inline constexpr double kRad2Deg = 180.0 / kPi;
inline constexpr double kEps = 1e-10;  // rcssserver's EPS

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  /// Vector of length `r` pointing at `dir_deg` degrees.
  static Vec2 polar(double r, double dir_deg) {
    return {r * std::cos(dir_deg * kDeg2Rad), r * std::sin(dir_deg * kDeg2Rad)};
  }

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;

  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  /// z component of the 3D cross product; > 0 when `o` is clockwise from *this on screen.
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  constexpr double r2() const { return x * x + y * y; }
  double r() const { return std::sqrt(r2()); }
  /// Direction in degrees, (-180,180]; the zero vector has direction 0 as in rcssserver.
  double th() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) * kRad2Deg; }
  double dist(Vec2 o) const { return (*this - o).r(); }
  constexpr double dist2(Vec2 o) const { return (*this - o).r2(); }
  /// Rotated by `deg` degrees (clockwise on screen for positive angles).
  Vec2 rotated(double deg) const {
    const double c = std::cos(deg * kDeg2Rad), s = std::sin(deg * kDeg2Rad);
    return {x * c - y * s, x * s + y * c};
  }
  /// Scaled to length `len`; rcssserver divides by max(|v|, EPS).
  Vec2 with_length(double len) const {
    const double m = r();
    return *this * (len / (m > kEps ? m : kEps));
  }
};

constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }

}  // namespace gliders
