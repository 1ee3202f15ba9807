// `gliders player --team NAME [--host H] [--port P] [--goalie] [--version V] [--policy base|gliders|...]
//  [--reconnect UNUM] [--debug DIR] [--server-timeout S]`: one player over UDP against an
//  rcssserver-protocol server. Exit codes: 0 after the game, 1 when it could not play (no
//  answer to the init, init refused or its reply lost), 3 when the server went silent
//  mid-game (stopped, or restarted: a team does not reconnect to a new server, it exits).
#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <string>

#include "commands.h"
#include "gliders/agent/debug_stream.h"
#include "gliders/agent/decision.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/teams.h"
#include "gliders/agent/udp_runner.h"

namespace gliders::app {

namespace {
std::atomic<bool> g_player_stop{false};
extern "C" void player_on_signal(int) { g_player_stop.store(true); }

struct PlayerArgs {
  std::string team, host = "127.0.0.1", policy = "base";
  int port = 6000, reconnect = 0;
  bool goalie = false;
  double version = 19.0;
  std::string debug_dir;
  bool debug_think_time = false;
  double server_timeout = 5.0;
  int rt_deadline_ms = agent::PlayerConfig{}.rt_deadline_ms;
  int rt_repeat = agent::PlayerConfig{}.rt_repeat;
};
}  // namespace

Run add_player(CLI::App& app) {
  auto a = std::make_shared<PlayerArgs>();
  CLI::App* sub = app.add_subcommand("player", "Run one Gliders player over UDP (rcssserver protocol v18/v19).");
  sub->add_option("--team", a->team, "team name")->required();
  sub->add_option("--host", a->host, "server host")->capture_default_str();
  sub->add_option("--port", a->port, "server player port")->capture_default_str();
  sub->add_flag("--goalie", a->goalie, "connect as the goalie");
  sub->add_option("--version", a->version, "protocol version (18 or 19)")->capture_default_str()
      ->check(CLI::IsMember({18.0, 19.0}));
  sub->add_option("--policy", a->policy, "decision policy")->capture_default_str()
      ->check(CLI::IsMember(agent::team_names()));
  sub->add_option("--reconnect", a->reconnect, "reconnect as this uniform number instead of init");
  sub->add_option("--debug", a->debug_dir,
                  "write the decision debug stream (docs/debug-format.md) to DIR/<team>-<side>-<unum>.jsonl");
  sub->add_flag("--debug-think-time", a->debug_think_time, "add the wall-clock think time to each debug line");
  sub->add_option("--server-timeout", a->server_timeout, "exit when the server has been silent this many seconds")
      ->capture_default_str()->check(CLI::Range(0.1, 3600.0));
  sub->add_option("--rt-deadline", a->rt_deadline_ms,
                  "real time: act at the latest this many ms after the cycle's sense_body when its see is late")
      ->capture_default_str()->check(CLI::Range(1, 90));
  sub->add_option("--rt-repeat", a->rt_repeat,
                  "real time: send the once-per-cycle commands (body, turn_neck, view) this many more times against "
                  "lost datagrams (0: off)")
      ->capture_default_str()->check(CLI::Range(0, 3));
  return [a]() -> int {
    agent::PlayerConfig cfg;
    cfg.team = a->team;
    cfg.goalie = a->goalie;
    cfg.version = a->version;
    cfg.reconnect_unum = a->reconnect;
    cfg.rt_deadline_ms = a->rt_deadline_ms;
    cfg.rt_repeat = a->rt_repeat;
    if (!a->debug_dir.empty())
      cfg.on_trace = agent::make_debug_file_sink(a->debug_dir, {.think_time = a->debug_think_time});
    agent::PlayerAgent player(cfg, agent::make_base_brain(*agent::team_config(a->policy)));
    std::signal(SIGINT, player_on_signal);
    std::signal(SIGTERM, player_on_signal);
    agent::UdpRunnerOptions opt;
    opt.host = a->host;
    opt.port = a->port;
    opt.silence_timeout_ms = static_cast<int>(a->server_timeout * 1000.0);
    auto r = agent::run_udp(player, opt, &g_player_stop);
    if (!r) {
      fmt::print(stderr, "gliders player: {}\n", r.error().to_string());
      return 1;
    }
    const auto& s = player.stats();
    const auto& f = player.faults();
    const auto& lost = player.world().lost_commands();
    const auto& sent = player.world().sent_commands();
    fmt::print(stderr,
               "gliders player {} {}: {} thinks, mean think {:.3f} ms, {} errors, {} warnings; {} cycles predicted, {} "
               "started from a see, {} late sense_body, {} repeated; lost or late commands: {} kick, {} dash, {} turn, {} say (of {}, {}, "
               "{}, {} sent)\n",
               a->team, player.world().self().unum, s.thinks,
               s.thinks ? static_cast<double>(s.think_ns_total) / static_cast<double>(s.thinks) / 1e6 : 0.0, s.errors,
               s.warnings, f.predicted_cycles, f.see_started, f.late_sense_body, f.repeated, lost.kick, lost.dash, lost.turn, lost.say,
               sent.kick, sent.dash, sent.turn, sent.say);
    for (const auto& e : s.first_errors) fmt::print(stderr, "  {}\n", e);
    if (player.init_reply_lost())
      fmt::print(stderr, "gliders player: the reply to our init was lost; played as {} {}, read from where the server put us{}\n",
                 player.world().our_side() == agent::Side::Left ? 'l' : 'r', player.world().self().unum,
                 f.init_place_wrong ? " (a late reply said otherwise: taken)" : "");
    if (!player.failure().empty()) {
      fmt::print(stderr, "gliders player: {}\n", player.failure());
      return 1;
    }
    if (r->no_reply) {
      fmt::print(stderr, "gliders player: no answer from {}:{} to {} inits\n", a->host, a->port, r->init_attempts);
      return 1;
    }
    if (r->timed_out) {
      fmt::print(stderr, "gliders player: the server at {}:{} has been silent for {:g} s (stopped or restarted); exiting\n",
                 a->host, a->port, a->server_timeout);
      return 3;
    }
    if (player.ended_without_time_over())
      fmt::print(stderr, "gliders player: the game is over (its time_over did not arrive)\n");
    return player.connected() ? 0 : 1;
  };
}

}  // namespace gliders::app
