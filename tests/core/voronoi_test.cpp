#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <set>
#include <vector>

#include "gliders/core/voronoi.h"

namespace gliders {

// Lets rapidcheck print counterexamples.
void showValue(Vec2 v, std::ostream& os) { os << '(' << v.x << ", " << v.y << ')'; }

namespace {

const Rect kField = Rect::from_center({0.0, 0.0}, {105.0, 68.0});

double nearest_site_dist(const std::vector<Vec2>& sites, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (Vec2 s : sites) best = std::min(best, s.dist(p));
  return best;
}

double total_cell_area(const Voronoi& v) {
  double a = 0.0;
  for (const auto& c : v.cells) a += c.area();
  return a;
}

TEST(Voronoi, ThreeSites) {
  const std::vector<Vec2> sites{{0.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}};
  const Voronoi v = voronoi(sites, kField);
  ASSERT_EQ(v.vertices.size(), 1u);
  EXPECT_NEAR(v.vertices[0].pos.x, 5.0, 1e-9);
  EXPECT_NEAR(v.vertices[0].pos.y, 5.0, 1e-9);
  EXPECT_NEAR(v.vertices[0].clearance, std::sqrt(50.0), 1e-9);
  ASSERT_EQ(v.triangles.size(), 1u);
  std::set<int> ids(v.triangles[0].begin(), v.triangles[0].end());
  EXPECT_EQ(ids, (std::set<int>{0, 1, 2}));
  EXPECT_GT(Triangle(sites[static_cast<std::size_t>(v.triangles[0][0])], sites[static_cast<std::size_t>(v.triangles[0][1])],
                     sites[static_cast<std::size_t>(v.triangles[0][2])])
                .signed_area(),
            0.0);
  ASSERT_EQ(v.edges.size(), 3u);
  for (const auto& e : v.edges) {  // each edge starts or ends at the vertex and reaches the border
    const double dv = std::min(e.seg.a.dist({5.0, 5.0}), e.seg.b.dist({5.0, 5.0}));
    EXPECT_LT(dv, 1e-9);
    const Vec2 far = e.seg.a.dist({5.0, 5.0}) < 1e-9 ? e.seg.b : e.seg.a;
    const double border = std::min({std::fabs(far.x - kField.left()), std::fabs(far.x - kField.right()),
                                    std::fabs(far.y - kField.top()), std::fabs(far.y - kField.bottom())});
    EXPECT_LT(border, 1e-9);
  }
  // The edge between sites 1 and 2 goes away from site 0: towards +x +y.
  for (const auto& e : v.edges) {
    if (std::set<int>{e.site_a, e.site_b} == std::set<int>{1, 2}) {
      const Vec2 far = e.seg.a.dist({5.0, 5.0}) < 1e-9 ? e.seg.b : e.seg.a;
      EXPECT_GT(far.x, 5.0);
      EXPECT_GT(far.y, 5.0);
    }
  }
  EXPECT_NEAR(total_cell_area(v), kField.area(), 1e-6);
  EXPECT_TRUE(v.cells[0].contains({-50.0, -30.0}));
}

TEST(Voronoi, SquareIsCocircularAndFanTriangulated) {
  const std::vector<Vec2> sites{{-10.0, -10.0}, {10.0, -10.0}, {10.0, 10.0}, {-10.0, 10.0}};
  const Voronoi v = voronoi(sites, kField);
  ASSERT_EQ(v.vertices.size(), 1u);  // one vertex of degree 4
  EXPECT_NEAR(v.vertices[0].pos.r(), 0.0, 1e-9);
  EXPECT_NEAR(v.vertices[0].clearance, std::sqrt(200.0), 1e-9);
  ASSERT_EQ(v.triangles.size(), 2u);
  double area = 0.0;
  for (const auto& t : v.triangles)
    area += Triangle(sites[static_cast<std::size_t>(t[0])], sites[static_cast<std::size_t>(t[1])],
                     sites[static_cast<std::size_t>(t[2])])
                .signed_area();
  EXPECT_NEAR(area, 400.0, 1e-9);
  for (const auto& c : v.cells) EXPECT_NEAR(c.area(), kField.area() / 4.0, 1e-6);
  EXPECT_EQ(v.edges.size(), 4u);
  EXPECT_EQ(delaunay_triangles(sites).size(), 2u);
}

TEST(Voronoi, CollinearSitesGiveStripsAndNoTriangles) {
  const std::vector<Vec2> sites{{-20.0, 5.0}, {0.0, 5.0}, {20.0, 5.0}};
  const Voronoi v = voronoi(sites, kField);
  EXPECT_TRUE(v.vertices.empty());
  EXPECT_TRUE(v.triangles.empty());
  ASSERT_EQ(v.edges.size(), 2u);
  for (const auto& e : v.edges) {
    EXPECT_NEAR(e.seg.a.x, e.seg.b.x, 1e-9);  // vertical lines at x = -10 and 10
    EXPECT_NEAR(std::fabs(e.seg.a.x), 10.0, 1e-9);
    EXPECT_NEAR(e.seg.length(), 68.0, 1e-9);
  }
  EXPECT_NEAR(v.cells[1].area(), 20.0 * 68.0, 1e-6);
  EXPECT_NEAR(v.cells[0].area(), 42.5 * 68.0, 1e-6);
}

TEST(Voronoi, DegenerateInputs) {
  EXPECT_TRUE(voronoi({}, kField).cells.empty());
  const std::vector<Vec2> one{{3.0, 4.0}};
  const Voronoi v1 = voronoi(one, kField);
  ASSERT_EQ(v1.cells.size(), 1u);
  EXPECT_NEAR(v1.cells[0].area(), kField.area(), 1e-9);
  // A repeat (after snapping to 1 mm) and a NaN are ignored: empty cells, no triangles.
  const std::vector<Vec2> dup{{0.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}, {10.0002, 0.0003}, {std::nan(""), 1.0}};
  const Voronoi v = voronoi(dup, kField);
  ASSERT_EQ(v.cells.size(), 5u);
  EXPECT_EQ(v.cells[0].empty() + v.cells[1].empty() + v.cells[2].empty() + v.cells[3].empty(), 1);
  EXPECT_TRUE(v.cells[1].empty() != v.cells[3].empty());
  EXPECT_TRUE(v.cells[4].empty());
  EXPECT_EQ(v.triangles.size(), 1u);
  EXPECT_NEAR(total_cell_area(v), kField.area(), 1e-6);
  // Sites outside the clip rectangle still shape it; their own cells may miss it entirely.
  const std::vector<Vec2> out{{0.0, 0.0}, {200.0, 0.0}};
  const Voronoi vo = voronoi(out, kField);
  EXPECT_TRUE(vo.cells[1].empty());
  EXPECT_NEAR(vo.cells[0].area(), kField.area(), 1e-9);
}

TEST(Delaunay, FindTriangleForFormationInterpolation) {
  // agent2d-style: sample ball positions triangulated, the ball located in one triangle.
  const std::vector<Vec2> samples{{-52.5, -34.0}, {52.5, -34.0}, {52.5, 34.0}, {-52.5, 34.0}, {0.0, 0.0}};
  const auto tris = delaunay_triangles(samples);
  ASSERT_EQ(tris.size(), 4u);
  const int k = find_triangle(samples, tris, {30.0, 1.0});
  ASSERT_GE(k, 0);
  const auto& t = tris[static_cast<std::size_t>(k)];
  EXPECT_TRUE(std::set<int>(t.begin(), t.end()) == (std::set<int>{1, 2, 4}));
  EXPECT_EQ(find_triangle(samples, tris, {60.0, 0.0}), -1);
}

// ------------------------------------------------------------------ properties

// Up to 30 distinct sites on a 1 mm grid inside (and a little outside) the field, so the
// snapping is exact and the checks see exactly the points Boost saw.
rc::Gen<std::vector<Vec2>> site_set() {
  const auto pt = rc::gen::apply([](int x, int y) { return Vec2{x / 1000.0, y / 1000.0}; },
                                 rc::gen::inRange(-60000, 60001), rc::gen::inRange(-40000, 40001));
  return rc::gen::map(rc::gen::container<std::vector<Vec2>>(pt), [](std::vector<Vec2> v) {
    std::sort(v.begin(), v.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() > 30) v.resize(30);
    return v;
  });
}

RC_GTEST_PROP(DelaunayProp, CircumcirclesAreEmptyAndTrianglesTileTheHull, ()) {
  const auto sites = *site_set();
  const auto tris = delaunay_triangles(sites);
  double area = 0.0;
  for (const auto& t : tris) {
    const Vec2 a = sites[static_cast<std::size_t>(t[0])], b = sites[static_cast<std::size_t>(t[1])],
               c = sites[static_cast<std::size_t>(t[2])];
    const Triangle tri(a, b, c);
    RC_ASSERT(tri.signed_area() > 0.0);
    area += tri.signed_area();
    const auto cc = tri.circumcircle();
    if (!cc) continue;  // needle triangles too thin for a stable circle
    for (std::size_t i = 0; i < sites.size(); ++i) {
      if (static_cast<int>(i) == t[0] || static_cast<int>(i) == t[1] || static_cast<int>(i) == t[2]) continue;
      RC_ASSERT(sites[i].dist(cc->center) >= cc->r - 1e-6 * (1.0 + cc->r));
    }
  }
  const ConvexPolygon hull = ConvexPolygon::hull(sites);
  RC_ASSERT(std::fabs(area - hull.area()) <= 1e-6 * (1.0 + hull.area()));
}

RC_GTEST_PROP(VoronoiProp, CellsEdgesAndVerticesAreNearestRegions, ()) {
  const auto sites = *site_set();
  RC_PRE(!sites.empty());
  const Voronoi v = voronoi(sites, kField);
  RC_ASSERT(v.sites == sites);
  RC_ASSERT(std::fabs(total_cell_area(v) - kField.area()) < 1e-6 * kField.area());
  for (const auto& vx : v.vertices) {
    RC_ASSERT(kField.contains(vx.pos));
    RC_ASSERT(std::fabs(vx.clearance - nearest_site_dist(sites, vx.pos)) < 1e-6);
  }
  for (const auto& e : v.edges) {
    for (const Vec2 p : {e.seg.a, e.seg.midpoint(), e.seg.b}) {
      RC_ASSERT(kField.contains(p));
      const double da = p.dist(sites[static_cast<std::size_t>(e.site_a)]);
      const double db = p.dist(sites[static_cast<std::size_t>(e.site_b)]);
      RC_ASSERT(std::fabs(da - db) < 1e-6 * (1.0 + da));
      RC_ASSERT(da <= nearest_site_dist(sites, p) + 1e-6 * (1.0 + da));
    }
  }
  // Random points of the field lie in the cell of their nearest site.
  for (int k = 0; k < 20; ++k) {
    const Vec2 p{*rc::gen::inRange(-52500, 52501) / 1000.0, *rc::gen::inRange(-34000, 34001) / 1000.0};
    std::size_t best = 0;
    for (std::size_t i = 1; i < sites.size(); ++i)
      if (sites[i].dist(p) < sites[best].dist(p)) best = i;
    // Points within a hair of a bisector may fall on either side after rounding.
    double second = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (i != best) second = std::min(second, sites[i].dist(p));
    if (second - sites[best].dist(p) < 1e-6) continue;
    RC_ASSERT(v.cells[best].contains(p));
  }
}


// ------------------------------------------------------------------ canonical ties

TEST(CanonicalDelaunay, CocircularSitesFanFromTheLargestX) {
  // Twelve lattice points on the circle of radius 5 m: one cell, a fan of ten triangles from
  // (5, 0), the site with the largest x.
  std::vector<Vec2> sites;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      if (x * x + y * y == 25) sites.push_back({static_cast<double>(x), static_cast<double>(y)});
  ASSERT_EQ(sites.size(), 12u);
  const auto tris = canonical_delaunay_triangles(sites);
  ASSERT_EQ(tris.size(), 10u);
  const int apex = static_cast<int>(std::find(sites.begin(), sites.end(), Vec2{5, 0}) - sites.begin());
  double area = 0.0;
  for (const auto& t : tris) {
    EXPECT_NE(std::find(t.begin(), t.end(), apex), t.end());
    const Triangle tri(sites[static_cast<std::size_t>(t[0])], sites[static_cast<std::size_t>(t[1])], sites[static_cast<std::size_t>(t[2])]);
    EXPECT_GT(tri.signed_area(), 0.0);
    area += tri.signed_area();
  }
  EXPECT_NEAR(area, ConvexPolygon::hull(sites).area(), 1e-9);
  // On a square with equal x the larger y breaks the tie: the diagonal from (1, 1).
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  for (const auto& t : canonical_delaunay_triangles(square)) EXPECT_NE(std::find(t.begin(), t.end(), 3), t.end());
}

TEST(CanonicalDelaunay, RepeatedSiteKeepsTheFirst) {
  const std::vector<Vec2> sites{{0, 0}, {10, 0}, {0, 10}, {10, 0.0001}, {10, 10.2}};
  for (const auto& t : canonical_delaunay_triangles(sites)) EXPECT_EQ(std::find(t.begin(), t.end(), 3), t.end());
  EXPECT_EQ(canonical_delaunay_triangles(sites).size(), 2u);
}

}  // namespace
}  // namespace gliders
