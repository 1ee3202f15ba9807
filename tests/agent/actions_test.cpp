// The ball holder's action generators: safe passes exist, blocked ones are rejected, every
// candidate carries its result state.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <set>

#include "gliders/agent/actions.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;

std::vector<ActionCandidate> of_kind(const std::vector<ActionCandidate>& all, ActionKind k) {
  std::vector<ActionCandidate> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out), [&](const auto& a) { return a.kind == k; });
  return out;
}

TEST(Actions, SafePassToFreeTeammateExists) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {12, 8}));
  s.opponents.push_back(player(Team::Theirs, 5, {-10, -15}));
  const auto all = generate_actions(s);
  const auto passes = of_kind(all, ActionKind::Pass);
  ASSERT_EQ(passes.size(), 1u);
  const auto& p = passes.front();
  EXPECT_EQ(p.plan.receiver, 9);
  EXPECT_GE(p.margin, 1);
  EXPECT_EQ(p.result.holder, 9);
  EXPECT_NEAR(p.result.ball.dist({12, 8}), 0.0, 1e-9);
  EXPECT_GT(p.result.time, p.plan.ball_steps - 1);
  EXPECT_EQ(p.plan.kind, "pass");
}

TEST(Actions, PassThroughAnOpponentIsRejected) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {16, 0}));
  s.opponents.push_back(player(Team::Theirs, 5, {8, 0.3}, 180.0));
  for (const auto& a : generate_actions(s)) {
    if (a.kind == ActionKind::Pass) {
      EXPECT_NE(a.plan.receiver, 9) << "direct pass through the opponent";
    }
  }
}

TEST(Actions, LeadAndThroughPassesReachableByTheReceiver) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {15, 5}));
  s.offside_line_x = 20.0;
  s.opponents.push_back(player(Team::Theirs, 4, {-10, -25}));  // far away
  const auto all = generate_actions(s);
  EXPECT_FALSE(of_kind(all, ActionKind::LeadPass).empty());
  const auto through = of_kind(all, ActionKind::ThroughPass);
  ASSERT_FALSE(through.empty());
  for (const auto& t : through) EXPECT_GT(t.plan.target.x, 20.0);  // into the space behind the line
}

TEST(Actions, OffsideReceiverGetsNoPass) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.offside_line_x = 10.0;
  s.teammates.push_back(player(Team::Ours, 9, {15, 5}));
  for (const auto& a : generate_actions(s)) EXPECT_NE(a.plan.receiver, 9);
}

TEST(Actions, DribblesInManyDirectionsAndLengths) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  const auto dribbles = of_kind(generate_actions(s), ActionKind::Dribble);
  std::set<int> dirs, lens;
  for (const auto& d : dribbles) {
    const Vec2 v = d.plan.target - s.ball.pos;
    dirs.insert(static_cast<int>(std::lround(v.th())));
    lens.insert(static_cast<int>(std::lround(v.r())));
    EXPECT_EQ(d.result.holder, s.self.unum);
  }
  EXPECT_GE(dirs.size(), 7u);
  EXPECT_GE(lens.size(), 3u);
  EXPECT_FALSE(of_kind(generate_actions(s), ActionKind::SelfPass).empty());
}

TEST(Actions, DribbleIntoAnOpponentIsRejected) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.opponents.push_back(player(Team::Theirs, 5, {4.5, 0}, 180.0));
  for (const auto& d : of_kind(generate_actions(s), ActionKind::Dribble)) {
    const Vec2 v = d.plan.target - s.ball.pos;
    EXPECT_FALSE(std::fabs(v.th()) < 1.0 && v.r() > 4.5) << "dribble straight through the opponent";
  }
}

