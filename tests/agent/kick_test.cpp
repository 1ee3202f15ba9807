// Smart kick: the kick table reaches the requested speed and direction for ball positions all
// around the player, checked by simulating the kicks with the spec's physics.
#include <gtest/gtest.h>

#include "gliders/agent/decision.h"
#include "gliders/agent/kick.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::simulate;

struct Outcome {
  bool done = false;
  int kicks = 0;
  Vec2 vel;
};

/// Runs smart_kick until the ball leaves the kickable area (at most 4 kicks).
Outcome run_kick(Scene s, Vec2 target, double speed) {
  Outcome o;
  for (int i = 0; i < 4; ++i) {
    if (!s.kickable()) break;
    auto r = smart_kick(s, target, speed);
    if (!r) break;
    simulate(s, r->first);
    ++o.kicks;
    o.vel = s.ball.vel / s.sp.ball_decay;  // the velocity the kick gave (before decay)
    if (r->steps == 1) { o.done = true; break; }
  }
  return o;
}

TEST(Kick, OneStepKickGivesExactVelocity) {
  Scene s = make_scene({0, 0}, 30.0, {0.5, 0.2}, {0.1, -0.05});
  const Vec2 want{1.2, 0.4};
  auto k = one_step_kick(s, s.self.pos, s.ball.pos, s.ball.vel, want);
  ASSERT_TRUE(k.has_value());
  simulate(s, *k);
  const Vec2 got = s.ball.vel / s.sp.ball_decay;
  EXPECT_NEAR(got.x, want.x, 1e-9);
  EXPECT_NEAR(got.y, want.y, 1e-9);
}

TEST(Kick, OneStepKickRefusesTooFast) {
  Scene s = make_scene({0, 0}, 0.0, {-0.9, 0.0});  // behind, far edge: low kick rate
  EXPECT_FALSE(one_step_kick(s, s.self.pos, s.ball.pos, s.ball.vel, {2.9, 0.0}).has_value());
}

TEST(Kick, SmartKickReachesSpeedAllAround) {
  int exact = 0, total = 0, kicks = 0;
  double worst_dir = 0.0;
  for (double ang = -180.0; ang < 180.0; ang += 30.0)
    for (double d : {0.5, 0.8, 1.0}) {
      for (double target_dir : {0.0, 90.0, 180.0}) {
        Scene s = make_scene({0, 0}, 0.0, Vec2::polar(d, ang));
        const Vec2 target = Vec2::polar(20.0, target_dir);
        const double speed = 2.5;
        Outcome o = run_kick(s, target, speed);
        ++total;
        ASSERT_TRUE(o.done) << "ball at " << ang << "/" << d << " to " << target_dir;
        if (std::fabs(o.vel.r() - speed) <= 0.1) ++exact;
        worst_dir = std::max(worst_dir, std::fabs(normalize_deg(o.vel.th() - target_dir)));
        EXPECT_LE(o.kicks, 4);  // planned for <= 3, re-planned every cycle
        kicks += o.kicks;
      }
    }
  // every case reaches 2.5 m/cycle (within 0.1) and the direction within 3 degrees
  EXPECT_EQ(exact, total);
  EXPECT_LT(worst_dir, 3.0);
  std::printf("smart kick: %d/%d within 0.1 of 2.5, worst direction error %.3f deg, %.2f kicks on average\n",
              exact, total, worst_dir, static_cast<double>(kicks) / total);
}

TEST(Kick, SmartKickSlowPassIsOneStep) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  auto r = smart_kick(s, {10, 0}, 1.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->steps, 1);
}

TEST(Kick, IntermediatePointsAvoidOpponents) {
  // an opponent right beside the player on the side where the ball would be pulled round
  Scene s = make_scene({0, 0}, 0.0, {-0.7, 0.0});
  s.opponents.push_back(testing::player(Team::Theirs, 5, {0.0, 1.4}));
  auto r = smart_kick(s, {20, 0}, 2.6);
  ASSERT_TRUE(r.has_value());
  simulate(s, r->first);
  if (r->steps > 1) {
    EXPECT_GT(s.ball.pos.dist({0.0, 1.4}), s.default_type.kickable_area(s.sp));
  }
}

TEST(Kick, StopBallKillsSpeed) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0}, {0.8, 0.3});
  auto a = stop_ball(s);
  ASSERT_TRUE(a.has_value());
  simulate(s, *a);
  EXPECT_LT(s.ball.vel.r(), 1e-6);
}

TEST(Kick, NotKickableGivesNothing) {
  Scene s = make_scene({0, 0}, 0.0, {3.0, 0.0});
  EXPECT_FALSE(smart_kick(s, {10, 0}, 2.0).has_value());
  EXPECT_FALSE(hold_ball(s).has_value());
}

TEST(Kick, HoldBallKeepsBallKickable) {
  Scene s = make_scene({0, 0}, 0.0, {0.7, 0.0}, {0.3, 0.0});
  s.opponents.push_back(testing::player(Team::Theirs, 5, {2.5, 0.0}));
  auto a = hold_ball(s);
  ASSERT_TRUE(a.has_value());
  simulate(s, *a);
  EXPECT_TRUE(s.kickable());
}

}  // namespace
}  // namespace gliders::agent

namespace gliders::agent {
namespace {

TEST(Deflect, AShotThroughADefendersFeetIsTurnedAwayNotHelpedIn) {
  // recorded against helios-base: a shot from 12 m at 2.4 m/s runs past our defender 6 m out;
  // he kicked it on into our goal. Every kick he can make must leave it out of the goal.
  for (double body : {-160.0, -90.0, 0.0, 90.0, 170.0}) {
    Scene s = testing::make_scene({-43.7, -3.9}, body, {-43.6, -3.3}, {-2.39, 0.62});
    ASSERT_TRUE(s.kickable());
    ASSERT_TRUE(heads_into_our_goal(s.sp, s.ball.pos, s.ball.vel));
    BaseBrain b;
    const Act a = b.decide(s);
    ASSERT_EQ(a.body, BodyCommand::Kick) << a.label;
    Scene after = s;
    testing::simulate(after, a);
    EXPECT_FALSE(heads_into_our_goal(s.sp, after.ball.pos, after.ball.vel))
        << "body " << body << " " << a.label << " ball vel " << after.ball.vel.x << "," << after.ball.vel.y;
  }
}

TEST(Deflect, TheBestOfOneFullKickMovesTheBallAwayFromOurGoal) {
  Scene s = testing::make_scene({-45.0, 0.0}, 0.0, {-44.5, 0.1}, {-1.5, 0.0});
  const auto k = deflect_kick(s);
  ASSERT_TRUE(k.has_value());
  Scene after = s;
  testing::simulate(after, *k);
  EXPECT_GT(after.ball.vel.x, s.ball.vel.x * s.sp.ball_decay);
  EXPECT_FALSE(heads_into_our_goal(s.sp, after.ball.pos, after.ball.vel));
  EXPECT_FALSE(heads_into_our_goal(s.sp, {-30, 0}, {-0.5, 0.0}));  // stops long before the line
  EXPECT_FALSE(heads_into_our_goal(s.sp, {-45, 0}, {-2.0, 3.0}));  // wide
}

}  // namespace
}  // namespace gliders::agent
