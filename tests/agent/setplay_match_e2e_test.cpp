// Base vs base in the in-process fast mode: set plays are restarted in time (no drop ball
// after an untaken restart, no free-kick fault), and the game flows (goals, restarts).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "gliders/agent/teams.h"
#include "gliders/server/match.h"
#include "match_test_support.h"

namespace gliders::agent {
namespace {

using testing::match_log_dir;
using testing::read_maybe_gz;
using testing::referee_modes;
using testing::short_match_config;
using testing::summarise_restarts;

TEST(SetPlayMatch, BaseVsBaseRestartsInTime) {
  const std::string dir = match_log_dir("setplay");
  const server::MatchConfig cfg = short_match_config(1000, dir, 11);
  server::TeamRegistry reg;
  register_teams(reg);
  const auto t0 = std::chrono::steady_clock::now();
  auto r = server::run_team_match(cfg, reg, "base", "base");
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  EXPECT_EQ(r->cycles, 1000);

  const auto modes = referee_modes(read_maybe_gz(r->logs.rcl));
  ASSERT_FALSE(modes.empty());
  std::printf("match %d - %d in %.1f s wall (%.3f ms per player-cycle incl. server)\n", r->score_l, r->score_r, secs,
              secs * 1000.0 / (r->cycles * 22.0));
  testing::expect_restarts_in_time(summarise_restarts(modes), cfg.sp.drop_ball_time);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gliders::agent
