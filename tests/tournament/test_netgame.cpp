// The parsing and process pieces of network and Slurm games: rcg file names, team directories,
// play names, the game command lines, task results, and killing a whole session.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "gliders/tournament/netgame.h"
#include "gliders/tournament/process.h"
#include "gliders/tournament/runner.h"
#include "gliders/tournament/slurm.h"

namespace fs = std::filesystem;
using namespace gliders::tournament;

TEST(RcgName, PlainScoreWithDatePrefix) {
  auto s = parse_rcg_name("/logs/20261216120000-L_3-vs-R_1.rcg");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->left, "L");
  EXPECT_EQ(s->right, "R");
  EXPECT_EQ(s->score_l, 3);
  EXPECT_EQ(s->score_r, 1);
  EXPECT_FALSE(s->penalties_l);
}

TEST(RcgName, UndatedCompressedAndRcl) {
  auto s = parse_rcg_name("HELIOS2023_0-vs-gliders_12.rcg.gz");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->left, "HELIOS2023");
  EXPECT_EQ(s->score_l, 0);
  EXPECT_EQ(s->right, "gliders");
  EXPECT_EQ(s->score_r, 12);
  auto r = parse_rcg_name("a-b_2-vs-c_0.rcl");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->left, "a-b");  // a dash inside a name is not a date prefix
  EXPECT_EQ(r->score_l, 2);
}

TEST(RcgName, PenaltiesOnlyAfterADrawOnBothSides) {
  auto s = parse_rcg_name("20261216-L_2_4-vs-R_2_3.rcg");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->score_l, 2);
  EXPECT_EQ(s->score_r, 2);
  ASSERT_TRUE(s->penalties_l && s->penalties_r);
  EXPECT_EQ(*s->penalties_l, 4);
  EXPECT_EQ(*s->penalties_r, 3);
  // Not a draw: the second number belongs to the name.
  auto n = parse_rcg_name("team_7_3-vs-other_1_0.rcg");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->left, "team_7");
  EXPECT_EQ(n->score_l, 3);
  EXPECT_EQ(n->right, "other_1");
  EXPECT_EQ(n->score_r, 0);
  EXPECT_FALSE(n->penalties_l);
}

TEST(RcgName, CoachNameStaysWithTheTeam) {
  auto s = parse_rcg_name("base_coach_1-vs-base_b_0.rcg");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->left, "base_coach");
  EXPECT_EQ(s->right, "base_b");
}

TEST(RcgName, RejectsOtherNames) {
  EXPECT_FALSE(parse_rcg_name("incomplete.rcg"));
  EXPECT_FALSE(parse_rcg_name("rcssserver.rcg"));
  EXPECT_FALSE(parse_rcg_name("L_x-vs-R_1.rcg"));
  EXPECT_FALSE(parse_rcg_name("_3-vs-R_1.rcg"));
  EXPECT_FALSE(parse_rcg_name("L-vs-R.rcg"));
  EXPECT_FALSE(parse_rcg_name(""));
}

