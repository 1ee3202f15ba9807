// `gliders coach --team NAME [--host H] [--port 6002] [--version V]`: the online coach over UDP.
#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <string>

#include "commands.h"
#include "gliders/agent/coach_agent.h"
#include "gliders/agent/udp_runner.h"

namespace gliders::app {

namespace {
std::atomic<bool> g_coach_stop{false};
extern "C" void coach_on_signal(int) { g_coach_stop.store(true); }

struct CoachArgs {
  std::string team, host = "127.0.0.1";
  int port = 6002;
  double version = 19.0;
};
}  // namespace

Run add_coach(CLI::App& app) {
  auto a = std::make_shared<CoachArgs>();
  CLI::App* sub = app.add_subcommand("coach", "Run the Gliders online coach over UDP (olcoach port).");
  sub->add_option("--team", a->team, "team name")->required();
  sub->add_option("--host", a->host, "server host")->capture_default_str();
  sub->add_option("--port", a->port, "server online-coach port")->capture_default_str();
  sub->add_option("--version", a->version, "protocol version")->capture_default_str();
  return [a]() -> int {
    agent::CoachConfig cfg;
    cfg.team = a->team;
    cfg.version = a->version;
    agent::CoachAgent coach(cfg);
    std::signal(SIGINT, coach_on_signal);
    std::signal(SIGTERM, coach_on_signal);
    agent::UdpRunnerOptions opt;
    opt.host = a->host;
    opt.port = a->port;
    auto r = agent::run_udp(coach, opt, &g_coach_stop);
    if (!r) {
      fmt::print(stderr, "gliders coach: {}\n", r.error().to_string());
      return 1;
    }
    for (const auto& e : coach.error_texts()) fmt::print(stderr, "  {}\n", e);
    return 0;
  };
}

}  // namespace gliders::app
