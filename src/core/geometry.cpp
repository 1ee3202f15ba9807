#include "gliders/core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gliders {

namespace {

// Where the line o + t*d (d need not be unit) meets a circle: values of t, ascending.
struct TPair {
  int n = 0;
  double t[2] = {0.0, 0.0};
};

TPair circle_params(Vec2 o, Vec2 d, const Circle& c) {
  TPair out;
  const double dd = d.r2();
  if (dd == 0.0) {  // a point: on the boundary or not
    if (o.dist2(c.center) == c.r * c.r) out.n = 1;
    return out;
  }
  // Foot of the perpendicular from the centre, then half the chord: stabler than the quadratic.
  const double t0 = (c.center - o).dot(d) / dd;
  const Vec2 foot = o + d * t0;
  const double h2 = c.r * c.r - foot.dist2(c.center);
  if (h2 < 0.0) return out;
  if (h2 == 0.0) {
    out.n = 1;
    out.t[0] = t0;
    return out;
  }
  const double dt = std::sqrt(h2 / dd);
  out.n = 2;
  out.t[0] = t0 - dt;
  out.t[1] = t0 + dt;
  return out;
}

// Liang-Barsky: narrows [t0, t1] to the part of o + t*d inside r; false when empty.
bool clip_params(Vec2 o, Vec2 d, const Rect& r, double& t0, double& t1) {
  auto edge = [&](double p, double q) {  // keep p*t <= q
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) {
      if (t > t1) return false;
      if (t > t0) t0 = t;
    } else {
      if (t < t0) return false;
      if (t < t1) t1 = t;
    }
    return true;
  };
  return edge(-d.x, o.x - r.left()) && edge(d.x, r.right() - o.x) && edge(-d.y, o.y - r.top()) &&
         edge(d.y, r.bottom() - o.y);
}

// p lies on the closed segment [a, b], given that it is collinear with it.
bool within_box(Vec2 a, Vec2 b, Vec2 p) {
  return p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
         p.y <= std::max(a.y, b.y);
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

}  // namespace

// ---------------------------------------------------------------- Line

Line Line::from_coefficients(double a, double b, double c) {
  const double n = std::hypot(a, b);
  if (n == 0.0) return Line{};
  return Line{a / n, b / n, c / n};
}

Line Line::through(Vec2 p, Vec2 q) {
  const Vec2 d = q - p;
  const double n = d.r();
  if (n == 0.0) return through(p, AngleDeg(0.0));
  const double a = -d.y / n, b = d.x / n;
  return Line{a, b, -(a * p.x + b * p.y)};
}

Line Line::through(Vec2 p, AngleDeg dir) {
  const double a = -dir.sin(), b = dir.cos();
  return Line{a, b, -(a * p.x + b * p.y)};
}

Line Line::perpendicular_bisector(Vec2 p, Vec2 q) {
  const Vec2 d = q - p;
  const double n = d.r();
  const Vec2 m = (p + q) * 0.5;
  if (n == 0.0) return Line{1.0, 0.0, -m.x};
  const double a = d.x / n, b = d.y / n;
  return Line{a, b, -(a * m.x + b * m.y)};
}

Line Line::perpendicular_through(Vec2 p) const {
  const double na = -b, nb = a;
  return Line{na, nb, -(na * p.x + nb * p.y)};
}

std::optional<Vec2> Line::intersection(const Line& o) const {
  const double det = a * o.b - o.a * b;
  if (std::fabs(det) <= kEps) return std::nullopt;
  return Vec2{(b * o.c - o.b * c) / det, (o.a * c - a * o.c) / det};
}

std::optional<double> Line::y_at(double x) const {
  if (b == 0.0) return std::nullopt;
  return -(a * x + c) / b;
}

std::optional<double> Line::x_at(double y) const {
  if (a == 0.0) return std::nullopt;
  return -(b * y + c) / a;
}

