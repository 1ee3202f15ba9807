// Stamina pacing, blocking a dribbler, the goalie's angle and single kicks under pressure.
#include <gtest/gtest.h>

#include "gliders/agent/actions.h"
#include "gliders/agent/decision.h"
#include "gliders/agent/defense.h"
#include "gliders/agent/formation.h"
#include "gliders/agent/goalie.h"
#include "gliders/agent/kick.h"
#include "gliders/agent/skills.h"
#include "gliders/agent/stamina.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;

// ---- stamina ----
TEST(Stamina, CalmPaceIsAboutTheRecoveryNotFullPower) {
  Scene s = make_scene({0, 0}, 0.0, {20, 0});
  s.opponents.push_back(player(Team::Theirs, 5, {25, 0}));
  bool recovering = false;
  const InterceptTable t = intercept_table(s);
  const double p = positioning_dash_power(s, t, recovering);
  const double inc = s.self_type.stamina_inc_max * s.self.recovery;
  EXPECT_NEAR(p, std::min(inc * DefaultStaminaDef().calm_pace, s.sp.max_dash_power), 1e-9);
  EXPECT_LT(p, s.sp.max_dash_power);
  EXPECT_FALSE(recovering);
}

TEST(Stamina, RecoveryModeHasHysteresis) {
  Scene s = make_scene({0, 0}, 0.0, {20, 0});
  s.opponents.push_back(player(Team::Theirs, 5, {25, 0}));
  const InterceptTable t = intercept_table(s);
  bool recovering = false;
  s.self.stamina = 0.45 * s.sp.stamina_max;
  const double low = positioning_dash_power(s, t, recovering);
  EXPECT_TRUE(recovering);
  EXPECT_LT(low, s.self_type.stamina_inc_max);  // dashes less than it recovers
  s.self.stamina = 0.6 * s.sp.stamina_max;      // between the two thresholds: still recovering
  positioning_dash_power(s, t, recovering);
  EXPECT_TRUE(recovering);
  s.self.stamina = 0.75 * s.sp.stamina_max;
  positioning_dash_power(s, t, recovering);
  EXPECT_FALSE(recovering);
}

TEST(Stamina, BeatenDefenderSprintsAndEmptyCapacitySpendsTheRest) {
  // their ball at x = -20, our defender at -15 (the ball is past him): full power
  Scene s = make_scene({-15, 0}, 180.0, {-20, 0});
  s.opponents.push_back(player(Team::Theirs, 9, {-20.5, 0}));
  bool recovering = false;
  EXPECT_DOUBLE_EQ(positioning_dash_power(s, intercept_table(s), recovering), s.sp.max_dash_power);
  s.self.capacity = 0.0;
  s.self.stamina = 40.0;
  EXPECT_NEAR(positioning_dash_power(s, intercept_table(s), recovering), 40.0 + s.self_type.extra_stamina, 1e-9);
}

// ---- block ----
TEST(Block, DribblerWayLeadsToOurGoal) {
  const Vec2 start{-20, 10};
  const Vec2 dir = dribble_direction(make_scene({-30, 0}, 0.0, start), start);  // a ball at rest
  EXPECT_EQ(dribbler_position(start, dir, 2, 2), start);
  const Vec2 q = dribbler_position(start, dir, 2, 12);
  EXPECT_NEAR(q.dist(start), 10 * DefaultBlockDef().dribble_speed, 1e-9);
  EXPECT_LT(q.dist({-52.5, 0}), start.dist({-52.5, 0}));
}

TEST(Block, TheDefenderAheadBlocksNotTheOneBehind) {
  // an opponent dribbles at x = -20 towards our goal; self is 8 m goal side, a teammate 3 m
  // behind the dribbler (he would only chase)
  Scene s = make_scene({-28, 1}, 0.0, {-20, 0});
  s.self.unum = 4;
  s.opponents.push_back(player(Team::Theirs, 9, {-19.5, 0}, 180.0));
  s.teammates.push_back(player(Team::Ours, 6, {-17, 0}, 180.0));
  const InterceptTable t = intercept_table(s);
  const auto plan = block_plan(s, t);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->blocker, 4);
  EXPECT_LT(plan->point.x, -20.0);  // in front of the dribbler, goal side
  BaseBrain b;
  const Act a = b.decide(s);
  EXPECT_TRUE(a.label.rfind("block", 0) == 0 || a.label == "tackle") << a.label;
}

