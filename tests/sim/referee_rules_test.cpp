// Scenario tests of the referees (spec §7): set up a World, drive hooks and steps, check
// modes, placements, cards and announcements.
#include <gtest/gtest.h>

#include <cmath>

#include "gliders/sim/physics.h"
#include "referee_support.h"

namespace gliders::sim {
namespace {

using test::L;
using test::R;
using test::make_world;
using test::said;
using test::texts;

constexpr double kEpsTest = 1e-9;

// ---------------------------------------------------------------------------------------
// Ball out of play (TouchRef) through the real step()
// ---------------------------------------------------------------------------------------

TEST(RefereeTouch, BallOverTouchLineGivesKickInToOpponentsOnTheLine) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {10.0, 33.5};
  w.ball.vel = {0.3, 1.0};
  referee::on_kick(w, out, L(7), 1.0);  // left touched it last
  out.clear();
  step(w, out);  // the ball moves to y = 34.5 > 34 + ball_size
  EXPECT_EQ(w.mode, PlayMode::KickIn_r);
  EXPECT_NEAR(w.ball.pos.x, 10.3, 1e-9);
  EXPECT_DOUBLE_EQ(w.ball.pos.y, 34.0);
  EXPECT_EQ(w.ball.vel, Vec2(0, 0));
  ASSERT_EQ(out.referee.size(), 1u);
  EXPECT_EQ(out.referee[0].text, "kick_in_r");
  EXPECT_EQ(out.referee[0].time, w.time);
}

TEST(RefereeTouch, BallOnTheLineStaysInPlayUntilFullyOut) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {0.0, 34.05};  // centre over the line but within ball_size
  referee::on_kick(w, out, R(4), 1.0);
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  w.ball.pos = {0.0, 34.09};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::KickIn_l);
}

TEST(RefereeTouch, OverGoalLineByAttackersIsGoalKickByDefendersIsCorner) {
  for (int last : {L(9), R(3)}) {
    World w = make_world();
    Outbox out;
    referee::change_play_mode(w, out, PlayMode::PlayOn);
    w.ball.pos = {52.0, 20.0};
    w.ball.vel = {1.0, 0.5};
    referee::on_kick(w, out, last, 1.0);
    out.clear();
    step(w, out);
    if (last == L(9)) {
      EXPECT_EQ(w.mode, PlayMode::GoalKick_r);
      EXPECT_DOUBLE_EQ(w.ball.pos.x, 47.0);
      EXPECT_DOUBLE_EQ(w.ball.pos.y, 9.16);
      EXPECT_TRUE(said(out, "goal_kick_r"));
    } else {
      EXPECT_EQ(w.mode, PlayMode::CornerKick_l);
      EXPECT_DOUBLE_EQ(w.ball.pos.x, 51.5);
      EXPECT_DOUBLE_EQ(w.ball.pos.y, 33.0);
      EXPECT_TRUE(said(out, "corner_kick_l"));
    }
  }
}

TEST(RefereeTouch, CornerOnTheTopSideAndLeftGoalLine) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {-52.55, -25.0};
  referee::analyse(w, out);  // previous ball position recorded in play
  referee::on_kick(w, out, L(2), 1.0);
  w.ball.pos = {-53.0, -25.5};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::CornerKick_r);
  EXPECT_DOUBLE_EQ(w.ball.pos.x, -51.5);
  EXPECT_DOUBLE_EQ(w.ball.pos.y, -33.0);
}

TEST(RefereeTouch, GoalThenFiftyOneStoppageStepsThenKickOffOfTheOtherSide) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 600;
  w.ball.pos = {51.0, 1.0};
  w.ball.vel = {2.0, 0.0};
  referee::analyse(w, out);  // prev ball position
  referee::on_kick(w, out, L(9), 2.0);
  w.player(L(10)).pos = {20.0, 3.0};  // a left player in the opponents' half
  out.clear();
  step(w, out);
  const int goal_time = w.time;
  EXPECT_EQ(goal_time, 601);
  ASSERT_EQ(w.mode, PlayMode::AfterGoal_l);
  EXPECT_EQ(w.teams[0].score, 1);
  ASSERT_EQ(texts(out), std::vector<std::string>{"goal_l_1"});  // no play-mode name for goals
  EXPECT_EQ(w.ball.vel, Vec2(0, 0));
  EXPECT_GT(w.ball.pos.x, 52.5);  // the ball stays where it is
  // 50 more stoppage steps with the same cycle number...
  for (int k = 1; k <= 50; ++k) {
    out.clear();
    step(w, out);
    ASSERT_EQ(w.mode, PlayMode::AfterGoal_l) << k;
    ASSERT_EQ(w.time, goal_time) << k;
    ASSERT_EQ(w.stoppage_time, k);
  }
  // ... and the 51st ends the stoppage: kick-off of the team that conceded.
  out.clear();
  step(w, out);
  EXPECT_EQ(w.mode, PlayMode::KickOff_r);
  EXPECT_EQ(w.time, goal_time + 1);
  EXPECT_EQ(w.stoppage_time, 0);
  ASSERT_EQ(out.referee.size(), 1u);
  EXPECT_EQ(out.referee[0].text, "kick_off_r");
  EXPECT_EQ(out.referee[0].time, goal_time);  // "601,51 (referee kick_off_r)"
  EXPECT_EQ(out.referee[0].stoppage_time, 51);
  EXPECT_EQ(w.ball.pos, Vec2(0, 0));
  // Own-half rule at the kick-off: the left player goes back to x = -size, and as a player
  // of the non-kicking side he is then pushed out of the centre circle.
  EXPECT_LE(w.player(L(10)).pos.x, -w.ptype(L(10)).player_size + 1e-9);
  EXPECT_GE(w.player(L(10)).pos.r(), 9.15 + w.ptype(L(10)).player_size - 1e-9);
}

TEST(RefereeTouch, SecondGoalAnnouncesTheNewScoreAndRightGoalScoresForRight) {
  World w = make_world();
  Outbox out;
  w.teams[1].score = 1;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {-52.0, -3.0};
  referee::analyse(w, out);
  w.ball.pos = {-52.7, -3.1};
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::AfterGoal_r);
  EXPECT_EQ(texts(out), std::vector<std::string>{"goal_r_2"});
}

