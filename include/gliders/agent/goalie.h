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

/// A ball on its way into our goal (between the posts, with a margin) that the goalie may catch:
/// the earliest point of its path inside our penalty area that he reaches within his catch
/// length by the step the ball gets there. `reachable` is false when no point is reached in
/// time; `point` is then the path point he comes closest to being in time for (the best try).
struct ShotSave {
  Vec2 point;
  int ball_steps = 0;  ///< steps from now until the ball is at `point`
  int reach_steps = 0; ///< steps the goalie needs to be within catch length of `point`
  bool reachable = false;
};
/// nullopt when the ball's velocity is unknown or its path does not enter the goal mouth.
std::optional<ShotSave> shot_save_point(const Scene& s);
/// The goalie's answer to a shot (shot_save_point): a full-power run to the catch point,
/// nullopt when there is no shot. Once there, he waits facing the ball for the catch.
std::optional<Act> goalie_save(const Scene& s);

/// At his position: turn the body across the line to the ball (nullopt when it is within 15
/// degrees of that), so that a shot to either side is met by dashing forwards or backwards.
std::optional<Act> goalie_stance(const Scene& s);

struct GoalieFreeKickState {
  int mode_cycles = 0;  ///< cycles since the free kick started
  int moves_done = 0;   ///< moves done since the catch
};
/// The goalie holding the ball after a catch: one move to the side away from the opponents,
/// then (after `wait` cycles) a pass to a free teammate or a long clearing kick.
Act goalie_free_kick(const Scene& s, const GoalieFreeKickState& st, int wait = 20);

}  // namespace gliders::agent
