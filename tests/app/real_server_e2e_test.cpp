// Our team on the real rcssserver 19.0.0, and helios-base (the field's base team) on our server:
// short synch-mode games (server::half_time=30, 600 cycles) in which every client of the team
// under test goes through a recording UDP proxy. For that team: all 11 players and the coach
// connect, the server sends it no (error ...) or (warning ...) at all, the game runs to
// time_over, and its processes exit by themselves once the server has closed. Skipped, with the
// reason, where ../shared/reference is absent. Every process runs in its own session and is
// killed by session id at the end, whatever failed.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <thread>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "gliders/log/rcg.h"
#include "reference_support.h"
#include "binary_monitor_support.h"
#include "udp_probe.h"
#include "udp_proxy.h"

namespace fs = std::filesystem;

namespace {

constexpr int kHalfTime = 30;              // seconds of 10 cycles: 300 cycles a half
constexpr int kCycles = kHalfTime * 20;    // the whole game

using e2e::TempDir;

// What the proxy saw of one team: its 11 players' and its coach's inits and every error reply.
struct TeamView {
  std::set<int> unums;
  char side = 0;
  int coaches = 0;
  std::vector<std::string> errors;  ///< "client PORT: (error ...)"
  std::vector<std::string> unanswered;
};

TeamView view_of(const std::vector<e2e::ProxySession>& sessions) {
  TeamView v;
  static const std::regex player_init(R"(^\(init ([lr]) (\d+) )");
  static const std::regex coach_init(R"(^\(init ([lr]) ok\))");
  for (const auto& s : sessions) {
    const e2e::ProxyDatagram* first = nullptr;
    for (const auto& d : s.datagrams)
      if (d.to_client) {
        first = &d;
        break;
      }
    if (!first) {
      v.unanswered.push_back("client " + std::to_string(s.client_port));
      continue;
    }
    std::smatch m;
    if (s.port_offset == 0 && std::regex_search(first->text, m, player_init)) {
      v.unums.insert(std::stoi(m[2]));
      v.side = m[1].str()[0];
    } else if (s.port_offset == 2 && std::regex_search(first->text, m, coach_init)) {
      ++v.coaches;
    }
    for (const auto& e : e2e::error_replies(s)) v.errors.push_back("client " + std::to_string(s.client_port) + ": " + e);
  }
  return v;
}

void expect_team_clean(const TeamView& v, char side) {
  EXPECT_EQ(v.unums.size(), 11u) << "players that got an init reply";
  if (!v.unums.empty()) {
    EXPECT_EQ(*v.unums.begin(), 1);
    EXPECT_EQ(*v.unums.rbegin(), 11);
  }
  EXPECT_EQ(v.side, side);
  EXPECT_EQ(v.coaches, 1) << "online coaches that got (init " << side << " ok)";
  EXPECT_TRUE(v.unanswered.empty()) << v.unanswered.size() << " clients got no answer";
  std::string all;
  for (std::size_t i = 0; i < v.errors.size() && i < 20; ++i) all += "\n  " + v.errors[i];
  EXPECT_TRUE(v.errors.empty()) << v.errors.size() << " error/warning replies:" << all;
}

// The finished game's rcg: named L_n-vs-R_m (no longer incomplete), every cycle to time_over.
void expect_game_completed(const fs::path& logs, const std::string& left, const std::string& right) {
  const fs::path rcg = e2e::only_file(logs, ".rcg");
  ASSERT_FALSE(rcg.empty()) << "no single rcg in " << logs;
  const std::string name = rcg.filename().string();
  EXPECT_EQ(name.find("incomplete"), std::string::npos) << name;
  EXPECT_TRUE(std::regex_search(name, std::regex(left + "_\\d+-vs-" + right + "_\\d+\\.rcg$"))) << name;
  auto game = gliders::log::read_rcg(rcg.string());
  ASSERT_TRUE(game.has_value()) << game.error().to_string();
  ASSERT_FALSE(game->frames.empty());
  EXPECT_EQ(game->frames.back().cycle, kCycles);
  ASSERT_FALSE(game->playmodes.empty());
  EXPECT_EQ(game->playmodes.back().name, "time_over");
  EXPECT_EQ(game->team_l(), left);
  EXPECT_EQ(game->team_r(), right);
}

// Our team as a competition starts it; its PID file goes to the test's own directory.
std::vector<std::string> gliders_team(int port, const std::string& name, const fs::path& logs) {
  return {"/usr/bin/env", "GLIDERS_RUN_DIR=" + (logs / "run").string(), "/bin/sh", GLIDERS_SOURCE_DIR "/team/start.sh",
          "-b", GLIDERS_BIN, "-h", "127.0.0.1",
          "-p", std::to_string(port), "-P", std::to_string(port + 2), "-t", name, "--log-dir", logs.string()};
}

std::vector<std::string> helios_team(const fs::path& view, int port, const std::string& name) {
  return {"/bin/sh", (view / "helios-base" / "start.sh").string(), "-h", "127.0.0.1", "-p", std::to_string(port),
          "-P", std::to_string(port + 2), "-t", name};
}

// Our players' own summary lines (written when they exit): "... E errors, W warnings" for each.
void expect_players_reported_no_errors(const fs::path& dir, const std::string& team) {
  int reports = 0;
  for (int u = 1; u <= 11; ++u) {
    const std::string log = e2e::read_text(dir / (team + "-" + std::to_string(u) + ".log"));
    std::smatch m;
    if (std::regex_search(log, m, std::regex(R"(gliders player \S+ \d+: .* (\d+) errors, (\d+) warnings)"))) {
      ++reports;
      EXPECT_EQ(m[1], "0") << "player " << u << ":\n" << log;
      EXPECT_EQ(m[2], "0") << "player " << u << ":\n" << log;
    }
  }
  EXPECT_EQ(reports, 11) << "players that wrote their exit summary";
}

struct Ports {
  int server = 0, proxy = 0;
};
Ports two_blocks() {
  Ports p;
  const int base = 24000 + static_cast<int>(getpid() % 500) * 12;
  p.server = e2e::free_ports(base, 3, false);
  p.proxy = p.server > 0 ? e2e::free_ports(p.server + 3, 3, false) : -1;
  return p;
}

}  // namespace

