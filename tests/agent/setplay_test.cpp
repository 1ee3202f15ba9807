// Set plays: taker choice, positions against their restarts, the taker kicks in time and
// never touches the ball again after dashing.
#include <gtest/gtest.h>

#include "gliders/agent/decision.h"
#include "gliders/agent/setplay.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;
using testing::simulate;

Scene kick_in_scene(Team side) {
  Scene s = make_scene({5, 20}, 0.0, {10, 34});
  s.self.unum = 7;
  s.mode.type = PlayModeType::KickIn;
  s.mode.side = side;
  s.mode.raw = side == Team::Ours ? "kick_in_l" : "kick_in_r";
  return s;
}

TEST(SetPlay, TakerIsNearestFieldPlayer) {
  Scene s = kick_in_scene(Team::Ours);
  s.teammates.push_back(player(Team::Ours, 8, {9, 30}));
  EXPECT_EQ(set_play_taker(s), 8);
  s.teammates.back().pos = {-10, 0};
  EXPECT_EQ(set_play_taker(s), 7);
  // goal kick: the goalie, with the ball on its spot
  s.mode.type = PlayModeType::GoalKick;
  auto g = player(Team::Ours, 1, {-50, 0});
  g.goalie = true;
  s.teammates.push_back(g);
  s.ball.pos = {-47.0, 9.16};
  s.ball.vel = {};
  EXPECT_EQ(set_play_taker(s), 1);
  // ... kicked short: it lies still in the area, the nearest field player finishes it
  s.ball.pos = {-40.0, 12.0};
  s.teammates.back().pos = {-46.0, 9.0};
  s.teammates[s.teammates.size() - 2].pos = {-38.0, 13.0};  // unum 8
  EXPECT_EQ(set_play_taker(s), 8);
  // ... still rolling: the goalie's kick is not over yet
  s.ball.vel = {1.5, 0.0};
  EXPECT_EQ(set_play_taker(s), 1);
}

TEST(SetPlay, GoalKickPassMustLeaveTheArea) {
  Scene s = kick_in_scene(Team::Ours);
  s.mode.type = PlayModeType::GoalKick;
  s.ball.pos = {-47.0, 9.16};
  KickPlan p;
  p.target = {-47.0, 30.0};  // along the goal line: rests at y = 9.16 + 2.6 / 0.06 > 43
  p.first_speed = 2.6;
  EXPECT_TRUE(leaves_own_area(s, p));
  p.first_speed = 0.4;  // rests about 6.7 m away, still inside the area
  EXPECT_FALSE(leaves_own_area(s, p));
  p.target = {-30.0, 9.16};
  p.first_speed = 1.0;  // rests about 17 m ahead: x = -30.5, out by more than the margin
  EXPECT_TRUE(leaves_own_area(s, p));
}

TEST(SetPlay, WaitIsWellBelowDropBallTime) {
  for (auto t : {PlayModeType::KickOff, PlayModeType::KickIn, PlayModeType::CornerKick, PlayModeType::FreeKick,
                 PlayModeType::GoalKick, PlayModeType::IndirectFreeKick}) {
    Scene s = kick_in_scene(Team::Ours);
    s.mode.type = t;
    EXPECT_LT(set_play_wait(s), s.sp.drop_ball_time / 2);
  }
}

TEST(SetPlay, KeepsDistanceAtTheirRestart) {
  Scene s = kick_in_scene(Team::Theirs);
  const FormationSet f = FormationSet::builtin();
  for (int u = 2; u <= 11; ++u) {
    s.ball.pos = {static_cast<double>(u * 8 - 50), 34.0};
    EXPECT_GE(set_play_position(s, f, u).dist(s.ball.pos), kCenterCircleRadius) << u;
  }
  s.mode.type = PlayModeType::GoalKick;
  s.ball.pos = {47, 9.16};
  for (int u = 2; u <= 11; ++u) EXPECT_LT(set_play_position(s, f, u).x, kPenaltyAreaX) << u;
}

TEST(SetPlay, TakerKicksInTimeAndNotAgainAfterDash) {
  Scene s = kick_in_scene(Team::Ours);
  s.teammates.push_back(player(Team::Ours, 9, {25, 22}));  // open for a pass, further from the ball
  BaseBrain b;
  int kick_at = -1;
  for (int i = 0; i < s.sp.drop_ball_time && kick_at < 0; ++i) {
    const Act a = b.decide(s);
    if (a.body == BodyCommand::Kick) kick_at = i;
    simulate(s, a);
  }
  ASSERT_GE(kick_at, 0);
  EXPECT_LT(kick_at, s.sp.drop_ball_time - 30);
  // the kick switches the mode to play_on; from now on no kick after a dash until another
  // player has touched the ball
  s.mode.type = PlayModeType::PlayOn;
  s.mode.side = Team::Neutral;
  s.mode.raw = "play_on";
  bool dashed = false;
  for (int i = 0; i < 60; ++i) {
    // put the ball back at our feet now and then: the taker must not play it
    if (i % 10 == 5) {
      s.ball.pos = s.self.pos + Vec2{0.5, 0.0};
      s.ball.vel = {};
    }
    const Act a = b.decide(s);
    if (a.body == BodyCommand::Dash) dashed = true;
    if (dashed) {
      EXPECT_NE(a.body, BodyCommand::Kick) << "cycle " << i << " " << a.label;
    }
    simulate(s, a);
  }
}

}  // namespace
}  // namespace gliders::agent
