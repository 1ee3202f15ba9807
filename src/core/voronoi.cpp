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
