// Real-time games through the fault-injecting proxy (`gliders netem`), issue 17: our server in
// real time on a free port block; team LOSSY (11 players and the coach) talks to it through
// the proxy, team DIRECT directly. Every process is started, waited for (bounded) and stopped
// by PID.
//  - LossyGamesKeepTheirKicks: three 600-cycle games at once, the proxy at p = 0, 0.1 and 0.2
//    in both directions with 20 +- 10 ms of delay; at p = 0.2 LOSSY keeps >= 35% of its kicks
//    at p = 0 in one game (the >= 70% of the issue is a mean: KickRatioOverSeveralGames); no
//    client crashes or hangs, each exits within 5 s of its server's end.
//  - KickRatioOverSeveralGames (a measurement, GLIDERS_NETEM_ROUNDS=N): N rounds of p = 0 / 0.2.
//  - ALostInitReplyIsRecoveredFromWhereTheServerPutThePlayer: every init reply dropped.
//  - AStoppedAndRestartedServerEndsEveryClient: the proxy stops the server mid-game and starts
//    it again a second later: every client of both teams exits (code 3, "server went silent")
//    within its 5 s timeout, none reconnects, nothing is left running.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "e2e_support.h"
#include "paired_ratio.h"
#include "reference_support.h"
#include "gliders/log/rcg.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

using e2e::TempDir;

std::vector<std::string> server_args(int port, const fs::path& logs, int half_time, int seed = 5) {
  return {GLIDERS_BIN, "server", "--seed", std::to_string(seed), "--quiet",
          "server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
          "server::olcoach_port=" + std::to_string(port + 2), "server::auto_mode=true",
          "server::kick_off_wait=20", "server::connect_wait=300",
          "server::half_time=" + std::to_string(half_time), "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false",
          "server::game_log_dir=" + logs.string(), "server::text_log_dir=" + logs.string(),
          "server::game_log_dated=false", "server::text_log_dated=false", "server::text_logging=false"};
}

/// Seconds a game of `half_time` (s of 100 ms cycles per half) may take: 150 for the tests' 30.
int game_limit_s(int half_time) { return std::max(150, 5 * half_time); }

std::vector<std::string> netem_args(int listen, int server_port, double loss, const fs::path& dir, int seed = 11,
                                    int half_time = 30) {
  return {GLIDERS_BIN, "netem", "--listen", std::to_string(listen), "--server-port", std::to_string(server_port),
          "--loss", std::to_string(loss), "--delay", "20", "--jitter", "10", "--seed", std::to_string(seed),
          "--spare-first", "3", "--duration", std::to_string(game_limit_s(half_time)), "--stats", (dir / "netem.json").string()};
}

/// Words of the environment variable `name`, split at spaces (none when unset).
std::vector<std::string> env_words(const char* name) {
  std::vector<std::string> out;
  const char* v = std::getenv(name);
  if (!v) return out;
  std::string w;
  for (const char* c = v;; ++c) {
    if (*c == ' ' || *c == 0) {
      if (!w.empty()) out.push_back(w);
      w.clear();
      if (*c == 0) break;
    } else {
      w.push_back(*c);
    }
  }
  return out;
}

/// A client process and when it ended.
struct Client {
  std::string label;
  pid_t pid = -1;
  int status = -1;
  double ended_s = -1;  ///< seconds since the test's clock start
};

