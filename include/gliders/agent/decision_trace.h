#pragma once
// What a decision policy chose this cycle and why: the input of the debug stream (the chosen
// action, its tactic and desirable state, the best candidates with their ratings), which the
// log player draws as an overlay.
//
// Frame: the team frame (we attack +x), metres; the writer of the stream converts to the
// field frame. Ratings: lower is better (r = D(result, state), best = argmin).
#include <string>
#include <vector>

#include "gliders/agent/desirable_state.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

struct TraceCandidate {
  std::string kind;   ///< "pass", "dribble", "shoot", "hold", "self_pass", "cross", "home", "mark"...
  Vec2 target;        ///< where the action sends the ball (holder) or the player (positioning)
  DesirableState state;  ///< the candidate's own desirable state
  double rating = 0.0;   ///< lower is better
  int receiver = 0;      ///< pass receiver unum, 0 for none
  int depth = 1;         ///< chain length of the candidate (1 = a single action, 0 = not from a search)
  /// The state's tactic name when it is none of the desirable-state tactics (e.g. "ball" for a
  /// set-play kick or an intercept); empty = tactic_name(state.tactic).
  std::string tactic;
};

struct DecisionTrace {
  int cycle = -1;        ///< game cycle of the decision; -1 = nothing traced this cycle
  int unum = 0;
  std::string role;      ///< "holder", "position", or a decision outside both (action_trace.h)
  TraceCandidate chosen;
  std::vector<TraceCandidate> top;       ///< best first, a few
  std::vector<DesirableState> states;    ///< the desirable states on offer this cycle
  int nodes = 0;                         ///< search nodes evaluated (holder)
  double think_us = 0.0;                 ///< time the decision took, microseconds

  void clear() { *this = DecisionTrace{}; }
};

/// The trace seen from the other end of the field (a decision taken on a 180-degree rotated
/// scene, e.g. the penalty taker attacking the goal at x < 0).
inline void rotate_180(DecisionTrace& t) {
  const auto flip = [](TraceCandidate& c) {
    c.target = -c.target;
    c.state.point = -c.state.point;
  };
  flip(t.chosen);
  for (auto& c : t.top) flip(c);
  for (auto& s : t.states) s.point = -s.point;
}

}  // namespace gliders::agent
