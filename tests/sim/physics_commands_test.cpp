// Player commands: dash (bipedal, §4.3), turn (§4.4), turn_neck (§4.5), kick (§4.6), tackle
// (§4.8), catch (§4.9), move (§4.10), limits (§4.2), bookkeeping commands and counters.
#include <gtest/gtest.h>

#include <cstdio>

#include "physics_support.h"

using namespace gliders;
using namespace gliders::sim;
using namespace gliders::sim::test;

namespace {

TEST(PhysicsDash, DirectionRatesFromTheSpec) {
  ServerParams sp;
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, 0), 1.0);
  EXPECT_NEAR(dash_dir_rate(sp, 45), 0.7, 1e-12);
  EXPECT_NEAR(dash_dir_rate(sp, -90), 0.4, 1e-12);
  EXPECT_NEAR(dash_dir_rate(sp, 135), 0.55, 1e-12);
  EXPECT_NEAR(dash_dir_rate(sp, 180), 0.7, 1e-12);
}

TEST(PhysicsDash, StoredThenAppliedAtTheNextStep) {
  World w = make_world();
  const int i = 2;
  place(w, i, {0.0, 10.0}, 30.0);
  Player& p = w.player(i);
  p.effort = 0.9;
  apply(w, i, "(dash 80 45)");
  EXPECT_EQ(p.vel, Vec2{});  // nothing yet
  const double stamina = p.stamina;
  Outbox out;
  step(w, out);
  const PlayerType& t = w.ptype(i);
  const double a = 0.9 * 80 * 0.7 * t.dash_power_rate;
  const Vec2 expect = Vec2::polar(a, 30.0 + 45.0);
  EXPECT_NEAR(p.pos.x, expect.x, 1e-9);
  EXPECT_NEAR(p.pos.y, 10.0 + expect.y, 1e-9);
  EXPECT_NEAR(p.vel.x, expect.x * t.player_decay, 1e-9);
  EXPECT_NEAR(p.body, 30.0, 1e-9);  // symmetric: no rotation
  // Stamina: -80, then + recovery * stamina_inc_max.
  EXPECT_NEAR(p.stamina, stamina - 80.0 + t.stamina_inc_max, 1e-9);
  EXPECT_EQ(p.counters.dash, 1);
}

TEST(PhysicsDash, PowerAndDirectionAreClampedAndRounded) {
  World w = make_world();
  place(w, 3, {0.0, 10.0}, 0.0);
  apply(w, 3, "(dash -50 44.6)");  // negative power -> 0 (min_dash_power), dir -> 45
  EXPECT_EQ(w.player(3).leg_dash[0].power, 0.0);
  EXPECT_EQ(w.player(3).leg_dash[0].dir, 45.0);
  place(w, 4, {8.0, 10.0}, 0.0);
  apply(w, 4, "(dash 150 -200)");
  EXPECT_EQ(w.player(4).leg_dash[1].power, 100.0);
  EXPECT_EQ(w.player(4).leg_dash[1].dir, -180.0);
  apply(w, 5, "(dash 10 2.5)");  // rint: half to even
  EXPECT_EQ(w.player(5).leg_dash[0].dir, 2.0);
}

TEST(PhysicsDash, StaminaLimitedSplitTurnsToTheLeft) {
  World w = make_world();
  const int i = 6;
  place(w, i, {0.0, 10.0}, 0.0);
  Player& p = w.player(i);
  p.stamina = 50.0 - w.ptype(i).extra_stamina;  // 50 available for a cost of 100
  apply(w, i, "(dash 100)");
  apply_dash_effect(w, i);
  // c_L' = 25, c_R' = 50*50/(25+50) = 33.33: the legs' powers are 50 and 66.67.
  const PlayerType& t = w.ptype(i);
  const double al = p.effort * 50.0 * t.dash_power_rate;
  const double ar = p.effort * (2.0 * 50.0 * 50.0 / 75.0) * t.dash_power_rate;
  EXPECT_NEAR(p.acc.x, (al + ar) / 2.0, 1e-12);
  const double omega = (al - ar) / (2.0 * t.player_size) * kRad2Deg;
  EXPECT_NEAR(p.pending_body, omega, 1e-9);
  EXPECT_LT(p.pending_body, 0.0);
  EXPECT_EQ(p.stamina, 0.0);
}

