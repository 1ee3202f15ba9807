#include "gliders/tournament/runner.h"

#include <fmt/core.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

namespace gliders::tournament {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::map<std::string, std::string> TournamentConfig::identity() const {
  std::map<std::string, std::string> m;
  m["team_a"] = team_a;
  m["team_b"] = team_b;
  m["games"] = std::to_string(games);
  m["seed"] = std::to_string(seed);
  std::string opts;
  for (const auto& o : options) opts += (opts.empty() ? "" : " ") + o;
  m["options"] = opts;
  m["sprt"] = sprt ? fmt::format("{} {} {} {}", sprt->elo0, sprt->elo1, sprt->alpha, sprt->beta) : "none";
  return m;
}

std::optional<std::pair<int, int>> parse_match_score(const std::string& line) {
  const auto dash = line.rfind(" - ");
  if (dash == std::string::npos) return std::nullopt;
  const auto sp = line.rfind(' ', dash == 0 ? 0 : dash - 1);
  if (sp == std::string::npos || sp >= dash) return std::nullopt;
  try {
    std::size_t used = 0;
    const std::string l = line.substr(sp + 1, dash - sp - 1);
    const int sl = std::stoi(l, &used);
    if (used != l.size()) return std::nullopt;
    const std::string rest = line.substr(dash + 3);
    const int sr = std::stoi(rest, &used);
    if (used == 0 || used >= rest.size() || rest[used] != ' ') return std::nullopt;
    return std::make_pair(sl, sr);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

TournamentResult evaluate(std::vector<GameRecord> games, const std::optional<SprtParams>& sprt_params) {
  TournamentResult r;
  std::vector<int> gf, ga;
  int failed = 0;
  for (const auto& g : games) {
    if (g.ok) {
      gf.push_back(g.score_a);
      ga.push_back(g.score_b);
    } else {
      ++failed;
    }
  }
  r.summary = summarize(gf, ga, failed);
  if (sprt_params) r.sprt = sprt(r.summary.wins, r.summary.draws, r.summary.losses, *sprt_params);
  r.games = std::move(games);
  return r;
}

namespace {

struct Running {
  int index;
  pid_t pid;
  Clock::time_point start;
  fs::path dir;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// Starts one game as `EXE match ...` with stdout/stderr into the game directory.
Result<pid_t> spawn(const TournamentConfig& cfg, int index, const fs::path& dir) {
  const bool a_left = index % 2 == 0;
  std::vector<std::string> args = {cfg.exe,
                                   "match",
                                   "--left",
                                   a_left ? cfg.team_a : cfg.team_b,
                                   "--right",
                                   a_left ? cfg.team_b : cfg.team_a,
                                   "--seed",
                                   std::to_string(cfg.seed + static_cast<std::uint64_t>(index)),
                                   "--out",
                                   dir.string()};
  for (const auto& o : cfg.options) args.push_back(o);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out_path = (dir / "stdout.txt").string(), err_path = (dir / "stderr.txt").string();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) return fail("fork", 0, std::strerror(errno));
  if (pid == 0) {
    // The worker dies with the runner, so a killed runner leaves no game writing into its dir.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    const int o = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) _exit(126);
    dup2(o, 1);
    dup2(e, 2);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

GameRecord finish(const TournamentConfig& cfg, const Running& r, int status, bool timed_out) {
  GameRecord g;
  g.index = r.index;
  g.seed = cfg.seed + static_cast<std::uint64_t>(r.index);
  g.team_a = cfg.team_a;
  g.team_b = cfg.team_b;
  g.a_left = r.index % 2 == 0;
  g.duration_s = std::chrono::duration<double>(Clock::now() - r.start).count();
  const std::string out = read_file(r.dir / "stdout.txt");
  const std::string err = read_file(r.dir / "stderr.txt");
  if (timed_out) {
    g.reason = fmt::format("timeout after {:.0f} s (killed)", cfg.game_timeout_s);
    return g;
  }
  if (WIFSIGNALED(status)) {
    g.reason = fmt::format("worker killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
    return g;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    g.reason = fmt::format("worker exited with {}: {}", WIFEXITED(status) ? WEXITSTATUS(status) : -1, last_line(err));
    return g;
  }
  std::istringstream lines(out);
  std::string first, line;
  std::getline(lines, first);
  while (std::getline(lines, line)) {
    if (line.rfind("rcg: ", 0) == 0) g.rcg = line.substr(5);
    if (line.rfind("rcl: ", 0) == 0) g.rcl = line.substr(5);
  }
  auto score = parse_match_score(first);
  if (!score) {
    g.reason = "cannot read the score from the worker output: '" + first + "'";
    return g;
  }
  g.score_a = g.a_left ? score->first : score->second;
  g.score_b = g.a_left ? score->second : score->first;
  g.ok = true;
  return g;
}

void kill_and_reap(pid_t pid) {
  kill(pid, SIGKILL);
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
}

}  // namespace

Result<TournamentResult> run_tournament(const TournamentConfig& cfg,
                                        const std::function<void(const Progress&)>& on_progress) {
  if (cfg.games < 0) return fail("--games", 0, "must be >= 0");
  if (cfg.exe.empty()) return fail("tournament", 0, "no worker executable");
  std::error_code ec;
  fs::create_directories(fs::path(cfg.out) / "games", ec);
  if (ec) return fail(cfg.out, 0, "cannot create: " + ec.message());
  auto store = Store::open((fs::path(cfg.out) / "results.sqlite").string(), cfg.identity());
  if (!store) return tl::unexpected(store.error());
  auto recorded = (*store)->games();
  if (!recorded) return tl::unexpected(recorded.error());
  std::vector<GameRecord> games = std::move(*recorded);
  std::set<int> done_idx;
  for (const auto& g : games) done_idx.insert(g.index);
  std::vector<int> pending;
  for (int i = cfg.games - 1; i >= 0; --i)
    if (!done_idx.count(i)) pending.push_back(i);  // back() is the lowest index

  TournamentResult result = evaluate(games, cfg.sprt);
  bool stop = result.sprt && result.sprt->decision != SprtDecision::Continue;
  result.stopped_early = stop && !pending.empty();

  const auto t0 = Clock::now();
  int finished_now = 0;
  const int jobs = std::max(1, cfg.jobs);
  std::vector<Running> running;
  while (!stop && (!pending.empty() || !running.empty())) {
    while (!stop && !pending.empty() && static_cast<int>(running.size()) < jobs) {
      const int idx = pending.back();
      pending.pop_back();
      const fs::path dir = fs::path(cfg.out) / "games" / fmt::format("game_{:04d}", idx);
      fs::remove_all(dir, ec);  // leftovers of a killed run
      fs::create_directories(dir, ec);
      auto pid = spawn(cfg, idx, dir);
      if (!pid) {
        for (auto& r : running) kill_and_reap(r.pid);
        return tl::unexpected(pid.error());
      }
      running.push_back({idx, *pid, Clock::now(), dir});
    }
    bool any = false;
    for (std::size_t k = 0; k < running.size();) {
      int st = 0;
      const pid_t w = waitpid(running[k].pid, &st, WNOHANG);
      const bool timed_out =
          w == 0 && std::chrono::duration<double>(Clock::now() - running[k].start).count() > cfg.game_timeout_s;
      if (w == 0 && !timed_out) {
        ++k;
        continue;
      }
      if (timed_out) kill_and_reap(running[k].pid);
      GameRecord g = finish(cfg, running[k], st, timed_out);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      if (auto p = (*store)->put(g); !p) {
        for (auto& r : running) kill_and_reap(r.pid);
        return tl::unexpected(p.error());
      }
      games.push_back(g);
      ++finished_now;
      any = true;
      result = evaluate(games, cfg.sprt);
      if (result.sprt && result.sprt->decision != SprtDecision::Continue) stop = true;
      if (on_progress) {
        Progress pr;
        pr.done = static_cast<int>(games.size());
        pr.total = cfg.games;
        pr.summary = result.summary;
        const double el = std::chrono::duration<double>(Clock::now() - t0).count();
        pr.eta_s = el / finished_now * static_cast<double>(cfg.games - pr.done) / 1.0;
        pr.last = &games.back();
        on_progress(pr);
      }
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // SPRT stop: the games still running are not needed; they are not recorded.
  if (!running.empty() || !pending.empty()) result.stopped_early = true;
  for (auto& r : running) kill_and_reap(r.pid);
  std::sort(games.begin(), games.end(), [](const GameRecord& a, const GameRecord& b) { return a.index < b.index; });
  const bool early = result.stopped_early;
  result = evaluate(games, cfg.sprt);
  result.stopped_early = early;
  return result;
}

}  // namespace gliders::tournament
