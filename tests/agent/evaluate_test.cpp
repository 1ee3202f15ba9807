// The two evaluations: tropism prefers forward results; tactics maps each action to its own
// desirable state (shot -> goal, wing action -> wing, midfield -> open space); the teams.
#include <gtest/gtest.h>

#include <cmath>

#include "gliders/agent/evaluate.h"
#include "gliders/agent/teams.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;

ActionCandidate result_at(Vec2 ball, ActionKind kind = ActionKind::Dribble, int margin = 5) {
  ActionCandidate a;
  a.kind = kind;
  a.plan.target = ball;
  a.margin = margin;
  a.result.ball = ball;
  a.result.holder = 7;
  a.result.time = 5;
  a.result.margin = margin;
  a.result.scored = kind == ActionKind::Shoot;
  return a;
}

Scene midfield_scene() {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.offside_line_x = 25.0;
  const Vec2 opp[] = {{10, -15}, {10, 0}, {10, 15}, {25, -20}, {25, -7}, {25, 7}, {25, 20}, {50, 0}};
  int unum = 2;
  for (Vec2 p : opp) s.opponents.push_back(player(Team::Theirs, unum++, p, 180.0));
  s.teammates.push_back(player(Team::Ours, 9, {18, 8}));
  s.teammates.push_back(player(Team::Ours, 11, {15, 26}));
  return s;
}

TEST(Tropism, ValueIsXPlusGoalProximity) {
  EXPECT_DOUBLE_EQ(TropismEvaluator::value({30, 0}), 30.0 + (40.0 - 22.5));
  EXPECT_DOUBLE_EQ(TropismEvaluator::value({0, 0}), 0.0);
}

TEST(Tropism, PrefersForwardResults) {
  TropismEvaluator e;
  e.prepare(midfield_scene());
  const auto fwd = result_at({12, 0}), back = result_at({-5, 0});
  EXPECT_LT(e.rate(fwd, e.state_for(fwd), 1), e.rate(back, e.state_for(back), 1));
  EXPECT_EQ(e.state_for(fwd).tactic, Tactic::Goal);
  EXPECT_EQ(e.states().size(), 1u);
}

TEST(Tropism, ScoringShotBeatsEverything) {
  TropismEvaluator e;
  e.prepare(midfield_scene());
  const auto shot = result_at({53, 0}, ActionKind::Shoot, 1), run = result_at({45, 0});
  EXPECT_LT(e.rate(shot, e.state_for(shot), 2), e.rate(run, e.state_for(run), 1));
}

TEST(Tactics, ShotAndCrossAimAtTheGoal) {
  TacticsEvaluator e;
  e.prepare(midfield_scene());
  EXPECT_EQ(e.state_for(result_at({53, 1}, ActionKind::Shoot)).tactic, Tactic::Goal);
  EXPECT_EQ(e.state_for(result_at({44, 3}, ActionKind::Cross)).tactic, Tactic::Goal);
  EXPECT_EQ(e.state_for(result_at({40, 5}, ActionKind::LeadPass)).tactic, Tactic::Goal);  // in the box
}

TEST(Tactics, WingActionAimsAtItsWing) {
  TacticsEvaluator e;
  e.prepare(midfield_scene());
  const DesirableState left = e.state_for(result_at({15, 25}, ActionKind::LeadPass));
  EXPECT_EQ(left.tactic, Tactic::Wing);
  EXPECT_GT(left.point.y, 0.0);
  const DesirableState right = e.state_for(result_at({15, -25}));
  EXPECT_EQ(right.tactic, Tactic::Wing);
  EXPECT_LT(right.point.y, 0.0);
}

TEST(Tactics, MidfieldActionAimsAtOpenSpace) {
  TacticsEvaluator e;
  e.prepare(midfield_scene());
  const DesirableState st = e.state_for(result_at({5, 4}));
  EXPECT_EQ(st.tactic, Tactic::OpenSpace);
  // the states on offer: the goal first, both wings, open-space points
  ASSERT_GE(e.states().size(), 4u);
  EXPECT_EQ(e.states()[0].tactic, Tactic::Goal);
  EXPECT_EQ(e.states()[1].tactic, Tactic::Wing);
  EXPECT_EQ(e.states()[3].tactic, Tactic::OpenSpace);
}

