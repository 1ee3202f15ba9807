// Off-ball positioning with several desirable states: home, mobility (open space), and field
// control (mark / block) through a deterministic marker matching.
#include "gliders/agent/positioning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "gliders/agent/decision.h"
#include "gliders/core/rng.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;

/// The scene seen by `self_unum` when our 11 players stand at `ours` (index unum-1).
Scene team_scene(int self_unum, const std::array<Vec2, 11>& ours, const std::vector<Vec2>& theirs, Vec2 ball) {
  Scene s = make_scene(ours[static_cast<std::size_t>(self_unum - 1)], 0.0, ball);
  s.self.unum = self_unum;
  for (int u = 1; u <= 11; ++u)
    if (u != self_unum) s.teammates.push_back(player(Team::Ours, u, ours[static_cast<std::size_t>(u - 1)]));
  for (std::size_t i = 0; i < theirs.size(); ++i)
    s.opponents.push_back(player(Team::Theirs, static_cast<int>(i) + 2, theirs[i]));
  return s;
}

/// An intercept table that only says who gets the ball first.
InterceptTable table_for(bool our_ball, int chaser_unum) {
  InterceptTable t;
  t.self.steps = 50;
  t.teammate.unum = chaser_unum;
  t.teammate.steps = our_ball ? 2 : 10;
  t.opponent.steps = our_ball ? 10 : 2;
  return t;
}

bool is_control(Tactic t) { return t == Tactic::Mark || t == Tactic::Block; }

const FormationSet& formations() {
  static const FormationSet f = FormationSet::builtin();
  return f;
}

TEST(Positioning, HomeWhenNothingBetter) {
  // their ball far up the pitch, nobody near our goal: a forward stays at home
  const Vec2 ball{30.0, 0.0};
  const Formation& f = formations().defense;
  const auto ours = f.positions(ball);
  const Scene s = team_scene(11, ours, {{30.5, 0.0}, {25.0, -10.0}, {20.0, 12.0}}, ball);
  const PositionChoice c = choose_position(s, f, table_for(false, 10));
  EXPECT_EQ(c.chosen.state.tactic, Tactic::Home);
  EXPECT_NEAR(c.chosen.point.dist(ours[10]), 0.0, 1e-9);
  EXPECT_FALSE(c.our_ball);
  const PositionChoice back = choose_position(team_scene(2, ours, {{30.5, 0.0}, {25.0, -10.0}}, ball), f, table_for(false, 10));
  EXPECT_EQ(back.chosen.state.tactic, Tactic::Home);
  EXPECT_EQ(back.candidates.size(), 1u);  // nobody dangerous: nothing to mark or block

  // our ball and no opponent anywhere: every point is equally open, home keeps the shape
  const Formation& o = formations().offense;
  const Scene alone = team_scene(9, o.positions({0.0, 0.0}), {}, {0.0, 0.0});
  const PositionChoice a = choose_position(alone, o, table_for(true, 6));
  EXPECT_EQ(a.chosen.state.tactic, Tactic::Home);
}

TEST(Positioning, AttackerLeavesHisMarkerForOpenSpace) {
  const Vec2 ball{0.0, 0.0};
  const Formation& f = formations().offense;
  const auto ours = f.positions(ball);
  const Vec2 home = ours[10];  // the centre forward
  // a defender stands next to his home; the others are far
  const Vec2 marker = home + Vec2{1.0, 0.5};
  const Scene s = team_scene(11, ours, {marker, {40.0, -25.0}, {40.0, 25.0}, {45.0, 0.0}}, ball);
  const PositionChoice c = choose_position(s, f, table_for(true, 6));
  ASSERT_TRUE(c.our_ball);
  EXPECT_EQ(c.chosen.state.tactic, Tactic::Mobility);
  EXPECT_GT(c.chosen.point.dist(marker), home.dist(marker) + 2.0);
  EXPECT_LE(c.chosen.point.dist(home), DefaultPositioningDef().mobility_radius + 1e-9);
  // the home candidate was rated too, and worse
  const auto h = std::find_if(c.candidates.begin(), c.candidates.end(),
                              [](const PositionCandidate& p) { return p.state.tactic == Tactic::Home; });
  ASSERT_NE(h, c.candidates.end());
  EXPECT_GT(h->rating, c.chosen.rating);
}

