// `gliders sensor-conformance DIR [--examples N]`: regenerates, from the rcg in DIR, the
// sense_body and see messages of every player*.txt(.gz) transcript there and reports how many
// match (see gliders/sim/sensor_conformance.h), e.g. DIR = ../shared/fixtures/transcripts.
// Exit code 0 when every message matches, 1 otherwise, 2 on unreadable input.
#include <fmt/core.h>

#include <memory>
#include <string>

#include "commands.h"
#include "gliders/sim/sensor_conformance.h"

namespace gliders::app {

Run add_sensor_conformance(CLI::App& app) {
  struct Args {
    std::string dir;
    std::size_t examples = 10;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "sensor-conformance", "Compare our sense_body/see messages with recorded rcssserver transcripts");
  sub->add_option("dir", a->dir, "directory with one .rcg(.gz) and the player*.txt(.gz) transcripts")
      ->required();
  sub->add_option("--examples", a->examples, "number of mismatches to list")->capture_default_str();
  return [a]() {
    auto rep = gliders::sim::check_sensor_conformance_dir(a->dir, a->examples);
    if (!rep) {
      fmt::print(stderr, "gliders sensor-conformance: {}\n", rep.error().to_string());
      return 2;
    }
    fmt::print("{}", gliders::sim::format_sensor_conformance(*rep));
    const bool all = rep->sense_body.match == rep->sense_body.total && rep->see.match == rep->see.total;
    return all ? 0 : 1;
  };
}

}  // namespace gliders::app
