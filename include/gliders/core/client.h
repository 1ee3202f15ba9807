#pragma once
// A protocol client with no I/O of its own ("sans-I/O"): players, coaches and test clients are
// written against this interface, and two runners move their datagrams:
//  - over UDP (gliders player / gliders coach, against our server or the real rcssserver), and
//  - in-process, in the simulator's fast mode, with no sockets and no sleeps.
// Either way the client sees exactly the same message text, so a result in fast mode holds on a
// real server. A client never reads the simulator's state.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gliders {

/// Where a client sends a datagram: the server's port for players/monitors, the trainer port or
/// the online-coach port. Only the first datagram (init) picks the port; replies come back from
/// the client's own per-client socket, and later datagrams go there.
enum class ServerPort : std::uint8_t { Player, Trainer, OnlineCoach };

class Client {
 public:
  virtual ~Client() = default;

  /// The port this client connects to, and its first datagram, e.g. "(init Gliders (version 19))".
  virtual ServerPort port() const = 0;
  virtual std::string init_message() = 0;

  /// One datagram from the server (without its trailing NUL). Datagrams to send in answer are
  /// appended to `out`, in order; in synch mode the answer to "(think)" ends with "(done)".
  virtual void on_datagram(std::string_view text, std::vector<std::string>& out) = 0;

  /// Called by real-time runners about every 10 ms with the milliseconds since the client
  /// started, so it can send its commands in time even when a see message is late. Synch and
  /// fast modes never call it.
  virtual void on_tick(std::int64_t now_ms, std::vector<std::string>& out) {
    (void)now_ms;
    (void)out;
  }

  /// True once the client wants to stop (server said goodbye, time over, fatal error).
  virtual bool finished() const = 0;
};

}  // namespace gliders
