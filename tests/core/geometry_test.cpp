#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <vector>

#include "gliders/core/angle.h"
#include "gliders/core/geometry.h"

namespace gliders {
namespace {

constexpr double kTol = 1e-9;

void expect_near(Vec2 got, Vec2 want, double tol = kTol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
}

// Generators: field-sized coordinates on a 1e-5 m grid, and small dyadic ones (exact arithmetic).
rc::Gen<double> coord() {
  return rc::gen::map(rc::gen::inRange<int>(-6000000, 6000001), [](int v) { return v * 1e-5; });
}
rc::Gen<Vec2> point() {
  return rc::gen::apply([](double x, double y) { return Vec2{x, y}; }, coord(), coord());
}
rc::Gen<Vec2> dyadic_point() {
  return rc::gen::apply([](int x, int y) { return Vec2{x / 16.0, y / 16.0}; },
                        rc::gen::inRange(-800, 801), rc::gen::inRange(-800, 801));
}
rc::Gen<double> degrees() {
  return rc::gen::map(rc::gen::inRange<int>(-3600000, 3600001), [](int v) { return v * 1e-3; });
}
rc::Gen<double> radius() {
  return rc::gen::map(rc::gen::inRange<int>(1, 4000001), [](int v) { return v * 1e-5; });
}

// ------------------------------------------------------------------ angles

TEST(Angle, NormaliseKnownValues) {
  EXPECT_EQ(normalize_deg(180.0), -180.0);
  EXPECT_EQ(normalize_deg(-180.0), -180.0);
  EXPECT_EQ(normalize_deg(190.0), -170.0);
  EXPECT_EQ(normalize_deg(-190.0), 170.0);
  EXPECT_EQ(normalize_deg(540.0), -180.0);
  EXPECT_EQ(normalize_deg(720.0), 0.0);
  EXPECT_EQ(normalize_deg(359.5), -0.5);
  EXPECT_EQ(normalize_deg(-1e-300), -1e-300);  // in range: untouched
  EXPECT_LT(normalize_deg(-1e-17 - 180.0), 180.0);
  EXPECT_TRUE(std::isnan(normalize_deg(std::nan(""))));
  EXPECT_TRUE(std::isnan(normalize_deg(INFINITY)));
}

TEST(Angle, ServerNormalizeKeepsBothPiEnds) {
  EXPECT_EQ(server_normalize_rad(kPi), kPi);
  EXPECT_EQ(server_normalize_rad(-kPi), -kPi);
  EXPECT_NEAR(server_normalize_rad(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(server_normalize_rad(-7.0), -7.0 + 2 * kPi, 1e-15);
  EXPECT_NEAR(server_normalize_rad(13.0), 13.0 - 4 * kPi, 1e-15);
  EXPECT_NEAR(server_normalize_rad(10.0), 10.0 - 4 * kPi, 1e-15);  // fmod then one more turn
}

TEST(Angle, ArithmeticAndSides) {
  const AngleDeg a(170.0), b(-170.0);
  EXPECT_DOUBLE_EQ((a + AngleDeg(20.0)).deg(), -170.0);
  EXPECT_DOUBLE_EQ((b - a).deg(), 20.0);
  EXPECT_DOUBLE_EQ(a.dist(b), 20.0);
  EXPECT_TRUE(b.is_right_of(a));  // 170 -> -170 is a 20 degree clockwise turn
  EXPECT_TRUE(a.is_left_of(b));
  EXPECT_TRUE(AngleDeg(180.0).is_within(a, b));
  EXPECT_FALSE(AngleDeg(0.0).is_within(a, b));
  EXPECT_TRUE(AngleDeg(0.0).is_within(b, a));  // the long way round
  EXPECT_DOUBLE_EQ(AngleDeg::bisect_cw(a, b).deg(), -180.0);
  EXPECT_DOUBLE_EQ(AngleDeg::of({0.0, 1.0}).deg(), 90.0);  // +y is down: clockwise on screen
  EXPECT_DOUBLE_EQ(AngleDeg::of({-1.0, 0.0}).deg(), -180.0);
  EXPECT_DOUBLE_EQ(AngleDeg::of({0.0, 0.0}).deg(), 0.0);
  expect_near(rotate({1.0, 0.0}, AngleDeg(90.0)), {0.0, 1.0}, 1e-15);
  expect_near(polar(2.0, AngleDeg(-90.0)), {0.0, -2.0}, 1e-15);
}

RC_GTEST_PROP(AngleProp, NormaliseInRangeIdempotentCongruent, ()) {
  const double d = *degrees();
  const double n = normalize_deg(d);
  RC_ASSERT(n >= -180.0);
  RC_ASSERT(n < 180.0);
  RC_ASSERT(normalize_deg(n) == n);
  const double k = (d - n) / 360.0;
  RC_ASSERT(std::fabs(k - std::round(k)) < 1e-9);
}

RC_GTEST_PROP(AngleProp, AddSubtractRoundTrip, ()) {
  const AngleDeg a(*degrees()), b(*degrees());
  RC_ASSERT(((a + b) - b).dist(a) < 1e-9);
  RC_ASSERT(a.dist(b) == b.dist(a));
  RC_ASSERT(a.dist(b) <= 180.0);
  RC_ASSERT(AngleDeg::bisect_cw(a, b).is_within(a, b));
}

RC_GTEST_PROP(AngleProp, RotationPreservesLengthAndAddsAngle, ()) {
  const Vec2 v = *point();
  const AngleDeg a(*degrees());
  const Vec2 w = rotate(v, a);
  RC_ASSERT(std::fabs(w.r() - v.r()) <= 1e-12 * (1.0 + v.r()));
  if (v.r() > 1e-3) RC_ASSERT(AngleDeg::of(w).dist(AngleDeg::of(v) + a) < 1e-9);
}

// ------------------------------------------------------------------ lines

TEST(Line, ThroughPointsAndDistances) {
  const Line l = Line::through(Vec2{0.0, 1.0}, Vec2{4.0, 1.0});  // y = 1, direction 0
  EXPECT_DOUBLE_EQ(l.angle().deg(), 0.0);
  EXPECT_DOUBLE_EQ(l.signed_dist({2.0, 3.0}), 2.0);  // below on screen = right of +x
  EXPECT_DOUBLE_EQ(l.signed_dist({2.0, -1.0}), -2.0);
  expect_near(l.projection({7.0, -5.0}), {7.0, 1.0});
  expect_near(l.reflect({7.0, -5.0}), {7.0, 7.0});
  EXPECT_DOUBLE_EQ(*l.y_at(100.0), 1.0);
  EXPECT_FALSE(l.x_at(0.0).has_value());
  const Line v = Line::through(Vec2{3.0, 0.0}, AngleDeg(90.0));
  EXPECT_FALSE(v.y_at(0.0).has_value());
  EXPECT_NEAR(*v.x_at(12.0), 3.0, 1e-15);
  expect_near(*l.intersection(v), {3.0, 1.0});
  EXPECT_FALSE(l.intersection(Line::through(Vec2{0.0, 5.0}, AngleDeg(180.0))).has_value());
  EXPECT_TRUE(l.is_parallel(Line::through(Vec2{0.0, 5.0}, AngleDeg(180.0))));
  const Line f = Line::from_coefficients(0.0, 2.0, -4.0);  // y = 2
  EXPECT_DOUBLE_EQ(f.dist({0.0, 5.0}), 3.0);
  const Line deg = Line::through(Vec2{1.0, 1.0}, Vec2{1.0, 1.0});
  EXPECT_DOUBLE_EQ(deg.angle().deg(), 0.0);
  EXPECT_DOUBLE_EQ(deg.dist({1.0, 1.0}), 0.0);
}

TEST(Line, PerpendicularBisectorAndPerpendicular) {
  const Line b = Line::perpendicular_bisector({0.0, 0.0}, {2.0, 0.0});
  EXPECT_DOUBLE_EQ(b.dist({1.0, 17.0}), 0.0);
  EXPECT_LT(b.signed_dist({0.0, 0.0}), 0.0);
  EXPECT_GT(b.signed_dist({2.0, 0.0}), 0.0);
  const Line l = Line::through(Vec2{0.0, 0.0}, AngleDeg(30.0));
  const Line p = l.perpendicular_through({5.0, 5.0});
  EXPECT_NEAR(p.angle().deg(), 120.0, 1e-12);
  EXPECT_NEAR(p.dist({5.0, 5.0}), 0.0, 1e-12);
}

TEST(Line, CircleCrossingsOrderedAlongDirection) {
  const Line l = Line::through(Vec2{-10.0, 0.0}, AngleDeg(0.0));
  const Hits h = l.intersection(Circle{{0.0, 0.0}, 2.0});
  ASSERT_EQ(h.size(), 2u);
  expect_near(h[0], {-2.0, 0.0});
  expect_near(h[1], {2.0, 0.0});
  EXPECT_EQ(Line::through(Vec2{0.0, 2.0}, AngleDeg(0.0)).intersection(Circle{{0, 0}, 2.0}).size(), 1u);
  EXPECT_TRUE(Line::through(Vec2{0.0, 2.5}, AngleDeg(0.0)).intersection(Circle{{0, 0}, 2.0}).empty());
}

RC_GTEST_PROP(LineProp, IntersectionLiesOnBoth, ()) {
  const Line l1 = Line::through(*point(), *point());
  const Line l2 = Line::through(*point(), AngleDeg(*degrees()));
  const auto x = l1.intersection(l2);
  if (!x) {
    RC_ASSERT(l1.is_parallel(l2, 1e-9));
    return;
  }
  const double scale = 1.0 + x->r();
  RC_ASSERT(l1.dist(*x) <= 1e-9 * scale / std::fabs(l1.a * l2.b - l1.b * l2.a));
  RC_ASSERT(l2.dist(*x) <= 1e-9 * scale / std::fabs(l1.a * l2.b - l1.b * l2.a));
}

RC_GTEST_PROP(LineProp, ProjectionIsNearestAndBisectorEquidistant, ()) {
  const Vec2 p = *point(), q = *point(), r = *point();
  const Line l = Line::through(p, q);
  const Vec2 f = l.projection(r);
  RC_ASSERT(l.dist(f) < 1e-9);
  RC_ASSERT(std::fabs(f.dist(r) - l.dist(r)) < 1e-9);
  if (p != q) {
    const Line b = Line::perpendicular_bisector(p, q);
    const Vec2 m = b.projection(r);
    RC_ASSERT(std::fabs(m.dist(p) - m.dist(q)) < 1e-7);
    RC_ASSERT(b.signed_dist(p) < 0.0);
  }
}

RC_GTEST_PROP(LineProp, CircleCrossingsOnBoth, ()) {
  const Line l = Line::through(*point(), AngleDeg(*degrees()));
  const Circle c{*point(), *radius()};
  for (Vec2 x : l.intersection(c)) {
    RC_ASSERT(l.dist(x) < 1e-9);
    RC_ASSERT(std::fabs(x.dist(c.center) - c.r) < 1e-7);
  }
  RC_ASSERT(l.intersection(c).empty() == (l.dist(c.center) > c.r));
}

// ------------------------------------------------------------------ segments

TEST(Segment, NearestPointAndDistance) {
  const Segment s{{0.0, 0.0}, {10.0, 0.0}};
  expect_near(s.nearest_point({5.0, 3.0}), {5.0, 0.0});
  expect_near(s.nearest_point({-5.0, 3.0}), {0.0, 0.0});
  expect_near(s.nearest_point({15.0, -3.0}), {10.0, 0.0});
  EXPECT_DOUBLE_EQ(s.dist({13.0, 4.0}), 5.0);
  EXPECT_DOUBLE_EQ(s.project_t({2.5, 9.0}), 0.25);
  const Segment z{{1.0, 1.0}, {1.0, 1.0}};
  EXPECT_DOUBLE_EQ(z.dist({4.0, 5.0}), 5.0);
  EXPECT_EQ(z.nearest_point({4.0, 5.0}), (Vec2{1.0, 1.0}));
}

TEST(Segment, Intersections) {
  const Segment s{{0.0, 0.0}, {4.0, 4.0}};
  expect_near(*s.intersection(Segment{{0.0, 4.0}, {4.0, 0.0}}), {2.0, 2.0});
  EXPECT_FALSE(s.intersection(Segment{{0.0, 4.0}, {1.0, 3.0}}).has_value());
  // touching end
  expect_near(*s.intersection(Segment{{4.0, 4.0}, {8.0, 0.0}}), {4.0, 4.0});
  // collinear overlap: the overlap point nearest to s.a
  expect_near(*s.intersection(Segment{{6.0, 6.0}, {3.0, 3.0}}), {3.0, 3.0});
  expect_near(*s.intersection(Segment{{-1.0, -1.0}, {1.0, 1.0}}), {0.0, 0.0});
  EXPECT_FALSE(s.intersection(Segment{{5.0, 5.0}, {6.0, 6.0}}).has_value());
  // parallel apart
  EXPECT_FALSE(s.intersects(Segment{{0.0, 1.0}, {4.0, 5.0}}));
  // zero-length segments
  EXPECT_TRUE(s.intersects(Segment{{1.0, 1.0}, {1.0, 1.0}}));
  EXPECT_FALSE(s.intersects(Segment{{1.0, 2.0}, {1.0, 2.0}}));
  // with a line
  expect_near(*s.intersection(Line::through(Vec2{0.0, 3.0}, AngleDeg(0.0))), {3.0, 3.0});
  EXPECT_FALSE(s.intersection(Line::through(Vec2{0.0, 5.0}, AngleDeg(0.0))).has_value());
  // with a circle, ordered from a to b
  const Hits h = Segment{{-5.0, 0.0}, {5.0, 0.0}}.intersection(Circle{{0.0, 0.0}, 1.0});
  ASSERT_EQ(h.size(), 2u);
  expect_near(h[0], {-1.0, 0.0});
  expect_near(h[1], {1.0, 0.0});
  EXPECT_EQ(Segment({0.0, 0.0}, {5.0, 0.0}).intersection(Circle{{0.0, 0.0}, 1.0}).size(), 1u);
  EXPECT_TRUE(Segment({0.0, 0.0}, {0.5, 0.0}).intersection(Circle{{0.0, 0.0}, 1.0}).empty());
}

RC_GTEST_PROP(SegmentProp, IntersectionPointOnBoth, ()) {
  const Segment s1{*point(), *point()}, s2{*point(), *point()};
  const auto x = s1.intersection(s2);
  RC_ASSERT(x.has_value() == s1.intersects(s2));
  if (x) {
    RC_ASSERT(s1.dist(*x) < 1e-7);
    RC_ASSERT(s2.dist(*x) < 1e-7);
  }
  RC_ASSERT(s1.intersects(s2) == s2.intersects(s1));
}

RC_GTEST_PROP(SegmentProp, ExactIntersectsAgreesWithSeparation, ()) {
  // Dyadic coordinates make every cross product exact, so intersects() must be exactly right:
  // disjoint segments have positive distance.
  const Segment s1{*dyadic_point(), *dyadic_point()}, s2{*dyadic_point(), *dyadic_point()};
  const double d = std::min({s1.dist(s2.a), s1.dist(s2.b), s2.dist(s1.a), s2.dist(s1.b)});
  if (!s1.intersects(s2)) RC_ASSERT(d > 0.0);
  if (d == 0.0) RC_ASSERT(s1.intersects(s2));
}

RC_GTEST_PROP(SegmentProp, DistanceProperties, ()) {
  const Vec2 p = *point(), q = *point(), r = *point();
  RC_ASSERT(p.dist(q) == q.dist(p));
  const Segment s{p, q};
  const double d = s.dist(r);
  RC_ASSERT(d <= r.dist(p) + 1e-12);
  RC_ASSERT(d <= r.dist(q) + 1e-12);
  RC_ASSERT(d + 1e-9 >= s.line().dist(r));
  RC_ASSERT(Segment(q, p).dist(r) - d < 1e-9);
}

RC_GTEST_PROP(SegmentProp, CircleCrossingsOnBoth, ()) {
  const Segment s{*point(), *point()};
  const Circle c{*point(), *radius()};
  const Hits h = s.intersection(c);
  for (Vec2 x : h) {
    RC_ASSERT(s.dist(x) < 1e-7);
    RC_ASSERT(std::fabs(x.dist(c.center) - c.r) < 1e-7);
  }
  if (h.size() == 2) RC_ASSERT(h[0].dist(s.a) <= h[1].dist(s.a));
  // One end inside and one outside: exactly one crossing.
  if (c.center.dist(s.a) < c.r - 1e-6 && c.center.dist(s.b) > c.r + 1e-6) RC_ASSERT(h.size() == 1u);
}

// ------------------------------------------------------------------ rays

TEST(Ray, CircleRectLineSegment) {
  const Ray r{{0.0, 0.0}, AngleDeg(0.0)};
  const Hits h = r.intersection(Circle{{5.0, 0.0}, 1.0});
  ASSERT_EQ(h.size(), 2u);
  expect_near(h[0], {4.0, 0.0});
  expect_near(h[1], {6.0, 0.0});
  EXPECT_TRUE(r.intersection(Circle{{-5.0, 0.0}, 1.0}).empty());
  EXPECT_EQ(r.intersection(Circle{{0.0, 0.0}, 1.0}).size(), 1u);  // from inside: the exit
  const Rect field = Rect::from_center({0.0, 0.0}, {105.0, 68.0});
  expect_near(*r.intersection(field), {52.5, 0.0});  // inside: exit point
  const Ray in{{-60.0, 10.0}, AngleDeg(0.0)};
  expect_near(*in.intersection(field), {-52.5, 10.0});  // outside: entry point
  EXPECT_FALSE(Ray({-60.0, 10.0}, AngleDeg(180.0)).intersection(field).has_value());
  const Ray diag{{0.0, 0.0}, AngleDeg(45.0)};
  expect_near(*diag.intersection(field), {34.0, 34.0});
  expect_near(*r.intersection(Line::through(Vec2{3.0, 0.0}, AngleDeg(90.0))), {3.0, 0.0});
  EXPECT_FALSE(r.intersection(Line::through(Vec2{-3.0, 0.0}, AngleDeg(90.0))).has_value());
  expect_near(*r.intersection(Segment{{2.0, -1.0}, {2.0, 1.0}}), {2.0, 0.0});
  EXPECT_FALSE(r.intersection(Segment{{-2.0, -1.0}, {-2.0, 1.0}}).has_value());
  expect_near(*r.intersection(Segment{{5.0, 0.0}, {3.0, 0.0}}), {3.0, 0.0});  // collinear
  expect_near(r.nearest_point({-3.0, 4.0}), {0.0, 0.0});
  EXPECT_DOUBLE_EQ(r.dist({3.0, 4.0}), 4.0);
}

RC_GTEST_PROP(RayProp, CircleAndRectHitsOnBoth, ()) {
  const Ray r{*point(), AngleDeg(*degrees())};
  const Circle c{*point(), *radius()};
  for (Vec2 x : r.intersection(c)) {
    RC_ASSERT(r.dist(x) < 1e-7);
    RC_ASSERT(r.project_t(x) >= -1e-9);
    RC_ASSERT(std::fabs(x.dist(c.center) - c.r) < 1e-7);
  }
  const Vec2 tl = *point();
  const Rect box{tl, {*radius() + 0.1, *radius() + 0.1}};
  const auto hit = r.intersection(box);
  if (box.contains(r.origin)) RC_ASSERT(hit.has_value());
  if (hit) {
    RC_ASSERT(box.contains(*hit));
    const double edge = std::min({std::fabs(hit->x - box.left()), std::fabs(hit->x - box.right()),
                                  std::fabs(hit->y - box.top()), std::fabs(hit->y - box.bottom())});
    RC_ASSERT(edge < 1e-9);
    RC_ASSERT(r.dist(*hit) < 1e-7);
  }
}

// ------------------------------------------------------------------ circles, rects

TEST(Circle, ContainsCircumcircleIntersections) {
  const Circle c{{1.0, 1.0}, 2.0};
  EXPECT_TRUE(c.contains({3.0, 1.0}));  // boundary included
  EXPECT_FALSE(c.contains({3.0001, 1.0}));
  const auto cc = Circle::circumcircle({0.0, 0.0}, {4.0, 0.0}, {0.0, 4.0});
  ASSERT_TRUE(cc.has_value());
  expect_near(cc->center, {2.0, 2.0});
  EXPECT_NEAR(cc->r, std::sqrt(8.0), 1e-12);
  EXPECT_FALSE(Circle::circumcircle({0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}).has_value());
  EXPECT_FALSE(Circle::circumcircle({0.0, 0.0}, {0.0, 0.0}, {2.0, 2.0}).has_value());
  const Hits h = Circle{{0.0, 0.0}, 5.0}.intersection(Circle{{8.0, 0.0}, 5.0});
  ASSERT_EQ(h.size(), 2u);
  expect_near(h[0], {4.0, 3.0});  // right of the +x line of centres is +y (down)
  expect_near(h[1], {4.0, -3.0});
  EXPECT_EQ(Circle({0.0, 0.0}, 1.0).intersection(Circle{{2.0, 0.0}, 1.0}).size(), 1u);
  EXPECT_TRUE(Circle({0.0, 0.0}, 1.0).intersection(Circle{{3.0, 0.0}, 1.0}).empty());
  EXPECT_TRUE(Circle({0.0, 0.0}, 5.0).intersection(Circle{{1.0, 0.0}, 1.0}).empty());
  EXPECT_TRUE(Circle({0.0, 0.0}, 5.0).intersection(Circle{{0.0, 0.0}, 5.0}).empty());
  expect_near(c.nearest_boundary_point({10.0, 1.0}), {3.0, 1.0});
  expect_near(c.nearest_boundary_point({1.0, 1.0}), {3.0, 1.0});
}

RC_GTEST_PROP(CircleProp, CircumcircleThroughAllAndCircleCrossings, ()) {
  const Vec2 p = *point(), q = *point(), s = *point();
  if (const auto cc = Circle::circumcircle(p, q, s)) {
    const double tol = 1e-9 * (1.0 + cc->r) * (1.0 + cc->r);
    RC_ASSERT(std::fabs(cc->center.dist(p) - cc->r) < tol);
    RC_ASSERT(std::fabs(cc->center.dist(q) - cc->r) < tol);
    RC_ASSERT(std::fabs(cc->center.dist(s) - cc->r) < tol);
  }
  const Circle a{p, *radius()}, b{q, *radius()};
  for (Vec2 x : a.intersection(b)) {
    RC_ASSERT(std::fabs(x.dist(a.center) - a.r) < 1e-6);
    RC_ASSERT(std::fabs(x.dist(b.center) - b.r) < 1e-6);
  }
}

TEST(Rect, FieldAreas) {
  // The left penalty area: x in [-52.5, -36], |y| <= 20.16.
  const Rect pa = Rect::from_edges(-52.5, -20.16, -36.0, 20.16);
  EXPECT_DOUBLE_EQ(pa.width(), 16.5);
  EXPECT_DOUBLE_EQ(pa.height(), 40.32);
  EXPECT_TRUE(pa.contains({-36.0, 20.16}));
  EXPECT_FALSE(pa.contains({-35.999, 0.0}));
  EXPECT_TRUE(pa.expanded(0.085).contains({-35.92, 20.24}));
  const Rect field{{-52.5, -34.0}, {105.0, 68.0}};
  expect_near(field.center(), {0.0, 0.0});
  EXPECT_DOUBLE_EQ(field.right(), 52.5);
  EXPECT_DOUBLE_EQ(field.bottom(), 34.0);
  EXPECT_EQ(field.clamp({60.0, -40.0}), (Vec2{52.5, -34.0}));
  EXPECT_DOUBLE_EQ(field.area(), 105.0 * 68.0);
  const auto c = field.clip(Segment{{0.0, 0.0}, {100.0, 0.0}});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->a, (Vec2{0.0, 0.0}));
  expect_near(c->b, {52.5, 0.0});
  EXPECT_FALSE(field.clip(Segment{{60.0, 0.0}, {100.0, 0.0}}).has_value());
  const auto l = field.clip(Line::through(Vec2{0.0, 10.0}, AngleDeg(180.0)));
  ASSERT_TRUE(l.has_value());
  expect_near(l->a, {52.5, 10.0});
  expect_near(l->b, {-52.5, 10.0});
  const auto rr = field.clip(Ray{{0.0, 0.0}, AngleDeg(-90.0)});
  ASSERT_TRUE(rr.has_value());
  expect_near(rr->b, {0.0, -34.0});
}

RC_GTEST_PROP(RectProp, ClipStaysInsideAndOnSegment, ()) {
  const Segment s{*point(), *point()};
  const Rect box{*point(), {*radius(), *radius()}};
  const auto c = box.clip(s);
  if (box.contains(s.a) || box.contains(s.b)) RC_ASSERT(c.has_value());
  if (c) {
    RC_ASSERT(box.contains(c->a));
    RC_ASSERT(box.contains(c->b));
    RC_ASSERT(s.dist(c->a) < 1e-7);
    RC_ASSERT(s.dist(c->b) < 1e-7);
  }
}

// ------------------------------------------------------------------ triangles, polygons

TEST(Triangle, AreaCentroidContainsBarycentric) {
  const Triangle t{{0.0, 0.0}, {4.0, 0.0}, {0.0, 3.0}};
  EXPECT_DOUBLE_EQ(t.area(), 6.0);
  EXPECT_GT(t.signed_area(), 0.0);  // clockwise on screen (y down)
  expect_near(t.centroid(), {4.0 / 3.0, 1.0});
  EXPECT_TRUE(t.contains({2.0, 1.5}));  // on the hypotenuse
  EXPECT_TRUE(t.contains({0.0, 0.0}));
  EXPECT_FALSE(t.contains({2.0, 1.6}));
  const auto w = t.barycentric({1.0, 1.0});
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR((*w)[0], 1.0 - 0.25 - 1.0 / 3.0, 1e-12);
  EXPECT_NEAR((*w)[1], 0.25, 1e-12);
  EXPECT_NEAR((*w)[2], 1.0 / 3.0, 1e-12);
  const Triangle flat{{0.0, 0.0}, {2.0, 2.0}, {4.0, 4.0}};
  EXPECT_TRUE(flat.contains({3.0, 3.0}));
  EXPECT_FALSE(flat.contains({5.0, 5.0}));  // on the line, outside the hull
  EXPECT_FALSE(flat.barycentric({1.0, 1.0}).has_value());
}

RC_GTEST_PROP(TriangleProp, ContainsCentroidAndBarycentricRebuilds, ()) {
  const Triangle t{*point(), *point(), *point()};
  RC_PRE(t.area() > 1e-3);
  RC_ASSERT(t.contains(t.centroid()));
  RC_ASSERT(t.contains(t.a) && t.contains(t.b) && t.contains(t.c));
  const Vec2 p = *point();
  const auto w = t.barycentric(p);
  RC_ASSERT(w.has_value());
  const Vec2 back = t.a * (*w)[0] + t.b * (*w)[1] + t.c * (*w)[2];
  RC_ASSERT(back.dist(p) < 1e-6);
  const bool inside = (*w)[0] >= 1e-9 && (*w)[1] >= 1e-9 && (*w)[2] >= 1e-9;
  const bool outside = (*w)[0] < -1e-9 || (*w)[1] < -1e-9 || (*w)[2] < -1e-9;
  if (inside) RC_ASSERT(t.contains(p));
  if (outside) RC_ASSERT(!t.contains(p));
}

TEST(ConvexPolygon, HullAreaCentroidClip) {
  const std::vector<Vec2> pts{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {1, 0}, {2, 2}};
  const ConvexPolygon sq = ConvexPolygon::hull(pts);
  EXPECT_EQ(sq.size(), 4u);  // interior, collinear and repeated points dropped
  EXPECT_DOUBLE_EQ(sq.area(), 4.0);
  expect_near(sq.centroid(), {1.0, 1.0});
  EXPECT_TRUE(sq.contains({2.0, 1.0}));
  EXPECT_FALSE(sq.contains({2.1, 1.0}));
  // keep the left of a line going down (angle 90) through x = 0.5: the part with x >= 0.5
  const ConvexPolygon half = sq.clip(Line::through(Vec2{0.5, 0.0}, AngleDeg(90.0)));
  EXPECT_DOUBLE_EQ(half.area(), 3.0);
  expect_near(half.centroid(), {1.25, 1.0});
  EXPECT_TRUE(sq.clip(Line::through(Vec2{5.0, 0.0}, AngleDeg(90.0))).empty());
  const ConvexPolygon r = ConvexPolygon::from_rect(Rect{{1.0, 2.0}, {3.0, 4.0}});
  EXPECT_DOUBLE_EQ(r.area(), 12.0);
  expect_near(r.centroid(), {2.5, 4.0});
  EXPECT_EQ(ConvexPolygon::hull(std::vector<Vec2>{{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_TRUE(ConvexPolygon::hull(std::vector<Vec2>{{0, 0}, {1, 1}, {2, 2}}).contains({1.5, 1.5}));
}

RC_GTEST_PROP(ConvexPolygonProp, HullContainsInputsAndClipSplitsArea, ()) {
  const auto pts = *rc::gen::container<std::vector<Vec2>>(dyadic_point());
  const ConvexPolygon h = ConvexPolygon::hull(pts);
  for (Vec2 p : pts) RC_ASSERT(h.contains(p));
  RC_ASSERT(h.area() >= 0.0);
  if (h.size() >= 3 && h.area() > 0.0) RC_ASSERT(h.contains(h.centroid()));
  const Line l = Line::through(*point(), AngleDeg(*degrees()));
  const Line flipped{-l.a, -l.b, -l.c};
  const double parts = h.clip(l).area() + h.clip(flipped).area();
  RC_ASSERT(std::fabs(parts - h.area()) <= 1e-9 * (1.0 + h.area()));
}

}  // namespace
}  // namespace gliders