TEST(Positioning, DefenderMarksAFreeAttackerNearOurGoal) {
  // their ball on the right wing, a free attacker at our penalty spot area
  const Vec2 ball{-20.0, 20.0};
  const Vec2 attacker{-38.0, -4.0};
  const Formation& f = formations().defense;
  const auto ours = f.positions(ball);
  const std::vector<Vec2> theirs{{-20.5, 20.5}, attacker, {5.0, 0.0}};
  int takers = 0;
  for (int u = 2; u <= 11; ++u) {
    const Scene s = team_scene(u, ours, theirs, ball);
    const PositionChoice c = choose_position(s, f, table_for(false, 5));
    if (is_control(c.chosen.state.tactic) && c.chosen.opponent == 1) {
      ++takers;
      EXPECT_LT(c.chosen.point.dist(attacker), DefaultPositioningDef().block_dist + 1e-6);
      // goal side: nearer to our goal than the attacker
      EXPECT_LT(c.chosen.point.dist({-52.5, 0.0}), attacker.dist({-52.5, 0.0}));
      int deeper = 0;  // only a defensive role (one of the deepest homes) marks
      for (int v = 2; v <= 11; ++v) deeper += ours[static_cast<std::size_t>(v - 1)].x < ours[static_cast<std::size_t>(u - 1)].x;
      EXPECT_LT(deeper, DefaultPositioningDef().markers) << "unum " << u;
    }
  }
  EXPECT_EQ(takers, 1);
}

