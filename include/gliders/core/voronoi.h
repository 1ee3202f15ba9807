#pragma once
// Voronoi diagrams and Delaunay triangulations of point sets on the field (Boost.Polygon's
// sweep-line builder underneath). Uses: agent2d-style formations (Delaunay triangulation of
// sample ball positions, then interpolation inside the triangle holding the ball) and "open
// space" search (Voronoi vertices are the points farthest from their nearest opponents; a cell's
// area is the space a player controls).
//
// Boost.Polygon works on integer coordinates: sites are snapped to a grid of 1/scale metres
// (scale = 1000: 1 mm) and every output is computed from the snapped sites, which are returned.
// Coordinates must satisfy |x * scale|, |y * scale| < 2^30; non-finite sites are ignored, like
// sites that repeat an earlier one after snapping (they get an empty cell and no triangle).
#include <array>
#include <span>
#include <vector>

#include "gliders/core/geometry.h"
#include "gliders/core/vec2.h"

namespace gliders {

inline constexpr double kVoronoiDefaultScale = 1000.0;  // grid steps per metre

struct VoronoiVertex {
  Vec2 pos;
  double clearance = 0.0;  ///< distance to the (three or more) nearest sites, metres
};

/// A piece of the boundary between the cells of sites `site_a` and `site_b`.
struct VoronoiEdge {
  Segment seg;
  int site_a = -1;
  int site_b = -1;
};

struct Voronoi {
  std::vector<Vec2> sites;              ///< the input sites after snapping, same indices
  std::vector<VoronoiVertex> vertices;  ///< Voronoi vertices inside the clip rectangle
  std::vector<VoronoiEdge> edges;       ///< every edge once, clipped to the rectangle
  /// cells[i]: the region of the clip rectangle nearer to site i than to any other site (empty
  /// for ignored sites and for sites whose region misses the rectangle).
  std::vector<ConvexPolygon> cells;
  /// Delaunay triangles as site indices, each with positive signed area (clockwise on screen).
  /// Sites on a common circle (e.g. a square) are fan-triangulated; all-collinear input has none.
  std::vector<std::array<int, 3>> triangles;
};

/// Voronoi diagram of `sites` clipped to `clip`, with its dual Delaunay triangulation.
Voronoi voronoi(std::span<const Vec2> sites, const Rect& clip, double scale = kVoronoiDefaultScale);

/// Only the Delaunay triangles (site indices, positive signed area); cheaper than voronoi().
std::vector<std::array<int, 3>> delaunay_triangles(std::span<const Vec2> sites,
                                                   double scale = kVoronoiDefaultScale);

/// The Delaunay triangulation with its ties resolved by a rule that another implementation can
/// follow exactly (the formation editor's JavaScript does, web/src/formation/delaunay.js):
/// sites that repeat an earlier one after snapping are left out (the first one counts), and the
/// triangles of sites on one common circle (a cell with four or more cocircular sites, decided
/// exactly on the snapped grid) are a fan from the cell's site with the largest x, then the
/// largest y. That is what Boost's sweep gives on every formation file we have; where it already
/// does, Boost's own triangles (and their order) are kept. Positive signed area, like above.
std::vector<std::array<int, 3>> canonical_delaunay_triangles(std::span<const Vec2> sites,
                                                             double scale = kVoronoiDefaultScale);

/// Index into `triangles` of the first triangle containing p (boundary included), or -1.
int find_triangle(std::span<const Vec2> sites, std::span<const std::array<int, 3>> triangles, Vec2 p);

}  // namespace gliders
