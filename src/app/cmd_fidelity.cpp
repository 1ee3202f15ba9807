// `gliders fidelity DIR_A DIR_B [--a-name A] [--b-name B] [--json]`: the game-level figures
// (log/game_figures.h) of every rcg under DIR_A and under DIR_B, e.g. the same pairing played on
// the real rcssserver and on ours (scripts/fidelity), side by side: per figure both means with
// their 95% Student-t CIs, the relative difference, and whether they agree (within 10%, or one
// mean inside the other's CI).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "gliders/log/game_figures.h"
#include "gliders/log/rcg.h"
#include "gliders/tournament/stats.h"

namespace gliders::app {

namespace {

namespace fs = std::filesystem;

struct FidelityArgs {
  std::string dir_a, dir_b, name_a = "A", name_b = "B";
  bool json = false;
};

// Every finished game's rcg below `dir` (in name order, so that reruns list them alike).
std::vector<fs::path> rcg_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (!it->is_regular_file(ec) || n.find("incomplete") != std::string::npos) continue;
    if (n.ends_with(".rcg") || n.ends_with(".rcg.gz")) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Side {
  std::vector<std::string> names;                 ///< figure order (from the first game)
  std::map<std::string, std::vector<double>> values;
  int games = 0;
};

int read_side(const std::string& dir, Side& side) {
  const auto files = rcg_files(dir);
  if (files.empty()) {
    fmt::print(stderr, "gliders fidelity: no rcg under {}\n", dir);
    return 1;
  }
  for (const auto& f : files) {
    auto g = log::read_rcg(f.string());
    if (!g) {
      fmt::print(stderr, "gliders fidelity: {} (skipped)\n", g.error().to_string());
      continue;
    }
    const auto fig = log::game_figures(*g);
    if (side.names.empty())
      for (const auto& [n, v] : fig.values) side.names.push_back(n);
    for (const auto& [n, v] : fig.values) side.values[n].push_back(v);
    ++side.games;
  }
  return side.games > 0 ? 0 : 1;
}

std::string number(double x) {
  const double a = std::fabs(x);
  if (a >= 100) return fmt::format("{:.0f}", x);
  if (a >= 10) return fmt::format("{:.1f}", x);
  if (a >= 1) return fmt::format("{:.2f}", x);
  return fmt::format("{:.3f}", x);
}

}  // namespace

Run add_fidelity(CLI::App& app) {
  auto a = std::make_shared<FidelityArgs>();
  CLI::App* sub = app.add_subcommand(
      "fidelity",
      "Compare the game-level figures (goals, restarts, kicks, ball speed and thirds, stamina) of the rcg files "
      "under two directories, e.g. one pairing on the real rcssserver and on ours (scripts/fidelity): means, 95% "
      "CIs, relative difference, agreement (within 10% or inside the other's CI).");
  sub->add_option("dir_a", a->dir_a, "directory of set A's rcg files (searched recursively)")->required();
  sub->add_option("dir_b", a->dir_b, "directory of set B's rcg files")->required();
  sub->add_option("--a-name", a->name_a, "name of set A in the table")->capture_default_str();
  sub->add_option("--b-name", a->name_b, "name of set B in the table")->capture_default_str();
  sub->add_flag("--json", a->json, "one JSON object instead of the markdown table");
  return [a]() -> int {
    Side sa, sb;
    if (read_side(a->dir_a, sa) != 0 || read_side(a->dir_b, sb) != 0) return 1;
    nlohmann::json rows = nlohmann::json::array();
    if (!a->json) {
      fmt::print("| figure (per game) | {} (n={}) mean [95% CI] | {} (n={}) mean [95% CI] | {}/{} - 1 | agree |\n",
                 a->name_a, sa.games, a->name_b, sb.games, a->name_b, a->name_a);
      fmt::print("|---|---|---|---|---|\n");
    }
    for (const auto& name : sa.names) {
      if (!sb.values.count(name)) continue;
      const auto ca = tournament::mean_ci(sa.values[name]);
      const auto cb = tournament::mean_ci(sb.values[name]);
      const double rel = ca.mean != 0 ? cb.mean / ca.mean - 1.0 : (cb.mean == 0 ? 0.0 : std::numeric_limits<double>::infinity());
      const bool within = std::fabs(rel) <= 0.10;
      const bool inside = (cb.mean >= ca.low && cb.mean <= ca.high) || (ca.mean >= cb.low && ca.mean <= cb.high);
      const char* agree = within ? "yes (10%)" : inside ? "yes (CI)" : "NO";
      if (a->json) {
        rows.push_back({{"figure", name},
                        {"a", {{"n", ca.n}, {"mean", ca.mean}, {"low", ca.low}, {"high", ca.high}}},
                        {"b", {{"n", cb.n}, {"mean", cb.mean}, {"low", cb.low}, {"high", cb.high}}},
                        {"relative_difference", std::isfinite(rel) ? nlohmann::json(rel) : nlohmann::json(nullptr)},
                        {"within_10_percent", within},
                        {"inside_ci", inside}});
      } else {
        fmt::print("| {} | {} [{}, {}] | {} [{}, {}] | {} | {} |\n", name, number(ca.mean), number(ca.low),
                   number(ca.high), number(cb.mean), number(cb.low), number(cb.high),
                   std::isfinite(rel) ? fmt::format("{:+.1f}%", 100.0 * rel) : std::string("-"), agree);
      }
    }
    if (a->json)
      fmt::print("{}\n", nlohmann::json{{"a", {{"name", a->name_a}, {"games", sa.games}}},
                                        {"b", {{"name", a->name_b}, {"games", sb.games}}},
                                        {"figures", rows}}
                             .dump(2));
    return 0;
  };
}

}  // namespace gliders::app
