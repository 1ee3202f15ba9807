// Intercept: reach steps against a brute-force simulation of turn/dash with the spec's physics.
#include <gtest/gtest.h>

#include "gliders/agent/intercept.h"
#include "gliders/core/rng.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::simulate;

/// Greedy brute force: full turns until the body points at the target (within the same
/// tolerance rule), then full-power dashes; returns the first step within `control`.
int brute_force_reach(Scene s, Vec2 target, double control) {
  for (int n = 0; n < 200; ++n) {
    if (s.self.pos.dist(target) <= control) return n;
    const Vec2 rel = target - s.self.pos;
    const double angle = normalize_deg(rel.th() - s.self.body);
    const double tol = std::max(12.0, std::atan2(control, rel.r()) * kRad2Deg);
    if (std::fabs(angle) > tol)
      simulate(s, Act::turn(std::clamp(angle * (1.0 + s.self_type.inertia_moment * s.self.vel.r()), -180.0, 180.0)));
    else
      simulate(s, Act::dash(100.0));
  }
  return 200;
}

TEST(Intercept, ReachStepsMatchBruteForce) {
  Rng rng(12345);
  int within1 = 0, total = 0;
  for (int i = 0; i < 200; ++i) {
    Scene s = make_scene({0, 0}, rng.drand(-180.0, 180.0), {0, 0});
    s.self.vel = Vec2::polar(rng.drand(0.0, 0.5), rng.drand(-180.0, 180.0));
    const Vec2 target = Vec2::polar(rng.drand(1.0, 30.0), rng.drand(-180.0, 180.0));
    const double control = 0.8;
    const int model = player_reach_steps(s.self_type, s.sp, s.self.pos, s.self.vel, s.self.body, target, control);
    const int brute = brute_force_reach(s, target, control);
    ++total;
    if (std::abs(model - brute) <= 1) ++within1;
    EXPECT_LE(std::abs(model - brute), 3) << "target " << target.x << "," << target.y;
  }
  std::printf("reach steps within 1 of brute force: %d/%d\n", within1, total);
  EXPECT_GE(within1, total * 9 / 10);
}

TEST(Intercept, TableFindsFirstReachableBallStep) {
  // ball rolling across in front of the player
  Scene s = make_scene({0, 0}, 90.0, {-10, 8}, {1.5, 0.0});
  const InterceptTable t = intercept_table(s);
  ASSERT_LT(t.self.steps, kUnknownCount);
  // brute force: the first ball step n the player can reach in n steps
  int first = -1;
  for (int n = 0; n < 60 && first < 0; ++n) {
    const Vec2 bp = ball_pos_after(s.ball.pos, s.ball.vel, n, s.sp.ball_decay);
    if (brute_force_reach(s, bp, s.kickable_area() - 0.15) <= n) first = n;
  }
  ASSERT_GE(first, 0);
  EXPECT_LE(std::abs(t.self.steps - first), 1) << t.self.steps << " vs " << first;
}

TEST(Intercept, FastestTeammateAndOpponent) {
  Scene s = make_scene({0, 0}, 0.0, {10, 0});
  s.teammates.push_back(testing::player(Team::Ours, 9, {12, 0}));
  s.opponents.push_back(testing::player(Team::Theirs, 4, {20, 0}));
  const InterceptTable t = intercept_table(s);
  EXPECT_EQ(t.teammate.unum, 9);
  EXPECT_LT(t.teammate.steps, t.self.steps);
  EXPECT_LT(t.teammate.steps, t.opponent.steps);
  EXPECT_FALSE(t.we_are_fastest());
  EXPECT_TRUE(t.our_ball());
}

TEST(Intercept, BodyInterceptGetsTheBall) {
  Scene s = make_scene({0, 0}, 0.0, {8, 6}, {-0.8, 0.3});
  int n = 0;
  for (; n < 40 && !s.kickable(); ++n) {
    const InterceptTable t = intercept_table(s);
    auto a = body_intercept(s, t);
    ASSERT_TRUE(a.has_value());
    simulate(s, *a);
  }
  EXPECT_TRUE(s.kickable()) << "after " << n << " steps";
}

}  // namespace
}  // namespace gliders::agent
