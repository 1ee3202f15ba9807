#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gliders/tournament/runner.h"
#include "gliders/tournament/stats.h"

using namespace gliders::tournament;

TEST(Stats, StudentTQuantileMatchesTables) {
  // Two-sided 95% critical values from standard t tables.
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.5, 7), 0.0, 1e-12);
}

TEST(Stats, MeanCiOfKnownSample) {
  // 1..5: mean 3, s = sqrt(2.5), se = s/sqrt(5), t(0.975, 4) = 2.7764.
  const MeanCi c = mean_ci({1, 2, 3, 4, 5});
  EXPECT_EQ(c.n, 5);
  EXPECT_DOUBLE_EQ(c.mean, 3.0);
  EXPECT_NEAR(c.stddev, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(c.high - c.mean, 2.7764 * std::sqrt(2.5) / std::sqrt(5.0), 1e-3);
  EXPECT_NEAR(c.mean - c.low, c.high - c.mean, 1e-12);
  const MeanCi one = mean_ci({2});
  EXPECT_EQ(one.low, 2);
  EXPECT_EQ(one.high, 2);
}

TEST(Stats, SummaryCountsWdlPointsGoals) {
  const Summary s = summarize({3, 1, 0, 2}, {1, 1, 2, 0}, 1);
  EXPECT_EQ(s.games, 4);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.wins, 2);
  EXPECT_EQ(s.draws, 1);
  EXPECT_EQ(s.losses, 1);
  EXPECT_EQ(s.points, 7);
  EXPECT_EQ(s.goals_for, 6);
  EXPECT_EQ(s.goals_against, 4);
  EXPECT_DOUBLE_EQ(s.gd.mean, 0.5);
}

TEST(Stats, EloToScore) {
  EXPECT_DOUBLE_EQ(elo_to_score(0), 0.5);
  EXPECT_NEAR(elo_to_score(400), 10.0 / 11.0, 1e-12);
  EXPECT_NEAR(elo_to_score(-100) + elo_to_score(100), 1.0, 1e-12);
}

TEST(Stats, SprtDecisionsOnSyntheticData) {
  const SprtParams p{0, 20, 0.05, 0.05};
  const SprtResult strong = sprt(600, 200, 200, p);  // score 0.7: far above elo1
  EXPECT_EQ(strong.decision, SprtDecision::AcceptH1);
  EXPECT_GT(strong.llr, strong.upper);
  const SprtResult weak = sprt(200, 200, 600, p);  // score 0.3: far below elo0
  EXPECT_EQ(weak.decision, SprtDecision::AcceptH0);
  EXPECT_LT(weak.llr, weak.lower);
  const SprtResult few = sprt(5, 2, 5, p);  // too few games to tell
  EXPECT_EQ(few.decision, SprtDecision::Continue);
  EXPECT_NEAR(few.lower, std::log(0.05 / 0.95), 1e-12);
  EXPECT_NEAR(few.upper, std::log(0.95 / 0.05), 1e-12);
  // An exactly balanced result lies between the hypotheses' midpoint and H0: LLR < 0 for elo0 = 0.
  EXPECT_LT(sprt(100, 50, 100, p).llr, 0);
  EXPECT_EQ(sprt(0, 0, 0, p).decision, SprtDecision::Continue);
}

TEST(Runner, ParsesMatchScoreLine) {
  auto s = parse_match_score("base 3 - 1 base_2");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->first, 3);
  EXPECT_EQ(s->second, 1);
  EXPECT_FALSE(parse_match_score("garbage"));
  EXPECT_FALSE(parse_match_score("base x - 1 base_2"));
}
