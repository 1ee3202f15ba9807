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

#include "gliders/tournament/figures.h"
#include "gliders/tournament/netgame.h"
#include "gliders/tournament/process.h"
#include "gliders/tournament/slurm.h"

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
  // Only when set, so that stores written before the option existed still resume.
  if (!server_cmd.empty()) m["server"] = server_cmd;
  if (!formations_a.empty()) m["formations_a"] = formations_a;
  if (!formations_b.empty()) m["formations_b"] = formations_b;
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

bool TournamentConfig::network() const { return !server_cmd.empty() || is_team_dir(team_a) || is_team_dir(team_b); }

std::pair<std::string, std::string> play_names(const std::string& team_a, const std::string& team_b) {
  std::string a = team_play_name(team_a), b = team_play_name(team_b);
  if (a == b) {
    if (b.size() > 13) b.resize(13);
    b += "_b";
  }
  return {a, b};
}

std::vector<std::string> TournamentConfig::game_command(int index, const std::string& dir, int port) const {
  const bool a_left = index % 2 == 0;
  const std::string& left = a_left ? team_a : team_b;
  const std::string& right = a_left ? team_b : team_a;
  const std::string game_seed = std::to_string(seed + static_cast<std::uint64_t>(index));
  std::vector<std::string> args;
  if (network()) {
    const auto [name_a, name_b] = play_names(team_a, team_b);
    args = {exe, "tournament", "play-game", "--left", left, "--right", right, "--left-name", a_left ? name_a : name_b,
            "--right-name", a_left ? name_b : name_a, "--seed", game_seed, "--out", dir, "--port", std::to_string(port)};
    if (!server_cmd.empty()) {
      args.push_back("--server");
      args.push_back(server_cmd);
    }
  } else {
    // One thread per game: the games themselves already run in parallel (--jobs).
    args = {exe, "match", "--left", left, "--right", right, "--seed", game_seed, "--out", dir, "--threads", "1"};
    const std::string& formations_l = a_left ? formations_a : formations_b;
    const std::string& formations_r = a_left ? formations_b : formations_a;
    if (!formations_l.empty()) args.insert(args.end(), {"--formations", formations_l});
    if (!formations_r.empty()) args.insert(args.end(), {"--right-formations", formations_r});
  }
  for (const auto& o : options) args.push_back(o);
  return args;
}

namespace {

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

fs::path game_dir(const TournamentConfig& cfg, int index) {
  return fs::path(cfg.out) / "games" / fmt::format("game_{:04d}", index);
}

}  // namespace

GameRecord game_record(const TournamentConfig& cfg, int index, const std::string& dir_s, const WorkerExit& how) {
  const fs::path dir(dir_s);
  GameRecord g;
  g.index = index;
  g.seed = cfg.seed + static_cast<std::uint64_t>(index);
  g.team_a = cfg.team_a;
  g.team_b = cfg.team_b;
  g.a_left = index % 2 == 0;
  g.duration_s = how.duration_s;
  const std::string out = read_file(dir / "stdout.txt");
  const std::string err = read_file(dir / "stderr.txt");
  if (how.timed_out) {
    g.reason = fmt::format("timeout after {:.0f} s (killed)", cfg.game_timeout_s);
    return g;
  }
  if (how.signal) {
    g.reason = fmt::format("worker killed by signal {} ({})", how.signal, strsignal(how.signal));
    return g;
  }
  if (how.exit_code != 0) {
    g.reason = fmt::format("worker exited with {}: {}", how.exit_code, last_line(err));
    return g;
  }
  std::istringstream lines(out);
  std::string first, line;
  std::getline(lines, first);
  while (std::getline(lines, line)) {
    if (line.rfind("rcg: ", 0) == 0) g.rcg = line.substr(5);
    if (line.rfind("rcl: ", 0) == 0) g.rcl = line.substr(5);
    // A network team that connected first got the left side although it was meant for the right.
    if (line == "sides: swapped") g.a_left = !g.a_left;
  }
  auto score = parse_match_score(first);
  if (!score) {
    g.reason = "cannot read the score from the worker output: '" + first + "'";
    return g;
  }
  g.score_a = g.a_left ? score->first : score->second;
  g.score_b = g.a_left ? score->second : score->first;
  g.ok = true;
  // The match figures come from the rcg the game wrote (fast mode and network games alike).
  attach_figures(cfg.out, g);
  return g;
}

