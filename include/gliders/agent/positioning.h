#pragma once
// Off-ball positioning with several desirable states (issue 5, section 4).
//
// A player without the ball weighs candidate positions, each aimed at its own desirable
// state (desirable_state.h), and picks the one of lowest rating:
//   * Home      -- the formation's position for the current ball;
//   * Mobility  -- a point of open space near home where a pass can reach it (our ball only):
//                  the opponents' Voronoi vertices (open_space.h) plus a ring around home;
//   * Mark      -- goal-side next to a dangerous opponent (their ball only);
//   * Block     -- on the line from a dangerous opponent to our goal, a few metres off him
//                  (their ball only).
// Every candidate is rated by the same formula around the one metric D = state_distance:
//     r = travel_weight * D(self, S) + shape_weight(tactic) * D(S.point, home) - S.value
// (lower is better). S.value is the state's own quality in metres of "worth": receivability
// (openness, pass lane, forward progress) for Home/Mobility on our ball, danger of the
// opponent for Mark/Block on theirs. D(self, S) prefers what is reachable soon; the shape term
// keeps the team's formation (nobody wanders far from home for little gain).
//
// Marking/blocking goes through one deterministic matching (assign_markers): only the
// `markers` players with the deepest formation homes (the defensive roles) take part, each
// dangerous opponent gets at most one of them, and every player that computes it from the
// same view gets the same answer. The fastest teammate to the ball (who chases it) is left
// out.
//
// Frame: the team frame (we attack +x), metres; time in cycles.
#include <array>
#include <vector>

#include "gliders/agent/decision_trace.h"
#include "gliders/agent/desirable_state.h"
#include "gliders/agent/formation.h"
#include "gliders/agent/intercept.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

struct PositioningDef {
  // ---- the common terms (units: metres of rating per metre) ----
  double travel_weight = 0.35;         ///< per metre from self to the state (reachable soon)
  double mobility_shape_weight = 0.5;  ///< per metre a mobility point lies off home
  double control_shape_weight = 0.25;  ///< per metre a mark/block point lies off home

  // ---- mobility (our ball) ----
  double mobility_radius = 10.0;   ///< m: candidates farther from home are dropped
  double ring_radius = 5.0;        ///< m: the ring of fallback candidates around home
  int ring_points = 8;             ///< points on that ring
  double open_weight = 1.2;        ///< value per metre to the nearest opponent ...
  double open_cap = 7.0;           ///< ... counted up to this many metres
  double lane_weight = 0.6;        ///< value per metre of pass-lane clearance ...
  double lane_cap = 5.0;           ///< ... counted up to this many metres
  double lane_slope = 0.25;        ///< m of clearance an opponent needs per m along the lane
  double forward_weight = 0.15;    ///< value per metre of x (towards their goal)
  double spacing = 6.0;            ///< m: closer to a teammate than this costs ...
  double spacing_weight = 0.8;     ///< ... this much value per metre of the shortfall
  double holder_min_dist = 6.0;    ///< m: mobility points closer to the ball are dropped
  double offside_margin = 1.0;     ///< m: candidates stay this far behind the offside line

  // ---- field control (their ball) ----
  int markers = 7;                 ///< players (deepest homes, goalie excluded) that may mark: defenders and midfielders
  int max_dangerous = 7;           ///< opponents considered, by danger
  double danger_range = 40.0;      ///< m from our goal at which an opponent's danger is 0
  double max_mark_from_home = 22.0;///< m: a marker's home must be this close to his opponent
  double mark_dist = 1.5;          ///< m: the mark point, goal side of the opponent
  double block_dist = 5.0;         ///< m: the block point on the opponent -> our goal line
  double mark_weight = 18.0;       ///< value of marking an opponent of danger 1
  double block_weight = 11.0;      ///< value of blocking an opponent of danger 1
  double holder_block_bonus = 4.0; ///< extra block value against the opponent at the ball

  // ---- input filter and output ----
  int max_pos_count = 20;          ///< opponents seen longer ago are ignored
  int trace_top = 5;               ///< candidates kept in the decision trace
};

/// The defaults above (units in the field comments).
inline PositioningDef DefaultPositioningDef() { return {}; }

struct PositionCandidate {
  Vec2 point;            ///< where the player would go
  DesirableState state;  ///< the candidate's own desirable state (tactic, point, value)
  double rating = 0.0;   ///< lower is better
  int opponent = -1;     ///< Mark/Block: index into Scene::opponents, else -1
};

struct PositionChoice {
  PositionCandidate chosen;
  std::vector<PositionCandidate> candidates;  ///< every rated candidate, best first
  bool our_ball = false;                      ///< which situation was assumed
};

/// One marker -> opponent pair of the matching.
struct MarkAssignment {
  int unum = 0;      ///< our player
  int opponent = 0;  ///< index into Scene::opponents
};

/// The deterministic marking matching for the view of `s` (see the file comment), with the
/// formation `homes` (index unum-1). `chaser` (0 = none) is left out.
std::vector<MarkAssignment> assign_markers(const Scene& s, const std::array<Vec2, 11>& homes, int chaser,
                                           const PositioningDef& def = DefaultPositioningDef());

/// Danger of an opponent at `p`, in [0, 1]: 1 at our goal, 0 beyond def.danger_range.
double opponent_danger(Vec2 p, const PositioningDef& def);

// ---- the ratings, one per tactic (lower is better) ----
double rate_home(const Scene& s, const DesirableState& home, const PositioningDef& def);
double rate_mobility(const Scene& s, const DesirableState& state, Vec2 home, const PositioningDef& def);
double rate_control(const Scene& s, const DesirableState& state, Vec2 home, const PositioningDef& def);

/// How good a point is to receive a pass from `from` (value in metres, higher = better):
/// openness + pass-lane clearance + forward progress - crowding by teammates.
double receive_value(const Scene& s, Vec2 p, Vec2 from, const PositioningDef& def);

/// The choice for self (s.self.unum) with formation `f` (the caller picks offense/defense) and
/// the intercept table of `s` (who gets the ball first; the chaser is left out of marking).
PositionChoice choose_position(const Scene& s, const Formation& f, const InterceptTable& table,
                               const PositioningDef& def = DefaultPositioningDef());

/// Turn/dash to the chosen point (or face the ball when there), labelled "position_<tactic>".
/// Home and mobility points are approached with `calm_power` (positioning_dash_power), mark
/// and block points at full power.
Act go_to_position(const Scene& s, const PositionChoice& c, double calm_power = 100.0);

/// The decision trace of a choice: role "position", the chosen and the top candidates.
DecisionTrace position_trace(const Scene& s, const PositionChoice& c, const PositioningDef& def = DefaultPositioningDef());

}  // namespace gliders::agent