TEST(PhysicsDash, RightLegOnlyNeverRotatesAndGivesHalfTheAcceleration) {
  World w = make_world();
  place(w, 7, {0.0, 10.0}, 0.0);
  apply(w, 7, "(dash (r 100 0))");
  apply_dash_effect(w, 7);
  EXPECT_NEAR(w.player(7).acc.x, 0.5 * w.player(7).effort * 100 * w.ptype(7).dash_power_rate, 1e-12);
  EXPECT_EQ(w.player(7).pending_body, 0.0);
}

TEST(PhysicsTurn, InertiaAndSpeedAtParseTime) {
  World w = make_world();
  const int i = 8;
  place(w, i, {0.0, 10.0}, 10.0);
  w.player(i).vel = {0.3, 0.4};  // |v| = 0.5
  apply(w, i, "(turn 90)");
  const double expect = 10.0 + 90.0 / (1.0 + w.ptype(i).inertia_moment * 0.5);
  EXPECT_NEAR(w.player(i).pending_body, expect, 1e-9);
  EXPECT_EQ(w.player(i).body, 10.0);  // committed only at the next movement
  Outbox out;
  step(w, out);
  EXPECT_NEAR(w.player(i).body, expect, 1e-9);
  EXPECT_EQ(w.player(i).counters.turn, 1);
}

TEST(PhysicsTurn, NeckIsClampedAndOncePerCycle) {
  World w = make_world();
  apply(w, 9, "(turn_neck 70)(turn_neck 10)");
  EXPECT_EQ(w.player(9).pending_neck, 70.0);
  Outbox out;
  step(w, out);
  apply(w, 9, "(turn_neck 70)");
  EXPECT_EQ(w.player(9).pending_neck, 90.0);
  EXPECT_EQ(w.player(9).counters.turn_neck, 2);
}

TEST(PhysicsLimits, OneBodyCommandPerCycle) {
  World w = make_world();
  place(w, 1, {0.0, 10.0}, 0.0);
  apply(w, 1, "(turn 30)(turn 60)(dash 100)");
  EXPECT_EQ(w.player(1).counters.turn, 1);
  EXPECT_FALSE(w.player(1).leg_dash[0].set);
  Outbox out;
  step(w, out);
  apply(w, 1, "(turn 30)");
  EXPECT_EQ(w.player(1).counters.turn, 2);
}

TEST(PhysicsKick, PowerRateWithDirectionAndDistancePenalties) {
  World w = make_world();
  const int i = 10;
  place(w, i, {0.0, 0.0}, 0.0);
  const PlayerType& t = w.ptype(i);
  // Ball 45 degrees to the right, at 0.2 m from the player's surface.
  const double d = t.player_size + w.sp.ball_size + 0.2;
  w.ball.pos = Vec2::polar(d, 45.0);
  w.ball.vel = {};
  apply(w, i, "(kick 100 -30)");
  const double factor = t.kick_power_rate * (1.0 - 0.25 * 0.25 - 0.25 * 0.2 / t.kickable_margin);
  EXPECT_NEAR(kick_power_factor(t, 45.0, 0.2), factor, 1e-12);
  const Vec2 a = Vec2::polar(100.0 * factor, -30.0);
  EXPECT_NEAR(w.ball.acc.x, a.x, 1e-12);
  EXPECT_NEAR(w.ball.acc.y, a.y, 1e-12);
  EXPECT_EQ(w.player(i).counters.kick, 1);
  EXPECT_TRUE(w.player(i).state & state::kKick);
  Outbox out;
  step(w, out);
  // The ball moved with the clamped acceleration: p = p0 + a, v = 0.94 a.
  EXPECT_NEAR(w.ball.pos.x, Vec2::polar(d, 45.0).x + a.x, 1e-9);
  EXPECT_NEAR(w.ball.vel.y, a.y * 0.94, 1e-9);
  // KICK is in the show of the following step, then removed.
  EXPECT_TRUE(w.player(i).shown_state & state::kKick);
  EXPECT_FALSE(w.player(i).state & state::kKick);
}