TEST(RealServerE2E, GlidersAgainstHeliosBaseOnTheRealServer) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  TempDir tmp("real-server");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  const fs::path logs = tmp.path / "logs", team_logs = tmp.path / "team";
  fs::create_directories(logs);
  const Ports ports = two_blocks();
  ASSERT_GT(ports.proxy, 0);
  const std::string ours = "GL" + std::to_string(getpid() % 100000), theirs = "HB" + std::to_string(getpid() % 100000);

  std::vector<std::string> server = {"/bin/sh", (*view / "rcssserver").string()};
  for (const auto& o : e2e::game_options(ports.server, kHalfTime, logs)) server.push_back(o);
  e2e::Session srv(e2e::start(server, tmp.path / "server.out", true));
  ASSERT_TRUE(e2e::wait_udp_bound(ports.server, std::chrono::seconds(15))) << e2e::read_text(tmp.path / "server.out");
  e2e::UdpProxy proxy(ports.proxy, ports.server);
  ASSERT_TRUE(proxy.ok()) << proxy.error();

  // Ours first (left side), through the proxy; helios-base directly.
  e2e::Session team(e2e::start(gliders_team(ports.proxy, ours, team_logs), tmp.path / "ours.out", true));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  e2e::Session helios(e2e::start(helios_team(*view, ports.server, theirs), tmp.path / "helios.out", true));

  const int st = e2e::wait_bounded(srv.pid, std::chrono::seconds(150));
  srv.pid = -1;
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "server.out");
  // Once the server is gone our clients leave by themselves (time_over, or its silence).
  EXPECT_TRUE(e2e::wait_sessions_empty({&team}, std::chrono::seconds(20)))
      << team.members().size() << " of our processes still run after the server closed";
  proxy.stop();

  expect_game_completed(logs, ours, theirs);
  expect_team_clean(view_of(proxy.sessions()), 'l');
  expect_players_reported_no_errors(team_logs, ours);
}

