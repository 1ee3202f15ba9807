#pragma once
// 2D shapes and their intersections in the rcssserver field frame (metres, x right, y down,
// degrees positive clockwise on screen; see angle.h). Everything is a plain value type; no
// allocation except ConvexPolygon. "Contains" tests include the boundary, like rcssserver's
// RArea/CArea::inArea. Degenerate inputs (zero-length segments, coincident points, r = 0)
// never produce NaN: each function documents what it returns for them.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "gliders/core/angle.h"
#include "gliders/core/vec2.h"

namespace gliders {

/// Up to two intersection points, ordered as each function documents.
struct Hits {
  std::array<Vec2, 2> pts{};
  int n = 0;

  constexpr std::size_t size() const { return static_cast<std::size_t>(n); }
  constexpr bool empty() const { return n == 0; }
  constexpr const Vec2& operator[](std::size_t i) const { return pts[i]; }
  constexpr const Vec2* begin() const { return pts.data(); }
  constexpr const Vec2* end() const { return pts.data() + n; }
  constexpr void push(Vec2 p) { pts[static_cast<std::size_t>(n++)] = p; }
};

struct Circle;
struct Rect;

/// Infinite line a*x + b*y + c = 0 with (a, b) a unit normal. `direction()` = (b, -a); a point
/// with signed_dist > 0 lies clockwise (to the right on screen) of that direction.
struct Line {
  double a = 0.0, b = 1.0, c = 0.0;  // default: the x axis, direction 0

  /// From raw coefficients; (a, b) is rescaled to unit length. a = b = 0 gives the x axis.
  static Line from_coefficients(double a, double b, double c);
  /// Through `p` and `q`, directed p -> q. p == q gives the line through p with direction 0.
  static Line through(Vec2 p, Vec2 q);
  /// Through `p` with direction `dir`.
  static Line through(Vec2 p, AngleDeg dir);
  /// The points equidistant from p and q, directed so that p is on its left (signed_dist < 0)
  /// and q on its right; the normal points from p to q. p == q gives the line through p with
  /// normal (1, 0).
  static Line perpendicular_bisector(Vec2 p, Vec2 q);

  Vec2 normal() const { return {a, b}; }
  Vec2 direction() const { return {b, -a}; }
  AngleDeg angle() const { return AngleDeg::of(direction()); }
  /// Signed distance in metres, > 0 on the right (clockwise side) of direction().
  double signed_dist(Vec2 p) const { return a * p.x + b * p.y + c; }
  double dist(Vec2 p) const { return std::fabs(signed_dist(p)); }
  /// Foot of the perpendicular from p.
  Vec2 projection(Vec2 p) const { return p - normal() * signed_dist(p); }
  /// Mirror image of p.
  Vec2 reflect(Vec2 p) const { return p - normal() * (2.0 * signed_dist(p)); }
  /// Line through p at right angles to this one (direction rotated by +90).
  Line perpendicular_through(Vec2 p) const;
  /// Parallel (within `eps` on the cross product of the unit normals), including coincident.
  bool is_parallel(const Line& o, double eps = kEps) const {
    return std::fabs(a * o.b - b * o.a) <= eps;
  }
  /// The single crossing point; nullopt when parallel or coincident.
  std::optional<Vec2> intersection(const Line& o) const;
  /// y of the point at abscissa x; nullopt for vertical lines.
  std::optional<double> y_at(double x) const;
  /// x of the point at ordinate y; nullopt for horizontal lines.
  std::optional<double> x_at(double y) const;
  /// Crossings with a circle, ordered along direction(). A tangent gives one point.
  Hits intersection(const Circle& c) const;
};

/// Closed segment from `a` to `b`.
struct Segment {
  Vec2 a, b;

  constexpr Segment() = default;
  constexpr Segment(Vec2 a_, Vec2 b_) : a(a_), b(b_) {}

