// `gliders report DIR`: (re)writes DIR/report.html from the tournament results in
// DIR/results.sqlite (the page `gliders tournament` writes at the end of a run).
#include <fmt/core.h>

#include <string>

#include "commands.h"
#include "gliders/tournament/report.h"

namespace gliders::app {

Run add_report(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write DIR/report.html from the tournament in DIR (results.sqlite): result table, histogram of goal "
      "differences, running mean with its 95% CI, links to the replays. `gliders view` serves it at /reports.");
  sub->add_option("dir", *dir, "tournament directory (the --out of gliders tournament)")->required();
  return [dir]() -> int {
    auto out = tournament::write_report(*dir);
    if (!out) {
      fmt::print(stderr, "gliders report: {}\n", out.error().to_string());
      return 1;
    }
    fmt::print("{}\n", out->string());
    return 0;
  };
}

}  // namespace gliders::app
