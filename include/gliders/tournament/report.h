#pragma once
// The tournament report: one self-contained HTML page (inline CSS and SVG, no script, no external
// assets) made from the tournament's SQLite store: the summary (W/D/L, points, goals, mean goal
// difference with its 95% CI), a histogram of goal differences, the running mean with its CI band
// over the games, and the result table with a link from each game to its log.
//
// The links are relative to the page (games/game_0007/....rcg). Opened as a file, they point at
// the log itself; served by `gliders view` under /report/..., the view turns them into the player
// on that log (see include/gliders/view/reports.h).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/tournament/store.h"

namespace gliders::tournament {

struct ReportData {
  std::map<std::string, std::string> params;  ///< the store's identity (team_a, team_b, games, seed, ...)
  std::vector<GameRecord> games;              ///< recorded games, by index
};

/// File name of the report inside the tournament directory.
inline constexpr const char* kReportFile = "report.html";

/// Where game `g`'s rcg log lies relative to the tournament directory `dir` ('/'-separated), or
/// empty when no such file exists. The log is looked for in the game's own directory
/// (games/game_NNNN/<file name of g.rcg>) first, so a moved tournament directory still links.
std::string game_log_link(const std::filesystem::path& dir, const GameRecord& g);

/// The page; `dir` is the tournament directory (for the links).
std::string render_report(const ReportData& data, const std::filesystem::path& dir);

/// Reads DIR/results.sqlite (its params and games). Fails naming the file when it is missing.
Result<ReportData> load_report_data(const std::filesystem::path& dir);

/// Loads DIR/results.sqlite and writes DIR/report.html through a temporary file and a rename,
/// so a browser never reads half a page. Returns the path written.
Result<std::filesystem::path> write_report(const std::filesystem::path& dir);

}  // namespace gliders::tournament