TEST(RefereeTouch, ShotPastThePostIsNoGoal) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {52.0, 7.2};
  referee::analyse(w, out);
  w.ball.pos = {52.7, 7.3};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::GoalKick_r);  // nobody touched it: goal kick
}

TEST(RefereeTouch, NoToucherOverTouchLineGivesDropBall) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {-20.0, -34.2};
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_DOUBLE_EQ(w.ball.pos.y, -34.0);
}

TEST(RefereeTouch, IndirectFreeKickShotIntoGoalIsNotAGoal) {
  World w = make_world();
  Outbox out;
  referee::place_ball(w, out, PlayMode::IndFreeKick_l, 1, {40.0, 0.0});
  referee::on_kick(w, out, L(9), 2.0);  // the kick switches to play_on
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  w.ball.pos = {52.0, 0.0};
  referee::analyse(w, out);
  w.ball.pos = {52.8, 0.0};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::GoalKick_r);
  EXPECT_EQ(w.teams[0].score, 0);
}

TEST(RefereeTouch, IndirectModeEndsWhenAnotherPlayerTouches) {
  World w = make_world();
  Outbox out;
  referee::place_ball(w, out, PlayMode::IndFreeKick_l, 1, {40.0, 0.0});
  referee::on_kick(w, out, L(9), 2.0);
  referee::on_kick(w, out, L(10), 2.0);  // a team-mate plays it on
  w.ball.pos = {52.0, 0.0};
  referee::analyse(w, out);
  w.ball.pos = {52.8, 0.0};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::AfterGoal_l);
}

// ---------------------------------------------------------------------------------------
// Set pieces (FreeKickRef)
// ---------------------------------------------------------------------------------------

TEST(RefereeFreeKick, KickFromSetPieceSwitchesToPlayOnAtOnce) {
  World w = make_world();
  Outbox out;
  referee::place_ball(w, out, PlayMode::KickIn_l, 1, {10.0, 34.0});
  w.time = 120;
  out.clear();
  referee::on_kick(w, out, L(8), 1.0);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  ASSERT_EQ(out.referee.size(), 1u);
  EXPECT_EQ(out.referee[0].text, "play_on");
  EXPECT_EQ(out.referee[0].time, 120);
  EXPECT_EQ(w.referee.last_playon_start, 120);
}

TEST(RefereeFreeKick, OpponentsArePushedOutOfTheCircleAtASetPiece) {
  World w = make_world();
  Outbox out;
  w.player(R(5)).pos = {12.0, 30.0};
  w.player(L(5)).pos = {11.0, 31.0};
  referee::place_ball(w, out, PlayMode::KickIn_l, 1, {10.0, 34.0});
  const double dr = w.player(R(5)).pos.dist(w.ball.pos);
  EXPECT_NEAR(dr, 9.15 + w.ptype(R(5)).player_size + 1e-5, 1e-7);
  EXPECT_EQ(w.player(R(5)).vel, Vec2(0, 0));
  EXPECT_EQ(w.player(L(5)).pos, Vec2(11.0, 31.0));  // the kicking side may stay
}

TEST(RefereeFreeKick, DoubleTouchAfterDashingIsFreeKickFault) {
  World w = make_world();
  Outbox out;
  referee::place_ball(w, out, PlayMode::KickIn_l, 1, {10.0, 34.0});
  w.player(L(8)).counters.dash = 5;
  referee::on_kick(w, out, L(8), 1.0);
  ASSERT_EQ(w.mode, PlayMode::PlayOn);
  // kick again without dashing: part of a compound kick, fine
  referee::on_kick(w, out, L(8), 0.5);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  // dash, then kick again: double touch
  w.player(L(8)).counters.dash = 6;
  w.ball.pos = {12.0, 30.0};
  out.clear();
  referee::on_kick(w, out, L(8), 0.5);
  EXPECT_EQ(w.mode, PlayMode::FreeKickFault_l);
  EXPECT_TRUE(said(out, "free_kick_fault_l"));
  EXPECT_TRUE(w.player(L(8)).state & state::kFreeKickFault);
  EXPECT_EQ(w.ball.pos, Vec2(12.0, 30.0));
  // after 30 stoppage steps + 1 the other team gets the free kick
  for (int k = 1; k <= 30; ++k) {
    referee::analyse(w, out);
    ASSERT_EQ(w.mode, PlayMode::FreeKickFault_l) << k;
  }
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::FreeKick_r);
}

TEST(RefereeFreeKick, TouchByAnotherPlayerEndsTheDoubleTouchRule) {
  World w = make_world();
  Outbox out;
  referee::place_ball(w, out, PlayMode::FreeKick_l, 1, {0.0, 0.0});
  referee::on_kick(w, out, L(6), 1.0);
  referee::on_kick(w, out, R(6), 1.0);  // (in the same cycle: offside is cancelled too)
  w.player(L(6)).counters.dash += 3;
  referee::on_kick(w, out, L(6), 1.0);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
}

TEST(RefereeFreeKick, UntakenKickInBecomesDropBallAfterDropBallTime) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {5.0, 34.0};
  referee::place_ball(w, out, PlayMode::KickIn_r, -1, {5.0, 34.0});
  out.clear();
  for (int k = 1; k < w.sp.drop_ball_time; ++k) {
    step(w, out);
    ASSERT_EQ(w.mode, PlayMode::KickIn_r) << k;
  }
  step(w, out);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"drop_ball", "play_on"}));
}

TEST(RefereeFreeKick, UntakenKickOffBecomesDropBallThroughStep) {
  World w = make_world();
  Outbox out;
  referee::kick_off(w, out);
  ASSERT_EQ(w.mode, PlayMode::KickOff_l);
  out.clear();
  int steps = 0;
  while (w.mode == PlayMode::KickOff_l && steps < 200) {
    step(w, out);
    ++steps;
  }
  EXPECT_EQ(steps, w.sp.drop_ball_time);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_EQ(w.time, w.sp.drop_ball_time);
  // The ball then lies still: after drop_ball_time more steps the stuck-ball rule drops it again.
  out.clear();
  for (int k = 0; k < w.sp.drop_ball_time; ++k) step(w, out);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"drop_ball", "play_on"}));
}