/// One team: the goalie first (so it gets number 1), the field players, then the coach. `extra`:
/// more options for every player (measurements: e.g. GLIDERS_NETEM_LOSSY_ARGS="--rt-repeat 0").
void start_team(std::vector<Client>& out, const std::string& team, int port, const fs::path& log,
                const std::vector<std::string>& extra = {}) {
  const std::string p = std::to_string(port);
  const auto player = [&](bool goalie) {
    std::vector<std::string> argv = {GLIDERS_BIN, "player", "--team", team, "--port", p, "--policy", "gliders"};
    if (goalie) argv.emplace_back("--goalie");
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  out.push_back({team + " goalie", e2e::start(player(true), log)});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (int i = 2; i <= 11; ++i) {
    out.push_back({team + " player " + std::to_string(i), e2e::start(player(false), log)});
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  out.push_back({team + " coach", e2e::start({GLIDERS_BIN, "coach", "--team", team, "--port", std::to_string(port + 2)}, log)});
}

/// Reaps every client that has ended, noting when.
bool reap_clients(std::vector<Client>& clients, Clock::time_point t0) {
  bool all = true;
  for (Client& c : clients) {
    if (c.pid < 0) continue;
    int st = 0;
    if (::waitpid(c.pid, &st, WNOHANG) == c.pid) {
      c.status = st;
      c.ended_s = std::chrono::duration<double>(Clock::now() - t0).count();
      c.pid = -1;
    } else {
      all = false;
    }
  }
  return all;
}

// GLIDERS_HELIOS_START names another copy (e.g. one whose library links are real links).
const fs::path kHeliosStart = std::getenv("GLIDERS_HELIOS_START") ? fs::path(std::getenv("GLIDERS_HELIOS_START"))
                                                                  : fs::path(GLIDERS_REFERENCE) / "helios-base" / "start.sh";

/// Live processes of session `sid` (helios-base's start.sh backgrounds its players).
int session_size(pid_t sid) {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = e2e::read_text(e.path() / "stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0, pgrp = 0, session = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %d %d %d", &state, &ppid, &pgrp, &session) == 4 && session == sid &&
        state != 'Z')
      ++n;
  }
  return n;
}

/// One real-time game with LOSSY behind the proxy at loss p (helios-base as LOSSY with `helios`).
struct Game {
  double loss = 0;
  bool helios = false;
  int server_seed = 5, netem_seed = 11;
  pid_t helios_sid = -1;
  double helios_gone_s = -1;  ///< when helios-base's last process ended
  TempDir tmp;
  int server_port = 0, proxy_port = 0;
  pid_t server = -1, netem = -1;
  int server_status = -1;
  double server_end_s = -1;
  std::vector<Client> clients;

  Game(double p, int ports_from, bool with_helios = false, int round = 0)
      : loss(p), helios(with_helios), server_seed(5 + 10 * round), netem_seed(11 + 10 * round),
        tmp("netem-game" + std::to_string(static_cast<int>(p * 100)) + (with_helios ? "h" : "") + "-" +
            std::to_string(round)) {
    server_port = e2e::free_ports(ports_from, 3, false);
    proxy_port = e2e::free_ports(server_port + 3, 3, false);
  }
  ~Game() {
    for (Client& c : clients)
      if (c.pid > 0) e2e::stop(c.pid);
    if (server > 0) e2e::stop(server);
    if (netem > 0) e2e::stop(netem);
    if (helios_sid > 0) {
      ::kill(-helios_sid, SIGKILL);
      ::waitpid(helios_sid, nullptr, WNOHANG);
    }
  }
  void start(int half_time) {
    fs::create_directories(tmp.path / "logs");
    server = e2e::start(server_args(server_port, tmp.path / "logs", half_time, server_seed), tmp.path / "server.out");
    netem = e2e::start(netem_args(proxy_port, server_port, loss, tmp.path, netem_seed, half_time), tmp.path / "netem.out");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    if (helios)
      helios_sid = e2e::start({"/bin/sh", kHeliosStart.string(), "-h", "127.0.0.1", "-p", std::to_string(proxy_port), "-t",
                               "LOSSY", "-P", std::to_string(proxy_port + 2)},
                              tmp.path / "lossy.out", true);
    else
      start_team(clients, "LOSSY", proxy_port, tmp.path / "lossy.out", env_words("GLIDERS_NETEM_LOSSY_ARGS"));
    std::this_thread::sleep_for(std::chrono::milliseconds(helios ? 2500 : 0));
    start_team(clients, "DIRECT", server_port, tmp.path / "direct.out");
  }
  /// Kicks per team from the counters of the last show.
  std::pair<int, int> kicks() const {
    for (const auto& e : fs::directory_iterator(tmp.path / "logs")) {
      if (e.path().extension() != ".rcg") continue;
      auto g = gliders::log::read_rcg(e.path().string());
      if (!g || g->frames.empty()) continue;
      int l = 0, r = 0;
      for (const auto& pl : g->frames.back().players) (pl.side == 'l' ? l : r) += pl.counters.kick;
      return {l, r};
    }
    return {-1, -1};
  }
};