TEST(RealServerE2E, HeliosBaseAgainstGlidersOnOurServer) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  TempDir tmp("our-server");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  const fs::path logs = tmp.path / "logs", team_logs = tmp.path / "team";
  fs::create_directories(logs);
  const Ports ports = two_blocks();
  ASSERT_GT(ports.proxy, 0);
  const std::string ours = "GL" + std::to_string(getpid() % 100000), theirs = "HB" + std::to_string(getpid() % 100000);

  std::vector<std::string> server = {GLIDERS_BIN, "server", "--quiet", "--seed", "14"};
  for (const auto& o : e2e::game_options(ports.server, kHalfTime, logs)) server.push_back(o);
  e2e::Session srv(e2e::start(server, tmp.path / "server.out", true));
  ASSERT_TRUE(e2e::wait_udp_bound(ports.server, std::chrono::seconds(15))) << e2e::read_text(tmp.path / "server.out");
  e2e::UdpProxy proxy(ports.proxy, ports.server);
  ASSERT_TRUE(proxy.ok()) << proxy.error();

  // helios-base first (left side), through the proxy; ours directly.
  e2e::Session helios(e2e::start(helios_team(*view, ports.proxy, theirs), tmp.path / "helios.out", true));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  e2e::Session team(e2e::start(gliders_team(ports.server, ours, team_logs), tmp.path / "ours.out", true));

  const int st = e2e::wait_bounded(srv.pid, std::chrono::seconds(150));
  srv.pid = -1;
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "server.out");
  EXPECT_TRUE(e2e::wait_sessions_empty({&helios, &team}, std::chrono::seconds(30)))
      << helios.members().size() << " helios-base and " << team.members().size()
      << " of our processes still run after the server closed";
  proxy.stop();

  expect_game_completed(logs, theirs, ours);
  expect_team_clean(view_of(proxy.sessions()), 'l');
  expect_players_reported_no_errors(team_logs, ours);
}

namespace {

// The messages every client gets without asking: not replies to what a test sent.
const std::initializer_list<const char*> kPeriodic = {"(see_global", "(hear", "(player_type", "(server_param",
                                                      "(player_param", "(sense_body", "(see ",
                                                      "(change_player_type", "(clang", "(ok clang"};

/// A probe whose replies() leaves out the periodic messages.
class ProbeClient : public gliders::server::testing::UdpProbe {
 public:
  using UdpProbe::UdpProbe;
  std::vector<std::string> replies(int ms) { return UdpProbe::replies(ms, kPeriodic); }
};

// The replies of a server on `port` to an online coach's multi-command datagrams (a player of
// team A connected first, as the coach's init needs).
std::vector<std::vector<std::string>> online_coach_replies(int port, const std::vector<std::string>& datagrams,
                                                           int players = 1) {
  std::vector<std::unique_ptr<ProbeClient>> team;
  for (int i = 0; i < players; ++i) {
    team.push_back(std::make_unique<ProbeClient>(port));
    // With several players the first is the goalie (unum 1).
    team.back()->send(players > 1 && i == 0 ? "(init A (version 19) (goalie))" : "(init A (version 19))");
    team.back()->replies(300);
  }
  ProbeClient coach(port + 2);
  coach.send("(init A (version 19))");
  coach.replies(300);
  std::vector<std::vector<std::string>> out;
  for (const auto& d : datagrams) {
    coach.send(d);
    out.push_back(coach.replies(400));
  }
  return out;
}

// The replies to `datagrams` of an online coach on the real server and on ours (a fresh server
// each, no logs): {real, ours}.
std::vector<std::vector<std::vector<std::string>>> coach_replies_on_both(const fs::path& view, const fs::path& dir,
                                                                        const std::vector<std::string>& datagrams,
                                                                        int players) {
  std::vector<std::vector<std::vector<std::string>>> seen;
  for (bool real : {true, false}) {
    const int port = e2e::free_ports(27000 + static_cast<int>(getpid() % 500) * 6, 3, false);
    if (port <= 0) return {};
    std::vector<std::string> server = real ? std::vector<std::string>{"/bin/sh", (view / "rcssserver").string()}
                                           : std::vector<std::string>{GLIDERS_BIN, "server", "--quiet"};
    for (const auto& o : {"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
                          "server::olcoach_port=" + std::to_string(port + 2), std::string("server::game_logging=false"),
                          std::string("server::text_logging=false")})
      server.push_back(o);
    e2e::Session srv(e2e::start(server, dir / (real ? "real.out" : "ours.out"), true));
    if (!e2e::wait_udp_bound(port + 2, std::chrono::seconds(15))) return {};
    seen.push_back(online_coach_replies(port, datagrams, players));
  }
  return seen;
}

}  // namespace

