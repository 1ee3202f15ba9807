// `gliders conformance LOG.rcg[.gz] LOG.rcl[.gz] [--json]`: replays every recorded step through
// our physics and reports how many transitions match the log (see gliders/sim/conformance.h).
#include <fmt/core.h>

#include <memory>
#include <string>

#include "commands.h"
#include "gliders/sim/conformance.h"

namespace gliders::app {

Run add_conformance(CLI::App& app) {
  struct Args {
    std::string rcg, rcl;
    bool json = false;
    gliders::sim::conformance::Options opt;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("conformance", "Compare our physics with a recorded rcssserver game, step by step");
  sub->add_option("rcg", a->rcg, "game log (.rcg or .rcg.gz)")->required();
  sub->add_option("rcl", a->rcl, "text log of the same game (.rcl or .rcl.gz)")->required();
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->add_option("--pos-tol", a->opt.pos_tol, "position/velocity tolerance in metres")->capture_default_str();
  sub->add_option("--ang-tol", a->opt.ang_tol, "angle tolerance in degrees")->capture_default_str();
  sub->add_option("--worst", a->opt.worst, "number of worst cases to list")->capture_default_str();
  return [a]() {
    auto rep = gliders::sim::conformance::run_files(a->rcg, a->rcl, a->opt);
    if (!rep) {
      fmt::print(stderr, "gliders conformance: {}\n", rep.error().to_string());
      return 2;
    }
    fmt::print("{}\n", a->json ? rep->json() : rep->text());
    return 0;
  };
}

}  // namespace gliders::app