TEST(RefereeFreeKick, GoalKickBecomesPlayOnWhenTheBallLeavesThePenaltyArea) {
  World w = make_world();
  Outbox out;
  w.player(R(9)).pos = {-40.0, 5.0};  // an attacker inside the area at the goal kick
  referee::place_ball(w, out, PlayMode::GoalKick_l, 1, {-47.0, 9.16});
  referee::analyse(w, out);
  // pushed out of the enlarged penalty area
  const double size = w.ptype(R(9)).player_size;
  EXPECT_NEAR(w.player(R(9)).pos.x, -36.0 + size, 1e-9);
  // a kick does not change the mode...
  referee::on_kick(w, out, L(1), 2.0);
  EXPECT_EQ(w.mode, PlayMode::GoalKick_l);
  w.ball.pos = {-37.0, 9.0};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::GoalKick_l);
  // ... leaving the (enlarged) area does
  w.ball.pos = {-35.8, 9.0};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
}

TEST(RefereeFreeKick, OpponentTouchAtGoalKickRetakesIt) {
  World w = make_world();
  Outbox out;
  referee::place_ball(w, out, PlayMode::GoalKick_r, -1, {47.0, -9.16});
  w.ball.pos = {45.0, -8.0};
  out.clear();
  referee::on_ball_touched(w, out, L(9));
  EXPECT_EQ(w.mode, PlayMode::GoalKick_r);
  EXPECT_EQ(w.ball.pos, Vec2(47.0, -9.16));
  EXPECT_TRUE(said(out, "goal_kick_r"));
}

TEST(RefereeFreeKick, StuckBallInPlayGivesDropBall) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {-40.0, 10.0};  // inside the left penalty area
  referee::analyse(w, out);  // anchor
  out.clear();
  for (int k = 1; k < w.sp.drop_ball_time; ++k) {
    w.ball.pos.x += (k % 2 ? 0.5 : -0.5);
    referee::analyse(w, out);
    ASSERT_TRUE(out.referee.empty()) << k;
  }
  referee::analyse(w, out);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"drop_ball", "play_on"}));
  // moved out of the penalty area to its corner
  EXPECT_NEAR(w.ball.pos.x, -36.0, 1e-9);
  EXPECT_NEAR(w.ball.pos.y, 20.16, 1e-9);
}

// ---------------------------------------------------------------------------------------
// Offside (OffsideRef)
// ---------------------------------------------------------------------------------------

/// Left attacks to +x: right defenders at 30 (second last) and 50 (goalie), the rest in
/// their own half further back.
World offside_world() {
  World w = make_world();
  for (int u = 1; u <= 11; ++u) w.player(R(u)).pos = {10.0 + u, -30.0 + 5.0 * u};
  w.player(R(1)).pos = {50.0, 0.0};
  w.player(R(2)).pos = {30.0, -10.0};
  for (int u = 3; u <= 11; ++u) w.player(R(u)).pos = {5.0 + u, -30.0 + 5.0 * u};
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {20.0, 0.0};
  w.player(L(8)).pos = {19.5, 0.0};  // passer
  w.player(L(9)).pos = {35.0, 4.0};  // beyond the line (30)
  w.player(L(10)).pos = {28.0, -4.0};  // onside
  return w;
}

TEST(RefereeOffside, ReceiverBeyondSecondLastDefenderIsOffside) {
  World w = offside_world();
  Outbox out;
  w.time = 1160;
  referee::on_kick(w, out, L(8), 2.0);
  w.time = 1162;
  out.clear();
  referee::on_kick(w, out, L(9), 1.0);
  EXPECT_EQ(w.mode, PlayMode::OffSide_l);
  EXPECT_EQ(texts(out), std::vector<std::string>{"offside_l"});
  // restart at (line x, player y)
  EXPECT_DOUBLE_EQ(w.ball.pos.x, 30.0);
  EXPECT_DOUBLE_EQ(w.ball.pos.y, 4.0);
  EXPECT_EQ(w.referee.kick_off_side, -1);
  for (int k = 1; k <= 30; ++k) {
    referee::analyse(w, out);
    ASSERT_EQ(w.mode, PlayMode::OffSide_l);
  }
  // the offender's team is kept behind the offside x and out of the 9.15 circle at the end
  for (int u = 2; u <= 11; ++u) EXPECT_LE(w.player(L(u)).pos.x, 30.0) << u;
  for (int u = 1; u <= 11; ++u) EXPECT_GE(w.player(L(u)).pos.dist(w.ball.pos), 9.15) << u;
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::FreeKick_r);
  EXPECT_EQ(texts(out), std::vector<std::string>{"free_kick_r"});
}

TEST(RefereeOffside, OnsideReceiverAndLaterTouchAreFine) {
  World w = offside_world();
  Outbox out;
  w.time = 10;
  referee::on_kick(w, out, L(8), 2.0);
  w.time = 11;
  referee::on_kick(w, out, L(10), 1.0);  // onside player: candidates recomputed
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
}

TEST(RefereeOffside, BallAheadOfDefendersSetsTheLine) {
  World w = offside_world();
  Outbox out;
  w.ball.pos = {33.0, 0.0};
  w.player(L(8)).pos = {32.5, 0.0};
  w.time = 10;
  referee::on_kick(w, out, L(8), 2.0);
  w.time = 12;
  referee::on_kick(w, out, L(9), 1.0);  // at 35 > max(30, 33)
  EXPECT_EQ(w.mode, PlayMode::OffSide_l);
  EXPECT_DOUBLE_EQ(w.ball.pos.x, 33.0);
}

TEST(RefereeOffside, NeverBehindTheHalfwayLine) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  // every right player deep in the left half (x < 0): the line is 0, not their x
  for (int u = 1; u <= 11; ++u) w.player(R(u)).pos = {-10.0 - u, -25.0 + 4.0 * u};
  w.ball.pos = {-30.0, 0.0};
  w.player(L(8)).pos = {-30.5, 0.0};
  w.player(L(9)).pos = {-5.0, 2.0};  // ahead of every defender, but in his own half
  w.player(L(10)).pos = {1.0, -2.0};  // just beyond the halfway line
  w.time = 10;
  referee::on_kick(w, out, L(8), 2.0);
  ASSERT_EQ(w.referee.offside_candidates.size(), 1u);
  EXPECT_EQ(w.referee.offside_candidates[0].player, L(10));
  EXPECT_DOUBLE_EQ(w.referee.offside_candidates[0].pos.x, 0.0);
  w.time = 12;
  referee::on_kick(w, out, L(9), 1.0);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
}

