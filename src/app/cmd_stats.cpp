// `gliders stats LOG.rcg[.gz] ... [--json] [--csv]`: the match statistics of game logs (any rcg
// version, plain or gzipped), per side: a text table, JSON (docs/stats.md) or CSV. A log that
// cannot be read is reported by name and skipped; the exit code is then 1.
#include <fmt/core.h>

#include <string>
#include <vector>

#include "commands.h"
#include "gliders/log/rcg.h"
#include "gliders/log/stats.h"

namespace gliders::app {
namespace {

struct StatsArgs {
  std::vector<std::string> logs;
  bool json = false;
  bool csv = false;
};

int run_stats(const StatsArgs& a) {
  int rc = 0;
  std::vector<std::string> jsons;
  bool header = true;
  for (const std::string& path : a.logs) {
    auto game = log::read_rcg(path);
    if (!game) {
      // read_rcg names the file and the byte offset of the bad record.
      fmt::print(stderr, "gliders stats: {}: cannot read the log: {}\n", path, game.error().to_string());
      rc = 1;
      continue;
    }
    if (game->frames.empty()) {
      fmt::print(stderr, "gliders stats: {}: the log holds no show record\n", path);
      rc = 1;
      continue;
    }
    const log::MatchStats s = log::compute_stats(*game);
    if (a.json) {
      jsons.push_back(log::stats_json(s, path));
    } else if (a.csv) {
      fmt::print("{}", log::stats_csv(s, path, header));
      header = false;
    } else {
      fmt::print("{}{}", jsons.empty() && header ? "" : "\n", log::stats_table(s, path));
      header = false;
    }
  }
  if (a.json) {
    // One log: its object; several: an array of them.
    if (jsons.size() == 1 && a.logs.size() == 1) {
      fmt::print("{}\n", jsons.front());
    } else {
      std::string out = "[";
      for (std::size_t i = 0; i < jsons.size(); ++i) out += (i ? ",\n" : "\n") + jsons[i];
      fmt::print("{}\n]\n", out);
    }
  }
  return rc;
}

}  // namespace

Run add_stats(CLI::App& app) {
  auto args = std::make_shared<StatsArgs>();
  auto* sub = app.add_subcommand("stats", "match statistics of game logs (docs/stats.md)");
  sub->add_option("logs", args->logs, "rcg logs (v1-v6, JSON; plain or gzipped)")->required();
  auto* json = sub->add_flag("--json", args->json, "print JSON (one object per log; an array for several)");
  sub->add_flag("--csv", args->csv, "print CSV: one line per side and log")->excludes(json);
  return [args] { return run_stats(*args); };
}

}  // namespace gliders::app
