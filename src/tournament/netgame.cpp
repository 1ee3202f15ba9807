#include "gliders/tournament/netgame.h"

#include <fmt/core.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "gliders/tournament/process.h"

namespace gliders::tournament {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool is_team_dir(const std::string& spec) {
  std::error_code ec;
  return !spec.empty() && fs::is_directory(spec, ec) && fs::is_regular_file(fs::path(spec) / "start.sh", ec);
}

std::string team_play_name(const std::string& spec) {
  std::string base = spec;
  if (is_team_dir(spec)) {
    fs::path p = fs::weakly_canonical(fs::path(spec));
    if (p.filename().empty()) p = p.parent_path();
    base = p.filename().string();
  }
  std::string out;
  for (char c : base)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') out += c;
  if (out.size() > 15) out.resize(15);
  return out.empty() ? "team" : out;
}

namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// "NAME_3" or "NAME_2_4": the name and the trailing numbers (at most two).
struct SidePart {
  std::string name;
  std::vector<int> numbers;
};
std::optional<SidePart> split_side(const std::string& part) {
  SidePart s;
  std::string rest = part;
  while (s.numbers.size() < 2) {
    const auto us = rest.rfind('_');
    if (us == std::string::npos || !all_digits(rest.substr(us + 1)) || rest.size() - us - 1 > 6) break;
    s.numbers.push_back(std::stoi(rest.substr(us + 1)));
    rest = rest.substr(0, us);
  }
  std::reverse(s.numbers.begin(), s.numbers.end());
  if (s.numbers.empty() || rest.empty()) return std::nullopt;
  s.name = rest;
  return s;
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string last_nonempty_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A team's (init) name as the server reports it may carry the coach name: "NAME" or "NAME_COACH".
bool name_matches(const std::string& reported, const std::string& expected) {
  return reported == expected || reported.rfind(expected + "_", 0) == 0;
}

std::vector<std::string> server_argv(const NetGameConfig& cfg, int port) {
  std::vector<std::string> opts = {
      fmt::format("server::port={}", port),
      fmt::format("server::coach_port={}", port + 1),
      fmt::format("server::olcoach_port={}", port + 2),
      "server::synch_mode=true",
      "server::auto_mode=true",
      "server::game_logging=true",
      "server::text_logging=true",
      "server::game_log_dated=false",
      "server::text_log_dated=false",
      "server::game_log_fixed=false",
      "server::text_log_fixed=false",
      "server::game_log_dir=" + cfg.out,
      "server::text_log_dir=" + cfg.out,
  };
  for (const auto& o : cfg.options) opts.push_back(o);
  std::vector<std::string> argv;
  if (cfg.server_cmd.empty()) {
    argv = {cfg.exe, "server", "--quiet", "--seed", std::to_string(cfg.seed)};
  } else {
    // The user's command line goes through the shell (it may hold its own arguments); ours are
    // appended verbatim as "$@".
    argv = {"/bin/sh", "-c", "exec " + cfg.server_cmd + " \"$@\"", "gliders-server"};
  }
  argv.insert(argv.end(), opts.begin(), opts.end());
  return argv;
}

// A built-in team as team/start.sh starts it: the goalie first (it must get unum 1), then ten
// players, then the online coach on the online-coach port.
std::string builtin_team_script(const std::string& exe, const std::string& policy, const std::string& name, int port) {
  const std::string common = fmt::format("{} player --team {} --host 127.0.0.1 --port {} --policy {}", shell_quote(exe),
                                         shell_quote(name), port, shell_quote(policy));
  return fmt::format(
      "{0} --goalie &\nsleep 1\ni=2\nwhile [ $i -le 11 ]; do\n  {0} &\n  sleep 0.1\n  i=$((i + 1))\ndone\n"
      "sleep 0.5\n{1} coach --team {2} --host 127.0.0.1 --port {3} &\n",
      common, shell_quote(exe), shell_quote(name), port + 2);
}

Result<pid_t> start_team(const NetGameConfig& cfg, const std::string& spec, const std::string& name, int port,
                         const std::string& side) {
  SpawnOptions o;
  o.stdout_path = (fs::path(cfg.out) / (side + ".out")).string();
  o.stderr_path = (fs::path(cfg.out) / (side + ".err")).string();
  o.death_signal = SIGTERM;
  // A start.sh that looks for the gliders binary (team/start.sh does) finds this one.
  if (!std::getenv("GLIDERS_BIN")) o.env["GLIDERS_BIN"] = cfg.exe;
  // team/start.sh keeps its PID file in GLIDERS_RUN_DIR: the game's own directory, not /tmp (the
  // runner kills the team by session and never runs kill.sh).
  if (!std::getenv("GLIDERS_RUN_DIR")) o.env["GLIDERS_RUN_DIR"] = cfg.out;
  std::vector<std::string> argv;
  if (is_team_dir(spec)) {
    o.cwd = fs::absolute(spec).string();
    const fs::path start = fs::path(o.cwd) / "start.sh";
    const bool executable = access(start.c_str(), X_OK) == 0;
    argv = executable ? std::vector<std::string>{"./start.sh"} : std::vector<std::string>{"/bin/sh", "start.sh"};
    for (const auto& a : {std::string("-h"), std::string("127.0.0.1"), std::string("-p"), std::to_string(port),
                          std::string("-t"), name})
      argv.push_back(a);
  } else {
    argv = {"/bin/sh", "-c", builtin_team_script(cfg.exe, spec, name, port)};
  }
  return spawn_process(argv, o);
}

struct Sessions {
  pid_t server = 0, left = 0, right = 0;
  ~Sessions() {
    // Teams first: a synch server without its teams would only wait for them.
    kill_session(right);
    kill_session(left);
    kill_session(server);
  }
};

std::optional<RcgScore> score_from_logs(const fs::path& dir, std::string& rcg, std::string& rcl) {
  std::optional<RcgScore> score;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const bool is_rcg = n.ends_with(".rcg") || n.ends_with(".rcg.gz");
    const bool is_rcl = n.ends_with(".rcl") || n.ends_with(".rcl.gz");
    if (!is_rcg && !is_rcl) continue;
    auto s = parse_rcg_name(n);
    if (!s) continue;
    (is_rcg ? rcg : rcl) = e.path().string();
    if (is_rcg || !score) score = s;
  }
  return score;
}

// Our server's first stdout line: "LEFT SL - SR RIGHT".
std::optional<RcgScore> score_from_output(const std::string& out) {
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);
  std::istringstream words(line);
  RcgScore s;
  std::string dash;
  if (!(words >> s.left >> s.score_l >> dash >> s.score_r >> s.right) || dash != "-") return std::nullopt;
  return s;
}

}  // namespace

