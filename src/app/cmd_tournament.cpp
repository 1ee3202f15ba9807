// `gliders tournament --left A --right B --games N [--jobs J] [--seed S] [--out DIR] [--json]
// [--sprt ELO0 ELO1 ALPHA BETA] [--game-timeout SEC] [server::x=y ...]`: N fast-mode games of A
// against B in worker processes, results in DIR/results.sqlite (resumable), statistics at the end.
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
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
      "Play N fast-mode games of --left (team A) against --right (team B), alternating sides (even game: A on "
      "the left), game i with seed S+i, in parallel worker processes. Results go to DIR/results.sqlite as each "
      "game ends; rerunning the same command resumes. Statistics are from team A's view.");
  sub->add_option("--left", cfg.team_a, "team A (registry name)")->required();
  sub->add_option("--right", cfg.team_b, "team B (registry name)")->required();
  sub->add_option("--games", cfg.games, "number of games")->required()->check(CLI::NonNegativeNumber);
  sub->add_option("--jobs", cfg.jobs, "games at a time (default: number of cores)")->capture_default_str();
  sub->add_option("--seed", cfg.seed, "seed of game 0 (game i uses seed+i)")->capture_default_str();
  sub->add_option("--out", cfg.out, "output directory (results.sqlite, games/)")->capture_default_str();
  sub->add_option("--game-timeout", cfg.game_timeout_s, "seconds before a game is killed and recorded failed")
      ->capture_default_str();
  sub->add_option("--sprt", args->sprt, "ELO0 ELO1 ALPHA BETA: stop early once the SPRT on W/D/L decides")
      ->expected(4);
  sub->add_flag("--json", args->json, "print one JSON summary object on stdout at the end");
  sub->add_option("options", cfg.options, "server::NAME=VALUE / player::NAME=VALUE options for every game");
  return [args]() -> int {
    auto& c = args->cfg;
    const server::TeamRegistry reg = build_team_registry();
    for (const auto* t : {&c.team_a, &c.team_b}) {
      bool found = false;
      for (const auto& e : reg.entries()) found = found || e.name == *t;
      if (!found) {
        fmt::print(stderr, "gliders tournament: unknown team '{}' (see gliders match --list)\n", *t);
        return 2;
      }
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
      fmt::print("{}\n", j.dump());
    } else {
      fmt::print("{} vs {}: {} games ({} failed)  W/D/L {}/{}/{}  points {}  goals {}:{}\n", c.team_a, c.team_b,
                 s.games, s.failed, s.wins, s.draws, s.losses, s.points, s.goals_for, s.goals_against);
      fmt::print("goal difference {:+.3f}  95% CI [{:+.3f}, {:+.3f}]\n", s.gd.mean, s.gd.low, s.gd.high);
      if (res->sprt)
        fmt::print("SPRT llr {:.3f} [{:.3f}, {:.3f}]: {}{}\n", res->sprt->llr, res->sprt->lower, res->sprt->upper,
                   tournament::to_string(res->sprt->decision), res->stopped_early ? " (stopped early)" : "");
    }
    return 0;
  };
}

}  // namespace gliders::app