/// Games at once, one per (loss, round), waited for (bounded); clients reaped as they end. A
/// round's seeds (server and proxy) differ from another round's.
std::vector<std::unique_ptr<Game>> play_games(bool helios, Clock::time_point t0,
                                              const std::vector<std::pair<double, int>>& conditions, int half_time = 30) {
  const int base = (helios ? 29000 : 26000) + static_cast<int>(getpid() % 200) * 4;
  std::vector<std::unique_ptr<Game>> games;
  for (const auto& [p, round] : conditions) {
    games.push_back(std::make_unique<Game>(p, base + static_cast<int>(games.size()) * 1000, helios, round));
    EXPECT_GT(games.back()->server_port, 0);
    EXPECT_GT(games.back()->proxy_port, 0);
  }
  for (auto& g : games) g->start(half_time);
  // 600 cycles of 100 ms each, plus the connection and kick-off waits: well within 150 s.
  const auto limit = t0 + std::chrono::seconds(game_limit_s(half_time));
  for (;;) {
    bool running = false;
    for (auto& g : games) {
      // Clients are reaped (their end time taken) also after their own server has ended.
      reap_clients(g->clients, t0);
      if (g->server < 0) continue;
      int st = 0;
      if (::waitpid(g->server, &st, WNOHANG) == g->server) {
        g->server = -1;
        g->server_status = st;
        g->server_end_s = std::chrono::duration<double>(Clock::now() - t0).count();
      } else {
        running = true;
      }
    }
    if (!running || Clock::now() > limit) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Every client within 5 s of its server's end (then 2 s of grace before the verdict).
  const auto grace = Clock::now() + std::chrono::seconds(7);
  for (bool all = false; !all && Clock::now() < grace; std::this_thread::sleep_for(std::chrono::milliseconds(20))) {
    all = true;
    for (auto& g : games) {
      all = reap_clients(g->clients, t0) && all;
      if (g->helios_sid > 0 && g->helios_gone_s < 0) {
        int st = 0;
        ::waitpid(g->helios_sid, &st, WNOHANG);
        if (session_size(g->helios_sid) == 0) g->helios_gone_s = std::chrono::duration<double>(Clock::now() - t0).count();
        else all = false;
      }
    }
  }
  for (auto& g : games) {
    if (g->netem <= 0) continue;
    kill(g->netem, SIGTERM);
    e2e::wait_bounded(g->netem, std::chrono::seconds(10));
    g->netem = -1;
  }
  return games;
}
}  // namespace

TEST(NetemGames, LossyGamesKeepTheirKicks) {
  const auto t0 = Clock::now();
  auto games = play_games(false, t0, {{0.0, 0}, {0.1, 0}, {0.2, 0}});
  std::vector<std::pair<int, int>> kicks;
  for (auto& g : games) {
    SCOPED_TRACE("p = " + std::to_string(g->loss));
    ASSERT_TRUE(g->server_end_s > 0) << "the server did not end in time\n" << e2e::read_text(g->tmp.path / "server.out");
    EXPECT_TRUE(WIFEXITED(g->server_status) && WEXITSTATUS(g->server_status) == 0) << e2e::read_text(g->tmp.path / "server.out");
    for (const Client& c : g->clients) {
      ASSERT_GE(c.ended_s, 0) << c.label << " still running 7 s after the server ended\n"
                              << e2e::read_text(g->tmp.path / "lossy.out");
      EXPECT_LE(c.ended_s - g->server_end_s, 5.0) << c.label;
      EXPECT_TRUE(WIFEXITED(c.status)) << c.label << " was killed by signal " << WTERMSIG(c.status);
      EXPECT_EQ(WEXITSTATUS(c.status), 0) << c.label << "\n" << e2e::read_text(g->tmp.path / "lossy.out");
    }
    kicks.push_back(g->kicks());
    std::printf("netem game p=%.1f: LOSSY kicks %d, DIRECT kicks %d, proxy %s", g->loss, kicks.back().first,
                kicks.back().second, e2e::read_text(g->tmp.path / "netem.json").c_str());
  }
  ASSERT_EQ(kicks.size(), 3u);
  ASSERT_GT(kicks[0].first, 0);
  // Issue #17 asks for >= 70% on average: over 16 rounds (KickRatioOverSeveralGames,
  // docs/benchmarks.md) the ratio of the mean kicks is 75%, but one round's ratio spreads from
  // 52% to 166% (sd 36%; 40% in an earlier run), so one game cannot show 70%. The guard sits
  // below every measured round and above what a collapse gives: our team before the fault
  // handling 30%, helios-base under the same harness 7-15% in most rounds.
  EXPECT_GE(kicks[2].first, 0.35 * kicks[0].first) << "LOSSY kicks at p = 0.2 against p = 0";
  EXPECT_GT(kicks[1].first, 0);
}

