#pragma once
// The two evaluations of the paper for the ball holder's action chains (lower rating = better,
// as in DecisionTrace):
//
//   TropismEvaluator  (agent2d): one desirable state for every action, the opponent goal;
//                     value(s) = x_ball(s) + max(0, 40 - dist(ball(s), goal)), rating = -value.
//   TacticsEvaluator  (Gliders2012): tactics(a) picks each action's own desirable state --
//                     the opponent goal, an open-space point (open_space_points: Voronoi
//                     vertices and offside-line crossings) or a wing point -- and the rating is
//                     the one metric D(result(a), tactics(a)) (state_distance) minus the
//                     state's value (its openness bonus minus its own distance to the goal, so
//                     that states of different tactics compare: the goal state has value 0),
//                     minus the openness of the result itself (a free receiver). The risk it
//                     accepts depends on the state too: an action aimed at the goal in their
//                     half may be contested (margin 0), any other must be safe (accepts()).
//
// Both add the same shared terms (shared_terms()): a large bonus for a chain that ends in a
// scoring shot, a bonus for safety (the chain's smallest opponent margin), a cost per action
// and per step. So the only difference between the two is the desirable state.
#include <span>
#include <string_view>
#include <vector>

#include "gliders/agent/actions.h"
#include "gliders/agent/desirable_state.h"

namespace gliders::agent {

struct EvalConfig {
  double shot_bonus = 1000.0;    ///< a chain ending in a scoring shot
  double safety_weight = 0.5;    ///< per step of opponent margin ...
  int safety_cap = 6;            ///< ... up to this many steps
  double action_cost = 1.0;      ///< per action of the chain (prefer short chains)
  double step_cost = 0.05;       ///< per predicted step (prefer fast chains)
  // tactics only
  double openness_weight = 0.8;  ///< metres of rating per metre of openness of a state
  double openness_cap = 10.0;
  double wing_y = 17.0;          ///< |y| beyond which an attacking-half result is a wing action
  double goal_range = 22.0;      ///< results this close to the goal aim at the goal
  double open_space_behind = 2.0; ///< open-space states at most this far behind the result
  double result_openness_weight = 0.6; ///< metres of rating per metre from the result to the
  double result_openness_cap = 8.0;    ///< nearest opponent (a free receiver), up to the cap
  /// A Goal-tactic result beyond this x may have margin 0 (the opponent arrives with the ball)
  /// instead of the usual 1: the goal is worth that risk. 0 = never. The generator must offer
  /// such candidates (ActionGenConfig::contested_from_x), see team.cpp.
  double attack_risk_x = 15.0;
  int min_margin = 1;                  ///< the margin every other accepted action keeps
};

/// The terms both evaluators share (lower = better).
double shared_terms(const ChainState& result, int depth, const EvalConfig& cfg);

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::string_view name() const = 0;
  /// Once per decision, before any rating: computes the desirable states on offer.
  virtual void prepare(const Scene& root) = 0;
  /// tactics(a): the desirable state the last action of a chain is rated against.
  virtual DesirableState state_for(const ActionCandidate& last) const = 0;
  /// The rating of a chain of `depth` actions ending with `last` (lower = better).
  virtual double rate(const ActionCandidate& last, const DesirableState& state, int depth) const = 0;
  /// The states on offer this decision (for the trace).
  virtual std::span<const DesirableState> states() const = 0;
  /// Whether the chain may contain `a`, aimed at `state` (its risk is acceptable). The default
  /// takes whatever the generator offered (its min margins are the only limit).
  virtual bool accepts(const ActionCandidate& /*a*/, const DesirableState& /*state*/) const { return true; }
};

/// agent2d's tropism: every action against the opponent goal.
class TropismEvaluator final : public Evaluator {
 public:
  explicit TropismEvaluator(EvalConfig cfg = {});
  std::string_view name() const override { return "tropism"; }
  void prepare(const Scene& root) override;
  DesirableState state_for(const ActionCandidate& last) const override;
  double rate(const ActionCandidate& last, const DesirableState& state, int depth) const override;
  std::span<const DesirableState> states() const override { return states_; }
  /// value(s) = x + max(0, 40 - dist(ball, goal)) (higher = better).
  static double value(Vec2 ball);

 private:
  EvalConfig cfg_;
  std::vector<DesirableState> states_;
};

/// Gliders2012: each action against its own desirable state tactics(a).
class TacticsEvaluator final : public Evaluator {
 public:
  explicit TacticsEvaluator(EvalConfig cfg = {});
  std::string_view name() const override { return "tactics"; }
  void prepare(const Scene& root) override;
  DesirableState state_for(const ActionCandidate& last) const override;
  double rate(const ActionCandidate& last, const DesirableState& state, int depth) const override;
  std::span<const DesirableState> states() const override { return states_; }
  /// The tactic a result belongs to (the partition of the actions).
  Tactic tactic_for(const ActionCandidate& last) const;
  /// Margin >= min_margin, or >= 0 for a Goal-tactic result beyond attack_risk_x.
  bool accepts(const ActionCandidate& a, const DesirableState& state) const override;

 private:
  EvalConfig cfg_;
  double offside_x_ = 0.0;
  std::vector<Vec2> opponents_;         ///< seen recently, for the result's openness
  std::vector<DesirableState> states_;  ///< goal first, then wings, then open space
};

}  // namespace gliders::agent
