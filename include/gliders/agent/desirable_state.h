#pragma once
// Desirable states: the targets against which the paper's evaluations rate an action.
//
// agent2d rates every candidate by one metric against one state, the opponent goal
// ("tropism"). Gliders2012 keeps the metric but lets the state depend on the action:
// tactics(a) -> S, rating r(a) = D(result(a), tactics(a)), best = argmin. Off-ball positioning
// uses the same idea: each candidate point is compared with its own desirable state.
// Both the ball-holder evaluators (evaluate.h) and the positioning (positioning.h) use these
// types, so a trace of either reads the same.
//
// Frame: the team frame (we attack +x), metres.
#include <cstdint>
#include <string_view>

#include "gliders/core/vec2.h"

namespace gliders::agent {

/// Which kind of desirable state an action (or a candidate position) is aimed at.
enum class Tactic : std::uint8_t {
  Goal,       ///< the opponent goal
  OpenSpace,  ///< a point of open space between the opponents (Voronoi vertex / offside crossing)
  Wing,       ///< a wing point for a wing attack
  Home,       ///< the formation's home position (off-ball)
  Mobility,   ///< open space to receive a pass (off-ball)
  Block,      ///< between a dangerous opponent and our goal (off-ball)
  Mark,       ///< next to a dangerous opponent, goal side (off-ball)
};

constexpr std::string_view tactic_name(Tactic t) {
  switch (t) {
    case Tactic::Goal: return "goal";
    case Tactic::OpenSpace: return "open_space";
    case Tactic::Wing: return "wing";
    case Tactic::Home: return "home";
    case Tactic::Mobility: return "mobility";
    case Tactic::Block: return "block";
    case Tactic::Mark: return "mark";
  }
  return "?";
}

struct DesirableState {
  Tactic tactic = Tactic::Goal;
  Vec2 point;          ///< where the state is, team frame
  double value = 0.0;  ///< the state's own quality (e.g. the openness of an open-space point)
};

/// The one distance metric D of both evaluations: metres from a result point to the state.
inline double state_distance(Vec2 result, const DesirableState& s) { return result.dist(s.point); }

}  // namespace gliders::agent