// A measurement for docs/benchmarks.md, not part of CI: helios-base as LOSSY under the same
// harness (GLIDERS_NETEM_REFERENCE=1; skipped where ../shared/reference is absent).
TEST(NetemGames, HeliosBaseUnderTheSameHarness) {
  if (!fs::exists(kHeliosStart)) GTEST_SKIP() << "no reference helios-base at " << kHeliosStart;
  const char* on = std::getenv("GLIDERS_NETEM_REFERENCE");
  if (!on || std::string(on) != "1") GTEST_SKIP() << "a measurement: set GLIDERS_NETEM_REFERENCE=1 to run it";
  const auto t0 = Clock::now();
  auto games = play_games(true, t0, {{0.0, 0}, {0.1, 0}, {0.2, 0}});
  for (auto& g : games) {
    ASSERT_TRUE(g->server_end_s > 0) << "the server did not end in time\n" << e2e::read_text(g->tmp.path / "server.out");
    const auto k = g->kicks();
    EXPECT_GT(g->server_port, 0);
    EXPECT_GE(k.first, 0);
    EXPECT_NE(e2e::read_text(g->tmp.path / "netem.json").find("\"clients\":12"), std::string::npos)
        << "helios-base did not connect through the proxy\n" << e2e::read_text(g->tmp.path / "lossy.out");
    std::printf("helios-base netem game p=%.1f: LOSSY kicks %d, DIRECT kicks %d, helios-base gone %.1f s after the "
                "server (-1: not within 7 s), proxy %s",
                g->loss, k.first, k.second, g->helios_gone_s < 0 ? -1.0 : g->helios_gone_s - g->server_end_s,
                e2e::read_text(g->tmp.path / "netem.json").c_str());
  }
}

