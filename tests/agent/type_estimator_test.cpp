// Opponent type estimation: synthetic players of known types moving by the server's physics
// (dash, noise, speed cap, decay) and seen with the coach's rounding, and the freeform codec.
#include <gtest/gtest.h>

#include <cmath>

#include "gliders/agent/type_estimator.h"
#include "gliders/agent/world_model.h"
#include "gliders/core/params.h"
#include "gliders/core/rng.h"

namespace gliders::agent {
namespace {

double round4(double v) { return std::round(v * 1e4) / 1e4; }

/// Moves player `unum` of type `t` for `cycles` cycles of random dashes and turns.
void run_player(TypeEstimator& est, int unum, const PlayerType& t, int cycles, Rng& rng, bool with_jumps = false) {
  Vec2 pos{rng.drand(-40, 40), rng.drand(-30, 30)}, vel;
  double body = rng.drand(-180, 180);
  for (int c = 0; c < cycles; ++c) {
    if (rng.drand(0, 1) < 0.2) body += rng.drand(-90, 90);
    const double power = rng.drand(0, 100);
    const double rad = body * M_PI / 180.0;
    vel += Vec2{std::cos(rad), std::sin(rad)} * (power * t.dash_power_rate * t.effort_max);
    vel += Vec2{rng.drand(-0.02, 0.02), rng.drand(-0.02, 0.02)};  // player_rand noise
    if (vel.r() > t.player_speed_max) vel = vel * (t.player_speed_max / vel.r());
    pos += vel;
    vel = vel * t.player_decay;
    if (with_jumps && c % 37 == 5) pos += Vec2{8, 0};  // a collision or a move: not a step
    est.observe(c, unum, {round4(pos.x), round4(pos.y)}, {round4(vel.x), round4(vel.y)});
  }
}

TEST(TypeEstimator, NamesTheTypeFromTheDecay) {
  const ServerParams sp = ServerParams::defaults();
  const PlayerParams pp = PlayerParams::defaults();
  const auto types = generate_player_types(sp, pp, 42);
  ASSERT_GE(types.size(), 12u);
  TypeEstimator est;
  Rng rng(7);
  for (int u = 1; u <= 11; ++u) run_player(est, u, types[static_cast<std::size_t>(u)], 200, rng, u % 2 == 0);
  for (int u = 1; u <= 11; ++u) {
    EXPECT_GE(est.samples(u), TypeEstimator::kMinSamples) << u;
    EXPECT_EQ(est.estimate(u, types), u) << u;
  }
  const auto all = est.estimates(types);
  EXPECT_EQ(all[0], -1);
  EXPECT_EQ(all[11], 11);
}

TEST(TypeEstimator, UnknownWithoutEnoughSamplesAndAfterReset) {
  const ServerParams sp = ServerParams::defaults();
  const auto types = generate_player_types(sp, PlayerParams::defaults(), 42);
  TypeEstimator est;
  Rng rng(3);
  EXPECT_EQ(est.estimate(3, types), -1);
  run_player(est, 3, types[5], 3, rng);  // 2 steps only
  EXPECT_EQ(est.estimate(3, types), -1);
  run_player(est, 4, types[5], 100, rng);
  EXPECT_EQ(est.estimate(4, types), 5);
  est.reset(4);
  EXPECT_EQ(est.estimate(4, types), -1);
  // a player standing still gives no samples
  for (int c = 0; c < 100; ++c) est.observe(c, 6, {1, 1}, {0, 0});
  EXPECT_EQ(est.estimate(6, types), -1);
  EXPECT_EQ(est.estimate(0, types), -1);
  EXPECT_EQ(est.estimate(12, types), -1);
  EXPECT_EQ(est.estimate(4, {}), -1);
}

TEST(TypeEstimator, FreeformCodecRoundTrips) {
  std::array<int, 12> t{};
  t.fill(-1);
  t[1] = 0;
  t[2] = 17;
  t[11] = 9;
  const std::string text = encode_opponent_types(t);
  EXPECT_EQ(text, "(pt AR--------J)");
  auto back = decode_opponent_types("(freeform \"" + text + "\")");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, t);
  // as a helios-base coach sends it (fixture transcript, player07 at cycle 248)
  auto helios = decode_opponent_types("(freeform \"(pt ---K-----F-)\")");
  ASSERT_TRUE(helios.has_value());
  EXPECT_EQ((*helios)[4], 10);
  EXPECT_EQ((*helios)[10], 5);
  EXPECT_EQ((*helios)[1], -1);
  EXPECT_FALSE(decode_opponent_types("(freeform \"hello\")").has_value());
  EXPECT_FALSE(decode_opponent_types("(freeform \"(pt AR)\")").has_value());
  EXPECT_FALSE(decode_opponent_types("(freeform \"(pt AR---!----J)\")").has_value());
  EXPECT_FALSE(decode_opponent_types("(pt AR--------J").has_value());
  EXPECT_FALSE(decode_opponent_types("").has_value());
}

// Players take the estimates from their own coach only, and forget one when the server says
// that opponent changed type.
TEST(TypeEstimator, WorldModelTakesTheOwnCoachsEstimates) {
  WorldModel wm;
  wm.set_identity(Side::Right, 5, false, "us");
  Hear h;
  h.sender = HearSender::OnlineCoach;
  h.coach_side = Side::Left;  // the other team's coach
  h.message = "(freeform \"(pt ---K-----F-)\")";
  wm.update_hear(h);
  EXPECT_EQ(wm.opponent_types()[4], -1);
  h.coach_side = Side::Right;
  wm.update_hear(h);
  EXPECT_EQ(wm.opponent_types()[4], 10);
  EXPECT_EQ(wm.opponent_types()[10], 5);
  ChangePlayerType c;
  c.unum = 4;  // opponent: no type given
  wm.on_change_player_type(c);
  EXPECT_EQ(wm.opponent_types()[4], -1);
  EXPECT_EQ(wm.opponent_types()[10], 5);
}

}  // namespace
}  // namespace gliders::agent