TEST(PhysicsKick, NotKickableIsAFault) {
  World w = make_world();
  place(w, 10, {0.0, 0.0}, 0.0);
  w.ball.pos = {3.0, 0.0};
  apply(w, 10, "(kick 100 0)");
  EXPECT_EQ(w.ball.acc, Vec2{});
  EXPECT_TRUE(w.player(10).state & state::kKickFault);
  EXPECT_EQ(w.player(10).counters.kick, 0);
  w = make_world();
  w.mode = PlayMode::AfterGoal_l;  // forbidden mode
  place(w, 10, {0.0, 0.0}, 0.0);
  w.ball.pos = {0.5, 0.0};
  apply(w, 10, "(kick 100 0)");
  EXPECT_EQ(w.ball.acc, Vec2{});
  EXPECT_TRUE(w.player(10).state & state::kKickFault);
}

TEST(PhysicsKick, LegDashAndKickInTheSameCycle) {
  World w = make_world();
  place(w, 10, {0.0, 0.0}, 0.0);
  w.ball.pos = {0.6, 0.0};
  apply(w, 10, "(kick 50 0)(dash (l 100 0) (r 100 0))");
  EXPECT_NE(w.ball.acc, Vec2{});
  EXPECT_TRUE(w.player(10).leg_dash[0].set);
  EXPECT_TRUE(w.player(10).leg_dash[1].set);
}

TEST(PhysicsTackle, FreezeForTackleCycles) {
  World w = make_world();
  const int i = 13;
  place(w, i, {0.0, 0.0}, 0.0);
  w.ball.pos = {5.0, 0.0};  // out of reach: fault, still frozen
  apply(w, i, "(tackle 0)");
  EXPECT_TRUE(w.player(i).state & state::kTackleFault);
  EXPECT_EQ(w.player(i).counters.tackle, 1);
  w.ball.pos = {20.0, 0.0};
  int accepted_at = -1;
  for (int k = 1; k <= 12 && accepted_at < 0; ++k) {
    Outbox out;
    step(w, out);
    w.player(i).vel = {};
    apply(w, i, "(turn 1)");
    if (w.player(i).counters.turn == 1) accepted_at = k;
  }
  EXPECT_EQ(accepted_at, w.sp.tackle_cycles);  // tackle at t -> next body command at t + 10
}

TEST(PhysicsTackle, SuccessPushesTheBall) {
  World w = make_world();
  const int i = 14;
  place(w, i, {0.0, 0.0}, 0.0);
  w.ball.pos = {0.5, 0.0};
  w.ball.vel = {};
  // fail = (0.5/2)^6 tiny: try until the draw succeeds (a fresh world each time).
  bool pushed = false;
  for (std::uint64_t seed = 1; seed < 20 && !pushed; ++seed) {
    World v = w;
    v.rng_physics = Rng::derive(seed, "t");
    apply(v, i, "(tackle 0)");
    if (v.player(i).state & state::kTackleFault) continue;
    pushed = true;
    // Straight ahead on a ball in front: eff = 100 * 0.027 * (1 - 0) = 2.7.
    EXPECT_NEAR(v.ball.acc.x, 2.7, 1e-12);
    EXPECT_NEAR(v.ball.acc.y, 0.0, 1e-12);
  }
  EXPECT_TRUE(pushed);
}

