// The base policy on hand-built scenes: shoot, pass, dribble, intercept, formation, goalie.
#include <gtest/gtest.h>

#include "gliders/agent/decision.h"
#include "gliders/agent/goalie.h"
#include "gliders/agent/neck.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;
using testing::simulate;

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

TEST(Decision, ShootsInFrontOfEmptyGoal) {
  BaseBrain b;
  Scene s = make_scene({38, 2}, 0.0, {38.6, 2.0});
  const Act a = b.decide(s);
  EXPECT_EQ(a.body, BodyCommand::Kick);
  EXPECT_EQ(a.label, "shoot");
  // and the ball goes in: simulate the kicks and the roll
  Scene t = s;
  BaseBrain b2;
  for (int i = 0; i < 40; ++i) {
    const Act k = b2.decide(t);
    simulate(t, t.kickable() ? k : Act{});
    if (t.ball.pos.x > 52.5) break;
  }
  EXPECT_GT(t.ball.pos.x, 52.5);
  EXPECT_LT(std::fabs(t.ball.pos.y), t.sp.goal_width / 2.0);
}

TEST(Decision, PassesToFreeTeammate) {
  BaseBrain b;
  Scene s = make_scene({-10, 0}, 0.0, {-9.4, 0.0});
  // opponents close in front: no dribble, no shot
  for (int i = 0; i < 3; ++i) s.opponents.push_back(player(Team::Theirs, 2 + i, {-5.0, -2.0 + 2.0 * i}, 180.0));
  s.teammates.push_back(player(Team::Ours, 9, {-6, 18}));
  const Act a = b.decide(s);
  EXPECT_EQ(a.body, BodyCommand::Kick);
  EXPECT_EQ(a.label, "pass");
}

TEST(Decision, DribblesWhenNoPassIsSafe) {
  BaseBrain b;
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {-5, 30}));  // far behind and wide
  s.opponents.push_back(player(Team::Theirs, 3, {-4, 28}));  // marking him
  s.opponents.push_back(player(Team::Theirs, 4, {-2, 31}));
  const Act a = b.decide(s);
  EXPECT_EQ(a.body, BodyCommand::Kick);
  EXPECT_EQ(a.label, "dribble");
}

TEST(Decision, InterceptsWhenFastest) {
  BaseBrain b;
  Scene s = make_scene({0, 0}, 0.0, {5, 3}, {-0.3, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {20, 10}));
  const Act a = b.decide(s);
  EXPECT_TRUE(starts_with(a.label, "intercept")) << a.label;
}

TEST(Decision, GoesToFormationWhenTeammateIsFaster) {
  BaseBrain b;
  Scene s = make_scene({-20, -10}, 0.0, {10, 10});
  s.self.unum = 2;
  s.teammates.push_back(player(Team::Ours, 9, {11, 10}));
  const Act a = b.decide(s);
  EXPECT_TRUE(starts_with(a.label, "formation")) << a.label;
}

TEST(Decision, StaysOnsideOffTheBall) {
  BaseBrain b;
  Scene s = make_scene({30, 0}, 0.0, {20, 0});
  s.self.unum = 11;
  s.offside_line_x = 25.0;
  s.teammates.push_back(player(Team::Ours, 9, {20.5, 0}));
  // the formation places the centre forward beyond the line; the target is clamped
  for (int i = 0; i < 60; ++i) simulate(s, b.decide(s));
  EXPECT_LE(s.self.pos.x, 25.0);
}

TEST(Decision, TacklesOpponentWithBall) {
  BaseBrain b;
  Scene s = make_scene({0, 0}, 0.0, {0.9, 0.0});
  s.self.pos = {0, 0};
  // ball just outside our kickable area, at an opponent's feet
  s.ball.pos = {1.3, 0.0};
  s.opponents.push_back(player(Team::Theirs, 8, {1.9, 0.0}, 180.0));
  const Act a = b.decide(s);
  EXPECT_EQ(a.body, BodyCommand::Tackle);
}

