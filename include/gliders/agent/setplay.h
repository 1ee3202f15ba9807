#pragma once
// Set plays: who takes our restarts, where the others stand, how long the taker waits.
#include <optional>

#include "gliders/agent/formation.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

/// Our player who takes the current restart: the goalie for goal kicks (and free kicks in our
/// penalty area), otherwise the field player nearest to the ball (self included; ties to self).
int set_play_taker(const Scene& s);

/// Cycles the taker waits at the ball before kicking (teammates get into place). Always well
/// below drop_ball_time so the restart never becomes a drop ball.
int set_play_wait(const Scene& s);

/// Position for a player who does not take the restart: the set-play formation; against
/// their restart at least 9.15 m (+ margin) from the ball and out of their penalty area at
/// their goal kick; always behind the offside line.
Vec2 set_play_position(const Scene& s, const FormationSet& f, int unum);

/// Whether the ball of `plan` comes to rest out of our penalty area (with a 3 m margin): a goal
/// kick is in play only once the ball has left the area, and only the taker may play it before.
bool leaves_own_area(const Scene& s, const KickPlan& plan);

/// The taker's action: walk to the ball, wait, then pass/shoot/clear with a (multi-step) kick.
Act set_play_taker_action(const Scene& s, int mode_cycles);

/// Position of `unum` before kick-off (move command), from the before-kick-off formation; the
/// kick-off taker (11) comes to the centre spot for our kick-off.
Vec2 kick_off_position(const Scene& s, const FormationSet& f, int unum);

}  // namespace gliders::agent
