#pragma once
// Defending a dribbler: stand in his way before he gets there.
//
// Why: a dribbler runs almost as fast as a defender, so a defender who chases him from behind
// never catches up, and one who waits at his formation spot is dribbled past. The block point
// is the earliest point of the dribbler's way to our goal that a defender reaches before him;
// the defender who gets to his own block point first takes it, the others keep their shape.
#include <optional>

#include "gliders/agent/intercept.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

struct BlockDef {
  double dribble_speed = 0.85;  ///< m per step the dribbler is assumed to move with the ball
  int horizon = 40;             ///< steps of his way that are tried
  double control = 0.9;         ///< m: within this of the way counts as blocking it
  double goal_side = 1.0;       ///< m: the block point stands this far goal side of the way
  /// the opponent must control the ball within this many steps (a dribbler who kicks the ball
  /// far ahead of him needs up to about ten)
  int max_dribbler_steps = 12;
  /// How much his way follows the ball's current direction rather than the line to our goal
  /// (0 = straight at the goal; a winger runs down the line first and cuts in late).
  double heading_weight = 0.7;
  double heading_min_speed = 0.4;  ///< m/step: a slower ball says nothing about his way
};

inline BlockDef DefaultBlockDef() { return {}; }

struct BlockPlan {
  Vec2 point;        ///< where to stand
  int steps = 0;     ///< the dribbler's steps until he is there
  int blocker = 0;   ///< unum of our player who blocks first (self possibly)
};

/// The dribbler's position after `t` steps: from where he controls the ball, along `dir` (a unit
/// vector, dribble_direction) at the dribble speed, kept on the pitch (his first `start` steps
/// spent reaching the ball).
Vec2 dribbler_position(Vec2 start_point, Vec2 dir, int start, int t, const BlockDef& def = DefaultBlockDef());
/// The direction of his way from `start`: the line to our goal, turned towards the direction
/// the ball moves in when it moves fast enough (a dribble kicked ahead of him) and not away
/// from our goal.
Vec2 dribble_direction(const Scene& s, Vec2 start, const BlockDef& def = DefaultBlockDef());

/// The block against the opponent who gets to the ball first, if he controls it soon: the
/// earliest step of his way that some field player of ours (self included, goalie excluded)
/// reaches in time, and who. nullopt when their player does not get the ball soon.
std::optional<BlockPlan> block_plan(const Scene& s, const InterceptTable& table,
                                    const BlockDef& def = DefaultBlockDef());

}  // namespace gliders::agent
