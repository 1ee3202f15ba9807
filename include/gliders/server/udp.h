#pragma once
// The UDP runner of `gliders server`: three shared ports (players/monitors, offline coach,
// online coaches) on one address, a new reply socket per accepted client (as rcssserver), and
// the two timers around the Stadium: real time (10 ms ticks paced by a steady clock) and synch
// mode (no pacing; the think phase waits for every (done) or think_timeout_ms).
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/server/stadium.h"

namespace gliders::server {

struct UdpServerConfig {
  std::string address = "127.0.0.1";
  StadiumOptions stadium;   ///< ports from stadium.sp.port / coach_port / olcoach_port (0 = ephemeral)
  int think_timeout_ms = 1250;
  bool print_progress = false;  ///< "Someone missed a cycle at T" etc. on stderr
  /// WebSocket monitor port on `address` (rcssserver 20's server::ws_port, ws://ADDR:P/monitor);
  /// nullopt = none, 0 = any free port.
  std::optional<int> ws_port;
  std::vector<std::string> ws_allowed_origins;  ///< empty = any (see WsGatewayOptions)
  bool ws_stamp_shows = false;  ///< benchmarks: "sent_at" in every JSON show (WsGatewayOptions)
  int ws_batch_interval_ms = 20;  ///< the batched framing's pacing (WsGatewayOptions::batch_interval_ms)
};

/// server::ws_allowed_origins: "a, b,c" → {"a", "b", "c"} (blanks and tabs around each item
/// trimmed, empty items skipped).
std::vector<std::string> split_origins(const std::string& list);

struct UdpPorts {
  int player = 0, trainer = 0, online_coach = 0;
  int ws = 0;  ///< the WebSocket monitor port, 0 = none
};

class UdpServer {
 public:
  explicit UdpServer(UdpServerConfig config);
  ~UdpServer();
  /// Binds the three shared sockets; after this ports() gives the real port numbers.
  Result<void> bind();
  UdpPorts ports() const;
  /// Plays until the Stadium finishes or request_stop(); closes the logs and returns their paths.
  Result<LogPaths> run();
  /// Thread- and signal-safe.
  void request_stop() { stop_.store(true); }
  const Stadium& stadium() const;
  /// Show messages the WebSocket port dropped for browsers that read too slowly.
  std::uint64_t ws_dropped_shows() const;
  /// Real time: when each simulation step's datagrams went out, in ns since run() started
  /// (the cycle starts whose jitter `gliders server --cycle-timing` reports).
  const std::vector<std::int64_t>& cycle_starts_ns() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
};

}  // namespace gliders::server
