#pragma once
// Intercept table: for the free ball (simulated with decay) the first step at which each
// player can touch it, with the player's reach modelled by turn + dash of his player type.
#include <cmath>
#include <optional>
#include <vector>

#include "gliders/agent/skills.h"

namespace gliders::agent {

/// Steps a player needs until his position is within `control` of `target`: turns (each turn
/// covers 180 / (1 + inertia_moment * speed) degrees, speed decaying) plus full-power dashes
/// (the type's dash distance table), with the drift of the current velocity. Callers that only
/// ask "within `cap` steps?" pass it: counting stops past it (the result is then > cap).
int player_reach_steps(const PlayerType& t, const ServerParams& sp, Vec2 pos, Vec2 vel,
                       double body, Vec2 target, double control, bool body_known = true,
                       int cap = 1 << 20);

/// A cheap lower bound of player_reach_steps (no turns, every step at the type's top speed,
/// the whole drift of the current velocity towards the target): callers skip the full model
/// when even this bound cannot change their answer.
inline int reach_steps_lower_bound(const PlayerType& t, Vec2 pos, Vec2 vel, Vec2 target, double control) {
  const double reach = pos.dist(target) - control - vel.r() / (1.0 - t.player_decay);
  if (!(reach > 0.0)) return 0;  // also for NaN input: never cast a NaN to int
  return static_cast<int>(std::ceil(reach / t.player_speed_max - 1e-6));
}

struct InterceptEntry {
  int unum = 0;
  int steps = kUnknownCount;  ///< first ball step at which the player reaches the ball
  Vec2 point;                 ///< ball position at that step
};

struct InterceptTable {
  InterceptEntry self;
  InterceptEntry teammate;  ///< fastest teammate (not self)
  InterceptEntry opponent;  ///< fastest opponent
  std::vector<InterceptEntry> teammates, opponents;  ///< every tracked player
  bool we_are_fastest() const { return self.steps <= teammate.steps; }
  bool our_ball() const { return std::min(self.steps, teammate.steps) < opponent.steps; }
};

/// Builds the table for the ball of `s`, up to `max_steps` ball steps. Players tracked with
/// stale positions (pos_count) are treated as having moved towards the ball meanwhile
/// (their reach is reduced by pos_count steps, at most 3, for opponents only).
InterceptTable intercept_table(const Scene& s, int max_steps = 60);

/// The skill: go to the own intercept point (turn/dash); nullopt if the ball is kickable.
std::optional<Act> body_intercept(const Scene& s, const InterceptTable& table);

}  // namespace gliders::agent
