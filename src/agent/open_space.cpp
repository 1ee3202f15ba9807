// Open-space points from the opponents' Voronoi diagram (see open_space.h).
#include "gliders/agent/open_space.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gliders/core/voronoi.h"

namespace gliders::agent {

namespace {

double nearest_dist(std::span<const Vec2> pts, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& q : pts) best = std::min(best, q.dist(p));
  return best;
}

}  // namespace

std::vector<OpenSpacePoint> open_space_points(std::span<const Vec2> opponents,
                                              std::span<const Vec2> teammates,
                                              const OpenSpaceDef& def) {
  std::vector<OpenSpacePoint> out;
  if (opponents.empty() || def.max_points <= 0) return out;
  // The diagram is clipped a little beyond the area so edges reaching its border still cross
  // the offside line inside it.
  const Voronoi v = voronoi(opponents, def.area.expanded(5.0));
  const auto add = [&](Vec2 p, bool on_line) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !def.area.contains(p) || p.x > def.offside_x + 1e-9) return;
    OpenSpacePoint o;
    o.pos = p;
    o.on_offside_line = on_line;
    o.opponent_dist = nearest_dist(opponents, p);
    const double mate = teammates.empty() ? 0.0 : nearest_dist(teammates, p);
    o.rating = o.opponent_dist - mate;
    out.push_back(o);
  };
  for (const VoronoiVertex& vx : v.vertices) add(vx.pos, false);
  for (const VoronoiEdge& e : v.edges) {
    const double x0 = e.seg.a.x, x1 = e.seg.b.x;
    if ((x0 - def.offside_x) * (x1 - def.offside_x) > 0.0 || x0 == x1) continue;
    const double t = (def.offside_x - x0) / (x1 - x0);
    add(e.seg.a + (e.seg.b - e.seg.a) * t, true);
  }
  // Best first; ties by position so the order does not depend on the diagram's internals.
  std::sort(out.begin(), out.end(), [](const OpenSpacePoint& a, const OpenSpacePoint& b) {
    if (a.rating != b.rating) return a.rating > b.rating;
    if (a.pos.x != b.pos.x) return a.pos.x < b.pos.x;
    return a.pos.y < b.pos.y;
  });
  if (out.size() > static_cast<std::size_t>(def.max_points)) out.resize(static_cast<std::size_t>(def.max_points));
  return out;
}

}  // namespace gliders::agent