TEST(Block, AWingerRunningDownTheLineIsMetOnHisWayNotOnTheLineToTheGoal) {
  // recorded against helios-base: their winger kicks the ball ahead along the touch line at
  // y = -30; our full back stood on the line from him to our goal (y = -24) and ran beside
  // him for 40 m to the corner
  Scene s = make_scene({-18.0, -23.3}, 180.0, {-18.8, -30.6}, {-1.22, 0.02});
  s.self.unum = 4;
  s.opponents.push_back(player(Team::Theirs, 10, {-16.7, -31.2}, 180.0));
  s.opponents.back().vel = {-0.5, 0.0};
  const Vec2 dir = dribble_direction(s, {-19.5, -30.6});
  EXPECT_LT(dir.x, -0.9);  // mostly down the line
  const auto plan = block_plan(s, intercept_table(s));
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->blocker, 4);
  EXPECT_LT(plan->point.y, -27.0);  // on his way down the line
  EXPECT_LT(plan->point.x, -19.0);  // ahead of him
  // a slow ball says nothing about his way: straight at the goal
  s.ball.vel = {-0.1, 0.0};
  const Vec2 straight = dribble_direction(s, {-19.5, -30.6});
  EXPECT_NEAR(straight.th(), (Vec2{-52.5, 0.0} - Vec2{-19.5, -30.6}).th(), 1e-9);
}

TEST(Block, TheFullBackBesideAWingerContestsHisFreeBall) {
  // recorded against helios-base: the winger's ball runs 1-2 m ahead of him down the line;
  // our full back, level and 2.5 m inside, gets to it a few steps after him
  Scene s = make_scene({-44.5, 23.3}, 150.0, {-45.2, 25.7}, {-0.57, -0.11});
  s.self.unum = 5;
  s.opponents.push_back(player(Team::Theirs, 9, {-44.4, 26.1}, 180.0));
  s.opponents.back().vel = {-0.6, 0.0};
  const InterceptTable t = intercept_table(s);
  EXPECT_TRUE(contests_dribble(s, t)) << t.self.steps << " " << t.teammate.steps << " " << t.opponent.steps;
  BaseBrain b;
  EXPECT_EQ(b.decide(s).label.rfind("intercept", 0), 0u) << b.decide(s).label;
  // from behind him, he never catches up: no contest
  s.self.pos = {-38.0, 26.0};
  EXPECT_FALSE(contests_dribble(s, intercept_table(s)));
  // in their half: no contest either
  Scene far = make_scene({8.6, 23.3}, 180.0, {4.8, 25.7}, {-0.57, -0.11});
  far.opponents.push_back(player(Team::Theirs, 9, {5.6, 26.1}, 180.0));
  EXPECT_FALSE(contests_dribble(far, intercept_table(far)));
}

TEST(Block, NoBlockWhenWeGetTheBallFirst) {
  Scene s = make_scene({-20, 0}, 0.0, {-19, 0});
  s.opponents.push_back(player(Team::Theirs, 9, {-10, 0}, 180.0));
  EXPECT_FALSE(block_plan(s, intercept_table(s)).has_value());
}

// ---- goalie ----
TEST(Goalie, NearPostWhenTheBallIsLevelWithHim) {
  Scene s = make_scene({-51, 0}, 0.0, {-51.5, 20});
  s.self.goalie = true;
  const Vec2 p = goalie_position(s);
  EXPECT_GT(p.y, s.sp.goal_width / 2.0 - 1.0);
  EXPECT_LT(p.y, s.sp.goal_width / 2.0);
}

TEST(Goalie, BisectorCoversTheAngle) {
  // a ball wide on the left: he stands on the near side of the centre, closer to the near post
  Scene s = make_scene({-51, 0}, 0.0, {-40, -15});
  const Vec2 p = goalie_position(s);
  EXPECT_LT(p.y, 0.0);
  EXPECT_GT(p.y, -s.sp.goal_width / 2.0);
  // he is between the ball and the goal line
  EXPECT_LT(p.x, -40.0);
  EXPECT_GT(p.x, -52.5);
}