// A measurement for docs/benchmarks.md, not part of CI (GLIDERS_NETEM_ROUNDS=N): N rounds, each
// a game at p = 0 and one at p = 0.2 (20 +- 10 ms), every round with its own server and proxy
// seeds; GLIDERS_NETEM_AT_ONCE games run at once (default 2: one round; a round's two games are
// in the same batch, under the same machine load); GLIDERS_NETEM_HALF_TIME=S plays halves of S
// seconds (default 30: the 600 cycles of the tests; longer games spread less);
// GLIDERS_NETEM_LOSSY_ARGS adds options to LOSSY's players (e.g. "--rt-repeat 0");
// GLIDERS_NETEM_HELIOS=1 puts helios-base in LOSSY's place. Prints each game, the pooled ratio of
// the kicks at 0.2 to those at 0 with its bootstrap and delta-method 95% intervals, and the mean
// of the per-round ratios (paired_ratio.h).
TEST(NetemGames, KickRatioOverSeveralGames) {
  const char* rounds_env = std::getenv("GLIDERS_NETEM_ROUNDS");
  if (!rounds_env) GTEST_SKIP() << "a measurement: set GLIDERS_NETEM_ROUNDS=N to run it";
  const int rounds = std::max(1, std::atoi(rounds_env));
  const int at_once = std::getenv("GLIDERS_NETEM_AT_ONCE") ? std::max(1, std::atoi(std::getenv("GLIDERS_NETEM_AT_ONCE"))) : 2;
  const int half_time = std::getenv("GLIDERS_NETEM_HALF_TIME") ? std::clamp(std::atoi(std::getenv("GLIDERS_NETEM_HALF_TIME")), 5, 300) : 30;
  const bool helios = std::getenv("GLIDERS_NETEM_HELIOS") && std::string(std::getenv("GLIDERS_NETEM_HELIOS")) == "1";
  if (helios && !fs::exists(kHeliosStart)) GTEST_SKIP() << "no reference helios-base at " << kHeliosStart;
  // GLIDERS_NETEM_FIRST_ROUND=F: rounds F..F+N-1 (their seeds), to add rounds to a measurement.
  const int first = std::getenv("GLIDERS_NETEM_FIRST_ROUND") ? std::max(0, std::atoi(std::getenv("GLIDERS_NETEM_FIRST_ROUND"))) : 0;
  std::vector<std::pair<double, int>> all;
  for (int r = first; r < first + rounds; ++r)
    for (double p : {0.0, 0.2}) all.emplace_back(p, r);
  std::vector<double> k0(static_cast<std::size_t>(rounds), -1), k2(static_cast<std::size_t>(rounds), -1);
  const auto loadavg = [] {
    const std::string l = e2e::read_text("/proc/loadavg");
    return l.substr(0, l.find(' '));
  };
  std::printf("netem measurement: %d rounds from %d, half_time %d, %d games at once, load %s\n", rounds, first, half_time,
              at_once, loadavg().c_str());
  for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(at_once)) {
    const std::vector<std::pair<double, int>> batch(all.begin() + static_cast<std::ptrdiff_t>(i),
                                                    all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), i + at_once)));
    const auto t0 = Clock::now();
    const std::string load_before = loadavg();
    auto games = play_games(helios, t0, batch, half_time);
    for (std::size_t j = 0; j < games.size(); ++j) {
      const auto& g = *games[j];
      ASSERT_TRUE(g.server_end_s > 0) << "the server did not end in time\n" << e2e::read_text(g.tmp.path / "server.out");
      std::string bad;
      for (const Client& c : g.clients) {
        if (c.ended_s < 0) bad += c.label + " (still running); ";
        else if (c.ended_s - g.server_end_s > 5.0) bad += c.label + " (ended " + std::to_string(c.ended_s - g.server_end_s) + " s after the server); ";
        else if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) bad += c.label + " (status " + std::to_string(c.status) + "); ";
      }
      EXPECT_EQ(bad, "") << "p = " << g.loss << "\n" << e2e::read_text(g.tmp.path / "lossy.out");
      const auto k = g.kicks();
      (batch[j].first == 0.0 ? k0 : k2)[static_cast<std::size_t>(batch[j].second - first)] = k.first;
      std::printf("netem round %d (server seed %d, proxy seed %d) p=%.1f: LOSSY kicks %d, DIRECT kicks %d (load %s..%s)\n",
                  batch[j].second, g.server_seed, g.netem_seed, g.loss, k.first, k.second, load_before.c_str(),
                  loadavg().c_str());
      std::fflush(stdout);
    }
  }
  for (int r = 0; r < rounds; ++r) {
    ASSERT_GT(k0[static_cast<std::size_t>(r)], 0) << "round " << r;
    ASSERT_GE(k2[static_cast<std::size_t>(r)], 0) << "round " << r;
  }
  const auto st = netem_stats::paired_ratio(k0, k2);
  double s0 = 0, s2 = 0;
  for (int r = 0; r < rounds; ++r) {
    s0 += k0[static_cast<std::size_t>(r)];
    s2 += k2[static_cast<std::size_t>(r)];
  }
  std::printf("netem %s over %d rounds (half_time %d): mean kicks p=0 %.1f, p=0.2 %.1f; pooled ratio %.0f%% (bootstrap 95%% "
              "%.0f-%.0f%%, delta method %.0f-%.0f%%); mean of the per-round ratios %.0f%% (bootstrap 95%% %.0f-%.0f%%) sd "
              "%.0f%% min %.0f%% max %.0f%%\n",
              helios ? "helios-base" : "gliders", rounds, half_time, s0 / rounds, s2 / rounds, 100 * st.pooled,
              100 * st.pooled_lo, 100 * st.pooled_hi, 100 * st.delta_lo, 100 * st.delta_hi, 100 * st.mean_ratio,
              100 * st.mean_ratio_lo, 100 * st.mean_ratio_hi, 100 * st.sd_ratio, 100 * st.min_ratio, 100 * st.max_ratio);
}