// Protocol gap "the goalie type-change warning": rcssserver counts a player under a type only
// once substituted (Team::substitute, old type -1 before), so the goalie's change to type 0 is
// refused while another player was substituted to 0 and accepted once that one moved on.
// Recorded from the real server before the kick-off, compared with ours reply by reply.
TEST(RealServerE2E, GoalieTypeChangesGetTheSameRepliesOnBothServers) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  TempDir tmp("goalie-types");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  const std::vector<std::string> datagrams = {
      "(change_player_type 2 0)", "(change_player_type 1 0)", "(change_player_type 2 3)", "(change_player_type 1 0)",
      "(change_player_type 1 0)", "(change_player_type 3 3)", "(change_player_type 1 5)", "(change_player_type 1 goalie)"};
  const auto seen = coach_replies_on_both(*view, tmp.path, datagrams, 3);
  ASSERT_EQ(seen.size(), 2u) << "a server did not start";
  const std::vector<std::vector<std::string>> expected = {
      {"(ok change_player_type 2 0)"}, {"(warning max_of_that_type_on_field)"}, {"(ok change_player_type 2 3)"},
      {"(ok change_player_type 1 0)"}, {"(ok change_player_type 1 0)"},        {"(warning max_of_that_type_on_field)"},
      {"(ok change_player_type 1 5)"}, {"(error goalie_already_exists)"}};
  EXPECT_EQ(seen[0], expected) << "the real server's replies changed";
  EXPECT_EQ(seen[1], seen[0]) << "our server differs from the real one";
}

// Protocol gap: rcssserver runs only the first command of an online coach's datagram. Recorded
// from the real server here and compared with ours, datagram by datagram, byte for byte but the
// final NUL (team_names ends in a newline on both).
TEST(RealServerE2E, OnlineCoachRunsOnlyTheFirstCommandOfADatagramOnBothServers) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  TempDir tmp("coach-datagrams");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  const std::vector<std::string> datagrams = {"(team_names)(eye on)", "(eye on)(team_names)", "(eye off) (team_names)",
                                              "(team_names)"};
  const auto seen = coach_replies_on_both(*view, tmp.path, datagrams, 1);
  ASSERT_EQ(seen.size(), 2u) << "a server did not start";
  const std::vector<std::vector<std::string>> expected = {
      {"(ok team_names (team l A))\n"}, {"(ok eye on)"}, {"(ok eye off)"}, {"(ok team_names (team l A))\n"}};
  EXPECT_EQ(seen[0], expected) << "the real server's replies changed";
  EXPECT_EQ(seen[1], seen[0]) << "our server differs from the real one";
}

// Binary monitors (protocols 1 and 2): the scene of scripts/record_binary_monitor.py on the real
// server and on ours, records compared where rcssserver defines their bytes; the real server's
// also against tests/data/binary-monitor (what the unit test checks ours against).
TEST(RealServerE2E, BinaryMonitorsGetTheSameRecordsOnBothServers) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  if (std::system("python3 -c 'import socket' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is absent";
  TempDir tmp("binary-monitor");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  namespace bm = gliders::server::binary_monitor_test;
  std::vector<std::vector<bm::Record>> seen;
  for (bool real : {true, false}) {
    const int port = e2e::free_ports(27000 + static_cast<int>(getpid() % 500) * 6, 3, false);
    ASSERT_GT(port, 0);
    std::vector<std::string> server = real ? std::vector<std::string>{"/bin/sh", (*view / "rcssserver").string()}
                                           : std::vector<std::string>{GLIDERS_BIN, "server", "--quiet"};
    for (const auto& o : {"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
                          "server::olcoach_port=" + std::to_string(port + 2), std::string("server::game_logging=false"),
                          std::string("server::text_logging=false"), std::string("player::random_seed=42")})
      server.push_back(o);
    e2e::Session srv(e2e::start(server, tmp.path / (real ? "real.out" : "ours.out"), true));
    ASSERT_TRUE(e2e::wait_udp_bound(port, std::chrono::seconds(15)));
    const fs::path out = tmp.path / (real ? "real.bin" : "ours.bin");
    const pid_t rec = e2e::start({"python3", GLIDERS_SOURCE_DIR "/scripts/record_binary_monitor.py",
                                  std::to_string(port), out.string()},
                                 tmp.path / "record.out");
    const int st = e2e::wait_bounded(rec, std::chrono::seconds(30));
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "record.out");
    seen.push_back(bm::read_recording(out.string()));
  }
  const auto committed = bm::read_recording(GLIDERS_SOURCE_DIR "/tests/data/binary-monitor/rcssserver-19-scene.bin.gz");
  const std::vector<bm::Record>* others[] = {&seen[1], &committed};
  for (const std::vector<bm::Record>* other : others) {
    // Compare by (protocol, mode) in order: the number of shows in a time window may differ.
    std::map<std::pair<int, int>, std::vector<const bm::Record*>> a, b;
    for (const auto& r : seen[0]) a[std::make_pair(r.protocol, r.mode())].push_back(&r);
    for (const auto& r : *other) b[std::make_pair(r.protocol, r.mode())].push_back(&r);
    ASSERT_EQ(a.size(), b.size()) << (other == &committed ? "the recording" : "ours");
    for (const auto& [key, list] : a) {
      ASSERT_FALSE(b[key].empty()) << key.first << "/" << key.second;
      const std::size_t n = key.second == 1 ? 1 : list.size();  // shows: the first (same scene)
      ASSERT_GE(b[key].size(), n);
      for (std::size_t i = 0; i < n; ++i)
        bm::expect_same(*list[i], b[key][i]->bytes,
                        (other == &committed ? "recording " : "ours ") + std::to_string(key.first) + "/" +
                            std::to_string(key.second) + " #" + std::to_string(i));
    }
  }
}

