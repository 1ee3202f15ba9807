#pragma once
// The sans-I/O match orchestration of `gliders server`: the World plus the registry of
// connected clients (players, online coaches, the offline coach/trainer, monitors), driven in
// virtual time by 10 ms ticks exactly as rcssserver's timers do (spec §1.3-§1.7), producing
// the outbound datagrams of every client and writing the rcg (v6 text) and rcl logs.
// No sockets and no clocks: the UDP runners (udp.h) and the in-process fast mode (match.h)
// both drive this one class, so a client sees the same text either way.
//
// Driving it:
//   - Every datagram that arrives is given to receive(); it is queued and executed in the next
//     receive phase (receive_phase(): known clients in a shuffled order, all pending datagrams
//     of one client at a time, then new connections, as §1.5a).
//   - tick() advances the virtual clock by 10 ms and runs what is due at that time: receive
//     phase (real-time mode only), step, sense_body, visuals, coach visuals, and in synch mode
//     the start of a think phase (`(think)` to every awaited client).
//   - In synch mode, while thinking() is true the driver calls receive()/receive_phase() until
//     barrier_met() (every awaited client sent `(done)`) or its timeout, then end_think().
//   - take_outgoing() hands over the datagrams produced so far (text without the NUL), in
//     production order.
//   - finished() once the game is over (auto mode: game_over_wait after time_over; without
//     auto mode: when time_over is reached and `stop_at_time_over` is set); close() writes the
//     result message, closes and renames the logs.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/client.h"
#include "gliders/core/params.h"
#include "gliders/sim/world.h"

namespace gliders::server {

/// The adapter's name for a remote address (UDP: one per ip:port; fast mode: one per Client).
using Endpoint = std::uint64_t;

/// One outbound datagram.
struct Datagram {
  Endpoint to = 0;
  std::string text;  ///< without the trailing NUL (the UDP runner appends it)
  /// Send it from the shared port the client wrote to, not from its own reply socket
  /// (the answer to a known client writing to the shared port).
  bool from_shared_port = false;
  /// zlib level the client asked for with `(compression N)` (compression.h), -1 = plain.
  /// The UDP runner compresses; the in-process fast mode hands the plain text over.
  int compression = -1;
  /// A binary record (v1/v2 monitors, binary_monitor.h): sent as is, without the NUL.
  bool binary = false;
};

enum class ClientKind : std::uint8_t { None, Player, OnlineCoach, Trainer, Monitor };

struct StadiumOptions {
  ServerParams sp;  ///< port numbers, synch_mode, auto_mode, logs ... as rcssserver options
  PlayerParams pp;
  std::uint64_t seed = 1;  ///< simulator seed (rcssserver: time(0)); also the hetero seed
                           ///< when pp.random_seed < 0
  /// The date text of the log file names (rcssserver: the start time through log_date_format,
  /// e.g. "20261214033454-") and of the `(result YYYYMMDDHHMM ...)` message. The real server
  /// takes the wall clock; fast mode passes a fixed value so that the bytes repeat.
  std::string log_date = "20260101000000-";
  std::string result_date = "202601010000";
  /// Without auto mode: finish as soon as time_over is reached (fast mode, tests).
  bool stop_at_time_over = false;
  /// Write the logs (also subject to sp.game_logging / sp.text_logging). Off for unit tests
  /// that do not look at files.
  bool write_logs = true;
  /// Datagrams of known clients end in a NUL; one without gets rcssserver's
  /// `(warning message_not_null_terminated)` (v8+ clients, monitors v2+) and is executed
  /// anyway. On in the UDP runner; fast mode hands over text without NULs.
  bool warn_unterminated = false;
};

/// What close() wrote.
struct LogPaths {
  std::string rcg;  ///< "" when no game log was written
  std::string rcl;
};

class Stadium {
 public:
  explicit Stadium(StadiumOptions opts);
  ~Stadium();
  Stadium(const Stadium&) = delete;
  Stadium& operator=(const Stadium&) = delete;

  // ---- input ----
  /// Queues a datagram from `from`. `port` = the shared port it arrived on (player, trainer or
  /// online coach port); `own_socket` = it arrived on the client's own reply socket instead.
  void receive(Endpoint from, ServerPort port, bool own_socket, std::string_view text);
  /// Runs the receive phase now (§1.5a) on everything queued.
  void receive_phase();
  /// The remote end went away (socket error): the client is disabled and removed.
  void disconnect(Endpoint ep);
  /// `ep` is a connection of the WebSocket monitor port (rcssserver 20's server::ws_port):
  /// its `(dispinit version -1)` is accepted and served the JSON monitor protocol
  /// (log/monitor_json.h); over UDP -1 stays refused, as rcssserver 19 refuses it.
  void mark_websocket(Endpoint ep);

  // ---- time ----
  /// One 10 ms tick of the virtual clock (see the header comment).
  void tick();
  /// Synch mode: a think phase is open (the (think)s were sent, the step waits).
  bool thinking() const { return thinking_; }
  /// Every awaited client of the open think phase has sent (done).
  bool barrier_met() const;
  /// Ends the think phase (barrier met or timeout). `timed_out` counts a missed cycle.
  void end_think(bool timed_out = false);
  /// Virtual milliseconds since the start.
  std::int64_t now_ms() const { return now_ms_; }
  /// Kick-off procedure as (dispstart)/(start) (§7.5).
  void kick_off();

  // ---- output ----
  std::vector<Datagram> take_outgoing();
  bool has_outgoing() const { return !outgoing_.empty(); }

  // ---- clients ----
  ClientKind kind_of(Endpoint ep) const;
  /// True if `ep` is an accepted client (it gets its own reply socket).
  bool has_client(Endpoint ep) const { return kind_of(ep) != ClientKind::None; }
  int connected_players() const;
  /// The endpoint of player slot `index` (0..21), nullopt if none.
  std::optional<Endpoint> player_endpoint(int index) const;

  // ---- end ----
  bool finished() const { return finished_; }
  /// Result message, final team record, closes and renames the logs (idempotent).
  LogPaths close();

  const sim::World& world() const { return w_; }
  sim::World& world_mut() { return w_; }
  const StadiumOptions& options() const { return opts_; }
  int missed_cycles() const { return missed_total_; }

  struct Impl;

 private:
  StadiumOptions opts_;
  sim::World w_;
  std::unique_ptr<Impl> impl_;
  std::vector<Datagram> outgoing_;
  std::int64_t now_ms_ = 0;
  bool thinking_ = false;
  bool finished_ = false;
  int missed_total_ = 0;
  friend struct Impl;
};

}  // namespace gliders::server