TEST(NetemGames, AStoppedAndRestartedServerEndsEveryClient) {
  TempDir tmp("netem-stop");
  const int base = 27000 + static_cast<int>(getpid() % 200) * 20;
  const int server_port = e2e::free_ports(base, 3, false);
  const int proxy_port = e2e::free_ports(server_port + 3, 3, false);
  ASSERT_GT(server_port, 0);
  ASSERT_GT(proxy_port, 0);
  fs::create_directories(tmp.path / "logs");
  // The proxy runs the server: it stops it after 12 s (mid-game) and starts it again 1 s later.
  std::vector<std::string> netem = netem_args(proxy_port, server_port, 0.1, tmp.path);
  for (const char* a : {"--stop-server-at", "12", "--restart-server-after", "1", "--server-out"}) netem.emplace_back(a);
  netem.push_back((tmp.path / "server.out").string());
  netem.emplace_back("--");
  for (const auto& a : server_args(server_port, tmp.path / "logs", 30)) netem.push_back(a);
  const auto t0 = Clock::now();
  pid_t harness = e2e::start(netem, tmp.path / "netem.out", true);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<Client> clients;
  start_team(clients, "LOSSY", proxy_port, tmp.path / "clients.out");
  start_team(clients, "DIRECT", server_port, tmp.path / "clients.out");
  // Stopped at 12 s; 5 s of silence later every client must be gone (bound: 12 + 5 + 3).
  const auto limit = t0 + std::chrono::seconds(20);
  while (!reap_clients(clients, t0) && Clock::now() < limit) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string out = e2e::read_text(tmp.path / "clients.out");
  for (Client& c : clients) {
    EXPECT_GE(c.ended_s, 0) << c.label << " did not exit\n" << out;
    if (c.ended_s < 0) {
      e2e::stop(c.pid);
      continue;
    }
    EXPECT_GE(c.ended_s, 12.0) << c.label << " ended before the server stopped\n" << out;
    EXPECT_TRUE(WIFEXITED(c.status)) << c.label << " was killed by signal " << WTERMSIG(c.status);
    EXPECT_EQ(WEXITSTATUS(c.status), 3) << c.label << "\n" << out;
  }
  EXPECT_NE(out.find("has been silent for 5 s (stopped or restarted); exiting"), std::string::npos) << out;
  // The server was started again (and nobody reconnected to it: every client exited above).
  EXPECT_NE(e2e::read_text(tmp.path / "netem.out").find("restarted the server"), std::string::npos)
      << e2e::read_text(tmp.path / "netem.out");
  kill(harness, SIGTERM);
  e2e::wait_bounded(harness, std::chrono::seconds(10));
  EXPECT_TRUE(e2e::processes_with(tmp.path.string()).empty()) << "processes of the test still running";
}