TEST(Goalie, CatchesABallNearTheCornerOfTheCatchArea) {
  Scene s = make_scene({-50, 0}, 0.0, {-48.75, 0.0});  // 1.25 m: beyond the length, inside the corner
  s.self.goalie = true;
  ASSERT_GT(1.25, s.self_type.reliable_catchable_length(s.sp));
  const auto c = goalie_catch(s, false);
  ASSERT_TRUE(c.has_value());
  EXPECT_NE(c->a1, 0.0);  // aimed aside so the ball lies in the corner
  s.ball.pos = {-48.5, 0.0};  // 1.5 m: out of reach
  EXPECT_FALSE(goalie_catch(s, false).has_value());
}

TEST(Goalie, StepsOutAgainstADistantBall) {
  // the farther the ball, the farther he stands off the line (the angle he covers grows)
  Scene near = make_scene({-51, 0}, 0.0, {-42, 0});
  Scene far = make_scene({-51, 0}, 0.0, {-25, 0});
  const Vec2 pn = goalie_position(near), pf = goalie_position(far);
  EXPECT_GT(pf.x, pn.x + 2.0);
  EXPECT_GE(pf.x, -kPitchHalfLength + 4.5);
  EXPECT_LT(pf.x, -kPitchHalfLength + 5.5);
  EXPECT_GE(pn.x, -kPitchHalfLength + 1.5 - 1e-9);
}

// ---- formation shape ----
TEST(DefenceShape, DefendersKeepAWiderGapToADeeperBall) {
  const FormationSet f = FormationSet::builtin();
  for (const Formation* form : {&f.defense, &f.normal, &f.setplay_theirs}) {
    for (double by : {-20.0, 0.0, 20.0}) {
      const auto deep = form->positions({-36.0, by});
      const auto mid = form->positions({-18.0, by});
      for (int u = 2; u <= 5; ++u) {  // the back four
        EXPECT_LE(deep[static_cast<std::size_t>(u - 1)].x, -36.0 - 7.9) << "unum " << u;
        EXPECT_LE(mid[static_cast<std::size_t>(u - 1)].x, -18.0 - 2.9) << "unum " << u;
      }
      // the midfield screens a deep ball: not more than 4 m ahead of it
      for (int u = 6; u <= 8; ++u) EXPECT_LE(deep[static_cast<std::size_t>(u - 1)].x, -36.0 + 4.0 + 1e-9) << "unum " << u;
      // and the forwards come back to 12 m ahead of it
      for (int u = 9; u <= 11; ++u) EXPECT_LE(deep[static_cast<std::size_t>(u - 1)].x, -36.0 + 12.0 + 1e-9) << "unum " << u;
    }
  }
}

// ---- clearing ----
TEST(Clear, AvoidsTheOpponentOnTheStraightLine) {
  Scene s = make_scene({-35, 0}, 0.0, {-34.5, 0.0});
  const KickPlan free = clear_plan(s);
  EXPECT_GT(free.target.x, s.ball.pos.x + 20.0);  // away from our goal
  // an opponent and his mate wait on the clear's straight line: the clear goes wide of them
  s.opponents.push_back(player(Team::Theirs, 6, {-20, 0}, 180.0));
  s.opponents.push_back(player(Team::Theirs, 7, {-12, 2}, 180.0));
  const KickPlan c = clear_plan(s);
  const double dir = (c.target - s.ball.pos).th();
  EXPECT_GT(std::fabs(dir), 15.0);
  EXPECT_LT(std::fabs(dir), 85.0);
  EXPECT_GE(opponent_margin(s, s.ball.pos, (c.target - s.ball.pos).with_length(c.first_speed), 30, false), 1);
}

TEST(Clear, NotOutOfPlayInOurHalfWhenTheFieldIsOpen) {
  // near the touch line in our half, an open pitch: the clear stays in play
  Scene s = make_scene({-30, -30}, 0.0, {-29.5, -30.0});
  const KickPlan c = clear_plan(s);
  EXPECT_LT(std::fabs(c.target.y), kPitchHalfWidth - 3.0 + 1e-9);
  EXPECT_GT(c.target.x, s.ball.pos.x);
}

