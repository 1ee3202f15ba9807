// gliders: one executable, one subcommand per tool (server, player, coach, match, tournament,
// convert, view, conformance, bench, ...).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <utility>
#include <vector>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"gliders: RoboCup Soccer Simulation 2D team, simulator and tools"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gliders 0.1.0");

  using Adder = gliders::app::Run (*)(CLI::App&);
  const std::vector<Adder> adders = {
      gliders::app::add_params,
      gliders::app::add_conformance,
      gliders::app::add_view,
      gliders::app::add_convert,
      gliders::app::add_sensor_conformance,
      gliders::app::add_server,
      gliders::app::add_match,
      gliders::app::add_bench,
      gliders::app::add_player,
      gliders::app::add_coach,
      gliders::app::add_tournament,
      gliders::app::add_report,
      gliders::app::add_stats,
      gliders::app::add_formation,
      gliders::app::add_fidelity,
      gliders::app::add_netem,
  };
  std::vector<std::pair<CLI::App*, gliders::app::Run>> runs;
  for (Adder add : adders) {
    const auto before = app.get_subcommands({}).size();
    gliders::app::Run run = add(app);
    runs.emplace_back(app.get_subcommands({}).at(before), std::move(run));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : runs)
      if (sub->parsed()) return run();
  } catch (const std::exception& e) {
    fmt::print(stderr, "gliders: {}\n", e.what());
    return 1;
  }
  return 0;
}