TEST(RefereeOffside, RightTeamMirrored) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  for (int u = 1; u <= 11; ++u) w.player(L(u)).pos = {-5.0 - u, -25.0 + 4.0 * u};
  w.player(L(1)).pos = {-50.0, 0.0};
  w.player(L(2)).pos = {-30.0, 5.0};
  w.ball.pos = {-20.0, 0.0};
  w.player(R(8)).pos = {-19.5, 0.0};
  w.player(R(9)).pos = {-33.0, -6.0};
  w.time = 10;
  referee::on_kick(w, out, R(8), 2.0);
  w.time = 13;
  referee::on_ball_touched(w, out, R(9));  // a collision counts as a touch
  EXPECT_EQ(w.mode, PlayMode::OffSide_r);
  EXPECT_DOUBLE_EQ(w.ball.pos.x, -30.0);
  EXPECT_DOUBLE_EQ(w.ball.pos.y, -6.0);
}

TEST(RefereeOffside, NoOffsideFromGoalKickKickInOrCorner) {
  for (PlayMode m : {PlayMode::GoalKick_l, PlayMode::KickIn_l, PlayMode::CornerKick_l, PlayMode::FreeKick_l}) {
    World w = offside_world();
    Outbox out;
    referee::place_ball(w, out, m, 1, {20.0, 0.0});
    w.player(L(9)).pos = {35.0, 4.0};  // (the set piece pushed nobody of the left team)
    w.time = 10;
    referee::on_kick(w, out, L(8), 2.0);
    if (m == PlayMode::GoalKick_l) referee::change_play_mode(w, out, PlayMode::PlayOn);
    w.time = 12;
    referee::on_kick(w, out, L(9), 1.0);
    if (m == PlayMode::FreeKick_l) {
      EXPECT_EQ(w.mode, PlayMode::OffSide_l) << play_mode_name(m);  // free kicks do count
    } else {
      EXPECT_EQ(w.mode, PlayMode::PlayOn) << play_mode_name(m);
    }
  }
}

TEST(RefereeOffside, TwoContactsInTheSameCycleCancelTheCandidates) {
  World w = offside_world();
  Outbox out;
  w.time = 10;
  referee::on_kick(w, out, L(8), 2.0);
  referee::on_ball_touched(w, out, R(4));  // same (time, stoppage)
  EXPECT_TRUE(w.referee.offside_candidates.empty());
  w.time = 12;
  referee::on_kick(w, out, L(9), 1.0);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
}

TEST(RefereeOffside, FailedKickOfACandidateNearTheBallIsOffside) {
  World w = offside_world();
  Outbox out;
  w.time = 10;
  referee::on_kick(w, out, L(8), 2.0);
  w.time = 12;
  w.ball.pos = {37.0, 4.0};  // 2 m from the candidate
  referee::on_failed_kick(w, out, L(9));
  EXPECT_EQ(w.mode, PlayMode::OffSide_l);
}

TEST(RefereeOffside, DisabledWithUseOffsideOff) {
  ServerParams sp = test::quiet_params();
  sp.use_offside = false;
  World w = make_world(sp);
  for (int u = 1; u <= 11; ++u) w.player(R(u)).pos = {5.0 + u, 0.0};
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {0.0, 0.0};
  w.player(L(9)).pos = {40.0, 0.0};
  w.time = 10;
  referee::on_kick(w, out, L(8), 2.0);
  w.time = 12;
  referee::on_kick(w, out, L(9), 2.0);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
}

// ---------------------------------------------------------------------------------------
// Goalie catches and back passes (CatchRef)
// ---------------------------------------------------------------------------------------

TEST(RefereeCatch, LegalCatchGivesFreeKickAndMakesTheGoalieHoldTheBall) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 2397;
  w.ball.pos = {-48.0, 3.0};
  w.player(L(1)).pos = {-49.0, 3.0};
  referee::on_kick(w, out, R(9), 2.0);  // shot by an opponent
  w.time = 2398;
  out.clear();
  referee::on_ball_caught(w, out, L(1));
  EXPECT_EQ(texts(out), (std::vector<std::string>{"goalie_catch_ball_l", "free_kick_l"}));
  EXPECT_EQ(w.mode, PlayMode::FreeKick_l);
  EXPECT_EQ(w.ball_catcher, L(1));
  // holding the ball outside the area is a catch fault
  w.ball.pos = {-30.0, 3.0};
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::CatchFault_l);
  EXPECT_EQ(w.ball_catcher, -1);
}

TEST(RefereeCatch, BackPassFromTeamMateIsPenalised) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 2715;
  w.ball.pos = {-30.0, 0.0};
  referee::on_kick(w, out, L(4), 2.0);
  referee::analyse(w, out);  // team flags reset every step
  w.time = 2720;
  w.ball.pos = {-51.0, 2.0};  // inside the goal area
  out.clear();
  referee::on_ball_caught(w, out, L(1));
  EXPECT_EQ(texts(out), (std::vector<std::string>{"goalie_catch_ball_l", "back_pass_l"}));
  EXPECT_EQ(w.mode, PlayMode::BackPass_l);
  EXPECT_TRUE(w.player(L(4)).state & state::kBackPass);
  EXPECT_EQ(w.ball_catcher, -1);
  // moved out of the goal area in x only
  EXPECT_NEAR(w.ball.pos.x, -47.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.ball.pos.y, 2.0);
  for (int k = 1; k <= 30; ++k) referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::BackPass_l);
  // the offenders keep 5.5 m (the goal line is exempt)
  for (int u = 1; u <= 11; ++u) {
    if (std::fabs(w.player(L(u)).pos.x) >= 52.5) continue;
    EXPECT_GE(w.player(L(u)).pos.dist(w.ball.pos), 5.5) << u;
  }
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::IndFreeKick_r);
  EXPECT_EQ(texts(out), std::vector<std::string>{"indirect_free_kick_r"});
}

