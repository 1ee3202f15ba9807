#include "gliders/core/voronoi.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <boost/polygon/voronoi.hpp>

namespace gliders {

namespace {

namespace bp = boost::polygon;
using IPoint = bp::point_data<std::int32_t>;
using Diagram = bp::voronoi_diagram<double>;

constexpr double kMaxCoord = 1073741824.0;  // 2^30: keeps Boost's int32 arithmetic safe

struct Snapped {
  std::vector<Vec2> sites;     // snapped, every input index
  std::vector<IPoint> points;  // finite inputs only, in input order
  std::vector<int> index;      // points[k] is input index index[k]
};

Snapped snap(std::span<const Vec2> in, double scale) {
  Snapped s;
  s.sites.reserve(in.size());
  s.points.reserve(in.size());
  s.index.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double x = std::rint(in[i].x * scale), y = std::rint(in[i].y * scale);
    if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) >= kMaxCoord || std::fabs(y) >= kMaxCoord) {
      s.sites.push_back(in[i]);
      continue;
    }
    s.sites.push_back({x / scale, y / scale});
    s.points.emplace_back(static_cast<std::int32_t>(x), static_cast<std::int32_t>(y));
    s.index.push_back(static_cast<int>(i));
  }
  return s;
}

void build(const Snapped& s, Diagram& vd) {
  if (!s.points.empty()) bp::construct_voronoi(s.points.begin(), s.points.end(), &vd);
}

int site_of(const Diagram::cell_type& c, const Snapped& s) {
  return s.index[static_cast<std::size_t>(c.source_index())];
}

// Delaunay triangles around every Voronoi vertex (fan over the sites of its incident cells).
std::vector<std::array<int, 3>> triangles_of(const Diagram& vd, const Snapped& s) {
  std::vector<std::array<int, 3>> tris;
  tris.reserve(vd.vertices().size());
  std::vector<int> ring;
  for (const auto& v : vd.vertices()) {
    ring.clear();
    const auto* e = v.incident_edge();
    do {
      ring.push_back(site_of(*e->cell(), s));
      e = e->rot_next();
    } while (e != v.incident_edge());
    for (std::size_t k = 1; k + 1 < ring.size(); ++k) {
      std::array<int, 3> t{ring[0], ring[k], ring[k + 1]};
      const Triangle tri(s.sites[static_cast<std::size_t>(t[0])], s.sites[static_cast<std::size_t>(t[1])],
                         s.sites[static_cast<std::size_t>(t[2])]);
      const double a = tri.signed_area();
      if (a == 0.0) continue;
      if (a < 0.0) std::swap(t[1], t[2]);
      tris.push_back(t);
    }
  }
  return tris;
}

}  // namespace

