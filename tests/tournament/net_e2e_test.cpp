// Network tournaments end to end: a team directory with a competition start.sh (this repo's
// team/start.sh behind a wrapper) against a built-in team on our server in synch mode, an
// external server given with --server, and a team that fails to start. Short games; every
// process of the games must be gone afterwards.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "e2e_support.h"

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kShortGame = {"server::half_time=5", "server::nr_extra_halfs=0",
                                             "server::penalty_shoot_outs=false"};

fs::path make_team(const fs::path& parent, const std::string& name, const std::string& body) {
  const fs::path dir = parent / name;
  fs::create_directories(dir);
  std::ofstream(dir / "start.sh") << "#!/bin/sh\n" << body;
  chmod((dir / "start.sh").c_str(), 0755);
  return dir;
}

// No process of the test's games is left: none naming its directory, its (unique) team name or
// its ports. Built-in teams are found by port only: other tests may run "base" players too.
void expect_nothing_left(const fs::path& dir, const std::string& unique_team, int port_base, int ports) {
  std::vector<std::string> marks = {dir.string()};
  if (!unique_team.empty()) marks.push_back("--team " + unique_team + " ");
  for (int p = port_base; p < port_base + ports; ++p) marks.push_back("--port " + std::to_string(p) + " ");
  for (const auto& m : marks) EXPECT_TRUE(e2e::processes_with(m).empty()) << "a process with '" << m << "' is left";
}

struct Fixture {
  fs::path dir;
  int port = 0;
  Fixture(const std::string& tag) {
    dir = fs::temp_directory_path() / ("gliders-net-e2e-" + tag + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    port = e2e::free_ports(21000 + static_cast<int>(getpid() % 300) * 30, 12, false);
  }
  ~Fixture() { fs::remove_all(dir); }
};

}  // namespace

TEST(TournamentNetE2E, DirectoryTeamAgainstBuiltInTeamInSynchMode) {
  Fixture f("dir");
  ASSERT_GT(f.port, 0);
  const std::string name = "tn" + std::to_string(getpid() % 100000);
  const fs::path team = make_team(f.dir, name,
                                  "exec /bin/sh '" GLIDERS_SOURCE_DIR "/team/start.sh' -b '" GLIDERS_BIN "' \"$@\"\n");
  std::vector<std::string> args = {GLIDERS_BIN, "tournament", "--left", team.string(), "--right", "base",
                                   "--games", "2", "--jobs", "2", "--out", (f.dir / "t").string(), "--json",
                                   "--game-timeout", "60", "--port-base", std::to_string(f.port)};
  args.insert(args.end(), kShortGame.begin(), kShortGame.end());
  const pid_t p = e2e::start(args, f.dir / "out.txt");
  const int st = e2e::wait_bounded(p, std::chrono::seconds(110));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(f.dir / "out.txt");
  const auto r = e2e::rows(f.dir / "t" / "results.sqlite");
  ASSERT_EQ(r.size(), 2u) << e2e::read_text(f.dir / "out.txt");
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("game " + std::to_string(i));
    EXPECT_EQ(r[i].status, "ok") << r[i].reason;
    EXPECT_EQ(r[i].a_left, i == 0 ? 1 : 0);
    EXPECT_EQ(r[i].gd, r[i].score_a - r[i].score_b);
    // The recorded score is the one the server wrote into the rcg name, seen from team A.
    const std::string a = name + "_" + std::to_string(r[i].score_a);
    const std::string b = "base_" + std::to_string(r[i].score_b);
    const std::string expected = i == 0 ? a + "-vs-" + b + ".rcg" : b + "-vs-" + a + ".rcg";
    EXPECT_EQ(fs::path(r[i].rcg).filename().string(), expected);
    EXPECT_TRUE(fs::exists(r[i].rcg)) << r[i].rcg;
  }
  expect_nothing_left(f.dir, name, f.port, 6);
}

TEST(TournamentNetE2E, ExternalServerCommandAndATeamThatCannotStart) {
  Fixture f("ext");
  ASSERT_GT(f.port, 0);
  // "External" server: our own, behind a wrapper script, as a real rcssserver would be given.
  const fs::path wrapper = f.dir / "myserver.sh";
  std::ofstream(wrapper) << "#!/bin/sh\nexec '" GLIDERS_BIN "' server --quiet \"$@\"\n";
  chmod(wrapper.c_str(), 0755);
  std::vector<std::string> args = {GLIDERS_BIN, "tournament", "--left", "base", "--right", "base", "--games", "1",
                                   "--jobs", "1", "--out", (f.dir / "t").string(), "--game-timeout", "60",
                                   "--port-base", std::to_string(f.port), "--server", wrapper.string()};
  args.insert(args.end(), kShortGame.begin(), kShortGame.end());
  pid_t p = e2e::start(args, f.dir / "out.txt");
  int st = e2e::wait_bounded(p, std::chrono::seconds(80));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(f.dir / "out.txt");
  auto r = e2e::rows(f.dir / "t" / "results.sqlite");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].status, "ok") << r[0].reason;
  EXPECT_EQ(fs::path(r[0].rcg).filename().string(),
            "base_" + std::to_string(r[0].score_a) + "-vs-base_b_" + std::to_string(r[0].score_b) + ".rcg");

  // A team whose start.sh fails: the game is recorded failed with the reason, nothing is left.
  const fs::path broken = make_team(f.dir, "broken", "echo 'no binary here' >&2\nexit 3\n");
  args = {GLIDERS_BIN, "tournament", "--left", broken.string(), "--right", "base", "--games", "1", "--jobs", "1",
          "--out", (f.dir / "b").string(), "--game-timeout", "60", "--port-base", std::to_string(f.port)};
  args.insert(args.end(), kShortGame.begin(), kShortGame.end());
  p = e2e::start(args, f.dir / "out2.txt");
  st = e2e::wait_bounded(p, std::chrono::seconds(60));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(f.dir / "out2.txt");
  r = e2e::rows(f.dir / "b" / "results.sqlite");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].status, "failed");
  EXPECT_NE(r[0].reason.find("no binary here"), std::string::npos) << r[0].reason;
  EXPECT_NE(r[0].reason.find("exit 3"), std::string::npos) << r[0].reason;
  expect_nothing_left(f.dir, "", f.port, 6);
}

TEST(TournamentNetE2E, TimedOutGameIsRecordedAndLeavesNoProcess) {
  Fixture f("timeout");
  ASSERT_GT(f.port, 0);
  const std::string name = "to" + std::to_string(getpid() % 100000);
  const fs::path team = make_team(f.dir, name,
                                  "exec /bin/sh '" GLIDERS_SOURCE_DIR "/team/start.sh' -b '" GLIDERS_BIN "' \"$@\"\n");
  // Full-length halves and a timeout that strikes while the game is being played.
  const std::vector<std::string> args = {GLIDERS_BIN, "tournament", "--left", "base", "--right", team.string(),
                                         "--games", "1", "--jobs", "1", "--out", (f.dir / "t").string(),
                                         "--game-timeout", "10", "--port-base", std::to_string(f.port),
                                         "server::half_time=300"};
  const pid_t p = e2e::start(args, f.dir / "out.txt");
  const int st = e2e::wait_bounded(p, std::chrono::seconds(40));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(f.dir / "out.txt");
  const auto r = e2e::rows(f.dir / "t" / "results.sqlite");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].status, "failed");
  EXPECT_NE(r[0].reason.find("timeout"), std::string::npos) << r[0].reason;
  expect_nothing_left(f.dir, name, f.port, 6);
}