TEST(PhysicsCatch, InsideTheAreaStopsTheGoalieAtTheBall) {
  World w = make_world();
  const int g = 0;  // l1 is the goalie
  place(w, g, {-45.0, 0.0}, 0.0);
  w.player(g).type = 0;
  w.ball.pos = {-44.0, 0.1};
  w.ball.vel = {-0.5, 0.0};
  apply(w, g, "(catch 0)");
  EXPECT_EQ(w.player(g).counters.catch_, 1);
  EXPECT_EQ(w.player(g).catch_ban, w.sp.catch_ban_cycle);
  EXPECT_FALSE(w.player(g).state & state::kCatchFault);
  // The goalie jumps so that the surfaces touch.
  EXPECT_NEAR(w.player(g).pos.dist(w.ball.pos), w.sp.ball_size + w.ptype(g).player_size, 1e-9);
  EXPECT_EQ(w.player(g).vel, Vec2{});
}

TEST(PhysicsCatch, OutsideTheAreaOrNotGoalieIsAFault) {
  World w = make_world();
  place(w, 0, {-45.0, 0.0}, 0.0);
  w.player(0).type = 0;
  w.ball.pos = {-43.0, 0.0};  // 2 m ahead > 1.2
  apply(w, 0, "(catch 0)");
  EXPECT_TRUE(w.player(0).state & state::kCatchFault);
  EXPECT_EQ(w.player(0).counters.catch_, 0);
  place(w, 1, {-20.0, 0.0}, 0.0);
  w.ball.pos = {-19.5, 0.0};
  apply(w, 1, "(catch 0)");
  EXPECT_TRUE(w.player(1).state & state::kCatchFault);
}

TEST(PhysicsMove, MirroredForTheRightTeamAndOnlyWhenLegal) {
  World w = make_world();
  w.mode = PlayMode::BeforeKickOff;
  Outbox out;
  apply_player_datagram(w, 11, "(move -10 5)", out);  // r1
  EXPECT_EQ(w.player(11).pos, (Vec2{10.0, -5.0}));
  apply_player_datagram(w, 1, "(move 3 5)", out);  // own half is x < 0: warning, still moved
  EXPECT_EQ(w.player(1).pos, (Vec2{3.0, 5.0}));
  ASSERT_FALSE(out.to_player.empty());
  EXPECT_EQ(out.to_player.back().second, "(warning moving_to_opponent_field)");
  w = make_world();
  const Vec2 before = w.player(2).pos;
  apply(w, 2, "(move -10 5)(turn 30)");  // play_on: ignored, no slot taken
  EXPECT_EQ(w.player(2).pos, before);
  EXPECT_EQ(w.player(2).counters.move, 0);
  EXPECT_EQ(w.player(2).counters.turn, 1);
}

TEST(PhysicsMove, GoalieMovesAfterCatchAreLimited) {
  World w = make_world();
  w.mode = PlayMode::FreeKick_l;
  w.ball_catcher = 0;
  Outbox out;
  for (int k = 0; k < 3; ++k) {
    char cmd[32];
    std::snprintf(cmd, sizeof cmd, "(move -40 %d)", k);
    apply_player_datagram(w, 0, cmd, out);
    step(w, out);
    w.mode = PlayMode::FreeKick_l;
    w.ball_catcher = 0;
  }
  EXPECT_EQ(w.player(0).counters.move, 3);  // the refused one still counts
  EXPECT_EQ(w.player(0).pos.y, 1.0);
  bool refused = false;
  for (auto& m : out.to_player) refused |= m.second == "(error too_many_moves)";
  EXPECT_TRUE(refused);
}