Voronoi voronoi(std::span<const Vec2> in, const Rect& clip, double scale) {
  const Snapped s = snap(in, scale);
  Diagram vd;
  build(s, vd);
  Voronoi out;
  out.sites = s.sites;
  out.triangles = triangles_of(vd, s);

  for (const auto& v : vd.vertices()) {
    const Vec2 p{v.x() / scale, v.y() / scale};
    if (!clip.contains(p)) continue;
    const Vec2 site = s.sites[static_cast<std::size_t>(site_of(*v.incident_edge()->cell(), s))];
    out.vertices.push_back({p, p.dist(site)});
  }

  // Neighbour lists for the cells, edges clipped to the rectangle.
  std::vector<std::vector<int>> neighbours(in.size());
  for (const auto& e : vd.edges()) {
    if (!e.is_primary() || &e > e.twin()) continue;  // each pair once
    const int ia = site_of(*e.cell(), s), ib = site_of(*e.twin()->cell(), s);
    neighbours[static_cast<std::size_t>(ia)].push_back(ib);
    neighbours[static_cast<std::size_t>(ib)].push_back(ia);
    const Vec2 pa = s.sites[static_cast<std::size_t>(ia)], pb = s.sites[static_cast<std::size_t>(ib)];
    std::optional<Segment> piece;
    const auto* v0 = e.vertex0();
    const auto* v1 = e.vertex1();
    if (v0 && v1) {
      piece = clip.clip(Segment{{v0->x() / scale, v0->y() / scale}, {v1->x() / scale, v1->y() / scale}});
    } else {
      // Boost orients an edge with its own cell on the left in a y-up frame, so an edge from
      // vertex0 to vertex1 runs along (pa - pb) rotated by +90 there: (pa.y - pb.y, pb.x - pa.x).
      const Vec2 dir{pa.y - pb.y, pb.x - pa.x};
      if (v0) {
        piece = clip.clip(Ray::towards({v0->x() / scale, v0->y() / scale},
                                       Vec2{v0->x() / scale, v0->y() / scale} + dir));
      } else if (v1) {
        const Vec2 p1{v1->x() / scale, v1->y() / scale};
        piece = clip.clip(Ray::towards(p1, p1 - dir));
        if (piece) piece = Segment{piece->b, piece->a};
      } else {
        piece = clip.clip(Line::perpendicular_bisector(pa, pb));
      }
    }
    if (piece) out.edges.push_back({*piece, ia, ib});
  }

  // Each cell is the rectangle cut by the bisectors with its Delaunay neighbours.
  out.cells.resize(in.size());
  const ConvexPolygon box = ConvexPolygon::from_rect(clip);
  for (const auto& c : vd.cells()) {
    const int i = site_of(c, s);
    ConvexPolygon poly = box;
    const Vec2 p = s.sites[static_cast<std::size_t>(i)];
    for (int j : neighbours[static_cast<std::size_t>(i)]) {
      if (poly.empty()) break;
      poly = poly.clip(Line::perpendicular_bisector(p, s.sites[static_cast<std::size_t>(j)]));
    }
    if (poly.size() >= 3) out.cells[static_cast<std::size_t>(i)] = std::move(poly);
  }
  return out;
}

std::vector<std::array<int, 3>> delaunay_triangles(std::span<const Vec2> sites, double scale) {
  const Snapped s = snap(sites, scale);
  Diagram vd;
  build(s, vd);
  return triangles_of(vd, s);
}

namespace {

__extension__ typedef __int128 Wide;  // exact predicates on 2^30 grids need 128 bits

struct Grid {
  std::vector<std::int64_t> x, y;
};

// Exact predicates on the snapped grid (|coordinates| < 2^30 keeps every product in 128 bits).
Wide orient(const Grid& g, int a, int b, int c) {
  const auto A = static_cast<std::size_t>(a), B = static_cast<std::size_t>(b), C = static_cast<std::size_t>(c);
  return Wide(g.x[B] - g.x[A]) * Wide(g.y[C] - g.y[A]) - Wide(g.y[B] - g.y[A]) * Wide(g.x[C] - g.x[A]);
}

// Zero exactly when d lies on the circle through a, b, c.
bool cocircular(const Grid& g, int a, int b, int c, int d) {
  const auto D = static_cast<std::size_t>(d);
  auto rel = [&](int i, Wide& dx, Wide& dy) {
    dx = Wide(g.x[static_cast<std::size_t>(i)] - g.x[D]);
    dy = Wide(g.y[static_cast<std::size_t>(i)] - g.y[D]);
  };
  Wide adx, ady, bdx, bdy, cdx, cdy;
  rel(a, adx, ady);
  rel(b, bdx, bdy);
  rel(c, cdx, cdy);
  const Wide al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return adx * (bdy * cl - bl * cdy) - ady * (bdx * cl - bl * cdx) + al * (bdx * cdy - bdy * cdx) == 0;
}

}  // namespace

