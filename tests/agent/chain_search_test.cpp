// The chain search: a depth-2 chain is found when no single action scores, the node budget
// holds, the result is deterministic, the alternatives are sorted.
#include <gtest/gtest.h>

#include "gliders/agent/chain_search.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

using testing::make_scene;
using testing::player;

/// Self out of shooting range (and his dribbles too); a free teammate in range, their goalie
/// on the far side.
Scene pass_then_shoot_scene() {
  Scene s = make_scene({15, 0}, 0.0, {15.6, 0.0});
  s.teammates.push_back(player(Team::Ours, 9, {36, 8}));
  s.teammates.push_back(player(Team::Ours, 6, {0, -15}));
  s.opponents.push_back(player(Team::Theirs, 4, {0, 20}));
  s.opponents.push_back(player(Team::Theirs, 5, {-5, -25}));
  PlayerObject goalie = player(Team::Theirs, 1, {50, -5}, 180.0);
  goalie.goalie = true;
  s.opponents.push_back(goalie);
  return s;
}

ChainSearchConfig no_self_pass() {
  ChainSearchConfig cfg;
  cfg.gen.self_passes = false;  // a 16 m self pass would reach the shooting range itself
  return cfg;
}

TEST(ChainSearch, FindsPassThenShotWhenNoSingleActionScores) {
  const Scene s = pass_then_shoot_scene();
  for (int which = 0; which < 2; ++which) {
    TropismEvaluator t;
    TacticsEvaluator g;
    Evaluator& e = which == 0 ? static_cast<Evaluator&>(t) : g;
    ChainSearchConfig cfg = no_self_pass();
    cfg.max_depth = 2;
    const ChainResult r = search_chain(s, e, cfg);
    ASSERT_EQ(r.chain.size(), 2u) << e.name();
    EXPECT_EQ(r.chain.front().action.result.holder, 9) << e.name();
    EXPECT_EQ(r.chain.back().action.kind, ActionKind::Shoot) << e.name();
    EXPECT_EQ(r.chain.back().state.tactic, Tactic::Goal) << e.name();
    EXPECT_GT(r.expansions, 1);
    cfg.max_depth = 1;
    const ChainResult one = search_chain(s, e, cfg);
    ASSERT_EQ(one.chain.size(), 1u);
    EXPECT_NE(one.chain.front().action.kind, ActionKind::Shoot);
  }
}

TEST(ChainSearch, NodeBudgetIsRespected) {
  const Scene s = pass_then_shoot_scene();
  TropismEvaluator e;
  for (int budget : {1, 10, 40, 200}) {
    ChainSearchConfig cfg;
    cfg.max_depth = 4;
    cfg.max_nodes = budget;
    cfg.time_budget_ms = 0.0;
    const ChainResult r = search_chain(s, e, cfg);
    EXPECT_LE(r.nodes, budget);
    EXPECT_FALSE(r.chain.empty());
  }
}

TEST(ChainSearch, SameSceneSameChain) {
  const Scene s = pass_then_shoot_scene();
  TacticsEvaluator e1, e2;
  ChainSearchConfig cfg;
  cfg.max_depth = 3;
  cfg.time_budget_ms = 0.0;  // the node budget alone: the safety cap depends on the machine's load
  const ChainResult a = search_chain(s, e1, cfg), b = search_chain(s, e2, cfg);
  ASSERT_EQ(a.chain.size(), b.chain.size());
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.rating, b.rating);
  for (std::size_t i = 0; i < a.chain.size(); ++i) {
    EXPECT_EQ(a.chain[i].action.kind, b.chain[i].action.kind);
    EXPECT_EQ(a.chain[i].action.plan.target, b.chain[i].action.plan.target);
  }
}

TEST(ChainSearch, AlternativesBestFirstWithDistinctFirstActions) {
  const Scene s = pass_then_shoot_scene();
  TropismEvaluator e;
  const ChainResult r = search_chain(s, e);
  ASSERT_GE(r.alternatives.size(), 2u);
  EXPECT_LE(r.alternatives.size(), 8u);
  EXPECT_DOUBLE_EQ(r.alternatives.front().back().rating, r.rating);
  for (std::size_t i = 1; i < r.alternatives.size(); ++i) {
    EXPECT_LE(r.alternatives[i - 1].back().rating, r.alternatives[i].back().rating);
    EXPECT_FALSE(r.alternatives[i - 1].front().action.plan.target == r.alternatives[i].front().action.plan.target &&
                 r.alternatives[i - 1].front().action.kind == r.alternatives[i].front().action.kind);
  }
}

TEST(ChainSearch, SurroundedHolderHasNoSafeChain) {
  Scene s = make_scene({0, 0}, 0.0, {0.6, 0.0});
  int unum = 2;
  for (double dir = 0.0; dir < 360.0; dir += 45.0) s.opponents.push_back(player(Team::Theirs, unum++, Vec2::polar(1.6, dir)));
  TropismEvaluator e;
  EXPECT_TRUE(search_chain(s, e).chain.empty());
}

}  // namespace
}  // namespace gliders::agent