// Issue 17: an init reply that never comes. The proxy drops the first datagram that the server
// sends each client (its init reply); the server has the player already, so a second init from
// the same address would be refused. Each player reads its side and number from where the
// server put it, plays, and no second slot is taken: the left team has 3 players, the right 2,
// each of them moved from its initial place (its moves were executed).
namespace {
/// Five players (3 LEFTY, 2 RIGHTY) through a proxy that drops every client's first datagram
/// from the server (its init reply), against the server that `server_cmd` starts on
/// `server_port`: each reads its side and number from where the server put it, plays, and no
/// second slot is taken: the left team has 3 players, the right 2, each moved from its
/// initial place (its moves were executed).
void play_with_lost_init_replies(const TempDir& tmp, const std::vector<std::string>& server_cmd, int server_port,
                                 int proxy_port) {
  e2e::Session server(e2e::start(server_cmd, tmp.path / "server.out", true));
  ASSERT_TRUE(e2e::wait_udp_bound(server_port, std::chrono::seconds(15))) << e2e::read_text(tmp.path / "server.out");
  std::vector<std::string> netem = {GLIDERS_BIN, "netem", "--listen", std::to_string(proxy_port), "--server-port",
                                    std::to_string(server_port), "--drop-first-down", "1", "--duration", "60",
                                    "--stats", (tmp.path / "netem.json").string()};
  pid_t proxy = e2e::start(netem, tmp.path / "netem.out");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto t0 = Clock::now();
  std::vector<Client> clients;
  const std::string p = std::to_string(proxy_port);
  for (const auto& [team, n] : {std::pair<std::string, int>{"LEFTY", 3}, {"RIGHTY", 2}}) {
    for (int i = 0; i < n; ++i) {
      std::vector<std::string> argv = {GLIDERS_BIN, "player", "--team", team, "--port", p, "--policy", "gliders"};
      if (i == 0) argv.emplace_back("--goalie");
      clients.push_back({team + " " + std::to_string(i), e2e::start(argv, tmp.path / "clients.out")});
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  const int st = e2e::wait_bounded(server.pid, std::chrono::seconds(40));
  server.pid = -1;
  const auto limit = Clock::now() + std::chrono::seconds(7);
  while (!reap_clients(clients, t0) && Clock::now() < limit) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(proxy, SIGTERM);
  e2e::wait_bounded(proxy, std::chrono::seconds(10));
  const std::string out = e2e::read_text(tmp.path / "clients.out");
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "server.out");
  for (Client& c : clients) {
    EXPECT_GE(c.ended_s, 0) << c.label << " did not exit\n" << out;
    if (c.ended_s < 0) {
      e2e::stop(c.pid);
      continue;
    }
    EXPECT_TRUE(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0) << c.label << "\n" << out;
  }
  int recovered = 0;
  for (std::size_t at = out.find("the reply to our init was lost; played as"); at != std::string::npos;
       at = out.find("the reply to our init was lost; played as", at + 1))
    ++recovered;
  EXPECT_EQ(recovered, 5) << out;
  EXPECT_NE(e2e::read_text(tmp.path / "netem.json").find("\"dropped\":5"), std::string::npos)
      << e2e::read_text(tmp.path / "netem.json");
  std::optional<gliders::log::Game> game;
  for (const auto& e : fs::directory_iterator(tmp.path / "logs"))
    if (e.path().extension() == ".rcg") game = gliders::log::read_rcg(e.path().string()).value();
  ASSERT_TRUE(game && !game->frames.empty());
  int left = 0, right = 0;
  for (const auto& pl : game->frames.back().players) {
    if (pl.state == 0) continue;
    (pl.side == 'l' ? left : right) += 1;
    const double home_x = -3.0 * pl.unum * (pl.side == 'l' ? 1.0 : -1.0);
    EXPECT_GT(std::hypot(pl.x - home_x, pl.y + 37.0), 3.0) << pl.side << pl.unum << " never left its initial place";
  }
  EXPECT_EQ(left, 3);
  EXPECT_EQ(right, 2);
}

/// Two free port blocks of 3: the server's and the proxy's.
std::pair<int, int> two_blocks(int from) {
  const int server_port = e2e::free_ports(from + static_cast<int>(getpid() % 200) * 20, 3, false);
  return {server_port, server_port > 0 ? e2e::free_ports(server_port + 3, 3, false) : -1};
}
}  // namespace

// Issue 17: an init reply that never comes, on our server.
TEST(NetemGames, ALostInitReplyIsRecoveredFromWhereTheServerPutThePlayer) {
  TempDir tmp("netem-init");
  const auto [server_port, proxy_port] = two_blocks(28000);
  ASSERT_GT(proxy_port, 0);
  fs::create_directories(tmp.path / "logs");
  std::vector<std::string> srv = server_args(server_port, tmp.path / "logs", 3);
  srv.emplace_back("server::connect_wait=40");  // 4 s: the game starts without the other 17
  play_with_lost_init_replies(tmp, srv, server_port, proxy_port);
}

// The same on the real rcssserver 19 (skipped where ../shared/reference is absent): it places
// a new player as ours does, and refuses a second init from a known address.
TEST(NetemGames, ALostInitReplyIsRecoveredOnTheRealServer) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  TempDir tmp("netem-init-real");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  const auto [server_port, proxy_port] = two_blocks(33000);
  ASSERT_GT(proxy_port, 0);
  fs::create_directories(tmp.path / "logs");
  const std::string logs = (tmp.path / "logs").string();
  play_with_lost_init_replies(tmp,
                              {"/bin/sh", (*view / "rcssserver").string(), "server::port=" + std::to_string(server_port),
                               "server::coach_port=" + std::to_string(server_port + 1),
                               "server::olcoach_port=" + std::to_string(server_port + 2), "server::auto_mode=true",
                               "server::connect_wait=40", "server::kick_off_wait=20", "server::half_time=3",
                               "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false",
                               "server::game_log_dir=" + logs, "server::text_log_dir=" + logs,
                               "server::game_log_dated=false", "server::text_log_dated=false",
                               "server::text_logging=false"},
                              server_port, proxy_port);
}
