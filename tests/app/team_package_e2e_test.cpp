// The competition package (team/start.sh, team/kill.sh) run as a competition's scripts run it:
// `start.sh -h 127.0.0.1 -p P -t T -P P+2` from another working directory, on a read-only copy
// of the package with the binary beside the scripts, against our server on a free port block.
// Two teams from two copies: each connects 11 players and the coach (the server's rcl shows
// them), the default policy is gliders, and kill.sh stops exactly its own team while the other
// keeps running. Every process is stopped by PID at the end, whatever failed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "e2e_support.h"

namespace fs = std::filesystem;

namespace {

using e2e::TempDir;

// A package as it is handed to a competition: the two scripts and the binary, all read-only.
fs::path make_package(const fs::path& parent, const std::string& name) {
  const fs::path dir = parent / name;
  fs::create_directories(dir);
  for (const char* f : {"start.sh", "kill.sh"}) fs::copy_file(fs::path(GLIDERS_SOURCE_DIR) / "team" / f, dir / f);
  fs::create_symlink(GLIDERS_BIN, dir / "gliders");
  for (const char* f : {"start.sh", "kill.sh"})
    fs::permissions(dir / f, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                 fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  return dir;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// Runs a script to its end (start.sh and kill.sh return once their work is done), from `cwd`.
int run_script(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    // The test's stdout must not be inherited by the team's processes: they outlive the script.
    FILE* f = std::freopen(out.c_str(), "a", stdout);
    if (f) dup2(fileno(stdout), 2);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  return e2e::wait_bounded(pid, std::chrono::seconds(30));
}

std::vector<pid_t> team_processes(const std::string& team) { return e2e::processes_with(" --team " + team + " "); }

// The team's processes, stopped by PID whatever the test did.
struct Reaper {
  std::vector<std::string> teams;
  pid_t server = -1;
  ~Reaper() {
    for (const auto& t : teams)
      for (pid_t p : team_processes(t)) kill(p, SIGKILL);
    e2e::stop(server);
  }
};

bool wait_for(const std::function<bool()>& pred, std::chrono::seconds limit) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!pred()) {
    if (std::chrono::steady_clock::now() - t0 > limit) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

std::string cmdline(pid_t pid) {
  std::string s = e2e::read_text("/proc/" + std::to_string(pid) + "/cmdline");
  std::replace(s.begin(), s.end(), '\0', ' ');
  return s;
}

}  // namespace

TEST(TeamPackageE2E, CompetitionStyleStartAndKillOnAReadOnlyCopy) {
  TempDir tmp("package");
  const fs::path pkg_a = make_package(tmp.path, "pkg-a");
  const fs::path pkg_b = make_package(tmp.path, "pkg-b");
  const fs::path cwd = tmp.path / "elsewhere";
  const fs::path logs = tmp.path / "logs";
  fs::create_directories(cwd);
  fs::create_directories(logs);
  const auto before = listing(pkg_a);

  const int port = e2e::free_ports(23000 + static_cast<int>(getpid() % 400) * 6, 3, false);
  ASSERT_GT(port, 0);
  const std::string tag = std::to_string(getpid() % 100000);
  const std::string team_a = "pkA" + tag, team_b = "pkB" + tag;
  Reaper reaper;
  reaper.teams = {team_a, team_b};
  // Real time, no kick-off: the teams stay connected until they are stopped.
  reaper.server = e2e::start({GLIDERS_BIN, "server", "--quiet", "--seed", "1", "server::port=" + std::to_string(port),
                              "server::coach_port=" + std::to_string(port + 1),
                              "server::olcoach_port=" + std::to_string(port + 2), "server::game_log_dir=" + logs.string(),
                              "server::text_log_dir=" + logs.string(), "server::game_log_dated=false",
                              "server::text_log_dated=false"},
                             logs / "server.out");
  ASSERT_TRUE(wait_for([&] { return e2e::free_ports(port, 3, false) != port; }, std::chrono::seconds(10)))
      << "the server did not bind port " << port;

  // As a competition runs it: absolute path to the script, -P the coach port, default policy.
  const std::vector<std::string> common = {"-h", "127.0.0.1", "-p", std::to_string(port), "-P", std::to_string(port + 2)};
  std::vector<std::string> start_a = {(pkg_a / "start.sh").string(), "-t", team_a};
  start_a.insert(start_a.end(), common.begin(), common.end());
  int st = run_script(start_a, cwd, tmp.path / "start-a.out");
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "start-a.out");
  std::vector<std::string> start_b = {(pkg_b / "start.sh").string(), "-t", team_b, "--policy", "base",
                                      "--log-dir", (logs / "b").string()};
  start_b.insert(start_b.end(), common.begin(), common.end());
  st = run_script(start_b, cwd, tmp.path / "start-b.out");
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "start-b.out");