TEST(Positioning, OnlyDeepHomesMarkAndTheChaserIsLeftOut) {
  const Vec2 ball{-25.0, 0.0};
  const auto homes = formations().defense.positions(ball);
  Scene s = team_scene(2, homes, {{-40.0, -10.0}, {-40.0, 10.0}, {-35.0, 0.0}, {-30.0, -20.0}, {-30.0, 20.0}, {-28.0, 5.0}}, ball);
  const auto deepest = [&] {
    std::vector<int> u{2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    std::sort(u.begin(), u.end(), [&](int a, int b) { return homes[static_cast<std::size_t>(a - 1)].x < homes[static_cast<std::size_t>(b - 1)].x; });
    return u;
  }();
  const int chaser = deepest[0];
  const auto marks = assign_markers(s, homes, chaser);
  EXPECT_FALSE(marks.empty());
  std::set<int> allowed(deepest.begin() + 1, deepest.begin() + 1 + DefaultPositioningDef().markers);
  for (const auto& m : marks) {
    EXPECT_NE(m.unum, chaser);
    EXPECT_TRUE(allowed.count(m.unum)) << m.unum;
  }
}

/// Random scenes: players scattered over the field (seeded, so reproducible).
struct RandomScene {
  std::array<Vec2, 11> ours{};
  std::vector<Vec2> theirs;
  Vec2 ball;
  double offside = 0.0;
};

RandomScene random_scene(Rng& rng) {
  RandomScene r;
  r.ball = {rng.drand(-50.0, 50.0), rng.drand(-32.0, 32.0)};
  for (auto& p : r.ours) p = {rng.drand(-50.0, 50.0), rng.drand(-32.0, 32.0)};
  const int n = 1 + rng.irand(11);
  for (int i = 0; i < n; ++i) r.theirs.push_back({rng.drand(-52.0, 52.0), rng.drand(-33.0, 33.0)});
  r.offside = rng.bernoulli(0.5) ? rng.drand(0.0, 40.0) : 0.0;
  return r;
}

TEST(Positioning, NoTwoPlayersMarkTheSameOpponent) {
  Rng rng = Rng::derive(11, "positioning-test-marking");
  const Formation& f = formations().defense;
  for (int k = 0; k < 150; ++k) {
    RandomScene r = random_scene(rng);
    // opponents crowd our half so that there is something to mark
    for (auto& p : r.theirs) p.x = -std::fabs(p.x);
    const auto homes = f.positions(r.ball);
    std::map<int, int> marker_of;  // opponent index -> our unum
    for (int u = 2; u <= 11; ++u) {
      const Scene s = team_scene(u, homes, r.theirs, r.ball);
      const PositionChoice c = choose_position(s, f, table_for(false, 0));
      if (!is_control(c.chosen.state.tactic)) continue;
      const auto [it, fresh] = marker_of.emplace(c.chosen.opponent, u);
      EXPECT_TRUE(fresh) << "scene " << k << ": opponent " << c.chosen.opponent << " taken by " << it->second
                         << " and " << u;
    }
  }
}

TEST(Positioning, DeterministicAndIndependentOfListOrder) {
  Rng rng = Rng::derive(12, "positioning-test-determinism");
  for (int k = 0; k < 100; ++k) {
    const RandomScene r = random_scene(rng);
    const bool ours = k % 2 == 0;
    const Formation& f = ours ? formations().offense : formations().defense;
    const int self = 2 + k % 10;
    Scene s = team_scene(self, r.ours, r.theirs, r.ball);
    s.offside_line_x = r.offside;
    const PositionChoice a = choose_position(s, f, table_for(ours, 0));
    const PositionChoice b = choose_position(s, f, table_for(ours, 0));
    ASSERT_EQ(a.candidates.size(), b.candidates.size());
    for (std::size_t i = 0; i < a.candidates.size(); ++i) {
      EXPECT_EQ(a.candidates[i].point, b.candidates[i].point);
      EXPECT_EQ(a.candidates[i].rating, b.candidates[i].rating);
    }
    std::reverse(s.opponents.begin(), s.opponents.end());
    std::reverse(s.teammates.begin(), s.teammates.end());
    const PositionChoice rev = choose_position(s, f, table_for(ours, 0));
    EXPECT_EQ(rev.chosen.state.tactic, a.chosen.state.tactic) << "scene " << k;
    EXPECT_NEAR(rev.chosen.point.dist(a.chosen.point), 0.0, 1e-9) << "scene " << k;
  }
}

TEST(Positioning, CandidatesStayOnTheFieldAndOnside) {
  Rng rng = Rng::derive(13, "positioning-test-field");
  for (int k = 0; k < 200; ++k) {
    const RandomScene r = random_scene(rng);
    const bool ours = k % 2 == 0;
    const Formation& f = ours ? formations().offense : formations().defense;
    Scene s = team_scene(2 + k % 10, r.ours, r.theirs, r.ball);
    s.offside_line_x = r.offside;
    const PositionChoice c = choose_position(s, f, table_for(ours, 0));
    ASSERT_FALSE(c.candidates.empty());
    EXPECT_EQ(c.chosen.point, c.candidates.front().point);
    for (const auto& p : c.candidates) {
      EXPECT_LE(std::fabs(p.point.x), kPitchHalfLength) << "scene " << k;
      EXPECT_LE(std::fabs(p.point.y), kPitchHalfWidth) << "scene " << k;
      if (s.offside_line_x > 0.0) {
        EXPECT_LE(p.point.x, s.offside_line_x) << "scene " << k;
      }
    }
    for (std::size_t i = 1; i < c.candidates.size(); ++i) EXPECT_LE(c.candidates[i - 1].rating, c.candidates[i].rating);
  }
}

TEST(Positioning, RatingsUseTheOneMetric) {
  // a home candidate's rating is travel_weight * D(self, home) minus its value
  const PositioningDef def = DefaultPositioningDef();
  Scene s = make_scene({0.0, 0.0}, 0.0, {10.0, 0.0});
  const DesirableState home{Tactic::Home, {3.0, 4.0}, 1.0};
  EXPECT_NEAR(rate_home(s, home, def), def.travel_weight * 5.0 - 1.0, 1e-12);
  const DesirableState mark{Tactic::Mark, {6.0, 8.0}, 2.0};
  EXPECT_NEAR(rate_control(s, mark, {3.0, 4.0}, def), def.travel_weight * 10.0 + def.control_shape_weight * 5.0 - 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(opponent_danger({-52.5, 0.0}, def), 1.0);
  EXPECT_DOUBLE_EQ(opponent_danger({0.0, 0.0}, def), 0.0);
}

TEST(Positioning, TraceListsTheChoiceAndTheTopCandidates) {
  const Vec2 ball{0.0, 0.0};
  const Formation& f = formations().offense;
  Scene s = team_scene(11, f.positions(ball), {{12.0, 0.5}, {30.0, 10.0}}, ball);
  s.cycle = 77;
  const PositionChoice c = choose_position(s, f, table_for(true, 6));
  const DecisionTrace t = position_trace(s, c);
  EXPECT_EQ(t.role, "position");
  EXPECT_EQ(t.cycle, 77);
  EXPECT_EQ(t.unum, 11);
  EXPECT_EQ(t.chosen.kind, std::string(tactic_name(c.chosen.state.tactic)));
  EXPECT_EQ(t.chosen.target, c.chosen.point);
  ASSERT_FALSE(t.top.empty());
  EXPECT_LE(t.top.size(), static_cast<std::size_t>(DefaultPositioningDef().trace_top));
  EXPECT_EQ(t.top.front().target, c.chosen.point);
  EXPECT_EQ(t.states.size(), c.candidates.size());
}

TEST(Positioning, GoToPositionMovesTowardsTheChosenPoint) {
  Scene s = make_scene({0.0, 0.0}, 0.0, {10.0, 10.0});
  PositionChoice c;
  c.chosen.point = {10.0, 0.0};
  c.chosen.state = {Tactic::Mobility, {10.0, 0.0}, 0.0};
  c.our_ball = true;
  const Act a = go_to_position(s, c);
  EXPECT_EQ(a.body, BodyCommand::Dash);
  EXPECT_EQ(a.label, "position_mobility");
}

TEST(Positioning, NotANumberInTheSceneGivesHome) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Formation& f = formations().offense;
  Scene s = team_scene(9, f.positions({0.0, 0.0}), {{5.0, 5.0}, {nan, 3.0}}, {0.0, 0.0});
  s.self.pos = {nan, nan};
  const PositionChoice c = choose_position(s, f, table_for(true, 6));
  ASSERT_FALSE(c.candidates.empty());
  EXPECT_EQ(c.chosen.state.tactic, Tactic::Home);
  s.ball.pos = {nan, 0.0};
  const PositionChoice d = choose_position(s, formations().defense, table_for(false, 6));
  ASSERT_FALSE(d.candidates.empty());
}

TEST(Positioning, BaseBrainPositionsByDesirableStatesWhenConfigured) {
  // a forward far from the ball while a teammate gets it: the brain positions itself
  const Vec2 ball{0.0, 0.0};
  const Formation& f = formations().offense;
  auto ours = f.positions(ball);
  ours[6] = {0.5, 0.0};  // unum 7 at the ball
  const Vec2 home = ours[10];
  ours[10] = home + Vec2{-12.0, 6.0};  // unum 11 away from home
  const Scene s = team_scene(11, ours, {{30.0, -10.0}, {30.0, 10.0}}, ball);
  BaseConfig cfg;
  cfg.positioning = OffBallPositioning::DesirableStates;
  BaseBrain brain(cfg);
  const Act a = brain.decide(s);
  EXPECT_EQ(a.label.rfind("position_", 0), 0u) << a.label;
  ASSERT_NE(brain.trace(), nullptr);
  EXPECT_EQ(brain.trace()->role, "position");
  EXPECT_FALSE(brain.trace()->top.empty());

  BaseBrain formation_brain;  // the default stays the formation positioning
  EXPECT_EQ(formation_brain.decide(s).label, "formation");
}

}  // namespace
}  // namespace gliders::agent