TEST(Decision, BeforeKickOffMovesIntoOwnHalf) {
  BaseBrain b;
  for (int u = 1; u <= 11; ++u) {
    Scene s = make_scene({10, 10}, 0.0, {0, 0});
    s.self.unum = u;
    s.self.goalie = u == 1;
    s.mode.type = PlayModeType::BeforeKickOff;
    s.mode.raw = "before_kick_off";
    const Act a = b.decide(s);
    ASSERT_EQ(a.body, BodyCommand::Move) << u;
    EXPECT_LT(a.a1, 0.0);
    EXPECT_GT(Vec2(a.a1, a.a2).dist({0, 0}), kCenterCircleRadius - 0.01);
  }
}

TEST(Decision, NeckLooksAtBall) {
  BaseBrain b;
  Scene s = make_scene({0, 0}, 0.0, {5, 4});
  s.teammates.push_back(player(Team::Ours, 9, {5.5, 4}));  // he takes the ball
  s.self.unum = 6;
  const Act a = b.decide(s);
  ASSERT_TRUE(a.neck.has_value());
  const double head = predicted_body(s, a) + s.self.neck + *a.neck;
  EXPECT_LT(std::fabs(normalize_deg(head - Vec2(5, 4).th())), view_angle_deg(s.self.view_width) / 2.0);
}

TEST(Goalie, CatchesBallInArea) {
  BaseBrain b;
  Scene s = make_scene({-50, 0}, 0.0, {-49.2, 0.3}, {-0.5, 0.0});
  s.self.unum = 1;
  s.self.goalie = true;
  s.opponents.push_back(player(Team::Theirs, 9, {-45, 0}));
  // last touch by them
  s.opponents.back().pos = {-45, 0};
  const Act a = b.decide(s);
  EXPECT_EQ(a.body, BodyCommand::Catch);
}

TEST(Goalie, NoCatchAfterOwnTeamsTouch) {
  Scene s = make_scene({-50, 0}, 0.0, {-49.2, 0.3});
  s.self.goalie = true;
  EXPECT_FALSE(goalie_catch(s, true).has_value());
  EXPECT_TRUE(goalie_catch(s, false).has_value());
  s.ball.pos = {-30, 0};  // outside the penalty area
  EXPECT_FALSE(goalie_catch(s, false).has_value());
}

TEST(Goalie, NoCatchOfABackPassFromATeammateHeDidNotSeeAtTheBall) {
  // a defender far out passes back: the goalie sees the ball's velocity jump next to him, and
  // must not catch it when it arrives (an indirect free kick in our box)
  BaseBrain b;
  Scene s = make_scene({-50, 0}, 0.0, {-30.0, 5.0});
  s.self.unum = 1;
  s.self.goalie = true;
  s.teammates.push_back(player(Team::Ours, 3, {-29.4, 5.0}));
  s.teammates.back().pos_count = 4;  // seen a while ago
  s.opponents.push_back(player(Team::Theirs, 9, {-20, -10}));
  b.decide(s);
  s.ball.pos = {-32.0, 4.7};
  s.ball.vel = {-2.0, -0.3};  // the pass
  s.cycle += 1;
  b.decide(s);
  EXPECT_EQ(b.memory().last_toucher, Team::Ours);
  // ... and later it reaches him
  s.ball.pos = {-49.3, 0.4};
  s.ball.vel = {-0.4, -0.05};
  s.cycle += 9;
  const Act a = b.decide(s);
  EXPECT_NE(a.body, BodyCommand::Catch);
}

TEST(Goalie, PositionBetweenBallAndGoal) {
  Scene s = make_scene({-50, 0}, 0.0, {-30, 20});
  const Vec2 p = goalie_position(s);
  EXPECT_GT(p.y, 0.0);
  EXPECT_LT(p.y, s.sp.goal_width / 2.0);
  EXPECT_GT(p.x, -52.5);
  EXPECT_LT(p.x, -46.0);
}