TEST(RefereeCatch, GoalieKickingAndCatchingHisOwnBallIsABackPass) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 100;
  w.ball.pos = {-45.0, 0.0};
  referee::on_kick(w, out, L(1), 1.0);
  referee::analyse(w, out);
  w.time = 105;
  referee::on_ball_caught(w, out, L(1));
  EXPECT_EQ(w.mode, PlayMode::BackPass_l);
}

TEST(RefereeCatch, OpponentTouchInBetweenClearsTheBackPass) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 100;
  w.ball.pos = {-40.0, 0.0};
  referee::on_kick(w, out, L(4), 2.0);
  referee::analyse(w, out);
  w.time = 101;
  referee::on_kick(w, out, L(1), 1.0);  // goalie kicks...
  referee::analyse(w, out);
  w.time = 103;
  referee::on_kick(w, out, R(9), 1.0);  // ... an opponent plays it
  referee::analyse(w, out);
  w.time = 104;
  referee::on_ball_caught(w, out, L(1));
  EXPECT_EQ(w.mode, PlayMode::FreeKick_l);
}

TEST(RefereeCatch, CatchOutsideThePenaltyAreaIsCatchFault) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {-30.0, 5.0};
  out.clear();
  referee::on_ball_caught(w, out, L(1));
  EXPECT_EQ(texts(out), (std::vector<std::string>{"goalie_catch_ball_l", "catch_fault_l"}));
  EXPECT_EQ(w.mode, PlayMode::CatchFault_l);
  for (int k = 1; k <= 30; ++k) referee::analyse(w, out);
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::FreeKick_r);
}

// ---------------------------------------------------------------------------------------
// Fouls and cards (FoulRef)
// ---------------------------------------------------------------------------------------

/// Left 6 tackles right 10 who has the ball and dashed this cycle.
World foul_world(double detect_probability) {
  World w = make_world();
  for (auto& t : w.types) t.foul_detect_probability = detect_probability;
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.player(L(6)).pos = {0.0, 0.0};
  w.player(R(10)).pos = {0.9, 0.05};
  w.player(R(10)).body = 10.0;  // within 90 deg of the tackler->ball direction
  w.player(R(10)).dash_cycles = 1;
  w.ball.pos = {1.2, 0.0};
  w.time = 1723;
  return w;
}

TEST(RefereeFoul, DetectedFoulTackleGivesYellowThenSecondYellowGivesRed) {
  World w = foul_world(1.0);
  Outbox out;
  referee::on_tackle(w, out, L(6), 1.5, true);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_6"}));
  EXPECT_EQ(w.mode, PlayMode::FoulCharge_l);
  EXPECT_TRUE(w.player(L(6)).state & state::kYellowCard);
  EXPECT_EQ(w.player(L(6)).yellow_cards, 1);
  EXPECT_EQ(w.player(L(6)).foul_count, 1);
  EXPECT_TRUE(w.player(R(10)).state & state::kFoulCharged);
  EXPECT_EQ(w.player(R(10)).foul_cycles, w.sp.foul_cycles);
  EXPECT_EQ(w.ball.pos, Vec2(0.0, 0.0));  // at the tackler's position
  EXPECT_EQ(out.referee[1].time, 1723);
  for (int k = 1; k <= 30; ++k) referee::analyse(w, out);
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::FreeKick_r);
  EXPECT_EQ(texts(out), std::vector<std::string>{"free_kick_r"});

  // second foul tackle by the same player
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.player(L(6)).pos = {0.0, 0.0};
  w.player(R(10)).pos = {0.9, 0.05};
  w.player(R(10)).dash_cycles = 1;
  w.ball.pos = {1.2, 0.0};
  out.clear();
  referee::on_tackle(w, out, L(6), 1.5, true);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_6", "red_card_l_6"}));
  EXPECT_TRUE(w.player(L(6)).state & state::kRedCard);
  EXPECT_TRUE(w.player(L(6)).state & state::kDiscard);
  EXPECT_FALSE(w.player(L(6)).state & state::kYellowCard);
  EXPECT_TRUE(w.player(L(6)).red_card);
  EXPECT_FALSE(w.player(L(6)).enabled);
  EXPECT_EQ(w.player(L(6)).pos, parking_position(L(6)));
}

TEST(RefereeFoul, UndetectedTackleIsNoFoulButStillFreezesTheVictim) {
  World w = foul_world(0.0);
  Outbox out;
  referee::on_tackle(w, out, L(6), 1.5, true);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  EXPECT_TRUE(out.referee.empty());
  EXPECT_TRUE(w.player(R(10)).state & state::kFoulCharged);
}

TEST(RefereeFoul, NormalTackleFromBehindIsAFoulRedCardProbabilityGivesYellow) {
  World w = foul_world(1.0);
  w.sp.red_card_probability = 1.0;
  Outbox out;
  referee::on_tackle(w, out, L(6), 1.5, false);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_6"}));
}

TEST(RefereeFoul, VictimWhoDashedInThePreviousCycleIsFouled) {
  // his dash of the previous cycle was counted down once by the step: still "dashed recently"
  World w = foul_world(1.0);
  w.player(R(10)).dash_cycles = 1;
  reset_command_flags(w, R(10));
  ASSERT_EQ(w.player(R(10)).dash_cycles, 0);
  Outbox out;
  referee::on_tackle(w, out, L(6), 1.5, false);
  EXPECT_EQ(w.mode, PlayMode::FoulCharge_l);
  // two steps ago is too long
  World w2 = foul_world(1.0);
  reset_command_flags(w2, R(10));
  reset_command_flags(w2, R(10));
  Outbox out2;
  referee::on_tackle(w2, out2, L(6), 1.5, false);
  EXPECT_EQ(w2.mode, PlayMode::PlayOn);
}

TEST(RefereeFoul, VictimThatDidNotDashOrFacesAwayIsNoFoul) {
  for (int variant = 0; variant < 2; ++variant) {
    World w = foul_world(1.0);
    if (variant == 0) w.player(R(10)).dash_cycles = -1;  // his last dash is two steps old
    else w.player(R(10)).body = 150.0;
    Outbox out;
    referee::on_tackle(w, out, L(6), 1.5, false);
    EXPECT_EQ(w.mode, PlayMode::PlayOn) << variant;
  }
}

