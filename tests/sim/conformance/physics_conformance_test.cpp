// Replays the noise-free fixture match (shared/fixtures/physics) through our physics, one
// logged step at a time, and checks the fraction of transitions that match the log.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gliders/sim/conformance.h"

namespace {

// Measured 0.99999 (total: 1 of 152421 off, a post bounce whose outcome is within the input
// rounding), 0.99985 (ball), 1.0 (players) when written.
constexpr double kMinTotal = 0.99995, kMinBall = 0.9995, kMinPlayers = 0.99995;

const std::string kDir = std::string(GLIDERS_FIXTURES) + "/physics/";
const std::string kRcg = kDir + "20261214033454-HELIOS_L_0-vs-HELIOS_R_6.rcg.gz";
const std::string kRcl = kDir + "20261214033454-HELIOS_L_0-vs-HELIOS_R_6.rcl.gz";

const gliders::sim::conformance::GroupStats* find(const std::vector<gliders::sim::conformance::GroupStats>& v,
                                                  const std::string& name) {
  for (const auto& g : v)
    if (g.name == name) return &g;
  return nullptr;
}

TEST(PhysicsConformance, NoiseFreeFullMatch) {
  if (!std::filesystem::exists(kRcg) || !std::filesystem::exists(kRcl)) GTEST_SKIP() << "fixtures missing";
  auto rep = gliders::sim::conformance::run_files(kRcg, kRcl);
  ASSERT_TRUE(rep) << rep.error().to_string();
  std::printf("%s\n", rep->text().c_str());
  // The whole match: 6629 records, about 6500 one-step transitions, 23 objects each.
  EXPECT_GT(rep->steps, 6000);
  EXPECT_GT(rep->transitions(), 100000);
  // Thresholds: what the implementation reaches (see the report), minus a small margin.
  EXPECT_GE(rep->fraction(), kMinTotal);
  EXPECT_GE(rep->ball.fraction(), kMinBall);
  EXPECT_GE(rep->players.fraction(), kMinPlayers);
  const auto* free_ball = find(rep->ball_groups, "free movement");
  ASSERT_NE(free_ball, nullptr);
  EXPECT_GE(free_ball->fraction(), 0.999);
  const auto* free_players = find(rep->player_groups, "free movement");
  ASSERT_NE(free_players, nullptr);
  EXPECT_GE(free_players->fraction(), 0.999);
  const auto* dash = find(rep->player_groups, "dash");
  ASSERT_NE(dash, nullptr);
  EXPECT_GE(dash->fraction(), 0.999);
  const auto* turn = find(rep->player_groups, "turn");
  ASSERT_NE(turn, nullptr);
  EXPECT_GE(turn->fraction(), 0.999);
  for (const char* g : {"kick", "collision", "tackle"}) {
    const auto* ball_g = find(rep->ball_groups, g);
    ASSERT_NE(ball_g, nullptr) << g;
    EXPECT_GE(ball_g->fraction(), 0.99) << g;
    const auto* player_g = find(rep->player_groups, g);
    ASSERT_NE(player_g, nullptr) << g;
    EXPECT_GE(player_g->fraction(), 0.99) << g;
  }
  EXPECT_GE(rep->stamina.fraction(), 0.9999);
  EXPECT_EQ(rep->unmatched_random, 0);
}

}  // namespace
