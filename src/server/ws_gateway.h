#pragma once
// The WebSocket monitor port of `gliders server` (rcssserver 20's server::ws_port): monitors
// connect to ws://HOST:PORT/monitor and speak the monitor protocol in text messages, one
// message per datagram (JSON with `(dispinit version -1)`, log/monitor_json.h). Boost.Beast on
// its own I/O thread; the UDP runner's loop takes the messages as events and hands its output
// over without ever waiting: a browser that reads too slowly gets its show frames dropped,
// and is closed when even its other messages pile up.
//
// Our own player may ask for the subprotocol "gliders.batch.v1" (Sec-WebSocket-Protocol): it
// then gets every message queued within batch_interval_ms as one WebSocket text message, the
// monitor messages joined by '\n' (JSON has no raw newline). A synch-mode match makes 100-200
// shows a second; sending each to each browser is one TCP send per browser and show, most of
// the gateway's cost (docs/benchmarks.md), while a page draws at most 60 frames a second.
// Monitors without the subprotocol (rcssmonitor-web) get one message per datagram, at once.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/server/stadium.h"

namespace gliders::server {

struct WsGatewayOptions {
  std::string address = "127.0.0.1";
  int port = 0;  ///< 0 = any free port
  /// Origins a browser may connect from (exact match, as rcssserver's ws_allowed_origins);
  /// empty = any. A request without an Origin header (not a browser) is always accepted.
  std::vector<std::string> allowed_origins;
  std::size_t drop_shows_above = 64 * 1024;     ///< queued bytes from which new shows are dropped
  std::size_t close_above = 4 * 1024 * 1024;    ///< queued bytes at which the connection is closed
  /// Benchmarks: each JSON show gets "sent_at" (Unix time in ms, when it was handed over), so a
  /// browser can measure show-to-screen latency (bench/live_bench.mjs).
  bool stamp_shows = false;
  /// "gliders.batch.v1" connections: one write per connection at most this often.
  int batch_interval_ms = 20;
};

/// The subprotocol of batched connections (see above).
inline constexpr const char* kBatchSubprotocol = "gliders.batch.v1";

struct WsEvent {
  enum class Kind : std::uint8_t { Opened, Text, Closed };
  Kind kind = Kind::Text;
  Endpoint ep = 0;
  std::string text;
};

struct WsStats {
  std::uint64_t sent = 0;     ///< messages written to sockets
  std::uint64_t dropped = 0;  ///< show messages dropped for slow readers
};

class WsGateway {
 public:
  /// Connections get the endpoints first_id, first_id + 1, ... (apart from the UDP ones).
  WsGateway(WsGatewayOptions options, Endpoint first_id);
  ~WsGateway();
  WsGateway(const WsGateway&) = delete;
  WsGateway& operator=(const WsGateway&) = delete;

  /// Binds and starts the I/O thread; the port actually bound.
  Result<int> start();
  /// Readable (poll) while events wait; take_events() empties it.
  int wake_fd() const;
  std::vector<WsEvent> take_events();
  bool owns(Endpoint ep) const { return ep >= first_id_; }
  /// Queues a message; never blocks.
  void send(Endpoint ep, std::string text);
  /// One message for several connections (a show for every JSON monitor): stored once and
  /// shared by their queues.
  struct Broadcast {
    std::vector<Endpoint> to;
    std::string text;
  };
  /// Queues a whole flush's messages in one hand-over to the I/O thread; never blocks.
  void send(std::vector<Broadcast> batch);
  WsStats stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  Endpoint first_id_;
};

}  // namespace gliders::server