TEST(Actions, ShotOnlyInRangeAndItScores) {
  Scene near = make_scene({38, 2}, 0.0, {38.6, 2.0});
  const auto shots = of_kind(generate_actions(near), ActionKind::Shoot);
  ASSERT_EQ(shots.size(), 1u);
  EXPECT_TRUE(shots.front().result.scored);
  EXPECT_GT(shots.front().plan.target.x, 52.5);
  Scene far = make_scene({0, 0}, 0.0, {0.6, 0.0});
  EXPECT_TRUE(of_kind(generate_actions(far), ActionKind::Shoot).empty());
}

TEST(Actions, ContestedCandidatesOnlyBeyondTheGivenX) {
  int contested = 0;
  for (int k = 0; k < 40; ++k) {  // crowded attacking scenes, opponents shifted differently each time
    Scene s = make_scene({28, 0}, 0.0, {28.6, 0.0});
    int unum = 7;
    for (Vec2 p : {Vec2{38, -6}, Vec2{40, 6}, Vec2{33, 12}}) s.teammates.push_back(player(Team::Ours, unum++, p));
    unum = 2;
    int i = 0;
    for (Vec2 p : {Vec2{35, -3}, Vec2{37, 3}, Vec2{41, 0}, Vec2{33, 7}, Vec2{44, -8}, Vec2{30, -4}}) {
      ++i;
      const Vec2 shift{3.0 * std::sin(1.7 * k + i), 3.0 * std::cos(2.3 * k + 2 * i)};
      s.opponents.push_back(player(Team::Theirs, unum++, p + shift, 180.0));
    }
    ActionGenConfig cfg;
    const auto safe = generate_actions(s, cfg);
    cfg.contested_from_x = 30.0;
    const auto more = generate_actions(s, cfg);
    int here = 0;
    for (const auto& a : more) {
      // the margin each kind needs when it is not contested
      const std::string_view family = action_family(a.kind);
      const int need = a.kind == ActionKind::SelfPass ? cfg.min_dribble_margin + 1
                       : family == "dribble"           ? cfg.min_dribble_margin
                       : a.kind == ActionKind::Shoot    ? cfg.min_shot_margin
                                                        : cfg.min_pass_margin;
      if (a.kind == ActionKind::Hold || a.margin >= need) continue;
      ++here;
      EXPECT_GT(a.plan.target.x, 30.0) << action_kind_name(a.kind);
      EXPECT_EQ(a.margin, need - 1) << action_kind_name(a.kind);
    }
    // the safe candidates are all still there, the contested ones come on top
    EXPECT_EQ(more.size(), safe.size() + static_cast<std::size_t>(here)) << k;
    contested += here;
  }
  EXPECT_GT(contested, 0);
}

TEST(Actions, HoldOnlyWhenNoOpponentIsClose) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  EXPECT_EQ(of_kind(generate_actions(s), ActionKind::Hold).size(), 1u);
  s.opponents.push_back(player(Team::Theirs, 5, {1.5, 0.5}, 180.0));
  EXPECT_TRUE(of_kind(generate_actions(s), ActionKind::Hold).empty());
}

TEST(Actions, SuccessorStateMovesOpponentsAndTheReceiver) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {12, 8}));
  s.opponents.push_back(player(Team::Theirs, 5, {12, 20}));  // 12 m to the left of the receiver
  ActionContext ctx(s);
  ChainState at9;
  at9.ball = {12, 8};
  at9.holder = 9;
  const auto dribble_left = [&] {
    for (const auto& a : ctx.generate(at9)) {
      EXPECT_NE(a.plan.receiver, 9) << "no pass to the holder himself";
      EXPECT_NE(a.kind, ActionKind::Hold) << "hold only for the holder now";
      if (a.kind == ActionKind::Dribble && a.plan.target.y > 10.0 && std::fabs(a.plan.target.x - 12.0) < 0.1) {
        EXPECT_EQ(a.result.holder, 9);
        return true;
      }
    }
    return false;
  };
  at9.time = 1;
  EXPECT_TRUE(dribble_left());
  at9.time = 20;  // the opponent has had 20 steps to close in on the ball
  EXPECT_FALSE(dribble_left());
}

}  // namespace
}  // namespace gliders::agent
