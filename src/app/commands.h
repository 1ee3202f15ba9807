#pragma once
// Each subcommand lives in its own cmd_<name>.cpp and registers itself on the CLI11 app.
// A registration returns the callback to run when its subcommand is chosen; the callback
// returns the process exit code.
#include <CLI/CLI.hpp>
#include <functional>

namespace gliders::app {

using Run = std::function<int()>;

// Add new subcommands here and in main.cpp's table.
Run add_conformance(CLI::App& app);  // cmd_conformance.cpp
Run add_params(CLI::App& app);  // cmd_params.cpp
Run add_view(CLI::App& app);  // cmd_view.cpp
Run add_convert(CLI::App& app);  // cmd_convert.cpp
Run add_sensor_conformance(CLI::App& app);  // cmd_sensor_conformance.cpp
Run add_server(CLI::App& app);  // cmd_server.cpp
Run add_match(CLI::App& app);  // cmd_match.cpp
Run add_bench(CLI::App& app);  // cmd_bench.cpp
Run add_player(CLI::App& app);  // cmd_player.cpp
Run add_coach(CLI::App& app);  // cmd_coach.cpp
Run add_tournament(CLI::App& app);  // cmd_tournament.cpp
Run add_report(CLI::App& app);  // cmd_report.cpp
Run add_stats(CLI::App& app);  // cmd_stats.cpp
Run add_formation(CLI::App& app);  // cmd_formation.cpp
Run add_fidelity(CLI::App& app);  // cmd_fidelity.cpp
Run add_netem(CLI::App& app);  // cmd_netem.cpp

}  // namespace gliders::app