// ---- tackling ----
TEST(Tackle, PushIsStrongestStraightAheadAndNoneBehind) {
  Scene s = make_scene({0, 0}, 0.0, {1.0, 0.0});
  EXPECT_NEAR(tackle_push(s, 0.0).r(), s.sp.max_tackle_power * s.sp.tackle_power_rate, 1e-9);
  EXPECT_NEAR(tackle_push(s, 90.0).r(), 0.5 * s.sp.max_tackle_power * s.sp.tackle_power_rate, 1e-9);
  EXPECT_NEAR(tackle_push(s, 180.0).r(), s.sp.max_back_tackle_power * s.sp.tackle_power_rate, 1e-9);
}

TEST(Tackle, ADefenderRunningBackPushesTheBallAsideNotNowhere) {
  // a defender running back to our goal (his body towards it) beside the dribbler: "towards
  // their goal" would be a push backwards, which is none with the default
  // max_back_tackle_power; he pushes the ball across instead, away from the attacker
  Scene s = make_scene({-30, 0}, 180.0, {-31.0, 0.3});
  s.opponents.push_back(player(Team::Theirs, 9, {-31.2, 1.2}, 180.0));
  ASSERT_NEAR(tackle_push(s, 180.0).r(), 0.0, 1e-9);
  const Act a = tackle_clear(s);
  ASSERT_EQ(a.body, BodyCommand::Tackle);
  const Vec2 vel = s.ball.vel + tackle_push(s, a.a1);
  EXPECT_GT(vel.r(), 1.0);
  EXPECT_GT(vel.x, -0.9);  // not on towards our goal
  EXPECT_LT(vel.y, 0.0);   // away from the attacker's side
}

TEST(Tackle, NeverIntoOurOwnGoal) {
  // on our goal line, facing our goal: the strongest push (straight ahead) would score for them
  Scene s = make_scene({-47.5, 0}, 180.0, {-48.5, 0.0});
  s.opponents.push_back(player(Team::Theirs, 9, {-47.0, 1.0}, 180.0));
  const Act a = tackle_clear(s);
  Vec2 p = s.ball.pos, v = s.ball.vel + tackle_push(s, a.a1);
  for (int n = 0; n < 40 && p.x > -kPitchHalfLength; ++n) {
    p += v;
    v *= s.sp.ball_decay;
  }
  if (p.x <= -kPitchHalfLength) {
    EXPECT_GT(std::fabs(p.y), s.sp.goal_width / 2.0) << "own goal";
  }
}

TEST(Tackle, FoulRiskWhenTheOpponentStandsBetweenUsAndTheBall) {
  Scene s = make_scene({0, 0}, 0.0, {1.5, 0.0});
  s.opponents.push_back(player(Team::Theirs, 9, {0.9, 0.1}, 0.0));  // in front of us, on the ball
  EXPECT_TRUE(tackle_may_be_foul(s));
  s.opponents.back().body = 180.0;  // facing us: the referee lets it go
  EXPECT_FALSE(tackle_may_be_foul(s));
  s.opponents.back().body = 0.0;
  s.opponents.back().pos = {2.1, 0.0};  // beyond the ball
  EXPECT_FALSE(tackle_may_be_foul(s));
  s.opponents.back().pos = {0.9, 0.9};  // beside the line, wider than both bodies
  EXPECT_FALSE(tackle_may_be_foul(s));
}

// ---- pressure ----
TEST(Pressure, FirstActionsAreSingleKicksWhenAnOpponentIsClose) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {20, 5}));
  ActionGenConfig cfg;
  const auto free_actions = generate_actions(s, cfg);
  s.opponents.push_back(player(Team::Theirs, 5, {2.5, 1.5}, 180.0));
  EXPECT_TRUE(ball_under_pressure(s, cfg.pressure_dist));
  const auto pressed = generate_actions(s, cfg);
  for (const auto& a : pressed) {
    if (a.kind == ActionKind::Hold) continue;
    // every first kick is within what one kick gives in its direction
    const double dir = (a.plan.target - s.ball.pos).th();
    EXPECT_LE(a.plan.first_speed, max_one_step_speed(s, dir) + 1e-9) << action_kind_name(a.kind);
  }
  EXPECT_FALSE(free_actions.empty());
}

}  // namespace
}  // namespace gliders::agent