std::optional<RcgScore> parse_rcg_name(const std::string& path) {
  std::string n = fs::path(path).filename().string();
  for (const char* ext : {".gz", ".rcg", ".rcl"})
    if (n.ends_with(ext)) n.resize(n.size() - std::strlen(ext));
  const auto vs = n.find("-vs-");
  if (vs == std::string::npos) return std::nullopt;
  std::string left = n.substr(0, vs);
  const std::string right = n.substr(vs + 4);
  // rcssserver's default date prefix is "%Y%m%d%H%M%S-" (log_date_format): digits and a dash.
  const auto dash = left.find('-');
  if (dash != std::string::npos && all_digits(left.substr(0, dash))) left = left.substr(dash + 1);
  auto l = split_side(left);
  auto r = split_side(right);
  if (!l || !r) return std::nullopt;
  RcgScore s;
  // Penalties are written only after a draw, by both sides: "L_2_4-vs-R_2_3". Otherwise a second
  // trailing number belongs to the team name ("team_7_3").
  const bool penalties = l->numbers.size() == 2 && r->numbers.size() == 2 && l->numbers[0] == r->numbers[0];
  auto take = [penalties](SidePart& p, std::string& name, int& score, std::optional<int>& pen) {
    if (penalties) {
      score = p.numbers[0];
      pen = p.numbers[1];
      name = p.name;
    } else {
      score = p.numbers.back();
      name = p.numbers.size() == 2 ? fmt::format("{}_{}", p.name, p.numbers[0]) : p.name;
    }
  };
  take(*l, s.left, s.score_l, s.penalties_l);
  take(*r, s.right, s.score_r, s.penalties_r);
  return s;
}

