// `gliders server [--address A] [--conf FILE]... [--seed S] [server::x=y ...]`: the simulator
// over UDP, rcssserver-compatible (ports 6000/6001/6002, real-time or synch mode, logs).
#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "gliders/core/params.h"
#include "gliders/server/udp.h"

namespace gliders::app {

namespace {
struct ServerArgs {
  std::string address = "127.0.0.1";
  std::vector<std::string> confs;
  std::vector<std::string> options;
  long long seed = -1;
  std::string date;
  bool quiet = false;
  bool ws_stamp = false;
  int ws_batch_ms = 20;
  std::string cycle_timing;
};

// rcssserver 20's WebSocket options, taken out of the option list before the 19.0.0 parameter
// table sees them (they are not in its server_param message nor in the logs).
Result<void> take_ws_options(std::vector<std::string>& options, gliders::server::UdpServerConfig& cfg) {
  std::vector<std::string> rest;
  for (const std::string& o : options) {
    std::string_view v = o;
    while (v.starts_with('-')) v.remove_prefix(1);
    if (v.starts_with("server::ws_port=")) {
      const std::string n(v.substr(16));
      char* end = nullptr;
      const long port = std::strtol(n.c_str(), &end, 10);
      if (n.empty() || *end != '\0' || port < 0 || port > 65535) return fail(o, 0, "ws_port must be a port number");
      if (port > 0) cfg.ws_port = static_cast<int>(port);  // 0: off, as rcssserver
    } else if (v.starts_with("server::ws_allowed_origins=")) {
      std::string list(v.substr(27));
      if (list.size() >= 2 && (list.front() == '\'' || list.front() == '"') && list.back() == list.front())
        list = list.substr(1, list.size() - 2);
      cfg.ws_allowed_origins = gliders::server::split_origins(list);
    } else {
      rest.push_back(o);
    }
  }
  options = std::move(rest);
  return {};
}

/// The jitter of the real-time cycle starts as JSON: the intervals between consecutive starts
/// against the nominal step, and every start (ms since the server started).
std::string cycle_timing_json(const std::vector<std::int64_t>& starts_ns, int step_ms) {
  std::vector<double> dev;
  for (std::size_t i = 1; i < starts_ns.size(); ++i)
    dev.push_back(static_cast<double>(starts_ns[i] - starts_ns[i - 1]) / 1e6 - step_ms);
  double mean = 0, sq = 0, max_abs = 0;
  for (double d : dev) {
    mean += d;
    sq += d * d;
    max_abs = std::max(max_abs, std::fabs(d));
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, dev.size()));
  mean /= n;
  const double sd = std::sqrt(std::max(0.0, sq / n - mean * mean));
  std::vector<double> abs_dev;
  for (double d : dev) abs_dev.push_back(std::fabs(d));
  std::sort(abs_dev.begin(), abs_dev.end());
  const auto pct = [&](double q) {
    return abs_dev.empty() ? 0.0 : abs_dev[std::min(abs_dev.size() - 1, static_cast<std::size_t>(q * static_cast<double>(abs_dev.size())))];
  };
  // Drift: where the last start is against where it should be.
  const double drift = starts_ns.size() < 2 ? 0.0
                       : static_cast<double>(starts_ns.back() - starts_ns.front()) / 1e6 -
                             static_cast<double>(starts_ns.size() - 1) * step_ms;
  std::string out = fmt::format(
      "{{\"cycles\":{},\"step_ms\":{},\"interval_dev_ms\":{{\"mean\":{:.4f},\"sd\":{:.4f},\"p50_abs\":{:.4f},"
      "\"p99_abs\":{:.4f},\"max_abs\":{:.4f}}},\"drift_ms\":{:.3f},\"start_ms\":[",
      starts_ns.size(), step_ms, mean, sd, pct(0.5), pct(0.99), max_abs, drift);
  for (std::size_t i = 0; i < starts_ns.size(); ++i)
    out += fmt::format("{}{:.3f}", i ? "," : "", static_cast<double>(starts_ns[i]) / 1e6);
  out += "]}\n";
  return out;
}

std::atomic<gliders::server::UdpServer*> g_server{nullptr};
extern "C" void on_signal(int) {
  if (auto* s = g_server.load()) s->request_stop();
}
}  // namespace