// Recorded on the real server (tests/data/own-team-conformance, cycle 126): a tackle in the
// receive phase after the victim's dash, before his next command, is charged. rcssserver's
// dashed() is dash_cycles >= 0, and the step after a dash leaves it at 0.
TEST(RefereeFoul, FoulInOwnPenaltyAreaGivesIndirectFreeKick) {
  World w = make_world();
  for (auto& t : w.types) t.foul_detect_probability = 1.0;
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.player(R(4)).pos = {40.0, 2.0};  // right defender in his own area
  w.player(L(9)).pos = {40.9, 2.05};
  w.player(L(9)).dash_cycles = 1;
  w.player(L(9)).body = 0.0;
  w.ball.pos = {41.2, 2.0};
  referee::on_tackle(w, out, R(4), 1.0, false);
  ASSERT_EQ(w.mode, PlayMode::FoulCharge_r);
  EXPECT_EQ(w.ball.pos, Vec2(40.0, 2.0));  // own area: not moved out
  for (int k = 1; k <= 31; ++k) referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::IndFreeKick_l);
}

TEST(RefereeFoul, FoulInTheAttackingPenaltyAreaRestartsAtItsCorner) {
  World w = make_world();
  for (auto& t : w.types) t.foul_detect_probability = 1.0;
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.player(L(9)).pos = {45.0, 5.0};  // left attacker fouls in the right area
  w.player(R(4)).pos = {45.9, 5.05};
  w.player(R(4)).body = 0.0;
  w.player(R(4)).dash_cycles = 1;
  w.ball.pos = {46.2, 5.0};
  referee::on_tackle(w, out, L(9), 1.0, false);
  ASSERT_EQ(w.mode, PlayMode::FoulCharge_l);
  EXPECT_NEAR(w.ball.pos.x, 36.0, 1e-9);
  EXPECT_NEAR(w.ball.pos.y, 20.16, 1e-9);
  for (int k = 1; k <= 31; ++k) referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::FreeKick_r);
}

// ---------------------------------------------------------------------------------------
// Time (TimeRef), kick-off, auto mode
// ---------------------------------------------------------------------------------------

TEST(RefereeTime, HalfTimeAtCycle3000AndTimeOverAt6000) {
  ServerParams sp = test::quiet_params();
  sp.nr_extra_halfs = 0;  // as the fixtures
  sp.penalty_shoot_outs = false;
  World w = make_world(sp);
  ASSERT_EQ(referee::half_time_cycles(w.sp), 3000);
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 2999;
  w.ball.pos = {0.0, 0.0};
  w.player(R(9)).pos = {-10.0, 0.0};  // right player in the left half at half time
  out.clear();
  step(w, out);
  EXPECT_EQ(w.time, 3000);
  EXPECT_EQ(w.mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"half_time", "before_kick_off"}));
  EXPECT_EQ(out.referee[0].time, 3000);
  EXPECT_GE(w.player(R(9)).pos.x, 0.0);  // teleported into his own half
  EXPECT_EQ(w.referee.kick_off_side, -1);
  // before kick-off the clock does not run
  for (int k = 0; k < 5; ++k) step(w, out);
  EXPECT_EQ(w.time, 3000);
  out.clear();
  referee::kick_off(w, out);
  EXPECT_EQ(w.mode, PlayMode::KickOff_r);
  EXPECT_EQ(texts(out), std::vector<std::string>{"kick_off_r"});
  step(w, out);
  EXPECT_EQ(w.time, 3001);

  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 5999;
  out.clear();
  step(w, out);
  EXPECT_EQ(w.time, 6000);
  EXPECT_EQ(w.mode, PlayMode::TimeOver);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"time_up", "time_over"}));
  step(w, out);
  EXPECT_EQ(w.time, 6000);
}

TEST(RefereeTime, HalfTimeInSecondsIsConvertedToCycles) {
  ServerParams sp = test::quiet_params();
  sp.half_time = 25;
  EXPECT_EQ(referee::half_time_cycles(sp), 250);
  sp.simulator_step = 50;
  EXPECT_EQ(referee::half_time_cycles(sp), 500);
  World w = make_world(test::quiet_params());
  w.sp.half_time = 25;
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 250;
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::BeforeKickOff);
}

TEST(RefereeTime, DrawAfterNormalTimeGoesToExtraTimeThenPenalties) {
  World w = make_world();  // defaults: 2 extra halves, penalties on
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.referee.half_time_count = 1;
  w.time = 6000;
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"time_extended", "before_kick_off"}));
  EXPECT_EQ(w.time, 6000);
  EXPECT_EQ(w.referee.kick_off_side, 1);  // third period: left kicks off
  referee::kick_off(w, out);
  EXPECT_EQ(w.mode, PlayMode::KickOff_l);
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 7000;
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"time_extended", "before_kick_off"}));
  referee::kick_off(w, out);
  EXPECT_EQ(w.mode, PlayMode::KickOff_r);
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 8000;
  out.clear();
  referee::analyse(w, out);
  ASSERT_GE(out.referee.size(), 2u);
  EXPECT_TRUE(out.referee[0].text == "penalty_onfield_l" || out.referee[0].text == "penalty_onfield_r");
  EXPECT_TRUE(w.mode == PlayMode::PenaltySetup_l || w.mode == PlayMode::PenaltySetup_r);
}

TEST(RefereeTime, DifferentScoresAfterNormalTimeEndTheGame) {
  World w = make_world();
  w.teams[0].score = 2;
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.referee.half_time_count = 1;
  w.time = 6000;
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"time_up", "time_over"}));
}

TEST(RefereeTime, MissingTeamEndsTheGame) {
  ServerParams sp = test::quiet_params();
  World w = make_world(sp);
  w.teams[1].name.clear();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.referee.half_time_count = 1;
  w.time = 6000;
  out.clear();
  referee::analyse(w, out);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"time_up_without_a_team", "time_over"}));
}

