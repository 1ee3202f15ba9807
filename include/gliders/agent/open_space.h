#pragma once
// Open space between the opponents: the candidate desirable states of the Gliders tactics
// (pass into space) and of off-ball mobility (offer a pass).
//
// Candidates are the vertices of the opponents' Voronoi diagram (the points farthest from
// their nearest opponents) and the crossings of its edges with the offside line. Each is rated
// by  dist(nearest opponent) - dist(nearest teammate): high = free for us and near one of ours.
//
// Frame: the team frame (we attack +x), metres.
#include <span>
#include <vector>

#include "gliders/core/geometry.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

struct OpenSpacePoint {
  Vec2 pos;
  double rating = 0.0;           ///< dist to nearest opponent - dist to nearest teammate, metres
  double opponent_dist = 0.0;    ///< dist to the nearest opponent, metres
  bool on_offside_line = false;  ///< a crossing of a Voronoi edge with the offside line
};

struct OpenSpaceDef {
  Rect area = Rect::from_edges(-50.0, -32.0, 50.0, 32.0);  ///< candidates outside are dropped
  double offside_x = 52.5;  ///< candidates beyond it are dropped; its crossings are added
  int max_points = 16;      ///< keep the best this many
};

inline OpenSpaceDef DefaultOpenSpaceDef() { return {}; }

/// The open-space points, best (highest rating) first. With no opponents there is no diagram
/// and the result is empty; with no teammates the teammate term is 0.
std::vector<OpenSpacePoint> open_space_points(std::span<const Vec2> opponents,
                                              std::span<const Vec2> teammates,
                                              const OpenSpaceDef& def = DefaultOpenSpaceDef());

}  // namespace gliders::agent
