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
  double server_timeout = 5.0;
};
}  // namespace

Run add_coach(CLI::App& app) {
  auto a = std::make_shared<CoachArgs>();
  CLI::App* sub = app.add_subcommand("coach", "Run the Gliders online coach over UDP (olcoach port).");
  sub->add_option("--team", a->team, "team name")->required();
  sub->add_option("--host", a->host, "server host")->capture_default_str();
  sub->add_option("--port", a->port, "server online-coach port")->capture_default_str();
  sub->add_option("--version", a->version, "protocol version")->capture_default_str();
  sub->add_option("--server-timeout", a->server_timeout, "exit when the server has been silent this many seconds")
      ->capture_default_str()->check(CLI::Range(0.1, 3600.0));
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
    opt.silence_timeout_ms = static_cast<int>(a->server_timeout * 1000.0);
    auto r = agent::run_udp(coach, opt, &g_coach_stop);
    if (!r) {
      fmt::print(stderr, "gliders coach: {}\n", r.error().to_string());
      return 1;
    }
    for (const auto& e : coach.error_texts()) fmt::print(stderr, "  {}\n", e);
    if (!coach.connected() && coach.finished()) {
      fmt::print(stderr, "gliders coach: the server refused the init\n");
      return 1;
    }
    if (r->no_reply) {
      fmt::print(stderr, "gliders coach: no answer from {}:{} to {} inits\n", a->host, a->port, r->init_attempts);
      return 1;
    }
    if (r->timed_out) {
      fmt::print(stderr, "gliders coach: the server at {}:{} has been silent for {:g} s (stopped or restarted); exiting\n",
                 a->host, a->port, a->server_timeout);
      return 3;
    }
    if (coach.ended_without_time_over())
      fmt::print(stderr, "gliders coach: the game is over (its time_over did not arrive)\n");
    return 0;
  };
}

}  // namespace gliders::app