TEST(RefereeKickOff, OwnHalfTeleportAndCentreCircleBeforeKickOff) {
  World w = make_world();
  Outbox out;
  w.player(L(9)).pos = {10.0, 5.0};   // in the opponents' half
  w.player(R(9)).pos = {3.0, 1.0};    // in the centre circle; left kicks off
  w.player(L(10)).pos = {-2.0, 1.0};  // kicking side may be in the circle
  step(w, out);                        // before_kick_off: referees analyse
  EXPECT_LE(w.player(L(9)).pos.x, 0.0);
  EXPECT_GE(w.player(L(9)).pos.x, -52.5);
  EXPECT_LE(std::fabs(w.player(L(9)).pos.y), 34.0);
  // onto the circle (own-half rule), then 1e-5 further by the set-piece clearance
  EXPECT_NEAR(w.player(R(9)).pos.r(), 9.15 + w.ptype(R(9)).player_size, 2e-5);
  EXPECT_EQ(w.player(L(10)).pos, Vec2(-2.0, 1.0));
  // kick-off modes: to x = -size instead of a random spot
  out.clear();
  referee::kick_off(w, out);
  EXPECT_EQ(texts(out), std::vector<std::string>{"kick_off_l"});
  w.player(L(9)).pos = {10.0, 5.0};
  step(w, out);
  EXPECT_NEAR(w.player(L(9)).pos.x, -w.ptype(L(9)).player_size, 1e-9);
  EXPECT_NEAR(w.player(L(9)).pos.y, 5.0, 1e-9);
}

TEST(RefereeKickOff, KickOffOnlyAtAHalfBoundaryAndAssignsTypesAtTimeZero) {
  World w = make_world();
  Outbox out;
  referee::kick_off(w, out);
  EXPECT_EQ(w.mode, PlayMode::KickOff_l);
  EXPECT_FALSE(out.substitutions.empty());  // automatic type assignment at time 0
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.time = 1234;
  referee::change_play_mode(w, out, PlayMode::BeforeKickOff);
  referee::kick_off(w, out);
  EXPECT_EQ(w.mode, PlayMode::BeforeKickOff);  // not at a boundary: ignored
}

TEST(RefereeAutoMode, WaitsThenKicksOffAndEndsAfterGameOverWait) {
  ServerParams sp = test::quiet_params();
  sp.auto_mode = true;
  World w = make_world(sp);
  Outbox out;
  // all 22 connected: kick_off_wait (100) steps
  int k = 0;
  referee::AutoAction a = referee::AutoAction::None;
  while (a == referee::AutoAction::None && k < 1000) {
    a = referee::auto_mode_after_step(w, out, 22);
    ++k;
  }
  EXPECT_EQ(a, referee::AutoAction::KickOff);
  EXPECT_EQ(k, 100);
  EXPECT_EQ(w.mode, PlayMode::KickOff_l);
  // fewer players: connect_wait (300)
  World w2 = make_world(sp);
  k = 0;
  a = referee::AutoAction::None;
  while (a == referee::AutoAction::None && k < 1000) {
    a = referee::auto_mode_after_step(w2, out, 12);
    ++k;
  }
  EXPECT_EQ(k, 300);
  // time over: game_over_wait (100) steps
  referee::change_play_mode(w, out, PlayMode::TimeOver);
  k = 0;
  a = referee::AutoAction::None;
  referee::auto_mode_after_step(w, out, 22);  // first call after the change: counter loaded
  while (a == referee::AutoAction::None && k < 1000) {
    a = referee::auto_mode_after_step(w, out, 22);
    ++k;
  }
  EXPECT_EQ(a, referee::AutoAction::GameOver);
  EXPECT_GE(k, 99);
  EXPECT_LE(k, 100);
  // without auto_mode nothing happens
  World w3 = make_world();
  EXPECT_EQ(referee::auto_mode_after_step(w3, out, 22), referee::AutoAction::None);
}

// ---------------------------------------------------------------------------------------
// Relocation helpers and placements
// ---------------------------------------------------------------------------------------

TEST(RefereePlacement, PenaltyAreaCornerRuleAndGoalArea) {
  const Vec2 a = referee::move_out_of_penalty(1, {-40.0, 5.0});
  EXPECT_NEAR(a.x, -36.0, 1e-9);
  EXPECT_NEAR(a.y, 20.16, 1e-9);
  EXPECT_GT(a.y, 20.16);
  const Vec2 b = referee::move_out_of_penalty(-1, {-40.0, 5.0});
  EXPECT_EQ(b, Vec2(-40.0, 5.0));
  const Vec2 c = referee::move_out_of_penalty(0, {50.0, -1.0});
  EXPECT_LT(c.x, 36.0);
  EXPECT_LT(c.y, -20.16);
  const Vec2 d = referee::move_out_of_goal_area(0, {51.0, 3.0});
  EXPECT_LT(d.x, 47.0);
  EXPECT_NEAR(d.x, 47.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.y, 3.0);
  EXPECT_EQ(referee::truncate_to_pitch({60.0, -40.0}), Vec2(52.5, -34.0));
  World w = make_world();
  EXPECT_TRUE(referee::in_penalty_area(w, 1, {-52.58, 20.24}));
  EXPECT_FALSE(referee::in_penalty_area(w, 1, {-35.9, 0.0}));
  EXPECT_TRUE(referee::in_penalty_area(w, 0, {40.0, 0.0}));
  EXPECT_FALSE(referee::in_penalty_area(w, 1, {40.0, 0.0}));
}

TEST(RefereePlacement, PlayersOutsideTheOuterFieldAreClamped) {
  World w = make_world();
  w.player(L(3)).pos = {-60.0, 10.0};
  w.player(L(3)).vel = {0.2, 0.0};
  w.player(R(3)).pos = {20.0, 45.0};
  referee::place_players_in_field(w);
  EXPECT_EQ(w.player(L(3)).pos, Vec2(-57.5, 10.0));
  EXPECT_EQ(w.player(L(3)).vel, Vec2(0.2, 0.0));  // velocity kept
  EXPECT_EQ(w.player(R(3)).pos, Vec2(20.0, 39.0));
}

TEST(RefereePlacement, CornerKickClearsDefendersNearTheCorner) {
  World w = make_world();
  w.player(R(2)).pos = {50.0, 30.0};
  w.player(R(3)).pos = {52.0, 33.5};
  Outbox out;
  referee::place_ball(w, out, PlayMode::CornerKick_l, 1, {51.5, 33.0});
  for (int u : {2, 3}) {
    const Vec2 p = w.player(R(u)).pos;
    EXPECT_GE(p.dist(w.ball.pos), 9.15 + w.ptype(R(u)).player_size) << u;
    EXPECT_LE(std::fabs(p.x), 57.5 + 1e-9) << u;
    EXPECT_LE(std::fabs(p.y), 39.0 + 1e-9) << u;
  }
}

