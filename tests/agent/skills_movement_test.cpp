// Movement, stamina, tackle and the shoot/pass/dribble evaluations on hand-built scenes.
#include <gtest/gtest.h>

#include "gliders/agent/intercept.h"
#include "gliders/core/rng.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;
using testing::simulate;

TEST(GoToPoint, ArrivesFromAnyStart) {
  Rng rng(7);
  for (int i = 0; i < 50; ++i) {
    Scene s = make_scene({0, 0}, rng.drand(-180, 180), {30, 30});
    const Vec2 target = Vec2::polar(rng.drand(0.8, 25.0), rng.drand(-180, 180));
    const int model = player_reach_steps(s.self_type, s.sp, s.self.pos, s.self.vel, s.self.body, target, 0.5);
    int n = 0;
    GoToOptions opt;
    opt.dist_thr = 0.5;
    for (; n < model + 10; ++n) {
      auto a = go_to_point(s, target, opt);
      if (!a) break;
      simulate(s, *a);
    }
    EXPECT_LE(s.self.pos.dist(target), 0.5 + s.self.vel.r() + 1e-6) << "target " << target.x << "," << target.y;
    EXPECT_LE(n, model + 4) << "took " << n << " steps, model " << model;
  }
}

TEST(GoToPoint, NothingWhenThere) {
  Scene s = make_scene({5, 5}, 0.0, {0, 0});
  EXPECT_FALSE(go_to_point(s, {5.2, 5.0}).has_value());
}

TEST(GoToPoint, TurnsFirstWhenFacingAway) {
  Scene s = make_scene({0, 0}, 180.0, {0, 0});
  auto a = go_to_point(s, {20, 0});
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->body, BodyCommand::Turn);
}

TEST(Stamina, SafePowerKeepsAboveThreshold) {
  Scene s = make_scene({0, 0}, 0.0, {0, 0});
  s.self.stamina = 8000.0;
  EXPECT_DOUBLE_EQ(stamina_safe_power(s, 100.0), 100.0);
  s.self.stamina = 2500.0;  // just above recover_dec_thr * stamina_max = 2400
  EXPECT_LT(stamina_safe_power(s, 100.0), 100.0);
  // dashing with the safe power never drops the stamina to the threshold
  for (int i = 0; i < 300; ++i) simulate(s, Act::dash(stamina_safe_power(s, 100.0)));
  EXPECT_GT(s.self.stamina, s.sp.recover_dec_thr * s.sp.stamina_max);
}

TEST(Tackle, ProbabilityFrontAndBehind) {
  Scene s = make_scene({0, 0}, 0.0, {0.8, 0.0});
  EXPECT_GT(tackle_probability(s), 0.95);
  s.ball.pos = {-0.8, 0.0};
  EXPECT_EQ(tackle_probability(s), 0.0);
  s.ball.pos = {2.1, 0.0};
  EXPECT_EQ(tackle_probability(s), 0.0);
}

TEST(Ball, TravelFormulasAgree) {
  const double d = 0.94;
  const double v0 = first_speed_for(20.0, 1.0, d);
  auto n = ball_steps_to_travel(v0, 20.0, d);
  ASSERT_TRUE(n.has_value());
  EXPECT_GE(ball_travel(v0, *n, d), 20.0 - 1e-9);
  EXPECT_LT(ball_travel(v0, *n - 1, d), 20.0);
  EXPECT_FALSE(ball_steps_to_travel(1.0, 100.0, d).has_value());
}

TEST(Shoot, EmptyGoalCanScore) {
  Scene s = make_scene({38, 0}, 0.0, {38.6, 0.0});
  auto sh = best_shoot(s);
  ASSERT_TRUE(sh.has_value());
  EXPECT_GT(sh->target.x, 52.0);
  EXPECT_LT(std::fabs(sh->target.y), s.sp.goal_width / 2.0);
}

TEST(Shoot, GoalieInTheWayBlocksCentreShots) {
  Scene s = make_scene({40, 0}, 0.0, {40.6, 0.0});
  auto g = player(Team::Theirs, 1, {51.0, 0.0});
  g.goalie = true;
  s.opponents.push_back(g);
  auto sh = best_shoot(s);
  if (sh) {
    EXPECT_GT(std::fabs(sh->target.y), 2.0);  // not straight at the goalie
  }
}

TEST(Shoot, TooFarIsNoShot) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  EXPECT_FALSE(best_shoot(s).has_value());
}

TEST(Pass, FreeTeammateIsFound) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {15, 5}));
  auto p = best_pass(s);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->receiver, 9);
}

TEST(Pass, MarkedTeammateIsNotFound) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {15, 0}));
  s.opponents.push_back(player(Team::Theirs, 3, {7, 0}));   // on the line
  s.opponents.push_back(player(Team::Theirs, 4, {16, 1}));  // at the receiver
  s.opponents.push_back(player(Team::Theirs, 5, {16, -1}));
  s.opponents.push_back(player(Team::Theirs, 6, {18, 0}));
  EXPECT_FALSE(best_pass(s).has_value());
}

TEST(Dribble, OpenFieldDribblesForward) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  auto d = best_dribble(s);
  ASSERT_TRUE(d.has_value());
  EXPECT_GT(d->target.x, s.ball.pos.x + 2.0);
}

}  // namespace
}  // namespace gliders::agent