namespace {

// The state every executor shares: the store, the recorded games, the SPRT stop and progress.
struct Book {
  const TournamentConfig& cfg;
  Store& store;
  std::vector<GameRecord> games;
  TournamentResult result;
  bool stop = false;
  int finished_now = 0;
  Clock::time_point t0 = Clock::now();
  const std::function<void(const Progress&)>& on_progress;

  Result<void> record(const GameRecord& g) {
    if (auto p = store.put(g); !p) return p;
    games.push_back(g);
    ++finished_now;
    result = evaluate(games, cfg.sprt);
    if (result.sprt && result.sprt->decision != SprtDecision::Continue) stop = true;
    if (on_progress) {
      Progress pr;
      pr.done = static_cast<int>(games.size());
      pr.total = cfg.games;
      pr.summary = result.summary;
      const double el = std::chrono::duration<double>(Clock::now() - t0).count();
      pr.eta_s = el / finished_now * static_cast<double>(cfg.games - pr.done);
      pr.last = &games.back();
      on_progress(pr);
    }
    return {};
  }
};

struct Running {
  int index;
  int slot;
  pid_t pid;
  Clock::time_point start;
  fs::path dir;
};

// The worker gets SIGTERM first (a network game then kills its server and teams), SIGKILL after.
void stop_and_reap(pid_t pid) {
  kill(pid, SIGTERM);
  const auto t0 = Clock::now();
  int st = 0;
  while (!reap(pid, st)) {
    if (Clock::now() - t0 > std::chrono::seconds(5)) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
      }
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

Result<void> run_local(Book& book, std::vector<int> pending) {
  const TournamentConfig& cfg = book.cfg;
  const int jobs = std::max(1, cfg.jobs);
  std::vector<Running> running;
  std::error_code ec;
  auto stop_all = [&] {
    for (auto& r : running) stop_and_reap(r.pid);
    running.clear();
  };
  while (!book.stop && (!pending.empty() || !running.empty())) {
    while (!book.stop && !pending.empty() && static_cast<int>(running.size()) < jobs) {
      const int idx = pending.back();
      pending.pop_back();
      int slot = 0;
      while (std::any_of(running.begin(), running.end(), [slot](const Running& r) { return r.slot == slot; })) ++slot;
      const fs::path dir = game_dir(cfg, idx);
      fs::remove_all(dir, ec);  // leftovers of a killed run
      fs::create_directories(dir, ec);
      SpawnOptions o;
      o.stdout_path = (dir / "stdout.txt").string();
      o.stderr_path = (dir / "stderr.txt").string();
      o.new_session = false;
      // The worker dies with the runner (a network worker cleans up its server and teams first),
      // so a killed runner leaves no game writing into its dir.
      o.death_signal = SIGTERM;
      auto pid = spawn_process(cfg.game_command(idx, dir.string(), cfg.port_base + 3 * slot), o);
      if (!pid) {
        stop_all();
        return tl::unexpected(pid.error());
      }
      running.push_back({idx, slot, *pid, Clock::now(), dir});
    }
    bool any = false;
    for (std::size_t k = 0; k < running.size();) {
      int st = 0;
      const pid_t w = waitpid(running[k].pid, &st, WNOHANG);
      const double elapsed = std::chrono::duration<double>(Clock::now() - running[k].start).count();
      const bool timed_out = w == 0 && elapsed > cfg.game_timeout_s;
      if (w == 0 && !timed_out) {
        ++k;
        continue;
      }
      if (timed_out) stop_and_reap(running[k].pid);
      WorkerExit how;
      how.timed_out = timed_out;
      how.signal = !timed_out && WIFSIGNALED(st) ? WTERMSIG(st) : 0;
      how.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      how.duration_s = elapsed;
      const Running r = running[k];
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      if (auto p = book.record(game_record(cfg, r.index, r.dir.string(), how)); !p) {
        stop_all();
        return p;
      }
      any = true;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // SPRT stop: the games still running are not needed; they are not recorded.
  if (!running.empty() || !pending.empty()) book.result.stopped_early = true;
  stop_all();
  return {};
}

// ---------------------------------------------------------------------------------- Slurm
// out/slurm/jobs.txt: one line per submitted array, "JOBID idx idx ...", so that a rerun waits
// for an array still in the queue instead of submitting its games again.

std::string run_script(const TournamentConfig& cfg, int idx, const fs::path& dir) {
  std::vector<std::string> cmd = cfg.game_command(idx, dir.string(), 0);
  std::string line = fmt::format("timeout -k 5 {:.0f}", std::max(1.0, cfg.game_timeout_s));
  for (std::size_t k = 0; k < cmd.size(); ++k) {
    // Tasks sharing a node must not share a port block: the task id picks the first block.
    const bool is_port = k > 0 && cmd[k - 1] == "--port" && cfg.network();
    line.append(" ").append(is_port ? std::string("\"$PORT\"") : shell_quote(cmd[k]));
  }
  return fmt::format(
      "#!/bin/sh\n# Game {0} of a gliders tournament (written by gliders tournament --slurm).\n"
      "cd {1} || exit 1\nrm -f result.json\nPORT=$(({2} + 3 * (${{SLURM_ARRAY_TASK_ID:-0}} % 1000)))\n"
      "start=$(date +%s.%N)\n{3} > stdout.txt 2> stderr.txt < /dev/null\nrc=$?\nend=$(date +%s.%N)\n"
      "printf '{{\"exit\": %d, \"start\": %s, \"end\": %s}}\\n' \"$rc\" \"$start\" \"$end\" > result.json.tmp\n"
      "mv result.json.tmp result.json\n",
      idx, shell_quote(dir.string()), cfg.port_base, line);
}

// A finished task's record, or nullopt while its result.json is not there.
std::optional<GameRecord> collect(const TournamentConfig& cfg, int idx) {
  const fs::path dir = game_dir(cfg, idx);
  std::error_code ec;
  if (!fs::exists(dir / "result.json", ec)) return std::nullopt;
  WorkerExit how;
  auto r = parse_task_result(read_file(dir / "result.json"));
  if (!r) {
    GameRecord g = game_record(cfg, idx, dir.string(), how);
    g.ok = false;
    g.reason = "bad result.json: " + r.error().to_string();
    return g;
  }
  how.duration_s = std::max(0.0, r->end - r->start);
  // timeout(1): 124 when it stopped the game, 128+9 when it had to SIGKILL it.
  how.timed_out = r->exit_code == 124 || r->exit_code == 137;
  if (!how.timed_out && r->exit_code > 128) how.signal = r->exit_code - 128;
  how.exit_code = r->exit_code;
  return game_record(cfg, idx, dir.string(), how);
}

struct SlurmJob {
  std::string id;
  std::vector<int> games;
};

std::vector<SlurmJob> read_jobs(const fs::path& path) {
  std::vector<SlurmJob> jobs;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    SlurmJob j;
    if (!(words >> j.id)) continue;
    int idx = 0;
    while (words >> idx) j.games.push_back(idx);
    jobs.push_back(std::move(j));
  }
  return jobs;
}

Result<void> run_slurm(Book& book, std::vector<int> pending) {
  const TournamentConfig& cfg = book.cfg;
  const fs::path sdir = fs::absolute(fs::path(cfg.out) / "slurm");
  std::error_code ec;
  fs::create_directories(sdir, ec);
  std::set<int> waiting(pending.begin(), pending.end());
  // Results a killed runner did not record yet.
  for (auto it = waiting.begin(); it != waiting.end();) {
    if (auto g = collect(cfg, *it)) {
      if (auto p = book.record(*g); !p) return p;
      it = waiting.erase(it);
    } else {
      ++it;
    }
  }
  std::vector<SlurmJob> alive;
  std::set<int> in_queue;
  for (auto& j : read_jobs(sdir / "jobs.txt")) {
    bool wanted = false;
    for (int i : j.games) wanted = wanted || waiting.count(i);
    if (wanted && slurm_job_alive(j.id)) {
      for (int i : j.games) in_queue.insert(i);
      alive.push_back(std::move(j));
    }
  }
  std::vector<int> submit;
  for (int i : waiting)
    if (!in_queue.count(i)) submit.push_back(i);
  if (!book.stop && !submit.empty()) {
    std::vector<std::string> scripts;
    for (int idx : submit) {
      // Absolute: the task starts in Slurm's working directory (on a shared file system).
      const fs::path dir = fs::absolute(game_dir(cfg, idx));
      fs::remove_all(dir, ec);
      fs::create_directories(dir, ec);
      const fs::path script = dir / "run.sh";
      std::ofstream(script) << run_script(cfg, idx, dir);
      scripts.push_back(script.string());
    }
    const fs::path array_script = sdir / fmt::format("array_{:04d}.sh", submit.front());
    std::ofstream(array_script) << array_job_script(scripts);
    auto id = sbatch_array(array_script.string(), static_cast<int>(submit.size()), sdir.string(), cfg.sbatch_args,
                           cfg.game_timeout_s);
    if (!id) return tl::unexpected(id.error());
    std::ofstream jobs(sdir / "jobs.txt", std::ios::app);
    jobs << *id;
    for (int i : submit) jobs << ' ' << i;
    jobs << '\n';
    alive.push_back({*id, submit});
  } else if (book.stop) {
    for (int i : submit) waiting.erase(i);
  }

  auto last_queue_check = Clock::now();
  while (!book.stop && !waiting.empty()) {
    std::this_thread::sleep_for(std::chrono::duration<double>(cfg.slurm_poll_s));
    for (auto it = waiting.begin(); it != waiting.end() && !book.stop;) {
      if (auto g = collect(cfg, *it)) {
        if (auto p = book.record(*g); !p) return p;
        it = waiting.erase(it);
      } else {
        ++it;
      }
    }
    if (Clock::now() - last_queue_check < std::chrono::seconds(2)) continue;
    last_queue_check = Clock::now();
    for (auto j = alive.begin(); j != alive.end();) {
      if (slurm_job_alive(j->id)) {
        ++j;
        continue;
      }
      // The array has left the queue: a game still without result.json will never get one.
      for (int i : j->games) {
        if (!waiting.count(i)) continue;
        GameRecord g;
        if (auto done = collect(cfg, i)) {
          g = *done;
        } else {
          g = game_record(cfg, i, game_dir(cfg, i).string(), WorkerExit{});
          g.ok = false;
          g.reason = fmt::format("slurm task of job {} ended without a result (see {}/{}_*.out)", j->id,
                                 sdir.string(), j->id);
        }
        if (auto p = book.record(g); !p) return p;
        waiting.erase(i);
      }
      j = alive.erase(j);
    }
  }
  if (book.stop && !waiting.empty()) {
    book.result.stopped_early = true;
    for (auto& j : alive) scancel(j.id);
  }
  return {};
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
  // Games recorded before the figures existed get them now, from their logs.
  for (auto& g : *recorded) {
    if (!g.ok || !g.stats.empty()) continue;
    attach_figures(cfg.out, g);
    if (!g.stats.empty())
      if (auto p = (*store)->put(g); !p) return tl::unexpected(p.error());
  }
  Book book{cfg, **store, std::move(*recorded), {}, false, 0, Clock::now(), on_progress};
  std::set<int> done_idx;
  for (const auto& g : book.games) done_idx.insert(g.index);
  std::vector<int> pending;
  for (int i = cfg.games - 1; i >= 0; --i)
    if (!done_idx.count(i)) pending.push_back(i);  // back() is the lowest index

  book.result = evaluate(book.games, cfg.sprt);
  book.stop = book.result.sprt && book.result.sprt->decision != SprtDecision::Continue;
  book.result.stopped_early = book.stop && !pending.empty();

  auto r = cfg.slurm ? run_slurm(book, std::move(pending)) : run_local(book, std::move(pending));
  if (!r) return tl::unexpected(r.error());
  std::sort(book.games.begin(), book.games.end(),
            [](const GameRecord& a, const GameRecord& b) { return a.index < b.index; });
  const bool early = book.result.stopped_early;
  TournamentResult result = evaluate(book.games, cfg.sprt);
  result.stopped_early = early;
  return result;
}

}  // namespace gliders::tournament