Result<NetGameResult> play_net_game(const NetGameConfig& cfg, const std::atomic<bool>* stop) {
  if (cfg.left_name == cfg.right_name) return fail("play-game", 0, "both teams play under the name " + cfg.left_name);
  const fs::path dir = fs::absolute(cfg.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(cfg.out, 0, "cannot create: " + ec.message());
  NetGameConfig c = cfg;
  c.out = dir.string();
  auto stopped = [stop] { return stop && stop->load(); };

  Sessions s;
  int port = 0;
  // Parallel games probe port blocks; another process may take a block between the probe and
  // the server's bind, so a server that cannot bind is retried on the next block.
  for (int attempt = 0, candidate = c.port; attempt < 5 && port == 0; ++attempt, candidate += 3) {
    while (candidate + 2 <= 65535 && !udp_ports_free(candidate, 3)) candidate += 3;
    if (candidate + 2 > 65535) return fail("play-game", 0, fmt::format("no free UDP port block from {}", c.port));
    SpawnOptions o;
    o.stdout_path = (dir / "server.out").string();
    o.stderr_path = (dir / "server.err").string();
    o.death_signal = SIGTERM;
    auto pid = spawn_process(server_argv(c, candidate), o);
    if (!pid) return tl::unexpected(pid.error());
    s.server = *pid;
    const auto t0 = Clock::now();
    int st = 0;
    bool exited = false;
    while (udp_ports_free(candidate, 1)) {
      if (reap(s.server, st)) {
        exited = true;
        break;
      }
      if (stopped()) return fail("play-game", 0, "stopped");
      if (since(t0) > c.server_ready_wait_s) {
        return fail("server", 0, fmt::format("did not open UDP port {} within {:.0f} s", candidate, c.server_ready_wait_s));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!exited) {
      port = candidate;
      break;
    }
    s.server = 0;
    const std::string err = last_nonempty_line(file_text(dir / "server.err"));
    const bool bind_problem = err.find("in use") != std::string::npos || err.find("bind") != std::string::npos;
    if (!bind_problem || attempt == 4)
      return fail("server", 0,
                  fmt::format("exited at start ({}): {}",
                              WIFEXITED(st) ? "status " + std::to_string(WEXITSTATUS(st)) : "signal " + std::to_string(WTERMSIG(st)),
                              err));
  }

  // Sides follow the connection order: the left team starts first and gets time to connect.
  auto launch = [&](const std::string& spec, const std::string& name, const std::string& side,
                    pid_t& sid) -> Result<void> {
    auto pid = start_team(c, spec, name, port, side);
    if (!pid) return tl::unexpected(pid.error());
    sid = *pid;
    const auto t0 = Clock::now();
    int st = 0;
    while (since(t0) < c.team_start_wait_s) {
      if (stopped()) return fail("play-game", 0, "stopped");
      if (reap(sid, st)) {
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
          return fail(side + " team", 0,
                      fmt::format("start of '{}' failed ({}): {}", spec,
                                  WIFEXITED(st) ? "exit " + std::to_string(WEXITSTATUS(st))
                                                : "signal " + std::to_string(WTERMSIG(st)),
                                  last_nonempty_line(file_text(dir / (side + ".err")))));
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    return {};
  };
  if (auto r = launch(c.left, c.left_name, "left", s.left); !r) return tl::unexpected(r.error());
  if (auto r = launch(c.right, c.right_name, "right", s.right); !r) return tl::unexpected(r.error());

  int st = 0;
  // Players leave on their own once the game is over, a little before the server ends
  // (game_over_wait): a team without processes is a crash only if the server does not end soon.
  std::optional<Clock::time_point> gone[2];
  while (!reap(s.server, st)) {
    if (stopped()) return fail("play-game", 0, "stopped");
    for (auto [k, sid, side, spec] : {std::tuple{0, s.left, "left", c.left}, std::tuple{1, s.right, "right", c.right}}) {
      if (!session_members(sid).empty()) {
        gone[k].reset();
        continue;
      }
      if (!gone[k]) gone[k] = Clock::now();
      if (since(*gone[k]) > c.team_gone_grace_s)
        return fail(std::string(side) + " team", 0,
                    fmt::format("'{}' has no process left (it crashed or never connected): {}", spec,
                                last_nonempty_line(file_text(dir / (std::string(side) + ".err")))));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  s.server = 0;
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
    return fail("server", 0,
                fmt::format("ended with {}: {}",
                            WIFEXITED(st) ? "status " + std::to_string(WEXITSTATUS(st)) : "signal " + std::to_string(WTERMSIG(st)),
                            last_nonempty_line(file_text(dir / "server.err"))));

  NetGameResult res;
  auto score = score_from_logs(dir, res.rcg, res.rcl);
  if (!score) score = score_from_output(file_text(dir / "server.out"));
  if (!score) return fail("server", 0, "no result: no rcg named L_n-vs-R_m in " + c.out + " and no score on its stdout");
  for (const auto* n : {&score->left, &score->right})
    if (*n == "null")
      return fail("server", 0, fmt::format("a team did not connect (result {} {} - {} {})", score->left, score->score_l,
                                           score->score_r, score->right));
  const bool as_planned = name_matches(score->left, c.left_name) && name_matches(score->right, c.right_name);
  res.swapped = !as_planned && name_matches(score->left, c.right_name) && name_matches(score->right, c.left_name);
  res.left = res.swapped ? c.right_name : c.left_name;
  res.right = res.swapped ? c.left_name : c.right_name;
  res.score_l = score->score_l;
  res.score_r = score->score_r;
  return res;
}

}  // namespace gliders::tournament
