// `gliders player --debug DIR` over the network: our server in synch mode on 127.0.0.1 (a free
// port block), a goalie and a field player of each policy family, a 100-cycle game. Each player
// writes its own DIR/<team>-<side>-<unum>.jsonl of valid lines, and the converter attaches the
// stream to the server's rcg. Every process is started, waited for (bounded) and stopped by PID.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "e2e_support.h"
#include "gliders/log/decision_log.h"

namespace fs = std::filesystem;

namespace {

using e2e::TempDir;

// Processes of the test, stopped (SIGTERM, then SIGKILL) even when an assertion returns early.
struct Processes {
  std::vector<pid_t> pids;
  ~Processes() {
    for (pid_t p : pids) e2e::stop(p);
  }
};

std::vector<std::string> server_args(int port, const fs::path& logs, int half_time) {
  return {GLIDERS_BIN, "server", "--seed", "3", "--quiet",
          "server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
          "server::olcoach_port=" + std::to_string(port + 2), "server::synch_mode=true",
          "server::auto_mode=true", "server::kick_off_wait=1", "server::connect_wait=100",
          "server::half_time=" + std::to_string(half_time), "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false",
          "server::game_log_dir=" + logs.string(), "server::text_log_dir=" + logs.string(),
          "server::game_log_dated=false", "server::text_log_dated=false"};
}

std::vector<std::string> player_args(int port, const std::string& policy, bool goalie, const fs::path& debug) {
  std::vector<std::string> a = {GLIDERS_BIN, "player", "--team", "dbg", "--host", "127.0.0.1",
                                "--port", std::to_string(port), "--policy", policy, "--debug", debug.string()};
  if (goalie) a.push_back("--goalie");
  return a;
}

// A temporary directory with logs/ (the server's) and debug/ (the players' streams), a free port
// block for the server, and the processes, stopped at the end.
class PlayerDebugStream : public ::testing::Test {
 protected:
  void SetUp() override {
    port = e2e::free_ports(24000 + static_cast<int>(getpid() % 300) * 10, 3, false);
    ASSERT_GT(port, 0);
    fs::create_directories(logs);
  }
  pid_t start_server(int half_time) {
    const pid_t pid = e2e::start(server_args(port, logs, half_time), tmp.path / "server.out");
    procs.pids.push_back(pid);
    return pid;
  }

  TempDir tmp{"player-debug"};
  int port = 0;
  const fs::path logs = tmp.path / "logs", debug = tmp.path / "debug";
  Processes procs;
};

TEST_F(PlayerDebugStream, NetworkPlayersWriteTheirStream) {
  const pid_t server = start_server(5);
  // The players retry their init until the server answers: no wait for the bind is needed.
  const std::vector<std::pair<std::string, bool>> players = {{"base", true}, {"base", false}, {"gliders", false}};
  for (const auto& [policy, goalie] : players)
    procs.pids.push_back(e2e::start(player_args(port, policy, goalie, debug), tmp.path / "players.out"));

  // The game is 100 cycles; at its end the server exits and the players see it go silent.
  const int server_status = e2e::wait_bounded(server, std::chrono::seconds(60));
  procs.pids.front() = -1;
  ASSERT_EQ(server_status, 0) << e2e::read_text(tmp.path / "server.out");
  for (std::size_t i = 1; i < procs.pids.size(); ++i) {
    e2e::wait_bounded(procs.pids[i], std::chrono::seconds(30));
    procs.pids[i] = -1;
  }
  const std::string player_out = e2e::read_text(tmp.path / "players.out");

  ASSERT_TRUE(fs::is_directory(debug)) << "no debug directory written\n" << player_out;
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(debug)) files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"dbg-l-1.jsonl", "dbg-l-2.jsonl", "dbg-l-3.jsonl"})) << player_out;

  const gliders::log::DecisionLogRead read = gliders::log::read_decision_logs(debug.string());
  for (const auto& err : read.errors) ADD_FAILURE() << err.to_string();
  std::set<int> unums;
  std::set<std::string> roles;
  int prev_unum = 0, last_cycle = -1, max_cycle = 0;
  for (const auto& r : read.records) {
    EXPECT_EQ(r.side, 'l');
    EXPECT_EQ(r.team, "dbg");
    EXPECT_GE(r.cycle, 0);
    EXPECT_LE(r.cycle, 100);
    if (r.unum != prev_unum) last_cycle = -1;  // the next file (one per player)
    EXPECT_GE(r.cycle, last_cycle) << "unum " << r.unum;
    prev_unum = r.unum;
    last_cycle = r.cycle;
    max_cycle = std::max(max_cycle, r.cycle);
    unums.insert(r.unum);
    roles.insert(r.role);
  }
  EXPECT_EQ(unums, (std::set<int>{1, 2, 3}));
  EXPECT_GE(read.records.size(), 3u * 90u) << "one line per player and cycle";
  EXPECT_GE(max_cycle, 90);
  EXPECT_TRUE(roles.count("kickoff")) << "no kick-off moves traced";
  EXPECT_TRUE(roles.count("goalie")) << "the goalie traced nothing";

  // The stream belongs to the server's log: the converter attaches it frame by frame.
  std::vector<fs::path> rcgs;
  for (const auto& e : fs::directory_iterator(logs))
    if (e.path().extension() == ".rcg") rcgs.push_back(e.path());
  ASSERT_EQ(rcgs.size(), 1u);
  const fs::path glr = tmp.path / "game.glr";
  const pid_t convert = e2e::start({GLIDERS_BIN, "convert", rcgs[0].string(), "-o", glr.string(), "--debug",
                                    debug.string()},
                                   tmp.path / "convert.out");
  EXPECT_EQ(e2e::wait_bounded(convert, std::chrono::seconds(60)), 0);
  const std::string convert_out = e2e::read_text(tmp.path / "convert.out");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(convert_out, m, std::regex(R"((\d+) decisions attached, \d+ without a frame, 0 errors)")))
      << convert_out;
  EXPECT_GE(std::stoul(m[1].str()), 3u * 90u) << convert_out;
  EXPECT_TRUE(fs::exists(glr));
}

// A player stopped by SIGTERM in the middle of a game (as a tournament stops its teams) leaves
// complete lines: the buffered stream is flushed when it exits.
TEST_F(PlayerDebugStream, StoppedPlayerLeavesCompleteLines) {
  start_server(300);
  const pid_t player = e2e::start(player_args(port, "base", false, debug), tmp.path / "player.out");
  procs.pids.push_back(player);
  // The file is opened at the first traced decision; wait (bounded) until it is there.
  const fs::path file = debug / "dbg-l-1.jsonl";
  for (int i = 0; i < 500 && !fs::exists(file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(file)) << e2e::read_text(tmp.path / "player.out");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few cycles more
  e2e::stop(player);
  procs.pids.back() = -1;

  const std::string text = e2e::read_text(file);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const gliders::log::DecisionLogRead read = gliders::log::read_decision_logs(file.string());
  for (const auto& err : read.errors) ADD_FAILURE() << err.to_string();
  EXPECT_FALSE(read.records.empty());
}

}  // namespace
