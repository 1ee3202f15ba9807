// Tropism (agent2d) and tactics (Gliders2012) evaluations of action chains (see evaluate.h).
#include "gliders/agent/evaluate.h"

#include <algorithm>
#include <cmath>

#include "gliders/agent/open_space.h"

namespace gliders::agent {

namespace {

const Vec2 kGoal{kPitchHalfLength, 0.0};

DesirableState goal_state() { return {Tactic::Goal, kGoal, 0.0}; }

/// The distance from p to the nearest of `points`, at most `cap`.
double nearest_dist(Vec2 p, std::span<const Vec2> points, double cap) {
  double d = cap;
  for (Vec2 q : points) d = std::min(d, q.dist(p));
  return d;
}

/// dist(nearest opponent) - dist(nearest teammate), as open_space_points rates its points.
double openness(Vec2 p, std::span<const Vec2> opponents, std::span<const Vec2> teammates) {
  const double mate = teammates.empty() ? 0.0 : nearest_dist(p, teammates, 1e9);
  return nearest_dist(p, opponents, 30.0) - mate;
}

}  // namespace

double shared_terms(const ChainState& r, int depth, const EvalConfig& cfg) {
  double t = cfg.action_cost * depth + cfg.step_cost * r.time;
  t -= cfg.safety_weight * std::min(r.margin, cfg.safety_cap);
  if (r.scored) t -= cfg.shot_bonus;
  return t;
}

// ---- tropism ------------------------------------------------------------------------------
TropismEvaluator::TropismEvaluator(EvalConfig cfg) : cfg_(cfg) {}

void TropismEvaluator::prepare(const Scene&) { states_.assign(1, goal_state()); }

DesirableState TropismEvaluator::state_for(const ActionCandidate&) const { return goal_state(); }

double TropismEvaluator::value(Vec2 ball) { return ball.x + std::max(0.0, 40.0 - ball.dist(kGoal)); }

double TropismEvaluator::rate(const ActionCandidate& last, const DesirableState&, int depth) const {
  return -value(last.result.ball) + shared_terms(last.result, depth, cfg_);
}

// ---- tactics ------------------------------------------------------------------------------
TacticsEvaluator::TacticsEvaluator(EvalConfig cfg) : cfg_(cfg) {}

void TacticsEvaluator::prepare(const Scene& root) {
  std::vector<Vec2>& opp = opponents_;
  std::vector<Vec2> mates;
  opp.clear();
  for (const auto& o : root.opponents)
    if (o.pos_count <= 30) opp.push_back(o.pos);
  mates.push_back(root.self.pos);
  for (const auto& m : root.teammates)
    if (m.pos_count <= 30) mates.push_back(m.pos);
  offside_x_ = root.offside_line_x > 0.0 ? root.offside_line_x : kPitchHalfLength;
  // A state's value: its openness bonus minus its own distance to the goal, so that
  // D(result, state) - value reads as "the way to the goal through that state".
  const auto value_of = [&](Vec2 p, double open) {
    return cfg_.openness_weight * std::clamp(open, 0.0, cfg_.openness_cap) - p.dist(kGoal);
  };
  states_.clear();
  states_.push_back(goal_state());
  for (double side : {-1.0, 1.0}) {
    const Vec2 wing{44.0, side * 24.0};
    states_.push_back({Tactic::Wing, wing, value_of(wing, openness(wing, opp, mates))});
  }
  OpenSpaceDef def;
  def.offside_x = std::min(offside_x_, 48.0);
  for (const auto& p : open_space_points(opp, mates, def))
    states_.push_back({Tactic::OpenSpace, p.pos, value_of(p.pos, p.rating)});
}

Tactic TacticsEvaluator::tactic_for(const ActionCandidate& last) const {
  const Vec2 b = last.result.ball;
  if (last.result.scored || last.kind == ActionKind::Shoot || last.kind == ActionKind::Cross) return Tactic::Goal;
  const bool in_area = b.x > kPenaltyAreaX && std::fabs(b.y) < kPenaltyAreaHalfWidth;
  // in their box, in shooting distance or behind their last line: straight at the goal
  if (in_area || b.dist(kGoal) < cfg_.goal_range || b.x > offside_x_) return Tactic::Goal;
  if (b.x > 0.0 && std::fabs(b.y) > cfg_.wing_y) return Tactic::Wing;
  return Tactic::OpenSpace;
}

DesirableState TacticsEvaluator::state_for(const ActionCandidate& last) const {
  const Tactic t = tactic_for(last);
  const Vec2 b = last.result.ball;
  const DesirableState* best = nullptr;
  double best_r = 0.0;
  for (const auto& st : states_) {
    if (st.tactic != t) continue;
    if (t == Tactic::Wing && (st.point.y > 0.0) != (b.y > 0.0)) continue;
    // open space behind the result would reward running back: only states ahead of it
    if (t == Tactic::OpenSpace && st.point.x < b.x - cfg_.open_space_behind) continue;
    const double r = state_distance(b, st) - st.value;
    if (!best || r < best_r) {
      best = &st;
      best_r = r;
    }
  }
  return best ? *best : goal_state();
}

bool TacticsEvaluator::accepts(const ActionCandidate& a, const DesirableState& state) const {
  if (a.margin >= cfg_.min_margin) return true;
  const bool attacking = cfg_.attack_risk_x > 0.0 && state.tactic == Tactic::Goal && a.result.ball.x > cfg_.attack_risk_x;
  return attacking && a.margin >= 0;
}

double TacticsEvaluator::rate(const ActionCandidate& last, const DesirableState& state, int depth) const {
  double free_receiver = 0.0;
  if (!last.result.scored && cfg_.result_openness_weight > 0.0)
    free_receiver = cfg_.result_openness_weight * nearest_dist(last.result.ball, opponents_, cfg_.result_openness_cap);
  return state_distance(last.result.ball, state) - state.value - free_receiver + shared_terms(last.result, depth, cfg_);
}

}  // namespace gliders::agent