// Team graphics: the scene of scripts/record_team_graphics.py (the coach's replies to edge
// cases, the tiles of text and JSON monitors from the start, of a monitor that joins before the
// kick-off with 55 tiles waiting (32 a step) and of one that joins after it (8 a step)) on the
// real server and on ours, and each team's tiles in both game logs: the same, byte for byte.
TEST(RealServerE2E, TeamGraphicsAreRelayedAndLoggedAlikeOnBothServers) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  if (std::system("python3 -c 'import socket' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is absent";
  TempDir tmp("team-graphics");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  std::vector<std::string> recordings, logged;
  for (bool real : {true, false}) {
    const std::string name = real ? "real" : "ours";
    const fs::path logs = tmp.path / (name + "-logs");
    fs::create_directories(logs);
    const int port = e2e::free_ports(27000 + static_cast<int>(getpid() % 500) * 6, 3, false);
    ASSERT_GT(port, 0);
    std::vector<std::string> server = real ? std::vector<std::string>{"/bin/sh", (*view / "rcssserver").string()}
                                           : std::vector<std::string>{GLIDERS_BIN, "server", "--quiet"};
    for (const auto& o : {"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
                          "server::olcoach_port=" + std::to_string(port + 2), "server::game_log_dir=" + logs.string(),
                          std::string("server::text_logging=false")})
      server.push_back(o);
    e2e::Session srv(e2e::start(server, tmp.path / (name + ".out"), true));
    ASSERT_TRUE(e2e::wait_udp_bound(port + 2, std::chrono::seconds(15)));
    const fs::path out = tmp.path / (name + ".json");
    const pid_t rec = e2e::start({"python3", GLIDERS_SOURCE_DIR "/scripts/record_team_graphics.py",
                                  std::to_string(port), out.string()},
                                 tmp.path / "record.out");
    const int st = e2e::wait_bounded(rec, std::chrono::seconds(60));
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "record.out");
    recordings.push_back(e2e::read_text(out));
    ::kill(-srv.pid, SIGINT);  // both servers close and rename their logs on SIGINT
    e2e::wait_bounded(srv.pid, std::chrono::seconds(20));
    srv.pid = -1;
    const fs::path rcg = e2e::only_file(logs, ".rcg");
    ASSERT_FALSE(rcg.empty()) << name << ": no single game log in " << logs;
    // Per team in the order accepted: how the two coaches' datagrams interleave depends on when
    // each server reads which socket.
    std::ifstream in(rcg);
    std::string left, right;
    for (std::string line; std::getline(in, line);) {
      if (line.find("\"(team_graphic_l ") != std::string::npos) left += line + '\n';
      if (line.find("\"(team_graphic_r ") != std::string::npos) right += line + '\n';
    }
    logged.push_back(left + right);
  }
  EXPECT_NE(recordings[0].find("(ok team_graphic 3 4)"), std::string::npos) << recordings[0];
  EXPECT_EQ(recordings[1], recordings[0]) << "our server differs from the real one (" << tmp.path << ")";
  EXPECT_GT(logged[0].size(), 1000u);
  EXPECT_EQ(logged[1], logged[0]) << "the tiles in our game log differ from the real server's";
}
