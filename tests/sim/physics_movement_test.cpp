// Movement (§3.2), posts (§3.2.5-6), collisions (§3.4), the held ball (§3.5).
#include <gtest/gtest.h>

#include "physics_support.h"

using namespace gliders;
using namespace gliders::sim;
using namespace gliders::sim::test;

namespace {

TEST(PhysicsMovement, FreeBallDecays) {
  World w = make_world();
  w.ball.pos = {0.0, 0.0};
  w.ball.vel = {1.0, -0.5};
  inc_ball(w);
  EXPECT_DOUBLE_EQ(w.ball.pos.x, 1.0);
  EXPECT_DOUBLE_EQ(w.ball.pos.y, -0.5);
  EXPECT_DOUBLE_EQ(w.ball.vel.x, 0.94);
  EXPECT_DOUBLE_EQ(w.ball.vel.y, -0.47);
}

TEST(PhysicsMovement, AccelerationAndSpeedAreClamped) {
  World w = make_world();
  w.ball.vel = {2.5, 0.0};
  w.ball.acc = {5.0, 0.0};  // clamped to ball_accel_max 2.7, then the speed to 3.0
  inc_ball(w);
  EXPECT_NEAR(w.ball.pos.x, 3.0, 1e-12);
  EXPECT_NEAR(w.ball.vel.x, 3.0 * 0.94, 1e-12);
  EXPECT_EQ(w.ball.acc, Vec2{});
  // Without acceleration the speed is not clamped (§3.2.1).
  w.ball.pos = {};
  w.ball.vel = {3.5, 0.0};
  inc_ball(w);
  EXPECT_NEAR(w.ball.pos.x, 3.5, 1e-12);
}

TEST(PhysicsMovement, PlayerDecayOfItsTypeAndCommittedAngles) {
  World w = make_world();
  Player& p = w.player(3);
  p.type = 5;
  p.vel = {0.5, 0.2};
  p.pending_body = 33.0;
  p.pending_neck = -20.0;
  const Vec2 start = p.pos;
  inc_player(w, 3);
  EXPECT_NEAR(p.pos.x, start.x + 0.5, 1e-12);
  EXPECT_NEAR(p.vel.x, 0.5 * w.types[5].player_decay, 1e-12);
  EXPECT_NEAR(p.vel.y, 0.2 * w.types[5].player_decay, 1e-12);
  EXPECT_EQ(p.body, 33.0);
  EXPECT_EQ(p.neck, -20.0);
}

TEST(PhysicsMovement, NoiseIsBoundedByRandpTimesSpeed) {
  World w = make_world(false);
  for (int k = 0; k < 200; ++k) {
    w.ball.pos = {};
    w.ball.vel = {1.0, 0.0};
    inc_ball(w);
    // v' = v + noise with |noise| <= ball_rand * |v|; pos = v'
    EXPECT_LE(w.ball.pos.dist(Vec2{1.0, 0.0}), w.sp.ball_rand * 1.0 + 1e-12);
  }
}

TEST(PhysicsMovement, SlownessOnTopLimitsSpeed) {
  World w = make_world();
  w.sp.slowness_on_top_for_left_team = 0.5;
  place(w, 0, {0.0, -10.0});
  w.player(0).acc = {2.0, 0.0};
  inc_player(w, 0);
  EXPECT_NEAR(w.player(0).pos.x, 0.5 * w.sp.player_accel_max, 1e-12);
}

TEST(PhysicsMovement, BallBouncesOffAPost) {
  World w = make_world();
  // Straight at the centre of the post (52.44, -7.07) from the field.
  w.ball.pos = {51.0, -7.07};
  w.ball.vel = {2.0, 0.0};
  inc_ball(w);
  const double r = 0.06 + w.sp.ball_size;
  // Reaches the post surface at x = 52.44 - r and comes back by the remaining distance.
  const double hit = 52.44 - r;
  EXPECT_NEAR(w.ball.pos.x, hit - (51.0 + 2.0 - hit), 1e-9);
  EXPECT_NEAR(w.ball.pos.y, -7.07, 1e-9);
  EXPECT_NEAR(w.ball.vel.x, -2.0 * 0.94, 1e-9);
}

TEST(PhysicsMovement, PlayerInsidePostIsPushedOutAndFlagged) {
  World w = make_world();
  place(w, 4, {52.40, 7.07});
  w.player(4).vel = {0.01, 0.0};
  inc_player(w, 4);
  const double r = 0.06 + w.ptype(4).player_size;
  EXPECT_GE(w.player(4).pos.dist(Vec2{52.44, 7.07}) + 1e-9, r);
  EXPECT_TRUE(w.player(4).state & state::kPostCollide);
  EXPECT_TRUE(w.player(4).collided_post);
}

TEST(PhysicsCollision, TwoPlayersAreSeparatedAndBounceBack) {
  World w = make_world();
  place(w, 1, {0.0, 10.0});
  place(w, 12, {0.4, 10.0});
  w.player(1).vel = {0.3, 0.0};
  w.player(12).vel = {-0.2, 0.0};
  Outbox out;
  resolve_collisions(w, out);
  const double s = w.ptype(1).player_size + w.ptype(12).player_size;
  EXPECT_GE(w.player(1).pos.dist(w.player(12).pos), s);
  EXPECT_NEAR((w.player(1).pos.x + w.player(12).pos.x) / 2.0, 0.2, 1e-9);  // midpoint kept
  EXPECT_NEAR(w.player(1).vel.x, -0.03, 1e-12);
  EXPECT_NEAR(w.player(12).vel.x, 0.02, 1e-12);
  EXPECT_TRUE(w.player(1).state & state::kPlayerCollide);
  EXPECT_TRUE(w.player(12).collided_player);
}

TEST(PhysicsCollision, VelocityFlippedOncePerCallAndProposalsAveraged) {
  World w = make_world();
  // Three players in a row: the middle one gets two proposals and moves to their average.
  place(w, 2, {0.0, 10.0});
  place(w, 3, {0.5, 10.0});
  place(w, 4, {1.0, 10.0});
  w.player(2).type = w.player(3).type = w.player(4).type = 0;
  w.player(3).vel = {1.0, 0.0};
  Outbox out;
  resolve_collisions(w, out);
  EXPECT_NEAR(w.player(3).pos.x, 0.5, 1e-9);
  EXPECT_NEAR(w.player(3).vel.x, -0.1, 1e-12);  // several rounds, one flip
  // The gap closes as d <- d/2 + 0.3 per round; 10 rounds leave it 0.1/2^10 short.
  EXPECT_NEAR(w.player(3).pos.dist(w.player(2).pos), 0.6 - 0.1 / 1024.0, 1e-6);
}

TEST(PhysicsCollision, OutsidePlayOnOnlyThePlayerYields) {
  World w = make_world();
  w.mode = PlayMode::KickIn_l;
  w.ball.pos = {10.0, 34.0};
  w.ball.vel = {0.1, 0.0};
  place(w, 5, {10.2, 34.0});
  Outbox out;
  resolve_collisions(w, out);
  EXPECT_EQ(w.ball.pos, (Vec2{10.0, 34.0}));
  EXPECT_NEAR(w.player(5).pos.x, 10.0 + w.sp.ball_size + w.ptype(5).player_size, 1e-9);
  EXPECT_NEAR(w.ball.vel.x, -0.01, 1e-12);
  EXPECT_TRUE(w.player(5).state & state::kBallCollide);
  EXPECT_TRUE(w.player(5).state & state::kBallToPlayer);
}

TEST(PhysicsCollision, InPlayOnBallAndPlayerShareTheSeparation) {
  World w = make_world();
  w.ball.pos = {0.0, 0.0};
  place(w, 6, {0.2, 0.0});
  Outbox out;
  resolve_collisions(w, out);
  const double d = w.sp.ball_size + w.ptype(6).player_size;
  EXPECT_NEAR(w.player(6).pos.x - w.ball.pos.x, d, 1e-6);
  EXPECT_NEAR((w.player(6).pos.x + w.ball.pos.x) / 2.0, 0.1, 1e-9);
}

TEST(PhysicsHeldBall, PlacedInFrontOfTheGoalie) {
  World w = make_world();
  place(w, 0, {-45.0, 0.0}, 90.0);
  w.ball_catcher = 0;
  place_held_ball(w);
  EXPECT_NEAR(w.ball.pos.x, -45.0, 1e-9);
  EXPECT_NEAR(w.ball.pos.y, w.ptype(0).player_size + w.sp.ball_size, 1e-9);
}

}  // namespace