Hits Line::intersection(const Circle& circle) const {
  const Vec2 foot = projection(circle.center);
  const TPair tp = circle_params(foot, direction(), circle);
  Hits h;
  for (int i = 0; i < tp.n; ++i) h.push(foot + direction() * tp.t[i]);
  return h;
}

// ---------------------------------------------------------------- Segment

double Segment::project_t(Vec2 p) const {
  const Vec2 d = b - a;
  const double l2 = d.r2();
  return l2 == 0.0 ? 0.0 : (p - a).dot(d) / l2;
}

Vec2 Segment::nearest_point(Vec2 p) const {
  const double t = std::clamp(project_t(p), 0.0, 1.0);
  if (t == 0.0) return a;
  if (t == 1.0) return b;
  return a + (b - a) * t;
}

bool Segment::intersects(const Segment& o) const {
  const double d1 = (b - a).cross(o.a - a), d2 = (b - a).cross(o.b - a);
  const double d3 = (o.b - o.a).cross(a - o.a), d4 = (o.b - o.a).cross(b - o.a);
  const int s1 = sign(d1), s2 = sign(d2), s3 = sign(d3), s4 = sign(d4);
  if (s1 * s2 < 0 && s3 * s4 < 0) return true;
  if (s1 == 0 && within_box(a, b, o.a)) return true;
  if (s2 == 0 && within_box(a, b, o.b)) return true;
  if (s3 == 0 && within_box(o.a, o.b, a)) return true;
  if (s4 == 0 && within_box(o.a, o.b, b)) return true;
  return false;
}

std::optional<Vec2> Segment::intersection(const Segment& o) const {
  if (!intersects(o)) return std::nullopt;
  const Vec2 d1 = b - a, d2 = o.b - o.a;
  const double den = d1.cross(d2);
  if (den != 0.0) {
    const double t = std::clamp((o.a - a).cross(d2) / den, 0.0, 1.0);
    return a + d1 * t;
  }
  // Parallel and touching: collinear overlap (or a zero-length segment). The overlap starts at
  // the candidate nearest to a among the endpoints lying on both segments.
  std::optional<Vec2> best;
  double best_t = std::numeric_limits<double>::infinity();
  auto consider = [&](Vec2 p, const Segment& other) {
    const bool on = (other.b - other.a).cross(p - other.a) == 0.0 && within_box(other.a, other.b, p);
    if (!on) return;
    const double t = project_t(p);
    if (t < best_t) best_t = t, best = p;
  };
  consider(a, o);
  consider(b, o);
  consider(o.a, *this);
  consider(o.b, *this);
  if (!best) return a;  // cannot happen after intersects(); keep total
  return best;
}

std::optional<Vec2> Segment::intersection(const Line& l) const {
  const double sa = l.signed_dist(a), sb = l.signed_dist(b);
  if (sa == sb) return std::nullopt;
  if ((sa > 0.0 && sb > 0.0) || (sa < 0.0 && sb < 0.0)) return std::nullopt;
  const double t = sa / (sa - sb);
  if (t <= 0.0) return a;
  if (t >= 1.0) return b;
  return a + (b - a) * t;
}

Hits Segment::intersection(const Circle& c) const {
  const TPair tp = circle_params(a, b - a, c);
  Hits h;
  for (int i = 0; i < tp.n; ++i)
    if (tp.t[i] >= 0.0 && tp.t[i] <= 1.0) h.push(a + (b - a) * tp.t[i]);
  return h;
}

// ---------------------------------------------------------------- Ray

Vec2 Ray::nearest_point(Vec2 p) const {
  const double t = project_t(p);
  return t <= 0.0 ? origin : at(t);
}

std::optional<Vec2> Ray::intersection(const Line& l) const {
  const double s0 = l.signed_dist(origin);
  const double ds = l.normal().dot(dir.unit());
  if (ds == 0.0) return std::nullopt;
  const double t = -s0 / ds;
  if (t < 0.0) return std::nullopt;
  return at(t);
}