std::vector<std::array<int, 3>> canonical_delaunay_triangles(std::span<const Vec2> sites, double scale) {
  const Snapped s = snap(sites, scale);
  Grid g;
  g.x.assign(sites.size(), 0);
  g.y.assign(sites.size(), 0);
  // First occurrence of each snapped point only: Boost's choice among repeats is its own.
  std::vector<Vec2> unique_sites;
  std::vector<int> index;
  {
    std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, int>> seen;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      const int i = s.index[k];
      g.x[static_cast<std::size_t>(i)] = s.points[k].x();
      g.y[static_cast<std::size_t>(i)] = s.points[k].y();
      seen.push_back({{s.points[k].x(), s.points[k].y()}, i});
    }
    std::stable_sort(seen.begin(), seen.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<bool> keep(sites.size(), false);
    for (std::size_t k = 0; k < seen.size(); ++k)
      if (k == 0 || seen[k].first != seen[k - 1].first) keep[static_cast<std::size_t>(seen[k].second)] = true;
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (keep[i]) {
        unique_sites.push_back(sites[i]);
        index.push_back(static_cast<int>(i));
      }
  }
  std::vector<std::array<int, 3>> tris = delaunay_triangles(unique_sites, scale);
  for (auto& t : tris)
    for (int& v : t) v = index[static_cast<std::size_t>(v)];

  // Cells: triangles joined across an edge whose opposite vertices are cocircular.
  std::vector<int> parent(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) parent[t] = static_cast<int>(t);
  const auto root = [&](int t) {
    while (parent[static_cast<std::size_t>(t)] != t) t = parent[static_cast<std::size_t>(t)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(t)])];
    return t;
  };
  std::vector<std::pair<std::pair<int, int>, int>> edges;  // (min, max) vertex pair, triangle
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = tris[t][static_cast<std::size_t>(k)], b = tris[t][static_cast<std::size_t>((k + 1) % 3)];
      edges.push_back({{std::min(a, b), std::max(a, b)}, static_cast<int>(t)});
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    if (edges[k].first != edges[k + 1].first) continue;
    const auto& t1 = tris[static_cast<std::size_t>(edges[k].second)];
    const auto& t2 = tris[static_cast<std::size_t>(edges[k + 1].second)];
    int d = t2[0];
    for (int v : t2)
      if (v != edges[k].first.first && v != edges[k].first.second) d = v;
    if (cocircular(g, t1[0], t1[1], t1[2], d)) parent[static_cast<std::size_t>(root(edges[k].second))] = root(edges[k + 1].second);
  }
  std::vector<std::vector<int>> cells(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) cells[static_cast<std::size_t>(root(static_cast<int>(t)))].push_back(static_cast<int>(t));

  // Each cell of several triangles: Boost's triangles when they are already the canonical fan
  // (kept in place, so nothing moves), else the fan, written where the cell's first triangle was.
  std::vector<std::vector<std::array<int, 3>>> replacement(tris.size());
  std::vector<bool> keep(tris.size(), true);
  for (std::size_t r = 0; r < cells.size(); ++r) {
    const auto& cell = cells[r];
    if (cell.size() < 2) continue;
    std::vector<int> verts;
    for (int c : cell)
      for (int v : tris[static_cast<std::size_t>(c)]) verts.push_back(v);
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    const auto gx = [&](int v) { return g.x[static_cast<std::size_t>(v)]; };
    const auto gy = [&](int v) { return g.y[static_cast<std::size_t>(v)]; };
    int apex = verts.front();
    for (int v : verts)
      if (gx(v) > gx(apex) || (gx(v) == gx(apex) && gy(v) > gy(apex))) apex = v;
    std::vector<int> ring;
    for (int v : verts)
      if (v != apex) ring.push_back(v);
    // The cell is convex with the apex on it: the others are ordered by their turn seen from it.
    std::sort(ring.begin(), ring.end(), [&](int p, int q) { return orient(g, apex, p, q) > 0; });
    std::vector<std::array<int, 3>> fan;
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) fan.push_back({apex, ring[k], ring[k + 1]});
    const auto key = [](std::array<int, 3> a) { std::sort(a.begin(), a.end()); return a; };
    std::vector<std::array<int, 3>> mine, theirs;
    for (const auto& f : fan) mine.push_back(key(f));
    for (int c : cell) theirs.push_back(key(tris[static_cast<std::size_t>(c)]));
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    if (mine == theirs) continue;
    for (int c : cell) keep[static_cast<std::size_t>(c)] = false;
    replacement[static_cast<std::size_t>(cell.front())] = std::move(fan);
  }
  std::vector<std::array<int, 3>> out;
  out.reserve(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (keep[t]) out.push_back(tris[t]);
    for (const auto& f : replacement[t]) out.push_back(f);
  }
  return out;
}

int find_triangle(std::span<const Vec2> sites, std::span<const std::array<int, 3>> triangles, Vec2 p) {
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const auto& t = triangles[k];
    const Triangle tri(sites[static_cast<std::size_t>(t[0])], sites[static_cast<std::size_t>(t[1])],
                       sites[static_cast<std::size_t>(t[2])]);
    if (tri.contains(p)) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace gliders