  double length() const { return a.dist(b); }
  Vec2 midpoint() const { return (a + b) * 0.5; }
  AngleDeg angle() const { return direction(a, b); }
  Line line() const { return Line::through(a, b); }
  Line perpendicular_bisector() const { return Line::perpendicular_bisector(a, b); }
  /// Point of the segment nearest to p (a for a zero-length segment).
  Vec2 nearest_point(Vec2 p) const;
  double dist(Vec2 p) const { return p.dist(nearest_point(p)); }
  /// Position of p's projection as a fraction along a->b (0 at a, 1 at b; unclamped).
  double project_t(Vec2 p) const;
  /// True if the segments share at least one point (collinear overlaps and touching ends count).
  bool intersects(const Segment& o) const;
  /// The common point of two segments. Collinear overlapping segments give the point of the
  /// overlap nearest to this->a. nullopt if they do not meet.
  std::optional<Vec2> intersection(const Segment& o) const;
  /// Crossing with a line; nullopt when parallel (also when lying on it).
  std::optional<Vec2> intersection(const Line& l) const;
  /// Crossings with a circle's boundary, ordered from a to b.
  Hits intersection(const Circle& c) const;
};

/// Half-line from `origin` along `dir`.
struct Ray {
  Vec2 origin;
  AngleDeg dir;

  Ray() = default;
  Ray(Vec2 o, AngleDeg d) : origin(o), dir(d) {}
  /// The ray from `o` through `through` (direction 0 if they coincide).
  static Ray towards(Vec2 o, Vec2 through) { return {o, direction(o, through)}; }

  Vec2 at(double t) const { return origin + dir.unit() * t; }
  Line line() const { return Line::through(origin, dir); }
  /// Distance along the ray to p's projection (negative when p is behind the origin).
  double project_t(Vec2 p) const { return (p - origin).dot(dir.unit()); }
  Vec2 nearest_point(Vec2 p) const;
  double dist(Vec2 p) const { return p.dist(nearest_point(p)); }
  /// Crossing with a line; nullopt when parallel or behind the origin.
  std::optional<Vec2> intersection(const Line& l) const;
  /// Crossing with a segment; nullopt when none (collinear overlaps give the nearest point).
  std::optional<Vec2> intersection(const Segment& s) const;
  /// Crossings with a circle's boundary, nearest first (one if the origin is inside).
  Hits intersection(const Circle& c) const;
  /// First point where the ray meets the rectangle's boundary: the entry point when the
  /// origin is outside, the exit point when it is inside (or on the boundary).
  std::optional<Vec2> intersection(const Rect& r) const;
};

struct Circle {
  Vec2 center;
  double r = 0.0;

  constexpr Circle() = default;
  constexpr Circle(Vec2 c, double radius) : center(c), r(radius) {}
  /// Through three points; nullopt when they are collinear (or two coincide).
  static std::optional<Circle> circumcircle(Vec2 p, Vec2 q, Vec2 s);

  /// Boundary included (rcssserver CArea::inArea: distance <= r).
  bool contains(Vec2 p) const { return center.dist2(p) <= r * r; }
  double area() const { return kPi * r * r; }
  /// Point of the boundary nearest to p (center + r*(1,0) when p is the center).
  Vec2 nearest_boundary_point(Vec2 p) const;
  /// Crossings of two boundaries; ordered clockwise as seen from this centre, starting from
  /// the one on the right of the line of centres. Concentric circles give none.
  Hits intersection(const Circle& o) const;
  Hits intersection(const Line& l) const { return l.intersection(*this); }
  Hits intersection(const Segment& s) const { return s.intersection(*this); }
  Hits intersection(const Ray& ray) const { return ray.intersection(*this); }
};

/// Axis-aligned rectangle as rcssserver's field areas: top-left corner (smallest x and y) and
/// size (width along x, height along y), both in metres.
struct Rect {
  Vec2 top_left;
  Vec2 size;