TEST(Tactics, RatingIsTheMetricToItsOwnStateMinusTheStateValue) {
  TacticsEvaluator e;
  e.prepare(midfield_scene());
  const auto a = result_at({5, 4});
  const DesirableState st = e.state_for(a);
  EvalConfig cfg;
  // the nearest opponent of (5, 4) is (10, 0): the result's openness is sqrt(41) m
  const double free_a = cfg.result_openness_weight * std::sqrt(41.0);
  EXPECT_NEAR(e.rate(a, st, 1), state_distance(a.result.ball, st) - st.value - free_a + shared_terms(a.result, 1, cfg),
              1e-9);
  // and the goal state has value 0: D(result, goal) alone (and (40, 0) is 10 m from (50, 0): capped)
  const auto in_box = result_at({40, 0});
  EXPECT_NEAR(e.rate(in_box, e.state_for(in_box), 1),
              12.5 - cfg.result_openness_weight * cfg.result_openness_cap + shared_terms(in_box.result, 1, cfg), 1e-9);
}

TEST(Tactics, AFreeReceiverRatesBetter) {
  TacticsEvaluator e;
  Scene s = midfield_scene();
  s.opponents[1].pos = {10, 2.5};
  e.prepare(s);
  // the same distance to the same state, one result next to that opponent
  const DesirableState st{Tactic::OpenSpace, {20, 0}, 0.0};
  const auto crowded = result_at({10, 2}), free = result_at({10, -2});
  EXPECT_NEAR(e.rate(crowded, st, 1) - e.rate(free, st, 1), EvalConfig{}.result_openness_weight * (4.5 - 0.5), 1e-9);
}

TEST(Tactics, AcceptsAContestedActionOnlyWhenItAimsAtTheGoalInTheirHalf) {
  TacticsEvaluator tactics;
  TropismEvaluator tropism;
  tactics.prepare(midfield_scene());
  tropism.prepare(midfield_scene());
  const EvalConfig cfg;
  ASSERT_LT(cfg.attack_risk_x, 40.0);
  const auto contested_attack = result_at({40, 0}, ActionKind::ThroughPass, 0);
  const auto contested_midfield = result_at({5, 4}, ActionKind::Pass, 0);
  const auto safe_midfield = result_at({5, 4}, ActionKind::Pass, cfg.min_margin);
  const auto lost = result_at({40, 0}, ActionKind::ThroughPass, -1);
  EXPECT_EQ(tactics.state_for(contested_attack).tactic, Tactic::Goal);
  EXPECT_TRUE(tactics.accepts(contested_attack, tactics.state_for(contested_attack)));
  EXPECT_FALSE(tactics.accepts(contested_midfield, tactics.state_for(contested_midfield)));
  EXPECT_TRUE(tactics.accepts(safe_midfield, tactics.state_for(safe_midfield)));
  EXPECT_FALSE(tactics.accepts(lost, tactics.state_for(lost)));
  // tropism takes what the generator offers (its min margins decide)
  EXPECT_TRUE(tropism.accepts(contested_midfield, tropism.state_for(contested_midfield)));
}

TEST(Tactics, SharedTermsAreTheSameForBoth) {
  const auto safe = result_at({5, 4}, ActionKind::Dribble, 6), risky = result_at({5, 4}, ActionKind::Dribble, 1);
  for (int which = 0; which < 2; ++which) {
    TropismEvaluator t;
    TacticsEvaluator g;
    Evaluator& e = which == 0 ? static_cast<Evaluator&>(t) : g;
    e.prepare(midfield_scene());
    EXPECT_NEAR(e.rate(risky, e.state_for(risky), 1) - e.rate(safe, e.state_for(safe), 1), 0.5 * 5, 1e-9) << e.name();
  }
}

TEST(Teams, ConfigurationsByName) {
  const auto names = team_names();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(team_config("base")->holder, HolderEvaluation::Tropism);
  EXPECT_EQ(team_config("base")->positioning, OffBallPositioning::Formation);
  EXPECT_EQ(team_config("gliders")->holder, HolderEvaluation::Tactics);
  EXPECT_EQ(team_config("gliders")->positioning, OffBallPositioning::DesirableStates);
  EXPECT_EQ(team_config("gliders_holder")->positioning, OffBallPositioning::Formation);
  EXPECT_EQ(team_config("gliders_position")->holder, HolderEvaluation::Tropism);
  EXPECT_FALSE(team_config("nope").has_value());
  // the tactics holder lets the generator offer contested candidates (accepts() filters them)
  const double risk_x = EvalConfig{}.attack_risk_x;
  EXPECT_EQ(team_config("gliders")->search.gen.contested_from_x, risk_x);
  EXPECT_EQ(team_config("gliders_holder")->search.gen.contested_from_x, risk_x);
  EXPECT_GT(team_config("base")->search.gen.contested_from_x, 100.0);
  EXPECT_GT(team_config("gliders_position")->search.gen.contested_from_x, 100.0);
}

}  // namespace
}  // namespace gliders::agent
