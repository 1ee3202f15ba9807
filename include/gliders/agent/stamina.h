#pragma once
// Stamina over a full match: how hard a player without the ball may dash.
//
// Why: a player who dashes at full power whenever he moves sits at the recovery threshold by
// the middle of each half, runs at the pace of his recovery from then on and, once the stamina
// capacity is spent, cannot recover at all. Moving calmly when the game allows it keeps a
// reserve for the sprints that decide a game (an interception, a defender caught behind the ball).
#include "gliders/agent/intercept.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

struct StaminaDef {
  double recover_below = 0.5;   ///< share of stamina_max: recovery mode starts below it ...
  double recover_until = 0.7;   ///< ... and lasts until the stamina is back above this share
  double recover_pace = 25.0;   ///< in recovery mode: dash this much less than the recovery
  double calm_pace = 1.7;       ///< normal positioning: this many times the recovery per cycle
  double support_pace = 1.1;    ///< near a teammate who holds the ball
  double idle_pace = 0.5;       ///< the ball far ahead and safely ours
  double urgent_back = 10.0;    ///< m: their ball this close behind/ahead of a defender = sprint
  double danger_x = -15.0;      ///< their ball nearer our goal than this: everybody at full power
};

inline StaminaDef DefaultStaminaDef() { return {}; }

/// The power for moving without the ball. `recovering` is the caller's memory of the
/// recovery mode (hysteresis between recover_below and recover_until).
double positioning_dash_power(const Scene& s, const InterceptTable& table, bool& recovering,
                              const StaminaDef& def = DefaultStaminaDef());

}  // namespace gliders::agent