Run add_server(CLI::App& app) {
  auto args = std::make_shared<ServerArgs>();
  CLI::App* sub = app.add_subcommand(
      "server",
      "The simulator over UDP (rcssserver 19 protocol): players and monitors on server::port (6000), "
      "offline coach on server::coach_port (6001), online coaches on server::olcoach_port (6002); "
      "real-time or server::synch_mode=true; logs as rcssserver (incomplete.rcg renamed at the end). "
      "server::ws_port=P adds rcssserver 20's WebSocket monitor port (ws://ADDRESS:P/monitor, the JSON "
      "monitor protocol with (dispinit version -1)); server::ws_allowed_origins='a,b' limits the browsers' "
      "origins.");
  sub->add_option("--address", args->address, "address to bind")->capture_default_str();
  sub->add_option("--conf", args->confs, "rcssserver-style conf file(s) (server.conf / player.conf)");
  sub->add_option("--seed", args->seed, "simulator seed (default: the time, as rcssserver)");
  sub->add_option("--date", args->date, "date prefix of the log names (default: start time, log_date_format)");
  sub->add_flag("--quiet", args->quiet, "no progress output");
  sub->add_flag("--ws-stamp", args->ws_stamp,
                "benchmarks: every JSON show on the WebSocket port carries \"sent_at\" (Unix ms) for latency figures");
  sub->add_option("--ws-batch-ms", args->ws_batch_ms,
                  "the batched WebSocket framing (gliders.batch.v1): one write per watcher at most this often")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--cycle-timing", args->cycle_timing,
                  "real time: write the cycle starts and their jitter (JSON) to this file at the end");
  sub->add_option("options", args->options, "server::NAME=VALUE / player::NAME=VALUE options");
  return [args]() -> int {
    server::UdpServerConfig cfg;
    cfg.address = args->address;
    cfg.ws_stamp_shows = args->ws_stamp;
    cfg.ws_batch_interval_ms = args->ws_batch_ms;
    if (auto ws = take_ws_options(args->options, cfg); !ws) {
      fmt::print(stderr, "gliders server: {}\n", ws.error().to_string());
      return 2;
    }
    ServerParams& sp = cfg.stadium.sp;
    PlayerParams& pp = cfg.stadium.pp;
    for (const auto& path : args->confs) {
      std::ifstream in(path);
      if (!in) {
        fmt::print(stderr, "gliders server: cannot read {}\n", path);
        return 2;
      }
      std::stringstream ss;
      ss << in.rdbuf();
      auto w = apply_conf(ss.str(), path, sp, pp);
      if (!w) {
        fmt::print(stderr, "gliders server: {}\n", w.error().to_string());
        return 2;
      }
      for (const auto& m : *w) fmt::print(stderr, "warning: {}\n", m);
    }
    auto w = apply_options(args->options, sp, pp);
    if (!w) {
      fmt::print(stderr, "gliders server: {}\n", w.error().to_string());
      return 2;
    }
    for (const auto& m : *w) fmt::print(stderr, "warning: {}\n", m);
    const std::time_t now = std::time(nullptr);
    cfg.stadium.seed = args->seed >= 0 ? static_cast<std::uint64_t>(args->seed) : static_cast<std::uint64_t>(now);
    char buf[64];
    std::tm tm{};
    localtime_r(&now, &tm);
    if (args->date.empty()) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
      // log_date_format is the user's strftime format, as rcssserver takes it.
      cfg.stadium.log_date = std::strftime(buf, sizeof buf, sp.log_date_format.c_str(), &tm) ? buf : "";
#pragma GCC diagnostic pop
    } else {
      cfg.stadium.log_date = args->date;
    }
    cfg.stadium.result_date = std::strftime(buf, sizeof buf, "%Y%m%d%H%M", &tm) ? buf : "";
    cfg.print_progress = !args->quiet;
    server::UdpServer srv(cfg);
    if (auto r = srv.bind(); !r) {
      fmt::print(stderr, "gliders server: {}\n", r.error().to_string());
      return 1;
    }
    const auto ports = srv.ports();
    if (!args->quiet)
      fmt::print(stderr, "gliders server: {} players/monitors {} trainer {} online coach {} ({})\n", args->address,
                 ports.player, ports.trainer, ports.online_coach, sp.synch_mode ? "synch mode" : "real time");
    if (ports.ws)
      fmt::print(stderr, "gliders server: WebSocket monitors at ws://{}:{}/monitor\n", args->address, ports.ws);
    g_server.store(&srv);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    auto r = srv.run();
    g_server.store(nullptr);
    if (!r) {
      fmt::print(stderr, "gliders server: {}\n", r.error().to_string());
      return 1;
    }
    const auto& W = srv.stadium().world();
    fmt::print("{} {} - {} {}\n", W.teams[0].name.empty() ? "null" : W.teams[0].name, W.teams[0].score,
               W.teams[1].score, W.teams[1].name.empty() ? "null" : W.teams[1].name);
    if (!r->rcg.empty()) fmt::print("rcg: {}\n", r->rcg);
    if (!args->cycle_timing.empty()) {
      std::ofstream(args->cycle_timing) << cycle_timing_json(srv.cycle_starts_ns(), sp.simulator_step * std::max(1, sp.slow_down_factor));
    }
    if (!r->rcl.empty()) fmt::print("rcl: {}\n", r->rcl);
    return 0;
  };
}

}  // namespace gliders::app