  constexpr Rect() = default;
  constexpr Rect(Vec2 tl, Vec2 sz) : top_left(tl), size(sz) {}
  static constexpr Rect from_center(Vec2 c, Vec2 sz) { return {c - sz * 0.5, sz}; }
  static constexpr Rect from_edges(double left, double top, double right, double bottom) {
    return {{left, top}, {right - left, bottom - top}};
  }

  constexpr double left() const { return top_left.x; }
  constexpr double top() const { return top_left.y; }
  constexpr double right() const { return top_left.x + size.x; }
  constexpr double bottom() const { return top_left.y + size.y; }
  constexpr double width() const { return size.x; }
  constexpr double height() const { return size.y; }
  constexpr Vec2 center() const { return top_left + size * 0.5; }
  constexpr double area() const { return size.x * size.y; }
  /// Corners clockwise on screen from the top-left: TL, TR, BR, BL.
  constexpr std::array<Vec2, 4> corners() const {
    return {top_left, Vec2{right(), top()}, Vec2{right(), bottom()}, Vec2{left(), bottom()}};
  }
  /// Boundary included.
  constexpr bool contains(Vec2 p) const {
    return p.x >= left() && p.x <= right() && p.y >= top() && p.y <= bottom();
  }
  /// p moved to the nearest point of the rectangle (p itself when inside).
  constexpr Vec2 clamp(Vec2 p) const {
    return {p.x < left() ? left() : (p.x > right() ? right() : p.x),
            p.y < top() ? top() : (p.y > bottom() ? bottom() : p.y)};
  }
  /// Grown by `m` on all four sides (shrunk when m < 0).
  constexpr Rect expanded(double m) const {
    return {top_left - Vec2{m, m}, size + Vec2{2.0 * m, 2.0 * m}};
  }
  /// The part of `s` inside the rectangle (Liang-Barsky); nullopt when it misses.
  std::optional<Segment> clip(const Segment& s) const;
  /// The part of the line inside the rectangle, directed along the line; nullopt if it misses.
  std::optional<Segment> clip(const Line& l) const;
  /// The part of the ray inside the rectangle; nullopt if it misses.
  std::optional<Segment> clip(const Ray& r) const;
};

struct Triangle {
  Vec2 a, b, c;

  constexpr Triangle() = default;
  constexpr Triangle(Vec2 a_, Vec2 b_, Vec2 c_) : a(a_), b(b_), c(c_) {}

  /// > 0 when a, b, c run clockwise on screen (positive cross product in this frame).
  constexpr double signed_area() const { return 0.5 * (b - a).cross(c - a); }
  double area() const { return std::fabs(signed_area()); }
  constexpr Vec2 centroid() const { return (a + b + c) / 3.0; }
  /// Boundary included; a degenerate triangle contains the points of its hull segment.
  bool contains(Vec2 p) const;
  /// Barycentric weights (wa, wb, wc) of p, summing to 1: p = wa*a + wb*b + wc*c. All three are
  /// >= 0 exactly when p is inside. nullopt for a degenerate (zero-area) triangle.
  std::optional<std::array<double, 3>> barycentric(Vec2 p) const;
  std::optional<Circle> circumcircle() const { return Circle::circumcircle(a, b, c); }
};

/// Convex polygon, vertices stored clockwise on screen (positive signed area), no repeats.
class ConvexPolygon {
 public:
  ConvexPolygon() = default;
  /// Convex hull of any point set (Andrew's monotone chain; collinear boundary points dropped).
  static ConvexPolygon hull(std::span<const Vec2> pts);
  static ConvexPolygon from_rect(const Rect& r);

  const std::vector<Vec2>& vertices() const { return v_; }
  std::size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  double area() const;
  /// Area centroid; for fewer than 3 vertices (or zero area) the mean of the vertices.
  Vec2 centroid() const;
  /// Boundary included.
  bool contains(Vec2 p) const;
  /// The part on the side of `l` where signed_dist(p) <= 0 (the left of its direction).
  ConvexPolygon clip(const Line& l) const;

 private:
  std::vector<Vec2> v_;
};

}  // namespace gliders
