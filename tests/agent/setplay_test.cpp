// Set plays: taker choice, positions against their restarts, the taker kicks in time and
// never touches the ball again after dashing.
#include <gtest/gtest.h>

#include <cmath>

#include "gliders/agent/decision.h"
#include "gliders/agent/setplay.h"
#include "gliders/agent/world_model.h"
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

Scene our_goal_kick_scene(Vec2 self, bool goalie) {
  Scene s = make_scene(self, 0.0, {-47.0, 9.16});
  s.self.unum = goalie ? 1 : 2;
  s.self.goalie = goalie;
  s.mode.type = PlayModeType::GoalKick;
  s.mode.side = Team::Ours;
  s.mode.raw = "goal_kick_l";
  s.teammates.push_back(player(Team::Ours, 3, {-30.0, -12.0}));
  s.teammates.push_back(player(Team::Ours, 6, {-20.0, 5.0}));
  s.opponents.push_back(player(Team::Theirs, 9, {-34.0, 0.0}));
  s.opponents.push_back(player(Team::Theirs, 10, {-33.0, 18.0}));
  return s;
}

bool in_our_area(Vec2 p) { return p.x < -kPenaltyAreaX && std::fabs(p.y) < kPenaltyAreaHalfWidth; }

/// Plays our goal kick with `b` deciding for self until the ball leaves the area (the mode
/// becomes play_on) or drop_ball_time runs out; checks that self never kicks after a dash
/// that followed its own kick (the free-kick fault). Returns the cycles the mode lasted.
int play_goal_kick(Scene& s, BaseBrain& b, int& kicks) {
  bool kicked = false, dashed_after_kick = false;
  for (int i = 0; i < s.sp.drop_ball_time; ++i) {
    if (!in_our_area(s.ball.pos)) return i;
    const Act a = b.decide(s);
    if (a.body == BodyCommand::Kick) {
      EXPECT_FALSE(dashed_after_kick) << "second touch after a dash at cycle " << i << " " << a.label;
      kicked = true;
      ++kicks;
    }
    if (a.body == BodyCommand::Dash && kicked) dashed_after_kick = true;
    simulate(s, a);
  }
  return s.sp.drop_ball_time;
}

TEST(SetPlay, GoalieTakesTheGoalKickWithOneKickOutOfTheArea) {
  for (const Vec2 start : {Vec2{-50.0, 2.0}, Vec2{-46.0, 12.0}, Vec2{-51.0, 15.0}}) {
    Scene s = our_goal_kick_scene(start, true);
    BaseBrain b;
    int kicks = 0;
    const int cycles = play_goal_kick(s, b, kicks);
    EXPECT_LT(cycles, s.sp.drop_ball_time / 2) << start.x << "," << start.y;
    EXPECT_EQ(kicks, 1) << "one kick sends the ball out, from " << start.x << "," << start.y;
  }
}

TEST(SetPlay, GoalKickTakerDoesNotDashWhileItsBallIsInTheArea) {
  // the goalie has kicked; the ball rolls slowly away from it, still in the area
  Scene s = our_goal_kick_scene({-47.4, 9.0}, true);
  BaseBrain b;
  const Act first = b.decide(s);  // at the ball on its spot: wait
  EXPECT_NE(first.body, BodyCommand::Kick);
  for (int i = 0; i < 20; ++i) simulate(s, b.decide(s));
  ASSERT_TRUE(b.memory().setplay_kicked);
  s.ball.pos = {-44.0, 10.0};  // as if the kick had been a poor one
  s.ball.vel = {0.2, 0.0};
  for (int i = 0; i < 20; ++i) {
    const Act a = b.decide(s);
    EXPECT_NE(a.body, BodyCommand::Dash) << a.label;
    EXPECT_NE(a.body, BodyCommand::Kick) << a.label;
    simulate(s, a);
  }
  EXPECT_FALSE(b.memory().dashed_since_kick);
}

TEST(SetPlay, FieldPlayerFinishesAGoalKickLyingInTheArea) {
  // the goalie kicked short and stands: the nearest field player (self, 2) plays the ball out
  for (const Vec2 ball : {Vec2{-42.0, 14.0}, Vec2{-45.5, 9.5}, Vec2{-38.0, -5.0}}) {
    Scene s = our_goal_kick_scene({-32.0, 12.0}, false);
    auto g = player(Team::Ours, 1, {-49.0, 9.0});
    g.goalie = true;
    s.teammates.push_back(g);
    s.ball.pos = ball;
    BaseBrain b;
    // the ball lies away from its spot (or, on the spot, the goalie has not kicked for long)
    int kicks = 0;
    for (int i = 0; i < 50; ++i) b.decide(s);
    const int cycles = play_goal_kick(s, b, kicks);
    EXPECT_LT(cycles, 45) << ball.x << "," << ball.y;
    EXPECT_GE(kicks, 1);
  }
}

TEST(SetPlay, FinisherOnlyForABallThatStaysInTheArea) {
  Scene s = our_goal_kick_scene({-32.0, 12.0}, false);
  EXPECT_FALSE(goal_kick_needs_finisher(s, 10));  // on its spot: the goalie's
  EXPECT_TRUE(goal_kick_needs_finisher(s, 60));   // ... unless he has not kicked for long
  s.ball.pos = {-41.0, 9.5};
  s.ball.vel = {1.2, 0.0};  // rolls out
  EXPECT_FALSE(goal_kick_needs_finisher(s, 20));
  s.ball.vel = {0.2, 0.0};  // stops in the area
  EXPECT_TRUE(goal_kick_needs_finisher(s, 20));
  s.mode.side = Team::Theirs;
  EXPECT_FALSE(goal_kick_needs_finisher(s, 20));
}

