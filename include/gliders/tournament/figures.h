#pragma once
// The match figures of tournament games (log/stats.h, docs/stats.md), per team rather than per
// side: each game's figures are computed from the rcg it wrote and stored with its result; the
// runner's JSON and the report show their per-team means with 95% CIs.
#include <filesystem>
#include <string>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/tournament/stats.h"
#include "gliders/tournament/store.h"

namespace gliders::tournament {

/// Figures of one game as stored: JSON text {"a": {FIGURE: value, ..., "stamina_slices": [20],
/// "possession_slices": [20]}, "b": {...}} for team A and team B (sides mapped by `a_left`).
Result<std::string> game_figures_json(const std::string& rcg_path, bool a_left);

/// The rcg of game `g` of the tournament in `dir`: its own game directory first (as the report
/// links it), else g.rcg as recorded; "" when neither exists.
std::string find_game_rcg(const std::filesystem::path& dir, const GameRecord& g);

/// Fills g.stats from the game's rcg when it is ok and has none yet; a log that cannot be read
/// leaves it empty (the result stands without figures).
void attach_figures(const std::filesystem::path& dir, GameRecord& g);

struct FigureMeans {
  std::string name;
  MeanCi a, b;  ///< over the ok games that have figures (95%)
};
/// Per-figure means of teams A and B, in the order of log::side_figures.
std::vector<FigureMeans> figure_means(const std::vector<GameRecord>& games);

/// One curve per team over the 20 time slices (10 per half), averaged over the games with figures.
struct SliceCurves {
  int games = 0;
  std::vector<double> stamina_a, stamina_b, possession_a;
};
SliceCurves slice_curves(const std::vector<GameRecord>& games);

/// One value of a figure per ok game with figures, in game order ({index, A's value, B's value}).
struct PerGame {
  int index = 0;
  double a = 0, b = 0;
};
std::vector<PerGame> per_game(const std::vector<GameRecord>& games, const std::string& figure);

}  // namespace gliders::tournament
