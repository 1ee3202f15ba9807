// `gliders netem --listen L --server-port P [faults] [-- SERVER COMMAND...]`: a fault-injecting
// UDP proxy between clients and a server (net/netem.h): ports L..L+N-1 forward to P..P+N-1.
// --transcripts DIR records every client's datagrams (net/netem.h). With a server command it
// also runs the server (in its own session), can stop it mid-game and start it again, and ends
// when the server ends.
#include <fmt/core.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "gliders/net/netem.h"
#include "gliders/tournament/process.h"

namespace gliders::app {

namespace {
std::atomic<bool> g_netem_stop{false};
extern "C" void netem_on_signal(int) { g_netem_stop.store(true); }

struct NetemArgs {
  int listen = 0, server_port = 6000, ports = 3;
  std::string server_host = "127.0.0.1";
  double loss = 0, duplicate = 0;
  int delay = 0, jitter = 0;
  double loss_up = -1, loss_down = -1, dup_up = -1, dup_down = -1;
  int delay_up = -1, delay_down = -1, jitter_up = -1, jitter_down = -1;
  std::uint64_t seed = 1;
  int spare_first = 0, drop_first_up = 0, drop_first_down = 0;
  double duration = 3600, stop_server_at = -1, restart_after = -1, linger = 1.0;
  std::string log, stats, server_out, transcripts;
  std::vector<std::string> server;
};

net::Faults faults(double loss, double dup, int delay, int jitter) {
  return net::Faults{.loss = loss, .duplicate = dup, .delay_ms = delay, .jitter_ms = jitter};
}
template <class T>
T pick(T specific, T both) {
  return specific >= 0 ? specific : both;
}
}  // namespace

Run add_netem(CLI::App& app) {
  auto a = std::make_shared<NetemArgs>();
  CLI::App* sub = app.add_subcommand(
      "netem", "Fault-injecting UDP proxy (loss, delay, jitter, duplication); optionally runs the server behind it.");
  sub->add_option("--listen", a->listen, "first listen port on 127.0.0.1")->required();
  sub->add_option("--server-host", a->server_host, "server host")->capture_default_str();
  sub->add_option("--server-port", a->server_port, "the server's first port")->capture_default_str();
  sub->add_option("--ports", a->ports, "consecutive ports forwarded (3: players, trainer, online coach)")
      ->capture_default_str()->check(CLI::Range(1, 16));
  const auto prob = CLI::Range(0.0, 1.0);
  const auto ms = CLI::Range(0, 60000);
  sub->add_option("--loss", a->loss, "drop probability, both directions")->check(prob);
  sub->add_option("--loss-up", a->loss_up, "drop probability client -> server")->check(prob);
  sub->add_option("--loss-down", a->loss_down, "drop probability server -> client")->check(prob);
  sub->add_option("--duplicate", a->duplicate, "duplication probability, both directions")->check(prob);
  sub->add_option("--duplicate-up", a->dup_up, "duplication probability client -> server")->check(prob);
  sub->add_option("--duplicate-down", a->dup_down, "duplication probability server -> client")->check(prob);
  sub->add_option("--delay", a->delay, "one-way delay (ms), both directions")->check(ms);
  sub->add_option("--delay-up", a->delay_up, "delay client -> server (ms)")->check(ms);
  sub->add_option("--delay-down", a->delay_down, "delay server -> client (ms)")->check(ms);
  sub->add_option("--jitter", a->jitter, "delay jitter (ms): uniform in delay +- jitter")->check(ms);
  sub->add_option("--jitter-up", a->jitter_up, "jitter client -> server (ms)")->check(ms);
  sub->add_option("--jitter-down", a->jitter_down, "jitter server -> client (ms)")->check(ms);
  sub->add_option("--seed", a->seed, "seed of the fault draws")->capture_default_str();
  sub->add_option("--spare-first", a->spare_first,
                  "never drop the first N datagrams of a client in each direction (a reliable init)")
      ->capture_default_str();
  sub->add_option("--drop-first-up", a->drop_first_up,
                  "always drop the first N datagrams of each client to the server (a lost init)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--drop-first-down", a->drop_first_down,
                  "always drop the first N datagrams of the server to each client (a lost init reply)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--duration", a->duration, "stop after this many seconds")->capture_default_str();
  sub->add_option("--log", a->log, "write one line per datagram (time dir client action delay bytes text)");
  sub->add_option("--transcripts", a->transcripts,
                  "write each client's datagrams to DIR/player07.txt, coach.txt ... (the fixtures' transcript format)");
  sub->add_option("--stats", a->stats, "write the counts as JSON to this file (also printed on stdout)");
  sub->add_option("--stop-server-at", a->stop_server_at, "with a server command: stop the server after S seconds");
  sub->add_option("--restart-server-after", a->restart_after,
                  "with --stop-server-at: start the server again S seconds after stopping it");
  sub->add_option("--server-out", a->server_out, "with a server command: its stdout and stderr go here");
  sub->add_option("--linger", a->linger, "seconds to keep forwarding after the server ended")->capture_default_str();
  sub->add_option("server", a->server, "server command line, after --");
  return [a]() -> int {
    net::NetemConfig cfg;
    cfg.upstream_host = a->server_host;
    for (int i = 0; i < a->ports; ++i)
      cfg.ports.push_back({.listen = a->listen == 0 ? 0 : a->listen + i, .upstream = a->server_port + i});
    cfg.up = faults(pick(a->loss_up, a->loss), pick(a->dup_up, a->duplicate), pick(a->delay_up, a->delay),
                    pick(a->jitter_up, a->jitter));
    cfg.down = faults(pick(a->loss_down, a->loss), pick(a->dup_down, a->duplicate), pick(a->delay_down, a->delay),
                      pick(a->jitter_down, a->jitter));
    cfg.seed = a->seed;
    cfg.spare_first = a->spare_first;
    cfg.drop_first_up = a->drop_first_up;
    cfg.drop_first_down = a->drop_first_down;
    cfg.log_path = a->log;
    cfg.transcript_dir = a->transcripts;
    net::Netem proxy(cfg);
    if (auto r = proxy.bind(); !r) {
      fmt::print(stderr, "gliders netem: {}\n", r.error().to_string());
      return 1;
    }
    std::signal(SIGINT, netem_on_signal);
    std::signal(SIGTERM, netem_on_signal);
    const auto limit = std::chrono::milliseconds(static_cast<std::int64_t>(a->duration * 1000.0));
    std::thread forward([&] { proxy.run(limit); });

    tournament::SpawnOptions so;
    so.stdout_path = so.stderr_path = a->server_out;
    so.death_signal = SIGTERM;  // the server does not outlive the harness
    pid_t server = -1;
    int exit_code = 0;
    auto start_server = [&]() -> bool {
      auto pid = tournament::spawn_process(a->server, so);
      if (!pid) {
        fmt::print(stderr, "gliders netem: cannot start the server: {}\n", pid.error().to_string());
        return false;
      }
      server = *pid;
      return true;
    };
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    if (!a->server.empty()) {
      if (!start_server()) {
        proxy.stop();
        forward.join();
        return 1;
      }
      bool stopped = false, restarted = false;
      double stopped_at = 0;
      while (!g_netem_stop.load() && elapsed() < a->duration) {
        int status = 0;
        if (server > 0 && tournament::reap(server, status)) {
          server = -1;
          if (!stopped || restarted) {
            // The server ended by itself: let the last datagrams through, then end.
            std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(a->linger * 1000)));
            break;
          }
        }
        if (!stopped && a->stop_server_at >= 0 && elapsed() >= a->stop_server_at) {
          if (server > 0) tournament::kill_session(server, 1.0);
          server = -1;
          stopped = true;
          stopped_at = elapsed();
          fmt::print(stderr, "gliders netem: stopped the server at {:.1f} s\n", stopped_at);
          if (a->restart_after < 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(a->linger * 1000)));
            break;
          }
        }
        if (stopped && !restarted && a->restart_after >= 0 && elapsed() >= stopped_at + a->restart_after) {
          if (!start_server()) {
            exit_code = 1;
            break;
          }
          restarted = true;
          fmt::print(stderr, "gliders netem: restarted the server at {:.1f} s\n", elapsed());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      if (server > 0) tournament::kill_session(server, 1.0);
    } else {
      while (!g_netem_stop.load() && elapsed() < a->duration)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    proxy.stop();
    forward.join();
    const std::string json = net::stats_json(proxy.stats());
    fmt::print("{}\n", json);
    if (!a->stats.empty()) std::ofstream(a->stats) << json << "\n";
    return exit_code;
  };
}

}  // namespace gliders::app