  // 11 players and the coach of each team, the players with the policy asked for.
  ASSERT_TRUE(wait_for([&] { return team_processes(team_a).size() == 12 && team_processes(team_b).size() == 12; },
                       std::chrono::seconds(10)))
      << team_processes(team_a).size() << " and " << team_processes(team_b).size() << " processes";
  int players_a = 0, coach_a = 0, goalies_a = 0;
  for (pid_t p : team_processes(team_a)) {
    const std::string c = cmdline(p);
    if (c.find(" player ") != std::string::npos) {
      ++players_a;
      EXPECT_NE(c.find(" --policy gliders"), std::string::npos) << c;
      EXPECT_NE(c.find(" --port " + std::to_string(port) + " "), std::string::npos) << c;
      if (c.find(" --goalie") != std::string::npos) ++goalies_a;
    } else if (c.find(" coach ") != std::string::npos) {
      ++coach_a;
      EXPECT_NE(c.find(" --port " + std::to_string(port + 2) + " "), std::string::npos) << c;
    }
  }
  EXPECT_EQ(players_a, 11);
  EXPECT_EQ(goalies_a, 1);
  EXPECT_EQ(coach_a, 1);
  for (pid_t p : team_processes(team_b)) {
    const std::string c = cmdline(p);
    if (c.find(" player ") == std::string::npos) continue;
    EXPECT_NE(c.find(" --policy base"), std::string::npos) << c;
  }
  // Give every client time to be seen by the server (its rcl records each one's commands).
  std::this_thread::sleep_for(std::chrono::seconds(2));

  // A bare kill.sh of copy A stops team A only; team B plays on.
  st = run_script({(pkg_a / "kill.sh").string()}, cwd, tmp.path / "kill-a.out");
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "kill-a.out");
  EXPECT_TRUE(team_processes(team_a).empty());
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_EQ(team_processes(team_b).size(), 12u) << "kill.sh of package A touched team B";
  st = run_script({(pkg_b / "kill.sh").string(), "-t", team_b}, cwd, tmp.path / "kill-b.out");
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "kill-b.out");
  EXPECT_TRUE(team_processes(team_b).empty());

  // The server saw all twelve clients of each team; nothing was written into the packages.
  e2e::stop(reaper.server);
  reaper.server = -1;
  std::string rcl;
  for (const auto& e : fs::directory_iterator(logs))
    if (e.path().extension() == ".rcl") rcl = e2e::read_text(e.path());
  ASSERT_FALSE(rcl.empty()) << "no rcl in " << logs;
  for (const auto& t : {team_a, team_b}) {
    for (int u = 1; u <= 11; ++u)
      EXPECT_NE(rcl.find("Recv " + t + "_" + std::to_string(u) + ": "), std::string::npos) << t << " " << u;
    EXPECT_NE(rcl.find("Recv " + t + "_Coach: "), std::string::npos) << t;
  }
  EXPECT_EQ(listing(pkg_a), before);
  EXPECT_EQ(listing(pkg_b), before);
  EXPECT_TRUE(fs::exists(logs / "b" / (team_b + "-1.log")));
  EXPECT_TRUE(fs::exists(logs / "b" / (team_b + "-coach.log")));
}

TEST(TeamPackageE2E, RejectsAnUnknownPolicyBeforeStartingAnything) {
  TempDir tmp("package-bad");
  const fs::path pkg = make_package(tmp.path, "pkg");
  const std::string team = "pkX" + std::to_string(getpid() % 100000);
  const int st = run_script({(pkg / "start.sh").string(), "-t", team, "--policy", "no_such_policy", "-p", "1"},
                            tmp.path, tmp.path / "start.out");
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 2) << e2e::read_text(tmp.path / "start.out");
  EXPECT_NE(e2e::read_text(tmp.path / "start.out").find("no_such_policy"), std::string::npos);
  EXPECT_TRUE(team_processes(team).empty());
  // The old meaning of -P (the policy) is gone: a port there is taken as the coach port.
  const int st2 = run_script({(pkg / "start.sh").string(), "-t", team, "-P", "not_a_port"}, tmp.path,
                             tmp.path / "start2.out");
  EXPECT_TRUE(WIFEXITED(st2) && WEXITSTATUS(st2) == 2) << e2e::read_text(tmp.path / "start2.out");
  EXPECT_TRUE(team_processes(team).empty());
}