TEST(RefereeMessages, ModeNamesAreAnnouncedExceptGoals) {
  World w = make_world();
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::IndFreeKick_r);
  referee::change_play_mode(w, out, PlayMode::AfterGoal_l);
  referee::change_play_mode(w, out, PlayMode::FoulCharge_r);
  EXPECT_EQ(texts(out), (std::vector<std::string>{"indirect_free_kick_r", "foul_charge_r"}));
}

TEST(RefereeMessages, CoachModeWithoutRefereeDisablesAllRules) {
  ServerParams sp = test::quiet_params();
  sp.coach = true;
  World w = make_world(sp);
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.ball.pos = {0.0, 40.0};
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);
  w.sp.coach_w_referee = true;
  referee::analyse(w, out);
  EXPECT_EQ(w.mode, PlayMode::PlayOn);  // drop ball, then play on at once
  EXPECT_TRUE(said(out, "drop_ball"));
}

// ---------------------------------------------------------------------------------------
// Illegal defense (off by default) and the penalty shoot-out
// ---------------------------------------------------------------------------------------

TEST(RefereeIllegalDefense, OffByDefaultAndCalledAfterTheDuration) {
  for (int number : {0, 3}) {
    ServerParams sp = test::quiet_params();
    sp.illegal_defense_number = number;
    World w = make_world(sp);
    Outbox out;
    referee::change_play_mode(w, out, PlayMode::PlayOn);
    for (int u = 2; u <= 4; ++u) w.player(L(u)).pos = {-45.0, -6.0 + 3.0 * u};
    w.ball.pos = {-20.0, 0.0};
    w.time = 50;
    referee::on_kick(w, out, R(9), 1.0);
    int steps = 0;
    while (w.mode == PlayMode::PlayOn && steps < 40) {
      ++w.time;
      referee::analyse(w, out);
      ++steps;
    }
    if (number == 0) {
      EXPECT_EQ(w.mode, PlayMode::PlayOn);
    } else {
      EXPECT_EQ(w.mode, PlayMode::IllegalDefense_l);
      EXPECT_EQ(steps, sp.illegal_defense_duration);
      EXPECT_EQ(w.ball.pos, Vec2(-41.5, 0.0));
      for (int k = 0; k < 31; ++k) referee::analyse(w, out);
      EXPECT_EQ(w.mode, PlayMode::FreeKick_r);
    }
  }
}

TEST(RefereePenalty, ShootOutSequenceWithNobodyKicking) {
  ServerParams sp = test::quiet_params();
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = true;
  World w = make_world(sp);
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.referee.half_time_count = 1;
  w.time = 6000;
  out.clear();
  referee::analyse(w, out);
  ASSERT_TRUE(w.mode == PlayMode::PenaltySetup_l || w.mode == PlayMode::PenaltySetup_r);
  const int g = w.referee.pen_side;
  EXPECT_NEAR(w.ball.pos.x, -g * 10.0, 1e-9);
  const bool left_first = w.mode == PlayMode::PenaltySetup_l;
  std::vector<PlayMode> modes{w.mode};
  for (int k = 0; k < 5000 && w.mode != PlayMode::TimeOver; ++k) {
    ++w.time;
    referee::analyse(w, out);
    if (w.mode != modes.back()) modes.push_back(w.mode);
  }
  // setup -> ready -> (timeout: miss) -> miss -> setup of the other team ...
  ASSERT_GE(modes.size(), 5u);
  EXPECT_EQ(modes[1], left_first ? PlayMode::PenaltyReady_l : PlayMode::PenaltyReady_r);
  EXPECT_EQ(modes[2], left_first ? PlayMode::PenaltyMiss_l : PlayMode::PenaltyMiss_r);
  EXPECT_EQ(modes[3], left_first ? PlayMode::PenaltySetup_r : PlayMode::PenaltySetup_l);
  // nobody ever scores: 5 + 5 kicks, then 5 + 5 extra kicks, then a draw
  EXPECT_EQ(w.teams[0].penalty_miss, 10);
  EXPECT_EQ(w.teams[1].penalty_miss, 10);
  EXPECT_TRUE(said(out, "penalty_draw"));
  EXPECT_EQ(w.mode, PlayMode::TimeOver);
}

TEST(RefereePenalty, EarlyDecisionWhenOneTeamCannotCatchUp) {
  ServerParams sp = test::quiet_params();
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = true;
  World w = make_world(sp);
  Outbox out;
  referee::change_play_mode(w, out, PlayMode::PlayOn);
  w.referee.half_time_count = 1;
  w.time = 6000;
  referee::analyse(w, out);
  // Left scores every kick (we credit it through a foul of the defending side), right misses.
  int guard = 0;
  while (w.mode != PlayMode::TimeOver && guard++ < 5000) {
    ++w.time;
    if (w.mode == PlayMode::PenaltyTaken_l || w.mode == PlayMode::PenaltyReady_l) {
      // a defending field player kicking the ball is a foul of the defenders: goal
      w.ball.pos = {0.0, 0.0};
      referee::on_kick(w, out, R(5), 1.0);
      continue;
    }
    referee::analyse(w, out);
  }
  EXPECT_EQ(w.mode, PlayMode::TimeOver);
  EXPECT_TRUE(said(out, "penalty_winner_l"));
  EXPECT_TRUE(said(out, "penalty_foul_r"));
  EXPECT_LT(w.teams[0].penalty_score + w.teams[0].penalty_miss + w.teams[1].penalty_score + w.teams[1].penalty_miss, 10);
}

// ---------------------------------------------------------------------------------------
// Determinism
// ---------------------------------------------------------------------------------------

TEST(RefereeDeterminism, SameSeedSameRelocations) {
  auto run = [] {
    World w = make_world(test::quiet_params(), 99);
    Outbox out;
    for (int u = 2; u <= 11; ++u) w.player(L(u)).pos = {5.0 * u, 0.0};
    step(w, out);
    std::vector<double> xs;
    for (int u = 2; u <= 11; ++u) xs.push_back(w.player(L(u)).pos.x + 1000 * w.player(L(u)).pos.y);
    return xs;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace gliders::sim
