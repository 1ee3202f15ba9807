#pragma once
// Tournament reports in `gliders view`: the report.html pages (gliders/tournament/report.h) found
// below the served directory, and the routes that serve them and turn their relative replay
// links into the player on that log. Every path goes through resolve_inside (server.h).
//   GET /reports          → an HTML list of the report pages below the root
//   GET /report/REL       → REL/…/report.html itself; for an rcg or replay file REL, a redirect
//                           to the player, /?replay=REL; anything else 403
#include <string>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/view/server.h"

namespace gliders::view {

/// The file name a tournament report has.
inline constexpr const char* kReportName = "report.html";

/// Relative ('/'-separated) paths of every report.html below `root`, at most `max_depth` levels
/// deep, sorted; links leaving `root` and the `skip` directory are left out.
Result<std::vector<std::string>> list_reports(const fs::path& root, int max_depth, const fs::path& skip = {});

/// The player URL that opens log `relative` (a path below the served root): "/?replay=" + the
/// path, percent-encoded as one query value.
std::string player_url(const std::string& relative);

/// The /reports page for the given report paths.
std::string reports_index_html(const std::vector<std::string>& reports);

}  // namespace gliders::view
