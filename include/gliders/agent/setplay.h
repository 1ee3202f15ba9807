#pragma once
// Set plays: who takes our restarts, where the others stand, how long the taker waits.
#include <optional>

#include "gliders/agent/formation.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

/// What the set-play code needs to remember between cycles (BaseMemory holds it).
struct SetPlayState {
  int mode_cycles = 0;  ///< cycles since the play mode changed
  bool kicked = false;  ///< we kicked in this set play and nobody else touched the ball since
  bool locked = false;  ///< ... and we dashed after that kick: a second touch is a free-kick fault
  /// The team's formations (not owned); with them our kick-off taker is the player whose
  /// kick-off position is nearest the ball, which every teammate knows without seeing anybody.
  const FormationSet* formations = nullptr;
};

/// Our player who takes the current restart: the goalie for goal kicks (and free kicks in our
/// penalty area), otherwise the field player nearest to the ball (self included unless
/// locked; ties to self). A goal kick that needs a finisher goes to the nearest field player.
/// Our kick-off (with st.formations): the player placed nearest the ball by the kick-off
/// formation (the teammates' estimates are stale after the kick-off moves).
int set_play_taker(const Scene& s, const SetPlayState& st = {});

/// Our goal kick was played but the ball will stop inside our penalty area (or the goalie has
/// not kicked for long): the mode stays goal_kick until the ball leaves the area, so a field
/// player must finish it before drop_ball_time runs out (a teammate's kick after the taker's
/// is legal with proper_goal_kicks off, a second kick by a taker who dashed is a fault).
bool goal_kick_needs_finisher(const Scene& s, int mode_cycles);

/// Whether this player runs set_play_taker_action: the taker, and in our goal kick also a
/// player who has kicked already (he stays put, so that he may kick again: no dash).
bool set_play_takes(const Scene& s, const SetPlayState& st);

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

/// The taker's action: walk to the ball, wait facing it (the best kick rate), then pass/shoot/
/// clear, with one kick when one kick can do it. In a goal kick only with one kick whose ball
/// leaves the area, and after our kick no dash while the mode lasts (kick again if the ball
/// is still at our feet, else stand and let a finisher come).
Act set_play_taker_action(const Scene& s, const SetPlayState& st);

/// For a player who may not touch the ball (he dashed after his set-play kick; a collision
/// counts as a touch too): `a`, unless it brings him within reach of a ball contact in the
/// next two cycles; then the dash (or standing still) that keeps him furthest from the ball.
Act keep_clear_of_ball(const Scene& s, const Act& a);

/// Position of `unum` before kick-off (move command), from the before-kick-off formation; the
/// kick-off taker (11) comes to the centre spot for our kick-off.
Vec2 kick_off_position(const Scene& s, const FormationSet& f, int unum);

}  // namespace gliders::agent
