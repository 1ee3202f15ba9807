// BaseBrain traces every decision for the debug stream: the holder search, both positioning
// modes (formation: its single home candidate), the holder's fallback, set plays, kick-off,
// goalie, the chase for the ball; and the penalty taker's rotated scene comes back unrotated.
#include <gtest/gtest.h>

#include "gliders/agent/action_trace.h"
#include "gliders/agent/debug_stream.h"
#include "gliders/agent/decision.h"
#include "gliders/agent/goalie.h"
#include "gliders/agent/setplay.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;

BaseBrain brain(OffBallPositioning positioning) {
  BaseConfig cfg;
  cfg.positioning = positioning;
  return BaseBrain(cfg);
}

// Off the ball, a teammate nearer to it: positioning, not chasing.
Scene off_ball_scene() {
  Scene s = make_scene({-20, -10}, 0.0, {10, 10});
  s.self.unum = 2;
  s.cycle = 120;
  s.teammates.push_back(player(Team::Ours, 9, {11, 10}));
  return s;
}

TEST(DecisionTrace, FormationPositioningTracesItsHomeCandidate) {
  BaseBrain b = brain(OffBallPositioning::Formation);
  const Scene s = off_ball_scene();
  const Act a = b.decide(s);
  ASSERT_EQ(a.label.rfind("formation", 0), 0u) << a.label;
  const DecisionTrace& t = *b.trace();
  EXPECT_EQ(t.cycle, 120);
  EXPECT_EQ(t.unum, 2);
  EXPECT_EQ(t.role, "position");
  EXPECT_EQ(t.chosen.kind, "home");
  EXPECT_EQ(t.chosen.state.tactic, Tactic::Home);
  EXPECT_EQ(t.chosen.state.point, t.chosen.target);
  const Vec2 home = BaseConfig{}.formations.offense.position(2, s.ball.pos);
  EXPECT_NEAR(t.chosen.target.dist(home), 0.0, 1e-9);
  ASSERT_EQ(t.top.size(), 1u);
  EXPECT_EQ(t.top[0].kind, "home");
  ASSERT_EQ(t.states.size(), 1u);
  EXPECT_EQ(t.states[0].tactic, Tactic::Home);
}

TEST(DecisionTrace, DesirableStatePositioningTracesItsCandidates) {
  BaseBrain b = brain(OffBallPositioning::DesirableStates);
  const Scene s = off_ball_scene();
  b.decide(s);
  const DecisionTrace& t = *b.trace();
  EXPECT_EQ(t.role, "position");
  EXPECT_EQ(t.cycle, 120);
  EXPECT_FALSE(t.top.empty());
  EXPECT_FALSE(t.states.empty());
  EXPECT_FALSE(t.chosen.kind.empty());
}

TEST(DecisionTrace, HolderTracesTheSearch) {
  BaseBrain b = brain(OffBallPositioning::Formation);
  Scene s = make_scene({38, 2}, 0.0, {38.6, 2.0});
  s.cycle = 7;
  b.decide(s);
  const DecisionTrace& t = *b.trace();
  EXPECT_EQ(t.role, "holder");
  EXPECT_GT(t.nodes, 0);
  EXPECT_EQ(t.chosen.kind, "shoot");
  EXPECT_GE(t.chosen.depth, 1);
}

TEST(DecisionTrace, EachDecideStartsAFreshTrace) {
  BaseBrain b = brain(OffBallPositioning::Formation);
  Scene hold = make_scene({38, 2}, 0.0, {38.6, 2.0});
  b.decide(hold);
  ASSERT_EQ(b.trace()->role, "holder");
  Scene off = off_ball_scene();
  off.cycle = 121;
  b.decide(off);
  EXPECT_EQ(b.trace()->role, "position");
  EXPECT_EQ(b.trace()->cycle, 121);
  EXPECT_EQ(b.trace()->nodes, 0);
}

TEST(DecisionTrace, BeforeKickOffTracesTheMove) {
  BaseBrain b;
  Scene s = make_scene({10, 10}, 0.0, {0, 0});
  s.mode.type = PlayModeType::BeforeKickOff;
  s.mode.raw = "before_kick_off";
  const Act a = b.decide(s);
  ASSERT_EQ(a.body, BodyCommand::Move);
  const DecisionTrace& t = *b.trace();
  EXPECT_EQ(t.role, "kickoff");
  EXPECT_EQ(t.chosen.kind, a.label);
  EXPECT_EQ(t.chosen.target, Vec2(a.a1, a.a2));
  EXPECT_EQ(t.chosen.state.tactic, Tactic::Home);
  EXPECT_EQ(t.chosen.depth, 0);
  EXPECT_TRUE(t.top.empty());
}