std::optional<Vec2> Ray::intersection(const Segment& s) const {
  const Vec2 u = dir.unit(), d = s.b - s.a, w = s.a - origin;
  const double den = u.cross(d);
  if (den == 0.0) {
    if (w.cross(u) != 0.0) return std::nullopt;  // parallel, apart
    const double ta = project_t(s.a), tb = project_t(s.b);
    if (std::max(ta, tb) < 0.0) return std::nullopt;
    if (std::min(ta, tb) <= 0.0) return origin;
    return ta <= tb ? s.a : s.b;
  }
  const double t = w.cross(d) / den;
  const double sp = w.cross(u) / den;
  if (t < 0.0 || sp < 0.0 || sp > 1.0) return std::nullopt;
  return s.a + d * sp;
}

Hits Ray::intersection(const Circle& c) const {
  const Vec2 u = dir.unit();
  const TPair tp = circle_params(origin, u, c);
  Hits h;
  for (int i = 0; i < tp.n; ++i)
    if (tp.t[i] >= 0.0) h.push(origin + u * tp.t[i]);
  return h;
}

std::optional<Vec2> Ray::intersection(const Rect& r) const {
  const Vec2 u = dir.unit();
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  if (!clip_params(origin, u, r, t0, t1)) return std::nullopt;
  const double t = r.contains(origin) ? t1 : t0;
  return r.clamp(origin + u * t);
}

// ---------------------------------------------------------------- Circle

std::optional<Circle> Circle::circumcircle(Vec2 p, Vec2 q, Vec2 s) {
  const Vec2 b = q - p, c = s - p;
  const double d = 2.0 * b.cross(c);
  const double b2 = b.r2(), c2 = c.r2();
  if (std::fabs(d) <= 1e-12 * (b2 + c2)) return std::nullopt;
  const Vec2 u{(c.y * b2 - b.y * c2) / d, (b.x * c2 - c.x * b2) / d};
  return Circle{p + u, u.r()};
}

Vec2 Circle::nearest_boundary_point(Vec2 p) const {
  const Vec2 v = p - center;
  if (v.x == 0.0 && v.y == 0.0) return center + Vec2{r, 0.0};
  return center + v * (r / v.r());
}

Hits Circle::intersection(const Circle& o) const {
  Hits h;
  const Vec2 d = o.center - center;
  const double dist = d.r();
  if (dist == 0.0) return h;
  if (dist > r + o.r || dist < std::fabs(r - o.r)) return h;
  const double along = (r * r - o.r * o.r + dist * dist) / (2.0 * dist);
  const double h2 = r * r - along * along;
  const Vec2 u = d / dist;
  const Vec2 base = center + u * along;
  if (h2 <= 0.0) {
    h.push(base);
    return h;
  }
  const Vec2 right{-u.y, u.x};  // u rotated by +90: clockwise on screen
  const double hh = std::sqrt(h2);
  h.push(base + right * hh);
  h.push(base - right * hh);
  return h;
}

// ---------------------------------------------------------------- Rect

std::optional<Segment> Rect::clip(const Segment& s) const {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = s.b - s.a;
  if (!clip_params(s.a, d, *this, t0, t1)) return std::nullopt;
  const Vec2 p = t0 == 0.0 ? s.a : clamp(s.a + d * t0);
  const Vec2 q = t1 == 1.0 ? s.b : clamp(s.a + d * t1);
  return Segment{p, q};
}

std::optional<Segment> Rect::clip(const Line& l) const {
  const Vec2 o = l.projection(center());
  const Vec2 d = l.direction();
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  if (!clip_params(o, d, *this, t0, t1)) return std::nullopt;
  return Segment{clamp(o + d * t0), clamp(o + d * t1)};
}

std::optional<Segment> Rect::clip(const Ray& r) const {
  const Vec2 u = r.dir.unit();
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  if (!clip_params(r.origin, u, *this, t0, t1)) return std::nullopt;
  const Vec2 p = t0 == 0.0 ? r.origin : clamp(r.origin + u * t0);
  return Segment{p, clamp(r.origin + u * t1)};
}

// ---------------------------------------------------------------- Triangle

