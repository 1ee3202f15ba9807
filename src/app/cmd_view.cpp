// gliders view [DIR] [--host H] [--port P]: serves the HTML5 log player and the replays and rcg
// logs found below DIR (rcg logs are converted to replays on demand, into a cache directory).
#include <fmt/core.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <pthread.h>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "commands.h"
#include "gliders/log/decision_log.h"
#include "gliders/log/rcg.h"
#include "gliders/log/replay.h"
#include "gliders/log/stats.h"
#include "gliders/view/formations.h"
#include "gliders/view/decision_tail.h"
#include "gliders/view/live.h"
#include "gliders/view/reports.h"
#include "gliders/view/server.h"

namespace gliders::app {

namespace {

// The converter behind /api/replay for rcg logs: the log module's reader and replay encoder.
// Its warnings (a log cut by a crash, bad debug lines) go to stderr: the replay is still served.
Result<void> convert_rcg(const std::filesystem::path& rcg, const std::filesystem::path& out) {
  std::vector<Error> warnings;
  auto done = log::convert_rcg_to_replay(rcg.string(), out.string(), "", &warnings);
  for (const Error& w : warnings) fmt::print(stderr, "gliders view: warning: {}\n", w.to_string());
  return done;
}

// What convert_rcg reads besides the rcg: the debug stream it attaches (part of the cache key).
std::vector<std::filesystem::path> conversion_inputs(const std::filesystem::path& rcg) {
  const std::string stream = log::decision_logs_next_to(rcg.string());
  if (stream.empty()) return {};
  return {stream};
}

// The match statistics behind /api/stats (docs/stats.md).
Result<std::string> rcg_stats(const std::filesystem::path& rcg) {
  auto game = log::read_rcg(rcg.string());
  if (!game) return tl::unexpected(game.error());
  return log::stats_json(log::compute_stats(*game));
}

}  // namespace

Run add_view(CLI::App& app) {
  struct Options {
    std::string dir = ".";
    std::string host = "127.0.0.1";
    int port = 8080;
    std::string cache;
    std::string web;
    int depth = 6;
    std::string formations;
    std::string open;
    std::string live;
    int live_version = 5;
    std::string live_debug;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("view", "Serve the HTML5 log player for the replays and rcg logs in DIR");
  sub->add_option("dir", opt->dir, "Directory searched (recursively) for *.glr replays and *.rcg[.gz] logs")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--host", opt->host, "Address to listen on")->capture_default_str();
  sub->add_option("--port", opt->port, "TCP port (0 = any free port; the chosen one is printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--cache", opt->cache,
                  "Directory for replays converted from rcg logs (default $XDG_CACHE_HOME/gliders/view)");
  sub->add_option("--web", opt->web, "Directory of the player's files (default: found automatically)");
  sub->add_option("--formations", opt->formations,
                  "The team's formation directory, shown and saved by the editor at /formation beside those below "
                  "DIR (default $GLIDERS_FORMATIONS_DIR, else team/formations of the repository or install)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--open", opt->open,
                  "A log below DIR (relative path) that the bare page / opens on (a redirect to /?replay=REL)");
  sub->add_option("--live", opt->live,
                  "HOST:PORT of a running rcssserver 19 (ours or the real one): watch and referee it live in the "
                  "player (/?live=); this monitor's shows go to the browsers, their referee commands to the server");
  sub->add_option("--live-debug", opt->live_debug,
                  "DIR where our running players write their decision streams (gliders player --debug DIR): "
                  "the live page draws them (/api/live/decisions)");
  sub->add_option("--live-version", opt->live_version, "monitor protocol of --live")
      ->check(CLI::Range(3, 5))
      ->capture_default_str();
  sub->add_option("--depth", opt->depth, "Directory levels searched below DIR")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();

  return [opt]() -> int {
    view::ServerOptions o;
    o.root = opt->dir;
    o.host = opt->host;
    o.port = opt->port;
    o.max_depth = opt->depth;
    o.conversion_inputs = conversion_inputs;
    o.stats = rcg_stats;
    o.open_replay = opt->open;
    o.cache_dir = opt->cache.empty() ? view::default_cache_dir() : std::filesystem::path(opt->cache);
    std::error_code ec;
    o.web_dir = opt->web.empty() ? view::default_web_dir(std::filesystem::read_symlink("/proc/self/exe", ec))
                                 : std::filesystem::path(opt->web);
    o.formations_dir = opt->formations.empty()
                           ? view::default_formations_dir(std::filesystem::read_symlink("/proc/self/exe", ec))
                           : std::filesystem::path(opt->formations);

    // Block SIGINT/SIGTERM in every thread (the server's workers inherit the mask); one watcher
    // thread waits for them and stops the server, since stop() is not async-signal-safe.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    std::unique_ptr<view::LiveRelay> relay;
    if (!opt->live.empty()) {
      const auto colon = opt->live.rfind(':');
      view::LiveRelayOptions lo;
      lo.host = colon == std::string::npos ? opt->live : opt->live.substr(0, colon);
      lo.port = colon == std::string::npos ? 6000 : std::atoi(opt->live.c_str() + colon + 1);
      lo.version = opt->live_version;
      relay = std::make_unique<view::LiveRelay>(lo);
      if (auto r = relay->start(); !r) {
        fmt::print(stderr, "gliders view: {}\n", r.error().to_string());
        return 1;
      }
      o.live = relay.get();
    }
    std::unique_ptr<view::DecisionTail> tail;
    if (!opt->live_debug.empty()) {
      view::DecisionTailOptions to;
      to.dir = opt->live_debug;
      tail = std::make_unique<view::DecisionTail>(std::move(to));
      if (auto r = tail->start(); !r) {
        fmt::print(stderr, "gliders view: {}\n", r.error().to_string());
        return 1;
      }
      o.decisions = tail.get();
    }
    view::Server server(o, convert_rcg);
    auto port = server.bind();
    if (!port) {
      fmt::print(stderr, "gliders view: {}\n", port.error().to_string());
      return 1;
    }
    fmt::print("gliders view: serving {} at http://{}:{}/ (player files {}, cache {})\n",
               std::filesystem::weakly_canonical(o.root, ec).string(), o.host, *port, o.web_dir.string(),
               o.cache_dir.string());
    fmt::print("gliders view: formation editor at http://{}:{}/formation (team formations {})\n", o.host, *port,
               o.formations_dir.string());
    if (!o.open_replay.empty())
      fmt::print("gliders view: the page opens on {}: http://{}:{}{}\n", o.open_replay, o.host, *port,
                 view::player_url(o.open_replay));
    if (relay)
      fmt::print("gliders view: live from {} (monitor protocol {}) at http://{}:{}/?live=\n", opt->live,
                 opt->live_version, o.host, *port);
    if (auto reports = view::list_reports(o.root, o.max_depth, o.cache_dir); reports && !reports->empty())
      fmt::print("gliders view: {} tournament report(s) at http://{}:{}/reports\n", reports->size(), o.host, *port);
    std::fflush(stdout);

    std::thread watcher([&server, &relay, &tail, signals] {
      int sig = 0;
      sigwait(&signals, &sig);
      if (relay) relay->stop();  // ends the event streams, which would hold the server's workers
      if (tail) tail->stop();
      server.stop();
    });
    auto ran = server.run();
    // run() returns after stop() (signal) or on a listen failure; wake the watcher either way.
    pthread_kill(watcher.native_handle(), SIGTERM);
    watcher.join();
    if (!ran) {
      fmt::print(stderr, "gliders view: {}\n", ran.error().to_string());
      return 1;
    }
    return 0;
  };
}

}  // namespace gliders::app
