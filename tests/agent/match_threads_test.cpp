// Base vs base in the fast mode with the players thinking on 1, 2 and 3 threads: the agents
// share no mutable state, so the rcg and rcl are byte-identical whatever the thread count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "gliders/agent/teams.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/server/match.h"

namespace gliders::agent {
namespace {

namespace fs = std::filesystem;

TEST(BaseMatchThreads, LogsDoNotDependOnTheThreadCount) {
  // One directory for every run: the directory is part of the logged server_param.
  const fs::path dir = fs::temp_directory_path() / ("gliders_base_threads_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  server::TeamRegistry reg;
  register_teams(reg);
  auto play = [&](int threads) {
    server::MatchConfig cfg = server::MatchConfig::defaults();
    cfg.seed = 5;
    cfg.threads = threads;
    cfg.sp.half_time = 15;  // 150 cycles per half: kick-offs, play on, half time
    cfg.sp.nr_extra_halfs = 0;
    cfg.sp.penalty_shoot_outs = false;
    cfg.sp.game_log_dir = dir.string();
    cfg.sp.text_log_dir = dir.string();
    auto r = server::run_team_match(cfg, reg, "base", "base");
    EXPECT_TRUE(r) << r.error().to_string();
    std::pair<std::string, std::string> bytes;
    if (!r) return bytes;
    EXPECT_EQ(r->cycles, 300);
    bytes = {log::read_file(r->logs.rcg).value(), log::read_file(r->logs.rcl).value()};
    fs::remove(r->logs.rcg);
    fs::remove(r->logs.rcl);
    return bytes;
  };
  const auto one = play(1);
  ASSERT_GT(one.second.size(), 100000u);
  for (int threads : {2, 3}) {
    const auto many = play(threads);
    EXPECT_TRUE(one.first == many.first) << threads << " threads gave other rcg bytes";
    EXPECT_TRUE(one.second == many.second) << threads << " threads gave other rcl bytes";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gliders::agent
