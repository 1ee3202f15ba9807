// `gliders tournament --left A --right B --games N [--jobs J] [--seed S] [--out DIR] [--json]
// [--sprt ELO0 ELO1 ALPHA BETA] [--game-timeout SEC] [--server CMD] [--slurm] [server::x=y ...]`:
// N games of A against B in worker processes (fast mode for built-in teams, synch mode over UDP
// for team directories or an external server) or as a Slurm job array, results in
// DIR/results.sqlite (resumable), statistics at the end.
// `gliders tournament play-game ...` is the worker of one network game (netgame.h).
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include <atomic>
#include <csignal>

#include "commands.h"
#include "gliders/tournament/figures.h"
#include "gliders/tournament/netgame.h"
#include "gliders/tournament/report.h"
#include "gliders/tournament/runner.h"
#include "team_registry.h"

namespace gliders::app {

namespace {
struct TournamentArgs {
  tournament::TournamentConfig cfg;
  std::vector<double> sprt;
  bool json = false;
};

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

std::atomic<bool> g_game_stop{false};
extern "C" void game_on_signal(int) { g_game_stop.store(true); }

// `play-game`: one network game; prints the score line as `gliders match` does.
void add_play_game(CLI::App& parent, std::shared_ptr<tournament::NetGameConfig> g) {
  CLI::App* sub = parent.add_subcommand(
      "play-game",
      "(worker) Play one game over UDP in synch mode: start the server on a free port block, the left team, "
      "then the right team; print 'LEFT SL - SR RIGHT', the log paths, and 'sides: swapped' if the right team "
      "got the left side; kill every process of the game at the end or on SIGTERM.");
  sub->add_option("--left", g->left, "left team: registry name or directory with start.sh")->required();
  sub->add_option("--right", g->right, "right team")->required();
  sub->add_option("--left-name", g->left_name, "name the left team plays under");
  sub->add_option("--right-name", g->right_name, "name the right team plays under");
  sub->add_option("--seed", g->seed, "our server's seed")->capture_default_str();
  sub->add_option("--out", g->out, "game directory (logs, process output)")->required();
  sub->add_option("--port", g->port, "first player port to try (P, P+1, P+2)")->capture_default_str();
  sub->add_option("--server", g->server_cmd, "external server command line (default: gliders server)");
  sub->add_option("--team-start-wait", g->team_start_wait_s, "seconds a start.sh may run before the next starts")
      ->capture_default_str();
  sub->add_option("options", g->options, "server::NAME=VALUE options for the server");
}

int play_game(tournament::NetGameConfig g) {
  g.exe = self_exe();
  if (g.left_name.empty()) g.left_name = tournament::team_play_name(g.left);
  if (g.right_name.empty()) g.right_name = tournament::team_play_name(g.right);
  if (g.left_name == g.right_name) g.right_name = tournament::play_names(g.left, g.right).second;
  std::signal(SIGTERM, game_on_signal);
  std::signal(SIGINT, game_on_signal);
  auto r = tournament::play_net_game(g, &g_game_stop);
  if (!r) {
    fmt::print(stderr, "gliders tournament play-game: {}\n", r.error().to_string());
    return 1;
  }
  fmt::print("{} {} - {} {}\n", r->left, r->score_l, r->score_r, r->right);
  if (!r->rcg.empty()) fmt::print("rcg: {}\n", r->rcg);
  if (!r->rcl.empty()) fmt::print("rcl: {}\n", r->rcl);
  if (r->swapped) fmt::print("sides: swapped\n");
  return 0;
}

std::string fmt_eta(double s) {
  if (s < 0) return "?";
  const long t = std::lround(s);
  return fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}
}  // namespace

Run add_tournament(CLI::App& app) {
  auto args = std::make_shared<TournamentArgs>();
  auto& cfg = args->cfg;
  cfg.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* sub = app.add_subcommand(
      "tournament",
      "Play N games of --left (team A) against --right (team B), alternating sides (even game: A on "
      "the left), game i with seed S+i, in parallel worker processes or as a Slurm job array (--slurm). Built-in "
      "teams play in the in-process fast mode; a team directory with a start.sh (-h HOST -p PORT -t NAME) or an "
      "external --server makes every game a synch-mode game over UDP on 127.0.0.1. Results go to "
      "DIR/results.sqlite as each game ends; rerunning the same command resumes. Statistics are from team A's "
      "view.");
  auto game = std::make_shared<tournament::NetGameConfig>();
  add_play_game(*sub, game);
  sub->add_option("--left", cfg.team_a, "team A: registry name or directory with start.sh");
  sub->add_option("--right", cfg.team_b, "team B: registry name or directory with start.sh");
  sub->add_option("--games", cfg.games, "number of games")->check(CLI::NonNegativeNumber);
  sub->add_option("--jobs", cfg.jobs, "games at a time (default: number of cores; with --slurm the scheduler decides)")
      ->capture_default_str();
  sub->add_option("--seed", cfg.seed, "seed of game 0 (game i uses seed+i)")->capture_default_str();
  sub->add_option("--out", cfg.out, "output directory (results.sqlite, games/)")->capture_default_str();
  sub->add_option("--game-timeout", cfg.game_timeout_s, "seconds before a game is killed and recorded failed")
      ->capture_default_str();
  sub->add_option("--sprt", args->sprt, "ELO0 ELO1 ALPHA BETA: stop early once the SPRT on W/D/L decides")
      ->expected(4);
  sub->add_option("--server", cfg.server_cmd,
                  "external server command line (e.g. rcssserver); gets server::port=P ... synch_mode=true "
                  "auto_mode=true game_log_dir=GAMEDIR, the score is read from its rcg file name");
  sub->add_option("--port-base", cfg.port_base, "network games: first UDP port (job slot k probes from base+3k)")
      ->capture_default_str();
  sub->add_flag("--slurm", cfg.slurm,
                "submit the games as a Slurm job array (sbatch; DIR must be on a file system the nodes share) and "
                "collect the results");
  sub->add_option("--sbatch-arg", cfg.sbatch_args, "extra sbatch option, e.g. --sbatch-arg=--partition=x (repeatable)")
      ->allow_extra_args(false);
  sub->add_flag("--json", args->json, "print one JSON summary object on stdout at the end");
  sub->add_option("--formations,--left-formations", cfg.formations_a,
                  "team A's formation directory (a built-in team; see gliders match --formations)");
  sub->add_option("--right-formations", cfg.formations_b, "team B's formation directory");
  sub->add_option("options", cfg.options, "server::NAME=VALUE / player::NAME=VALUE options for every game");
  return [args, game, sub]() -> int {
    if (sub->get_subcommand("play-game")->parsed()) return play_game(*game);
    auto& c = args->cfg;
    if (c.team_a.empty() || c.team_b.empty() || sub->count("--games") == 0) {
      fmt::print(stderr, "gliders tournament: --left, --right and --games are required\n");
      return 2;
    }
    const server::TeamRegistry reg = build_team_registry();
    for (std::string* t : {&c.team_a, &c.team_b}) {
      bool found = tournament::is_team_dir(*t);
      for (const auto& e : reg.entries()) found = found || e.name == *t;
      if (!found) {
        fmt::print(stderr,
                   "gliders tournament: unknown team '{}': neither a built-in team (see gliders match --list) nor a "
                   "directory with a start.sh\n",
                   *t);
        return 2;
      }
      // A directory plays under its absolute path, so that the workers find it from any cwd.
      if (tournament::is_team_dir(*t)) {
        std::filesystem::path p = std::filesystem::absolute(*t).lexically_normal();
        if (p.filename().empty()) p = p.parent_path();
        *t = p.string();
      }
    }
    for (auto [dir, team] : {std::pair{&c.formations_a, &c.team_a}, std::pair{&c.formations_b, &c.team_b}}) {
      if (dir->empty()) continue;
      if (tournament::is_team_dir(*team)) {
        fmt::print(stderr, "gliders tournament: --formations applies to built-in teams, not to the directory {}\n", *team);
        return 2;
      }
#ifdef GLIDERS_HAVE_AGENT_TEAMS
      if (auto set = agent::FormationSet::load(*dir); !set) {
        fmt::print(stderr, "gliders tournament: formations: {}\n", set.error().to_string());
        return 2;
      }
#endif
      *dir = std::filesystem::absolute(*dir).lexically_normal().string();  // the workers may run elsewhere
    }
    if (!args->sprt.empty()) c.sprt = tournament::SprtParams{args->sprt[0], args->sprt[1], args->sprt[2], args->sprt[3]};
    c.exe = self_exe();
    const bool tty = isatty(2) != 0;
    auto res = tournament::run_tournament(c, [&](const tournament::Progress& p) {
      const auto& s = p.summary;
      std::string last;
      if (p.last)
        last = p.last->ok ? fmt::format("game {} {}-{}", p.last->index, p.last->score_a, p.last->score_b)
                          : fmt::format("game {} FAILED: {}", p.last->index, p.last->reason);
      fmt::print(stderr, "{}[{}/{}] gd {:+.2f} [{:+.2f}, {:+.2f}]  W/D/L {}/{}/{}  failed {}  ETA {}  ({}){}",
                 tty ? "\r\033[K" : "", p.done, p.total, s.gd.mean, s.gd.low, s.gd.high, s.wins, s.draws,
                 s.losses, s.failed, fmt_eta(p.eta_s), last, tty ? "" : "\n");
      (void)tournament::write_report(c.out);  // the report follows the games; errors are reported at the end
    });
    if (tty) fmt::print(stderr, "\n");
    if (!res) {
      fmt::print(stderr, "gliders tournament: {}\n", res.error().to_string());
      return 1;
    }
    if (auto rep = tournament::write_report(c.out); !rep)
      fmt::print(stderr, "gliders tournament: report: {}\n", rep.error().to_string());
    const auto& s = res->summary;
    if (args->json) {
      nlohmann::json j = {{"team_a", c.team_a},        {"team_b", c.team_b},          {"games", s.games},
                          {"failed", s.failed},        {"wins", s.wins},              {"draws", s.draws},
                          {"losses", s.losses},        {"points", s.points},          {"goals_for", s.goals_for},
                          {"goals_against", s.goals_against}, {"mean_gd", s.gd.mean}, {"ci95_low", s.gd.low},
                          {"ci95_high", s.gd.high},    {"stopped_early", res->stopped_early}};
      if (res->sprt)
        j["sprt"] = {{"llr", res->sprt->llr},
                     {"lower", res->sprt->lower},
                     {"upper", res->sprt->upper},
                     {"decision", tournament::to_string(res->sprt->decision)}};
      // Per-team match figures (docs/stats.md): mean and 95% CI over the games that have them.
      nlohmann::json figs = nlohmann::json::object();
      for (const auto& m : tournament::figure_means(res->games)) {
        const auto ci = [](const tournament::MeanCi& v) {
          return nlohmann::json{{"n", v.n}, {"mean", v.mean}, {"ci95_low", v.low}, {"ci95_high", v.high}};
        };
        figs[m.name] = {{"a", ci(m.a)}, {"b", ci(m.b)}};
      }
      j["figures"] = figs;
      fmt::print("{}\n", j.dump());
    } else {
      fmt::print("{} vs {}: {} games ({} failed)  W/D/L {}/{}/{}  points {}  goals {}:{}\n", c.team_a, c.team_b,
                 s.games, s.failed, s.wins, s.draws, s.losses, s.points, s.goals_for, s.goals_against);
      fmt::print("goal difference {:+.3f}  95% CI [{:+.3f}, {:+.3f}]\n", s.gd.mean, s.gd.low, s.gd.high);
      if (res->sprt)
        fmt::print("SPRT llr {:.3f} [{:.3f}, {:.3f}]: {}{}\n", res->sprt->llr, res->sprt->lower, res->sprt->upper,
                   tournament::to_string(res->sprt->decision), res->stopped_early ? " (stopped early)" : "");
      // The main match figures per team (all of them in --json and report.html).
      static const char* const kShown[] = {"shots", "shots_on_target", "possession", "passes_completed", "kicks",
                                           "tackles", "stamina_end_mean"};
      for (const auto& m : tournament::figure_means(res->games)) {
        if (m.a.n == 0) break;
        for (const char* k : kShown)
          if (m.name == k)
            fmt::print("{:<18} A {:9.2f} [{:.2f}, {:.2f}]   B {:9.2f} [{:.2f}, {:.2f}]\n", m.name, m.a.mean, m.a.low,
                       m.a.high, m.b.mean, m.b.low, m.b.high);
      }
    }
    return 0;
  };
}

}  // namespace gliders::app