bool Triangle::contains(Vec2 p) const {
  const double d1 = (b - a).cross(p - a), d2 = (c - b).cross(p - b), d3 = (a - c).cross(p - c);
  const bool neg = d1 < 0.0 || d2 < 0.0 || d3 < 0.0;
  const bool pos = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
  if (neg && pos) return false;
  if (signed_area() != 0.0) return true;
  // Degenerate: all three cross products are zero for any point on the common line, so test
  // the hull segment (or the single point) explicitly.
  return within_box(a, b, p) || within_box(b, c, p) || within_box(a, c, p);
}

std::optional<std::array<double, 3>> Triangle::barycentric(Vec2 p) const {
  const double d = (b - a).cross(c - a);
  if (d == 0.0) return std::nullopt;
  const double wa = (b - p).cross(c - p) / d;
  const double wb = (c - p).cross(a - p) / d;
  return std::array<double, 3>{wa, wb, 1.0 - wa - wb};
}

// ---------------------------------------------------------------- ConvexPolygon

ConvexPolygon ConvexPolygon::hull(std::span<const Vec2> pts) {
  std::vector<Vec2> p(pts.begin(), pts.end());
  std::sort(p.begin(), p.end(), [](Vec2 l, Vec2 r) { return l.x < r.x || (l.x == r.x && l.y < r.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  ConvexPolygon out;
  if (p.size() < 3) {
    out.v_ = std::move(p);
    return out;
  }
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  auto turn = [](Vec2 o, Vec2 a, Vec2 b) { return (a - o).cross(b - o); };
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lo = k + 1; i-- > 0;) {  // upper chain
    while (k >= lo && turn(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);  // the last point repeats the first
  out.v_ = std::move(h);
  return out;
}

ConvexPolygon ConvexPolygon::from_rect(const Rect& r) {
  ConvexPolygon out;
  const auto c = r.corners();
  out.v_.assign(c.begin(), c.end());
  return out;
}

double ConvexPolygon::area() const {
  double s = 0.0;
  for (std::size_t i = 0, n = v_.size(); i < n; ++i) s += v_[i].cross(v_[(i + 1) % n]);
  return 0.5 * s;
}

Vec2 ConvexPolygon::centroid() const {
  if (v_.empty()) return {};
  // Relative to the first vertex, for precision far from the origin.
  const Vec2 o = v_[0];
  double a2 = 0.0;
  Vec2 acc;
  for (std::size_t i = 1; i + 1 < v_.size(); ++i) {
    const Vec2 p = v_[i] - o, q = v_[i + 1] - o;
    const double cr = p.cross(q);
    a2 += cr;
    acc += (p + q) * cr;
  }
  if (a2 == 0.0) {
    Vec2 m;
    for (Vec2 p : v_) m += p;
    return m / static_cast<double>(v_.size());
  }
  return o + acc / (3.0 * a2);
}

bool ConvexPolygon::contains(Vec2 p) const {
  const std::size_t n = v_.size();
  if (n == 0) return false;
  if (n == 1) return p == v_[0];
  if (n == 2) return (v_[1] - v_[0]).cross(p - v_[0]) == 0.0 && within_box(v_[0], v_[1], p);
  for (std::size_t i = 0; i < n; ++i)
    if ((v_[(i + 1) % n] - v_[i]).cross(p - v_[i]) < 0.0) return false;
  return true;
}

ConvexPolygon ConvexPolygon::clip(const Line& l) const {
  ConvexPolygon out;
  const std::size_t n = v_.size();
  out.v_.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = v_[i], q = v_[(i + 1) % n];
    const double sp = l.signed_dist(p), sq = l.signed_dist(q);
    if (sp <= 0.0) out.v_.push_back(p);
    if ((sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0)) out.v_.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  // Drop repeats created when the line passes through a vertex.
  std::vector<Vec2>& v = out.v_;
  v.erase(std::unique(v.begin(), v.end()), v.end());
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  return out;
}

}  // namespace gliders