/// The taker next to the ball kicks within 40 decisions.
bool takes_the_kick(BaseBrain& b, const Scene& s) {
  for (int i = 0; i < 40; ++i)
    if (b.decide(s).body == BodyCommand::Kick) return true;
  return false;
}

TEST(SetPlay, MissedSetPlayKickDoesNotLockTheTaker) {
  // the kick went out but the mode stayed kick_in (the ball was not kickable for the server):
  // the taker walks to the ball again and must still be allowed to kick it
  Scene s = kick_in_scene(Team::Ours);
  s.teammates.push_back(player(Team::Ours, 9, {25, 22}));
  s.self.pos = s.ball.pos + Vec2{-0.5, 0.0};
  BaseBrain b;
  ASSERT_TRUE(takes_the_kick(b, s));
  s.ball.pos = s.self.pos + Vec2{3.0, 0.0};  // the ball is out of reach: walk there
  int kicks_after = 0;
  for (int i = 0; i < 40; ++i) {
    const Act a = b.decide(s);
    kicks_after += a.body == BodyCommand::Kick ? 1 : 0;
    if (a.body == BodyCommand::Kick) break;
    s.ball.vel = {};
    simulate(s, a);
  }
  EXPECT_EQ(kicks_after, 1);
}

TEST(SetPlay, LockedTakerKeepsClearOfTheBall) {
  // after the kick-in and a dash the taker may not touch the ball, a collision included
  Scene s = kick_in_scene(Team::Ours);
  s.teammates.push_back(player(Team::Ours, 9, {25, 22}));
  s.self.pos = s.ball.pos + Vec2{-0.5, 0.0};
  BaseBrain b;
  ASSERT_TRUE(takes_the_kick(b, s));
  s.mode.type = PlayModeType::PlayOn;
  s.mode.side = Team::Neutral;
  s.mode.raw = "play_on";
  s.ball.pos = {-10.0, 10.0};  // the kick went away; the taker runs back to the formation
  s.ball.vel = {};
  for (int i = 0; i < 5; ++i) simulate(s, b.decide(s));
  ASSERT_TRUE(b.memory().dashed_since_kick);
  const double contact = s.self_type.player_size + s.sp.ball_size;
  for (const double ball_speed : {0.0, 0.5, 1.0}) {
    // ... and the ball lies (or rolls at him) on his way
    const Vec2 ahead = Vec2::polar(1.0, s.self.body);
    s.ball.pos = s.self.pos + ahead * 2.0 + Vec2{0.0, 0.1};
    s.ball.vel = ahead * -ball_speed;
    double closest = 1e9;
    for (int i = 0; i < 12; ++i) {
      const Act a = b.decide(s);
      EXPECT_NE(a.body, BodyCommand::Kick);
      simulate(s, a);
      closest = std::min(closest, s.self.pos.dist(s.ball.pos));
    }
    EXPECT_GT(closest, contact) << "ball speed " << ball_speed;
  }
}

TEST(SetPlay, KickOffTakerComesFromTheFormation) {
  // after the kick-off moves every estimate of a teammate is stale: one of them still "stands
  // at the ball"; all agree on the taker by the formation
  const FormationSet f = FormationSet::builtin();
  int expected = 0;
  double best = 1e9;
  for (int u = 2; u <= 11; ++u)
    if (kick_off_position(Scene{}, f, u).dist({0.0, 0.0}) < best) {
      best = kick_off_position(Scene{}, f, u).dist({0.0, 0.0});
      expected = u;
    }
  for (int self = 2; self <= 11; ++self) {
    Scene s = make_scene(kick_off_position(Scene{}, f, self), 0.0, {0.0, 0.0});
    s.self.unum = self;
    s.mode.type = PlayModeType::KickOff;
    s.mode.side = Team::Ours;
    s.mode.raw = "kick_off_l";
    const int stale = self == 7 ? 8 : 7;
    s.teammates.push_back(player(Team::Ours, stale, {0.5, 0.3}));
    s.teammates.back().pos_count = 8;
    SetPlayState st;
    st.formations = &f;
    EXPECT_EQ(set_play_taker(s, st), expected) << "self " << self;
  }
}

Hear referee(const std::string& mode) {
  Hear h;
  h.sender = HearSender::Referee;
  h.message = mode;
  return h;
}

TEST(SetPlayWorldModel, RefereePlacesTheBall) {
  // the estimate of a ball that went out keeps its old place and speed; the referee's
  // placement is known: goal kicks on their spot (the ball rolls in goal_kick, it is not
  // frozen), kick-offs on the centre spot
  for (const Side side : {Side::Left, Side::Right}) {
    WorldModel w;
    w.set_identity(side, 5, false, "t");
    w.update_hear(referee("play_on"));
    w.update_hear(referee(side == Side::Left ? "goal_kick_l" : "goal_kick_r"));  // ours
    EXPECT_EQ(w.game_mode().type, PlayModeType::GoalKick);
    EXPECT_NEAR(w.ball().pos.x, -47.0, 1e-9);
    EXPECT_NEAR(std::fabs(w.ball().pos.y), 9.16, 1e-9);
    EXPECT_EQ(w.ball().vel.r(), 0.0);
    w.update_hear(referee(side == Side::Left ? "goal_kick_r" : "goal_kick_l"));  // theirs
    EXPECT_NEAR(w.ball().pos.x, 47.0, 1e-9);
    w.update_hear(referee(side == Side::Left ? "goal_l_1" : "goal_r_1"));
    w.update_hear(referee(side == Side::Left ? "kick_off_r" : "kick_off_l"));
    EXPECT_EQ(w.game_mode().type, PlayModeType::KickOff);
    EXPECT_EQ(w.ball().pos.r(), 0.0);
    EXPECT_EQ(w.ball().pos_count, 0);
  }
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