TEST(PhysicsBookkeeping, ViewFocusPointtoAttentionSay) {
  World w = make_world();
  apply(w, 3, "(change_view wide low)");  // synch see: low quality ignored
  EXPECT_EQ(w.player(3).view_width, ViewWidth::Normal);
  EXPECT_EQ(w.player(3).counters.change_view, 0);
  apply(w, 3, "(change_view narrow)(change_focus 50 200)");
  EXPECT_EQ(w.player(3).view_width, ViewWidth::Narrow);
  EXPECT_EQ(w.player(3).focus_dist, 40.0);
  // normalize(0 + 200) = -160, clamped into the narrow cone (60 degrees): -30.
  EXPECT_NEAR(w.player(3).focus_dir, -30.0, 1e-12);
  place(w, 3, {0.0, 0.0}, 90.0);
  apply(w, 3, "(pointto 10 0)");
  EXPECT_NEAR(w.player(3).arm_target.y, 10.0, 1e-9);
  EXPECT_EQ(w.player(3).arm_timer, 0);
  apply(w, 3, "(pointto off)");  // arm not movable for point_to_ban cycles
  EXPECT_EQ(w.player(3).counters.pointto, 1);
  apply(w, 3, "(attentionto opp 4)(attentionto our 5)");  // player 3 is l4
  EXPECT_EQ(w.player(3).attention_side, kLeft);
  EXPECT_EQ(w.player(3).counters.attentionto, 2);
  apply(w, 3, "(attentionto our 4)(attentionto our 12)");  // self / out of range: ignored
  EXPECT_EQ(w.player(3).counters.attentionto, 2);
  Outbox out;
  apply_player_datagram(w, 3, "(say \"0123456789\")(say \"01234567890\")", out);
  EXPECT_EQ(out.says.size(), 1u);
  EXPECT_EQ(w.player(3).counters.say, 1);
  apply_player_datagram(w, 3, "(ear (off opp))", out);
  EXPECT_FALSE(w.player(3).ear_complete[1]);
  EXPECT_TRUE(w.player(3).ear_complete[0]);
  apply_player_datagram(w, 3, "(nonsense)", out);
  EXPECT_EQ(out.to_player.back().second, "(error illegal_command_form)");
}

TEST(PhysicsStamina, RecoveryEffortAndCapacity) {
  World w = make_world();
  const int i = 15;
  Player& p = w.player(i);
  const PlayerType& t = w.ptype(i);
  p.stamina = 2000.0;  // below both decrease thresholds (2400)
  p.recovery = 1.0;
  p.effort = t.effort_max;
  p.capacity = 10.0;
  update_stamina(w, i);
  EXPECT_NEAR(p.recovery, 1.0 - w.sp.recover_dec, 1e-12);
  EXPECT_NEAR(p.effort, t.effort_max - w.sp.effort_dec, 1e-12);
  EXPECT_NEAR(p.stamina, 2010.0, 1e-12);  // capacity limits the recovery
  EXPECT_EQ(p.capacity, 0.0);
  p.stamina = 5000.0;
  p.capacity = 1e5;
  update_stamina(w, i);
  EXPECT_NEAR(p.effort, t.effort_max, 1e-12);  // back up by effort_inc, clamped
  EXPECT_NEAR(p.stamina, 5000.0 + (1.0 - w.sp.recover_dec) * t.stamina_inc_max, 1e-9);
}

TEST(PhysicsTypes, SubstitutionAndAssignment) {
  World w = make_world();
  w.player(4).stamina = 100.0;
  substitute_player(w, 4, 7);
  EXPECT_EQ(w.player(4).type, 7);
  EXPECT_EQ(w.player(4).stamina, w.sp.stamina_max);
  EXPECT_EQ(w.player(4).effort, w.types[7].effort_max);
  World v = make_world();
  for (int i = 0; i < kNumPlayers; ++i) v.player(i).type = 0;
  auto changed = assign_player_types(v, kLeft);
  EXPECT_EQ(changed.size(), 10u);  // goalie keeps type 0, the others get 1..10
  EXPECT_EQ(v.player(0).type, 0);
  for (int u = 2; u <= 11; ++u) EXPECT_EQ(v.player(u - 1).type, u - 1);
}

}  // namespace
