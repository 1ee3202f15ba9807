// `gliders match --left TEAM --right TEAM [--seed S] [--out DIR] [--debug] [server::x=y ...]`: one match in
// the in-process fast mode (no sockets, no sleeps), logs to DIR, final score on stdout.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "gliders/agent/think_time.h"
#include "gliders/core/params.h"
#include "gliders/log/decision_log.h"
#include "gliders/server/match.h"
#include "gliders/view/formations.h"
#include "team_registry.h"

namespace gliders::app {

namespace {
// The name prefix rcssserver gives its logs: the start time through log_date_format (a strftime
// format the user may set, as rcssserver takes it).
std::string start_time_log_date(const std::string& format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char buf[64];
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  const std::size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
#pragma GCC diagnostic pop
  return std::string(buf, n);
}

struct MatchArgs {
  std::string left, right, out = ".", date;  ///< empty: the start time (log_date_format)
  std::uint64_t seed = 1;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool list = false;
  bool debug = false;
  std::string formations_l, formations_r;
  std::vector<std::string> options;
};

// --formations / --right-formations: the side's team, rebuilt with that directory's formation
// files, under its own name (or `<name>_f` when the other side plays the same team otherwise).
Result<void> use_formations(server::TeamRegistry& reg, std::string& left, std::string& right,
                            const std::string& dir_l, const std::string& dir_r) {
#ifdef GLIDERS_HAVE_AGENT_TEAMS
  const std::string name_l = left, name_r = right;
  for (int side = 0; side < 2; ++side) {
    const std::string& dir = side == 0 ? dir_l : dir_r;
    if (dir.empty()) continue;
    const std::string& name = side == 0 ? name_l : name_r;
    auto set = agent::FormationSet::load(dir);
    if (!set) {
      Error e = set.error();
      // A directory's own problems name the directory; a file's name the file and the line.
      if (e.where == dir) e.where = std::string(side == 0 ? "--formations " : "--right-formations ") + dir, e.offset = 0;
      return tl::unexpected(e);
    }
    const bool clash = name_l == name_r && dir_l != dir_r;
    const std::string key = clash ? name + "_f" : name;
    auto entry = agent::team_with_formations(name, key, std::move(*set));
    if (!entry) return tl::unexpected(entry.error());
    reg.add(std::move(*entry));
    (side == 0 ? left : right) = key;
  }
  return {};
#else
  if (!dir_l.empty() || !dir_r.empty()) return fail("match", 0, "--formations needs the agent module's teams");
  return {};
#endif
}
}  // namespace

Run add_match(CLI::App& app) {
  auto args = std::make_shared<MatchArgs>();
  CLI::App* sub = app.add_subcommand(
      "match",
      "Play one match in the in-process fast mode (synch mode without sockets or sleeps; same seed and "
      "teams give byte-identical logs). The log file names carry the start time, as rcssserver names them "
      "(or --date); the contents do not depend on it: the (result ...) message carries the fixed date "
      "202601010000 unless --date gives one, so the bytes repeat.");
  sub->add_option("--left", args->left, "left team (a name in the team registry)");
  sub->add_option("--right", args->right, "right team");
  sub->add_option("--seed", args->seed, "simulator seed (also the hetero player seed)")->capture_default_str();
  sub->add_option("--out", args->out, "directory for the rcg and rcl")->capture_default_str();
  sub->add_option("--date", args->date,
                  "date prefix of the log names (YYYYmmddHHMMSS-), also the (result ...) date; default: the start "
                  "time for the names only");
  sub->add_option("--threads", args->threads,
                  "threads the clients think on within a phase (the logs do not depend on it; default: the cores)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_flag("--list", args->list, "list the registered teams");
  sub->add_flag("--debug", args->debug,
                "write the players' decision debug stream (docs/debug-format.md) into <rcg name>.debug/, "
                "which `gliders convert` and `gliders view` attach to the replay");
  sub->add_option("--formations,--left-formations", args->formations_l,
                  "the left team's formation directory (normal.conf, offense.conf, defense.conf, setplay-our.conf, "
                  "setplay-opp.conf, before-kick-off.conf; a file left out keeps the built-in one), e.g. an edited "
                  "copy of team/formations");
  sub->add_option("--right-formations", args->formations_r, "the right team's formation directory");
  sub->add_option("options", args->options, "server::NAME=VALUE / player::NAME=VALUE options");
  return [args]() -> int {
    server::TeamRegistry reg = build_team_registry();
    if (args->list || args->left.empty() || args->right.empty()) {
      if (reg.entries().empty()) fmt::print("no teams registered\n");
      for (const auto& e : reg.entries()) fmt::print("{}\t{}\n", e.name, e.description);
      return args->list ? 0 : 2;
    }
    if (auto f = use_formations(reg, args->left, args->right, args->formations_l, args->formations_r); !f) {
      fmt::print(stderr, "gliders match: {}\n", f.error().to_string());
      return 2;
    }
    server::MatchConfig cfg = server::MatchConfig::defaults();
    cfg.seed = args->seed;
    cfg.threads = args->threads;
    cfg.sp.game_log_dir = args->out;
    cfg.sp.text_log_dir = args->out;
    auto w = apply_options(args->options, cfg.sp, cfg.pp);
    if (!w) {
      fmt::print(stderr, "gliders match: {}\n", w.error().to_string());
      return 2;
    }
    for (const auto& m : *w) fmt::print(stderr, "warning: {}\n", m);
    if (args->date.empty()) {
      cfg.log_date = start_time_log_date(cfg.sp.log_date_format);
    } else {
      cfg.log_date = args->date;
      if (args->date.size() >= 12) cfg.result_date = args->date.substr(0, 12);
    }
    // The log's name (with the score) is known only at the end: the stream goes to a fixed
    // directory first and is moved next to the rcg afterwards.
    if (args->debug) cfg.debug_dir = cfg.sp.game_log_dir + "/" + cfg.log_date + "debug-in-progress";
    std::vector<agent::TeamAgentStats> think_stats;  // measurement only, printed on stderr
    cfg.observe = [&think_stats](const sim::World&, std::span<const std::unique_ptr<Client>> clients, bool finished) {
      if (finished) think_stats = agent::team_agent_stats(clients);
    };
    auto r = server::run_team_match(cfg, reg, args->left, args->right);
    if (!r) {
      fmt::print(stderr, "gliders match: {}\n", r.error().to_string());
      return 1;
    }
    for (const auto& t : think_stats)
      fmt::print(stderr, "think time {}: median {:.3f} p99 {:.3f} max {:.3f} ms per player-cycle (CPU: {:.3f} / {:.3f} / {:.3f}); {} errors, {} warnings\n",
                 t.team, t.think_ns.quantile_ns(0.5) / 1e6, t.think_ns.quantile_ns(0.99) / 1e6, t.think_ns.max_ns() / 1e6,
                 t.think_cpu_ns.quantile_ns(0.5) / 1e6, t.think_cpu_ns.quantile_ns(0.99) / 1e6, t.think_cpu_ns.max_ns() / 1e6,
                 t.errors + t.coach_errors, t.warnings);
    fmt::print("{} {} - {} {}\n", r->team_l, r->score_l, r->score_r, r->team_r);
    if (!r->logs.rcg.empty()) fmt::print("rcg: {}\n", r->logs.rcg);
    if (!r->logs.rcl.empty()) fmt::print("rcl: {}\n", r->logs.rcl);
    if ((!args->formations_l.empty() || !args->formations_r.empty()) && !r->logs.rcg.empty()) {
      // Which formation files each side played with, for the log player's "formation" link.
      const auto abs = [](const std::string& d) {
        return d.empty() ? nlohmann::json(nullptr) : nlohmann::json(std::filesystem::absolute(d).lexically_normal().string());
      };
      const auto source = view::formation_source_file(r->logs.rcg);
      std::ofstream(source) << nlohmann::json{{"l", abs(args->formations_l)}, {"r", abs(args->formations_r)}}.dump() << "\n";
      fmt::print("formations: {}\n", source.string());
    }
    if (args->debug && !r->logs.rcg.empty()) {
      auto moved = log::move_decision_dir(cfg.debug_dir, r->logs.rcg);
      if (!moved) {
        fmt::print(stderr, "gliders match: debug stream: {}\n", moved.error().to_string());
        return 1;
      }
      fmt::print("debug: {}\n", *moved);
    }
    return 0;
  };
}

}  // namespace gliders::app