TEST(Goalie, FreeKickAfterCatchMovesThenKicksInTime) {
  BaseBrain b;
  Scene s = make_scene({-49, 0}, 0.0, {-48.6, 0.0});
  s.self.unum = 1;
  s.self.goalie = true;
  s.mode.type = PlayModeType::FreeKick;
  s.mode.side = Team::Ours;
  s.mode.raw = "free_kick_l";
  int moves = 0, kick_at = -1;
  for (int i = 0; i < s.sp.drop_ball_time && kick_at < 0; ++i) {
    const Act a = b.decide(s);
    if (a.body == BodyCommand::Move) {
      ++moves;
      const Vec2 off = s.ball.pos - s.self.pos;
      simulate(s, a);
      s.ball.pos = s.self.pos + off;  // the held ball moves with the goalie
      continue;
    }
    if (a.body == BodyCommand::Kick) kick_at = i;
    simulate(s, a);
  }
  EXPECT_LE(moves, s.sp.goalie_max_moves);
  EXPECT_GE(kick_at, 0);
  EXPECT_LT(kick_at, s.sp.drop_ball_time);
}

}  // namespace
}  // namespace gliders::agent

namespace gliders::agent {
namespace {

TEST(Penalty, GoalieDefendsTheGoalNearTheBall) {
  BaseBrain b;
  // their penalty at the far end (x > 0 in our frame): the goalie stays at that goal and
  // catches a ball that reaches him
  Scene s = testing::make_scene({50, 0}, 180.0, {49.2, 0.2}, {0.5, 0.0});
  s.self.unum = 1;
  s.self.goalie = true;
  s.mode.type = PlayModeType::PenaltyTaken;
  s.mode.side = Team::Theirs;
  s.mode.raw = "penalty_taken_r";
  const Act a = b.decide(s);
  EXPECT_EQ(a.body, BodyCommand::Catch) << a.label;
}

TEST(Penalty, TakerShootsOthersWait) {
  BaseBrain b;
  Scene s = testing::make_scene({-41, 0}, 180.0, {-41.6, 0.0});  // penalty spot at our end's side
  s.self.unum = 9;
  s.mode.type = PlayModeType::PenaltyReady;
  s.mode.side = Team::Ours;
  s.mode.raw = "penalty_ready_l";
  // the taker is the nearest field player: self
  const Act a = b.decide(s);
  EXPECT_NE(a.label, "penalty_wait");
  // it plays towards the goal at the ball's end (x < 0 here)
  ASSERT_EQ(a.body, BodyCommand::Kick) << a.label;
  Scene k = s;
  BaseBrain b3;
  for (int i = 0; i < 6 && k.kickable(); ++i) testing::simulate(k, b3.decide(k));
  EXPECT_LT(k.ball.vel.x, -1.0);
  Scene t = s;
  t.self.pos = {-30, 10};
  t.teammates.push_back(testing::player(Team::Ours, 9, {-41, 0}));
  t.self.unum = 5;
  BaseBrain b2;
  const Act w = b2.decide(t);
  EXPECT_EQ(w.label, "penalty_wait");
}

}  // namespace
}  // namespace gliders::agent

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;
using testing::simulate;

/// Plays the goalie against a shot (ball moving freely) until it crosses the line or he
/// catches; returns whether he caught it.
bool goalie_stops(Vec2 goalie_pos, double body, Vec2 ball, Vec2 vel) {
  BaseBrain b;
  Scene s = make_scene(goalie_pos, body, ball, vel);
  s.self.unum = 1;
  s.self.goalie = true;
  s.opponents.push_back(player(Team::Theirs, 9, ball - vel.with_length(0.7)));  // the shooter
  for (int i = 0; i < 30; ++i) {
    const Act a = b.decide(s);
    if (a.body == BodyCommand::Catch) return true;
    simulate(s, a);
    s.opponents.back().pos = {-30.0, 20.0};  // the shooter is no longer at the ball
    if (s.ball.pos.x < -kPitchHalfLength) return false;
  }
  return false;
}

