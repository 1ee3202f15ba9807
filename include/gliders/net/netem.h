#pragma once
// A fault-injecting UDP proxy for the rcssserver protocol (`gliders netem`, tests): it listens
// on one or more ports of 127.0.0.1 and forwards each datagram to the server with, per
// direction, a loss probability, a delay with uniform jitter (delay +- jitter, so datagrams may
// be reordered) and a duplication probability. Every random draw comes from seeded streams.
//
// Each client (source address on a listen port) gets its own upstream socket, so the server
// sees one address per client. The server answers from a per-client port of its own
// (rcssserver opens a socket per client): the proxy follows it as a client does, sending the
// client's later datagrams to the address the first reply came from. Replies reach the client from the listen
// port the client wrote to.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::net {

/// The faults of one direction.
struct Faults {
  double loss = 0.0;       ///< probability that a datagram is dropped
  double duplicate = 0.0;  ///< probability that a forwarded datagram is sent twice
  int delay_ms = 0;        ///< mean one-way delay
  int jitter_ms = 0;       ///< the delay is uniform in [delay - jitter, delay + jitter], >= 0
};

struct PortMap {
  int listen = 0;    ///< 0 = an ephemeral port (see Netem::listen_ports)
  int upstream = 0;  ///< the server's port
};

struct NetemConfig {
  std::string listen_address = "127.0.0.1";
  std::string upstream_host = "127.0.0.1";
  std::vector<PortMap> ports;
  Faults up;    ///< client -> server
  Faults down;  ///< server -> client
  std::uint64_t seed = 1;
  /// The first `spare_first` datagrams of each client in each direction are never dropped
  /// (they are delayed as the others): a reliable handshake (init and its reply) before a
  /// lossy game.
  int spare_first = 0;
  /// The first `drop_first_up` / `drop_first_down` datagrams of each client in that direction
  /// are always dropped (before spare_first applies): a lost init, or a lost init reply.
  int drop_first_up = 0;
  int drop_first_down = 0;
  /// Optional event log: one line per datagram, "T_MS DIR CLIENT ACTION DELAY_MS BYTES TEXT"
  /// (DIR up/down, ACTION pass/drop/dup, TEXT the first 40 characters).
  std::string log_path;
  /// Optional per-client transcripts in the format of ../shared/fixtures/transcripts (what
  /// `gliders sensor-conformance` reads): one file per client in this directory, one line per
  /// datagram `<ms>\t<C2S|S2C>\t<message>` (see transcript_line). C2S is written as the client
  /// sent it, S2C as it was delivered to the client (after the faults). A file is named after
  /// the server's first reply (transcript_name), so lines wait in memory until then.
  std::string transcript_dir;
};

/// One transcript line: ms since the proxy started, the direction, the datagram without its
/// trailing NULs, with backslash, newline, CR and NUL written as \\ \n \r \0; ends in '\n'.
std::string transcript_line(std::int64_t ms, bool to_server, std::string_view datagram);

/// The file name of a client's transcript from its first C2S datagram and the server's first
/// reply: `player07.txt` (`player01-goalie.txt` for a goalie init) for a left player,
/// `player07-r.txt` on the right, `coach.txt` / `coach-r.txt` for an online coach, `trainer.txt`,
/// `monitor.txt` (a dispinit); `client.txt` for anything else (an error reply). The caller makes it unique.
std::string transcript_name(std::string_view first_up, std::string_view first_down);

struct DirectionStats {
  std::int64_t received = 0;    ///< datagrams that reached the proxy
  std::int64_t dropped = 0;
  std::int64_t duplicated = 0;  ///< extra copies sent
  std::int64_t delivered = 0;   ///< copies sent on (received - dropped + duplicated, once due)
};

struct NetemStats {
  DirectionStats up, down;
  int clients = 0;
  std::int64_t followed = 0;  ///< clients whose upstream address moved to their first reply's source
};

/// The delay drawn for one datagram under `f` (>= 0), from `uniform01` in [0, 1).
int draw_delay_ms(const Faults& f, double uniform01);

class Netem {
 public:
  explicit Netem(NetemConfig config);
  ~Netem();
  Netem(const Netem&) = delete;
  Netem& operator=(const Netem&) = delete;

  /// Binds the listen sockets and opens the log. Errors: bad address, port in use, log file.
  Result<void> bind();
  /// The listen ports actually bound (after bind()), in the order of config.ports.
  std::vector<int> listen_ports() const;
  /// Forwards until stop() or until `limit` has passed; datagrams still in flight then are
  /// discarded. Call once.
  void run(std::chrono::milliseconds limit);
  /// Thread-safe; run() returns soon after.
  void stop() { stop_.store(true); }
  /// Thread-safe snapshot.
  NetemStats stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
};

/// The stats as one JSON object (for `gliders netem --stats` and the tests' reports).
std::string stats_json(const NetemStats& s);

}  // namespace gliders::net
