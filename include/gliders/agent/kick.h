#pragma once
// Kicks: one step and multi-step ("smart") kicks that bring the ball to a target velocity.
//
// The multi-step search is a small kick table: intermediate ball positions on rings inside
// the kickable area around the player's predicted position. A 2-step kick first places the
// ball at such a point (where the kick rate is good and opponents cannot reach it), then kicks
// it to the target velocity; a 3-step kick places it twice. Self motion is predicted with the
// player's decay (a kick does not move the player). Noise is ignored.
#include <optional>

#include "gliders/agent/skills.h"

namespace gliders::agent {

struct KickResult {
  Act first;               ///< the kick to send now
  int steps = 0;           ///< 1..3 kicks in total
  Vec2 final_vel;          ///< the ball's velocity after the last kick (predicted)
  double speed_error = 0;  ///< | |final_vel| - requested speed |
};

/// Acceleration the kick gives per power unit times maxpower, clamped to ball_accel_max: the
/// largest acceleration available for a ball at `ball` (relative rate of spec 4.6).
double max_kick_accel(const Scene& s, Vec2 self, double body, Vec2 ball);

/// One kick that gives the ball (at `ball_pos` with `ball_vel`) the velocity `target_vel`;
/// nullopt if the power would exceed maxpower or the speed the ball limit.
std::optional<Act> one_step_kick(const Scene& s, Vec2 self_pos, Vec2 ball_pos, Vec2 ball_vel,
                                 Vec2 target_vel);

/// The fastest ball in direction `dir` one kick can give now (clamped at ball_speed_max).
double max_one_step_speed(const Scene& s, double dir);

struct SmartKickOptions {
  int max_steps = 3;
  double speed_tolerance = 0.1;  ///< a plan within this of the requested speed is "exact"
  double opponent_margin = 0.3;  ///< intermediate points keep this clearance to opponents' kick areas
};

/// Kick the ball towards `target` with first speed `speed` using 1..max_steps kicks. If the
/// speed cannot be reached, the plan that reaches the highest speed (at most `speed`) is
/// returned. nullopt only if the ball is not kickable.
std::optional<KickResult> smart_kick(const Scene& s, Vec2 target, double speed,
                                     const SmartKickOptions& opt = {});

/// The ball's path from `pos` with `vel` crosses our goal line (x = -52.5, team frame) between
/// the posts widened by `margin` before it stops.
bool heads_into_our_goal(const ServerParams& sp, Vec2 pos, Vec2 vel, double margin = 1.0);

/// One full-power kick in the direction (of 36 round the body) that leaves the ball moving
/// furthest away from our goal and not into it. For a ball that no planned kick can turn: a
/// shot or a deflection running at our goal through a defender's feet.
std::optional<Act> deflect_kick(const Scene& s);

/// Stop the ball (kill its velocity) if one kick can; otherwise slow it down as much as possible.
std::optional<Act> stop_ball(const Scene& s);

/// Keep the ball: kick it to a point inside the kickable area, away from the opponents,
/// where it will rest next cycle (for waiting in set plays and under pressure).
std::optional<Act> hold_ball(const Scene& s);

}  // namespace gliders::agent