TEST(GoalieSave, FindsACatchPointOnAShotWideOfHim) {
  // a shot from 12 m to the far corner, 3.5 m beside the goalie: two turns would be too late,
  // a run along the goal line reaches the ball's path
  Scene s = make_scene({-49.5, 0.0}, 90.0, {-40.0, 4.0}, Vec2{-12.5, -9.5}.with_length(2.7));
  s.self.goalie = true;
  const auto save = shot_save_point(s);
  ASSERT_TRUE(save.has_value());
  EXPECT_TRUE(save->reachable);
  EXPECT_LE(save->reach_steps, save->ball_steps);
  EXPECT_LT(save->point.x, -kPenaltyAreaX);
}

TEST(GoalieSave, NoSaveForABallGoingWide) {
  Scene s = make_scene({-49.5, 0.0}, 90.0, {-40.0, 4.0}, Vec2{-12.5, 12.0}.with_length(2.7));
  s.self.goalie = true;
  EXPECT_FALSE(shot_save_point(s).has_value());
  s.ball.vel = {0.2, 0.0};  // away from the goal
  EXPECT_FALSE(shot_save_point(s).has_value());
}

TEST(GoalieSave, CatchesShotsHeCanReach) {
  // shots at either corner from 12 m, the goalie on his line facing across: he runs and catches
  EXPECT_TRUE(goalie_stops({-49.5, 0.0}, 90.0, {-40.0, 4.0}, Vec2{-12.5, -9.5}.with_length(2.7)));
  EXPECT_TRUE(goalie_stops({-49.5, 0.0}, 90.0, {-40.0, -4.0}, Vec2{-12.5, 9.5}.with_length(2.7)));
  EXPECT_TRUE(goalie_stops({-49.5, 1.0}, -80.0, {-41.0, 0.0}, Vec2{-11.5, -3.0}.with_length(2.8)));
  // facing the shooter he must turn first: the same shot is then too fast
  EXPECT_FALSE(goalie_stops({-49.5, 1.0}, 0.0, {-41.0, 0.0}, Vec2{-11.5, -3.0}.with_length(2.8)));
  // 4.3 m beside him from 8.5 m: too far
  EXPECT_FALSE(goalie_stops({-49.5, 1.0}, 0.0, {-41.0, 0.0}, Vec2{-11.5, -5.0}.with_length(2.8)));
}

TEST(GoalieSave, ABallOnTheLineNextStepKeepsHimAtTheGoal) {
  Scene s = make_scene({-51.0, 1.0}, 90.0, {-51.8, 2.0}, {-1.5, 0.0});
  s.self.goalie = true;
  const auto save = shot_save_point(s);
  ASSERT_TRUE(save.has_value());
  EXPECT_FALSE(save->reachable);
  EXPECT_LT(save->point.dist(s.ball.pos), 1e-9);  // not some default point up the field
}

TEST(GoalieSave, StandsAcrossTheBallsLineAtHisPosition) {
  BaseBrain b;
  Scene s = make_scene({-49.0, 0.0}, 180.0, {-30.0, 0.0});
  s.self.unum = 1;
  s.self.goalie = true;
  s.opponents.push_back(player(Team::Theirs, 9, {-29.0, 0.0}));
  s.self.pos = goalie_position(s);
  for (int i = 0; i < 5; ++i) simulate(s, b.decide(s));
  const double rel = std::fabs(normalize_deg((s.ball.pos - s.self.pos).th() - s.self.body));
  EXPECT_NEAR(rel, 90.0, 15.0);
}

TEST(GoalieSave, AShotFromCloseInTheCornerIsBeyondHim) {
  // 4 m out, straight into the far corner: no catch point is reachable in time
  Scene s = make_scene({-51.5, 2.0}, 90.0, {-48.5, 3.0}, Vec2{-4.0, -9.5}.with_length(2.8));
  s.self.goalie = true;
  const auto save = shot_save_point(s);
  ASSERT_TRUE(save.has_value());
  EXPECT_FALSE(save->reachable);
}

}  // namespace
}  // namespace gliders::agent
