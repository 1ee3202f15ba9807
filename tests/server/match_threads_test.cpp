// Fast mode on several threads: the clients of a phase think in parallel, the logs stay
// byte-identical to the single-threaded match, and a client's exception still reaches the caller.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "gliders/server/match.h"
#include "gliders/log/rcg_writer.h"
#include "scripted_clients.h"

namespace gliders::server {
namespace {

namespace fs = std::filesystem;

MatchConfig short_config(const fs::path& dir, int threads) {
  MatchConfig c = MatchConfig::defaults();
  c.seed = 7;
  c.threads = threads;
  c.sp.half_time = 10;
  c.sp.kick_off_wait = 10;
  c.sp.game_over_wait = 5;
  c.sp.nr_extra_halfs = 0;
  c.sp.penalty_shoot_outs = false;
  c.sp.game_log_dir = dir.string();
  c.sp.text_log_dir = dir.string();
  return c;
}

TEST(FastMatchThreads, LogsDoNotDependOnTheThreadCount) {
  // One directory for every run: the directory is part of the logged server_param.
  const fs::path dir = fs::temp_directory_path() / ("gliders_match_threads_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto play = [&](int threads) {
    auto r = run_match(short_config(dir, threads), testing::scripted_match_clients("Alpha", "Beta"));
    EXPECT_TRUE(r) << r.error().to_string();
    std::pair<std::string, std::string> bytes;
    if (!r) return bytes;
    bytes = {log::read_file(r->logs.rcg).value(), log::read_file(r->logs.rcl).value()};
    fs::remove(r->logs.rcg);
    fs::remove(r->logs.rcl);
    return bytes;
  };
  const auto one = play(1);
  ASSERT_GT(one.first.size(), 100000u);
  for (int threads : {2, 3, 8}) {
    const auto many = play(threads);
    EXPECT_TRUE(one.first == many.first) << threads << " threads gave other rcg bytes";
    EXPECT_TRUE(one.second == many.second) << threads << " threads gave other rcl bytes";
  }
  fs::remove_all(dir);
}

// A player that fails in the middle of the game (as a buggy team would).
class ThrowingPlayer : public testing::ScriptedPlayer {
 public:
  using ScriptedPlayer::ScriptedPlayer;
  void on_datagram(std::string_view text, std::vector<std::string>& out) override {
    if (text == "(think)" && ++thinks_ == 50) throw std::runtime_error("player gave up");
    ScriptedPlayer::on_datagram(text, out);
  }

 private:
  int thinks_ = 0;
};

TEST(FastMatchThreads, ClientExceptionReachesTheCaller) {
  for (int threads : {1, 2}) {
    auto clients = testing::scripted_match_clients("Alpha", "Beta", false);
    clients[5] = std::make_unique<ThrowingPlayer>("Alpha", 6, false);
    MatchConfig c = short_config(fs::temp_directory_path(), threads);
    c.write_logs = false;
    EXPECT_THROW((void)run_match(c, std::move(clients)), std::runtime_error) << threads << " threads";
  }
}

}  // namespace
}  // namespace gliders::server
