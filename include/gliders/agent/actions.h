#pragma once
// The ball holder's candidate actions and their predicted results, for the chain search
// (chain_search.h) and the evaluators (evaluate.h).
//
// A ChainState is "one of ours controls the ball at this point, this many steps from now".
// From a state the generators produce passes (direct, lead, through, crosses: several receive
// points per teammate), dribbles (many directions and lengths), self passes (long kicks into
// space that the holder runs onto), shots and hold. Every candidate is checked against the
// opponents' reach with the intercept model (opponent_margin, player_reach_steps) and carries
// its result state: ball position, next holder, time, safety margin.
//
// The opponents of a successor state are moved towards the ball by the elapsed time (a crude
// "they close in" model: the chain search must not believe in a second pass through a gap
// that closes while the first pass travels).
//
// Frame: the team frame (we attack +x), metres, steps.
#include <cstdint>
#include <string_view>
#include <vector>

#include "gliders/agent/skills.h"

namespace gliders::agent {

enum class ActionKind : std::uint8_t { Pass, LeadPass, ThroughPass, Cross, Dribble, SelfPass, Shoot, Hold };

constexpr std::string_view action_kind_name(ActionKind k) {
  switch (k) {
    case ActionKind::Pass: return "pass";
    case ActionKind::LeadPass: return "lead_pass";
    case ActionKind::ThroughPass: return "through_pass";
    case ActionKind::Cross: return "cross";
    case ActionKind::Dribble: return "dribble";
    case ActionKind::SelfPass: return "self_pass";
    case ActionKind::Shoot: return "shoot";
    case ActionKind::Hold: return "hold";
  }
  return "?";
}

/// The family a kind is executed (and labelled) as: "pass", "dribble", "shoot" or "hold".
constexpr std::string_view action_family(ActionKind k) {
  switch (k) {
    case ActionKind::Pass: case ActionKind::LeadPass: case ActionKind::ThroughPass: case ActionKind::Cross:
      return "pass";
    case ActionKind::Dribble: case ActionKind::SelfPass: return "dribble";
    case ActionKind::Shoot: return "shoot";
    case ActionKind::Hold: return "hold";
  }
  return "?";
}

/// One of ours controls the ball at `ball`, `time` steps from now.
struct ChainState {
  Vec2 ball;
  int holder = 0;        ///< unum of the holder (ours)
  int time = 0;          ///< steps from now
  int margin = 1000;     ///< the smallest safety margin of the actions that led here
  bool scored = false;   ///< a shot that scores ends here (ball in their goal)
};

struct ActionCandidate {
  ActionKind kind = ActionKind::Hold;
  KickPlan plan;         ///< target, first speed, ball steps, receiver; plan.kind = family
  ChainState result;     ///< the predicted state after the action
  int margin = 1000;     ///< steps the fastest opponent lags behind the ball (higher = safer)
};

struct ActionGenConfig {
  int min_pass_margin = 1;        ///< opponents must lag at least this many steps
  /// dribbles keep one step more: against helios-base two in three dribbles in midfield with a
  /// one-step margin were taken off us
  int min_dribble_margin = 2;
  /// Passes, dribbles and shots whose target lies beyond this x need one step less margin (a
  /// contested ball in their half); the evaluator decides which of those it accepts
  /// (Evaluator::accepts). A huge value (the default) = never.
  double contested_from_x = 1e9;
  int min_shot_margin = 1;
  double max_pass_dist = 38.0;
  double min_pass_dist = 3.0;
  double shoot_range = 25.0;      ///< shots only from this close to the goal centre
  double max_kick_speed = 2.7;    ///< what a (multi-step) kick usually achieves
  bool lead_passes = true;
  bool through_passes = true;
  bool self_passes = true;
  double opponent_close_in = 0.6; ///< metres per elapsed step the opponents move towards the ball
  /// m: an opponent this close to the ball can tackle it before a multi-step kick is done, so
  /// the first action of a chain must then be a single kick (ball_under_pressure)
  double pressure_dist = 3.2;
};

/// An opponent seen recently is within `dist` of the ball: a kick that needs more than one
/// step (the ball first moved round the player) would likely be tackled or kicked away meanwhile.
bool ball_under_pressure(const Scene& s, double dist);

/// The moving parts of a search: the root scene (self included among the teammates, an
/// assumed goalie when theirs is not seen) and a scratch copy whose players are moved for the
/// state being expanded. Built once per decision.
class ActionContext {
 public:
  ActionContext(const Scene& root, ActionGenConfig cfg = {});
  const ActionGenConfig& config() const { return cfg_; }
  const Scene& root() const { return root_; }
  /// The root state: self holds the ball now.
  ChainState root_state() const;
  /// Every candidate action from `from` (safe ones only, see ActionGenConfig).
  std::vector<ActionCandidate> generate(const ChainState& from);
  /// Candidate margin checks done so far (for the node count of the search).
  int checks() const { return checks_; }

 private:
  void prepare(const ChainState& from);
  void add_passes(const ChainState& from, std::vector<ActionCandidate>& out);
  void add_dribbles(const ChainState& from, std::vector<ActionCandidate>& out);
  void add_shots(const ChainState& from, std::vector<ActionCandidate>& out);
  bool try_pass(const ChainState& from, const PlayerObject& receiver, Vec2 target, double end_speed,
                ActionKind kind, std::vector<ActionCandidate>& out);
  ActionGenConfig cfg_;
  Scene root_;
  Scene work_;  ///< root_ with the players moved for the state being expanded
  int checks_ = 0;
  bool pressure_ = false;  ///< first actions are single kicks (ball_under_pressure)
  /// The first speed an action from `from` in direction `dir` can have: `speed`, or at most
  /// what one kick gives when the root is under pressure.
  double first_speed_cap(const ChainState& from, Vec2 target, double speed) const;
};

/// Margins are counted up to this many steps (more is "safe" for every rating).
inline constexpr int kMarginCap = 10;

/// opponent_margin (skills.h) made cheap for the search: the ball's path is computed once,
/// opponents far from its line are skipped with one bound, the count stops at `cap` and
/// returns as soon as the margin is below `need` (the candidate is rejected then anyway).
int path_margin(const Scene& s, Vec2 from, Vec2 vel, int max_steps, bool goalie_catch, int need, int cap);

/// Convenience: every candidate from the root of `s` (self holds the ball).
std::vector<ActionCandidate> generate_actions(const Scene& s, const ActionGenConfig& cfg = {});

}  // namespace gliders::agent
