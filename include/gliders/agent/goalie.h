#pragma once
// Goalie skills: positioning between ball and goal, catch, and the free kick after a catch.
#include <optional>

#include "gliders/agent/skills.h"

namespace gliders::agent {

/// Where the goalie stands: on the line from the goal centre to the ball, closer to the goal
/// line the nearer the ball, inside the goal area.
Vec2 goalie_position(const Scene& s);

/// Catch now if the ball is inside the reliable catch area, play is on, the ball is in our
/// penalty area and the catch ban is over. `back_pass_risk`: the last touch was ours (then a
/// catch would be a back-pass offence, so it is not attempted).
std::optional<Act> goalie_catch(const Scene& s, bool back_pass_risk);

struct GoalieFreeKickState {
  int mode_cycles = 0;  ///< cycles since the free kick started
  int moves_done = 0;   ///< moves done since the catch
};
/// The goalie holding the ball after a catch: one move to the side away from the opponents,
/// then (after `wait` cycles) a pass to a free teammate or a long clearing kick.
Act goalie_free_kick(const Scene& s, const GoalieFreeKickState& st, int wait = 20);

}  // namespace gliders::agent