TEST(DecisionTrace, TheirSetPlayTracesTheSetPlayPosition) {
  BaseBrain b;
  Scene s = make_scene({0, 0}, 0.0, {20, 30});
  s.self.unum = 4;
  s.mode.type = PlayModeType::KickIn;
  s.mode.side = Team::Theirs;
  s.mode.raw = "kick_in_r";
  s.teammates.push_back(player(Team::Ours, 9, {19, 29}));
  const Act a = b.decide(s);
  const DecisionTrace& t = *b.trace();
  EXPECT_EQ(t.role, "setplay");
  ASSERT_EQ(a.label, "setplay_defend");
  EXPECT_EQ(t.chosen.kind, a.label);
  EXPECT_EQ(t.chosen.target, set_play_position(s, FormationSet::builtin(), 4));
  EXPECT_EQ(t.chosen.state.tactic, Tactic::Home);
}

TEST(DecisionTrace, GoalieTracesItsPosition) {
  BaseBrain g;
  Scene s = make_scene({-50, 8}, 0.0, {-10, 15});  // far from his place for a ball up the field
  s.self.goalie = true;
  s.self.unum = 1;
  const Act a = g.decide(s);
  ASSERT_EQ(a.label.rfind("goalie_position", 0), 0u) << a.label;
  EXPECT_EQ(g.trace()->role, "goalie");
  EXPECT_EQ(g.trace()->chosen.target, goalie_position(s));
  EXPECT_EQ(g.trace()->chosen.state.tactic, Tactic::Home);
}

TEST(DecisionTrace, ChaseAimsAtTheBall) {
  BaseBrain c;
  Scene i = make_scene({0, 0}, 0.0, {5, 3}, {-0.3, 0.0});
  i.teammates.push_back(player(Team::Ours, 9, {20, 10}));
  const Act a = c.decide(i);
  ASSERT_EQ(a.label.rfind("intercept", 0), 0u) << a.label;
  EXPECT_EQ(c.trace()->role, "chase");
  EXPECT_EQ(c.trace()->chosen.kind, a.label);
  EXPECT_EQ(c.trace()->chosen.tactic, "ball");
  EXPECT_EQ(c.trace()->chosen.target, i.ball.pos);
}

TEST(DecisionTrace, PenaltyTakerTraceIsInOurFrame) {
  BaseBrain b;
  Scene s = make_scene({-41, 0}, 180.0, {-41.6, 0.0});  // the goal at x < 0 is attacked
  s.self.unum = 9;
  s.mode.type = PlayModeType::PenaltyReady;
  s.mode.side = Team::Ours;
  s.mode.raw = "penalty_ready_l";
  ASSERT_EQ(b.decide(s).body, BodyCommand::Kick);
  const DecisionTrace& t = *b.trace();
  EXPECT_EQ(t.role, "holder");
  EXPECT_LT(t.chosen.target.x, s.ball.pos.x + 1.0);  // towards the goal at x < 0, not away
  for (const auto& st : t.states) EXPECT_LE(st.point.x, 0.0) << tactic_name(st.tactic);
}

TEST(DecisionTrace, RotateTurnsEveryPoint) {
  DecisionTrace t;
  t.chosen.target = {1, 2};
  t.chosen.state.point = {3, 4};
  t.top.push_back(t.chosen);
  t.states.push_back({Tactic::Goal, {52.5, 0.0}, 0.0});
  rotate_180(t);
  EXPECT_EQ(t.chosen.target, Vec2(-1, -2));
  EXPECT_EQ(t.chosen.state.point, Vec2(-3, -4));
  EXPECT_EQ(t.top[0].target, Vec2(-1, -2));
  EXPECT_EQ(t.states[0].point, Vec2(-52.5, 0.0));
}

TEST(DecisionTrace, FieldRecordWritesTheTacticOverride) {
  DecisionTrace t;
  t.cycle = 3;
  t.unum = 5;
  t.role = "chase";
  t.chosen.kind = "intercept";
  t.chosen.target = {1, 2};
  t.chosen.state.point = {1, 2};
  t.chosen.tactic = "ball";
  t.chosen.depth = 0;
  const log::DecisionRecord r = to_field_record(t, Side::Right, "x");
  EXPECT_EQ(r.role, "chase");
  EXPECT_EQ(r.chosen.state.tactic, "ball");
  EXPECT_EQ(r.chosen.x, -1.0);
  EXPECT_EQ(r.chosen.depth, 0);
  const std::string line = log::format_decision_line(r);
  EXPECT_NE(line.find(R"("depth":0)"), std::string::npos) << line;
  auto back = log::parse_decision_line(line, "test", 1, 0);
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(back->chosen.state.tactic, "ball");
  EXPECT_EQ(back->chosen.depth, 0);
}

}  // namespace
}  // namespace gliders::agent
