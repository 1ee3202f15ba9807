#include "gliders/tournament/figures.h"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "gliders/log/rcg.h"
#include "gliders/log/stats.h"

namespace gliders::tournament {

namespace fs = std::filesystem;

Result<std::string> game_figures_json(const std::string& rcg_path, bool a_left) {
  auto game = log::read_rcg(rcg_path);
  if (!game) return tl::unexpected(game.error());
  const log::MatchStats m = log::compute_stats(*game);
  nlohmann::json j;
  for (char side : {'l', 'r'}) {
    nlohmann::json t;
    for (const auto& [name, v] : log::side_figures(m, side)) t[name] = v;
    const log::SideStats& s = m.side(side);
    t["stamina_slices"] = s.stamina_mean;
    std::vector<double> poss;
    for (int k = 0; k < log::kSlices; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const int both = m.sides[0].possession_cycles_by_slice[u] + m.sides[1].possession_cycles_by_slice[u];
      poss.push_back(both ? static_cast<double>(s.possession_cycles_by_slice[u]) / both : 0);
    }
    t["possession_slices"] = poss;
    j[(side == 'l') == a_left ? "a" : "b"] = t;
  }
  return j.dump();
}

std::string find_game_rcg(const fs::path& dir, const GameRecord& g) {
  if (g.rcg.empty()) return {};
  std::error_code ec;
  const fs::path own = dir / "games" / fmt::format("game_{:04d}", g.index) / fs::path(g.rcg).filename();
  if (fs::is_regular_file(own, ec)) return own.string();
  if (fs::is_regular_file(g.rcg, ec)) return g.rcg;
  return {};
}

void attach_figures(const fs::path& dir, GameRecord& g) {
  if (!g.ok || !g.stats.empty()) return;
  const std::string rcg = find_game_rcg(dir, g);
  if (rcg.empty()) return;
  if (auto j = game_figures_json(rcg, g.a_left)) g.stats = std::move(*j);
}

namespace {
// The parsed figures of the ok games that have them.
std::vector<std::pair<int, nlohmann::json>> parsed(const std::vector<GameRecord>& games) {
  std::vector<std::pair<int, nlohmann::json>> out;
  for (const auto& g : games) {
    if (!g.ok || g.stats.empty()) continue;
    auto j = nlohmann::json::parse(g.stats, nullptr, false);
    if (j.is_discarded() || !j.contains("a") || !j.contains("b")) continue;
    out.emplace_back(g.index, std::move(j));
  }
  return out;
}

double number(const nlohmann::json& j, const std::string& key) {
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0;
}
}  // namespace

std::vector<FigureMeans> figure_means(const std::vector<GameRecord>& games) {
  const auto all = parsed(games);
  std::vector<FigureMeans> out;
  // The names and their order come from the library, so a new figure shows up by itself.
  const log::MatchStats empty;
  for (const auto& [name, unused] : log::side_figures(empty, 'l')) {
    (void)unused;
    std::vector<double> a, b;
    for (const auto& [idx, j] : all) {
      a.push_back(number(j["a"], name));
      b.push_back(number(j["b"], name));
    }
    out.push_back({name, mean_ci(a), mean_ci(b)});
  }
  return out;
}

SliceCurves slice_curves(const std::vector<GameRecord>& games) {
  const auto all = parsed(games);
  SliceCurves c;
  c.games = static_cast<int>(all.size());
  c.stamina_a.assign(log::kSlices, 0);
  c.stamina_b.assign(log::kSlices, 0);
  c.possession_a.assign(log::kSlices, 0);
  for (const auto& game : all) {
    const auto& j = game.second;  // a named reference: clang 14 cannot capture a structured binding
    for (int k = 0; k < log::kSlices; ++k) {
      const auto u = static_cast<std::size_t>(k);
      auto at = [&](const char* team, const char* key) {
        const auto& arr = j[team][key];
        return arr.is_array() && arr.size() > u && arr[u].is_number() ? arr[u].get<double>() : 0.0;
      };
      c.stamina_a[u] += at("a", "stamina_slices") / static_cast<double>(all.size());
      c.stamina_b[u] += at("b", "stamina_slices") / static_cast<double>(all.size());
      c.possession_a[u] += at("a", "possession_slices") / static_cast<double>(all.size());
    }
  }
  return c;
}

std::vector<PerGame> per_game(const std::vector<GameRecord>& games, const std::string& figure) {
  std::vector<PerGame> out;
  for (const auto& [idx, j] : parsed(games)) out.push_back({idx, number(j["a"], figure), number(j["b"], figure)});
  return out;
}

}  // namespace gliders::tournament