TEST(TeamDir, NeedsADirectoryWithStartSh) {
  const fs::path dir = fs::temp_directory_path() / ("gliders-teamdir-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "My Team!");
  const fs::path team = dir / "My Team!";
  EXPECT_FALSE(is_team_dir(team.string()));  // no start.sh yet
  std::ofstream(team / "start.sh") << "#!/bin/sh\n";
  EXPECT_TRUE(is_team_dir(team.string()));
  EXPECT_TRUE(is_team_dir(team.string() + "/"));
  EXPECT_FALSE(is_team_dir((team / "start.sh").string()));
  EXPECT_FALSE(is_team_dir("base"));
  EXPECT_FALSE(is_team_dir(""));
  EXPECT_EQ(team_play_name(team.string()), "MyTeam");
  EXPECT_EQ(team_play_name(team.string() + "/"), "MyTeam");
  EXPECT_EQ(team_play_name("base"), "base");
  EXPECT_EQ(team_play_name("a_very_long_team_name_indeed"), "a_very_long_tea");
  EXPECT_EQ(team_play_name("!!!"), "team");
  fs::remove_all(dir);
}

TEST(PlayNames, EqualNamesGetASuffix) {
  EXPECT_EQ(play_names("base", "gliders"), std::make_pair(std::string("base"), std::string("gliders")));
  EXPECT_EQ(play_names("base", "base"), std::make_pair(std::string("base"), std::string("base_b")));
  const auto [a, b] = play_names("fifteen_chars_x", "fifteen_chars_x");
  EXPECT_NE(a, b);
  EXPECT_LE(b.size(), 15u);
}

TEST(GameCommand, FastModeForBuiltInTeamsNetworkOtherwise) {
  TournamentConfig cfg;
  cfg.exe = "/bin/gliders";
  cfg.team_a = "base";
  cfg.team_b = "base";
  cfg.seed = 10;
  cfg.options = {"server::half_time=20"};
  EXPECT_FALSE(cfg.network());
  auto even = cfg.game_command(0, "/o/g0", 0);
  EXPECT_EQ(even, (std::vector<std::string>{"/bin/gliders", "match", "--left", "base", "--right", "base", "--seed",
                                            "10", "--out", "/o/g0", "--threads", "1", "server::half_time=20"}));
  cfg.server_cmd = "rcssserver";
  EXPECT_TRUE(cfg.network());
  auto odd = cfg.game_command(1, "/o/g1", 16003);
  EXPECT_EQ(odd, (std::vector<std::string>{"/bin/gliders", "tournament", "play-game", "--left", "base", "--right",
                                           "base", "--left-name", "base_b", "--right-name", "base", "--seed", "11",
                                           "--out", "/o/g1", "--port", "16003", "--server", "rcssserver",
                                           "server::half_time=20"}));
  // Team B keeps its name on either side.
  EXPECT_EQ(cfg.identity().at("server"), "rcssserver");
}

TEST(GameRecord, SwappedSidesMapTheScoreByName) {
  const fs::path dir = fs::temp_directory_path() / ("gliders-record-" + std::to_string(getpid()));
  fs::create_directories(dir);
  TournamentConfig cfg;
  cfg.team_a = "A";
  cfg.team_b = "B";
  std::ofstream(dir / "stdout.txt") << "B 2 - 1 A\nrcg: /x/B_2-vs-A_1.rcg\nsides: swapped\n";
  WorkerExit ok;
  GameRecord g = game_record(cfg, 0, dir.string(), ok);  // game 0: A meant for the left
  ASSERT_TRUE(g.ok) << g.reason;
  EXPECT_FALSE(g.a_left);
  EXPECT_EQ(g.score_a, 1);
  EXPECT_EQ(g.score_b, 2);
  EXPECT_EQ(g.rcg, "/x/B_2-vs-A_1.rcg");
  WorkerExit to;
  to.timed_out = true;
  EXPECT_NE(game_record(cfg, 0, dir.string(), to).reason.find("timeout"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Slurm, TaskResultAndArrayScript) {
  auto r = parse_task_result(R"({"exit": 0, "start": 100.5, "end": 130.25})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->exit_code, 0);
  EXPECT_DOUBLE_EQ(r->end - r->start, 29.75);
  EXPECT_FALSE(parse_task_result("{\"start\": 1}"));
  EXPECT_FALSE(parse_task_result("not json"));
  const std::string s = array_job_script({"/o/games/game_0002/run.sh", "/o/it's/run.sh"});
  EXPECT_NE(s.find("0) exec /bin/sh '/o/games/game_0002/run.sh' ;;"), std::string::npos) << s;
  EXPECT_NE(s.find("1) exec /bin/sh '/o/it'\\''s/run.sh' ;;"), std::string::npos) << s;
}

TEST(Process, KillSessionTakesTheBackgroundedChildrenToo) {
  // A start.sh-like script: two sleeps in the background, the script itself exits at once.
  SpawnOptions o;
  auto pid = spawn_process({"/bin/sh", "-c", "sleep 30 & sleep 30 & exit 0"}, o);
  ASSERT_TRUE(pid) << pid.error().to_string();
  std::vector<pid_t> members;
  bool script_ended = false;
  for (int i = 0; i < 500 && !(script_ended && members.size() == 2); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    int st = 0;
    script_ended = script_ended || reap(*pid, st);
    members = session_members(*pid);
  }
  ASSERT_TRUE(script_ended);
  ASSERT_EQ(members.size(), 2u);
  kill_session(*pid);
  EXPECT_TRUE(session_members(*pid).empty());
  // Gone, or a zombie waiting for whoever adopted it (it was reparented when the script ended).
  for (pid_t p : members) {
    std::ifstream in("/proc/" + std::to_string(p) + "/stat");
    std::string stat;
    std::getline(in, stat);
    const auto paren = stat.rfind(')');
    const bool dead = stat.empty() || (paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'Z');
    EXPECT_TRUE(dead) << "pid " << p << " survived: " << stat;
  }
}

TEST(Process, PortProbeSeesABoundPort) {
  int port = 30000 + static_cast<int>(getpid() % 20000);
  while (!udp_ports_free(port, 1)) ++port;
  EXPECT_TRUE(udp_ports_free(port, 1));
  EXPECT_FALSE(udp_ports_free(0, 1));
  EXPECT_FALSE(udp_ports_free(65535, 3));
  EXPECT_EQ(shell_quote("a'b"), "'a'\\''b'");
}
