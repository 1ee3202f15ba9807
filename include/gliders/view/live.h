#pragma once
// `gliders view --live HOST:PORT`: an ordinary UDP monitor of any rcssserver 19 (ours or the
// real one) whose messages are relayed to the browsers in the JSON monitor protocol of
// rcssserver 20 (log/monitor_json.h), over server-sent events (/api/live/events), and whose
// referee commands (POST /api/live/command) go back to the server.
//
// The monitor speaks protocol v3-v5: `(dispinit version V)`, then the parameters, the types,
// a (show ...) per step with (pm M) (tm ...), board messages (incl. team graphics). A browser
// that reads too slowly loses shows (never the parameters or messages); a new browser gets
// the parameters and types first.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::view {

struct LiveRelayOptions {
  std::string host = "127.0.0.1";
  int port = 6000;
  int version = 5;                 ///< monitor protocol, 3..5
  std::size_t max_queued = 256;    ///< messages waiting per browser before shows are dropped
};

/// The text protocol has no stoppage counter: repeated shows of one cycle are counted here and
/// given as the JSON show's "stime" (what rcssserver 20 sends), so that none is merged away.
struct ShowCounter {
  int last_cycle = -1;
  int repeats = 0;
};

/// The text monitor protocol → JSON monitor messages (empty when the text is not relayed).
/// Parameters become {"server_param":...}; a show {"show":...}; (msg T B "(team_graphic_l (X Y
/// "xpm"...))") {"team_graphic":{"side","x","y","xpm":[...]}}; other board messages {"msg":...};
/// anything else (errors) stays as it is. `counter` (may be null) numbers repeated shows.
std::string monitor_text_to_json(std::string_view text, ShowCounter* counter = nullptr);

class LiveRelay {
 public:
  explicit LiveRelay(LiveRelayOptions options);
  ~LiveRelay();
  LiveRelay(const LiveRelay&) = delete;
  LiveRelay& operator=(const LiveRelay&) = delete;

  /// Resolves the server, opens the UDP socket and starts the monitor thread (it repeats the
  /// dispinit every 2 s until the server answers, and again when it falls silent).
  Result<void> start();
  /// Ends the thread and wakes every waiting browser (next() then returns false).
  void stop();
  bool stopped() const;

  struct Subscriber;
  /// A new browser: the current parameters and types are queued for it at once.
  std::shared_ptr<Subscriber> subscribe();
  /// Every message queued for `s` (waits up to `wait` for the first); empty on timeout or stop.
  std::vector<std::string> next(Subscriber& s, std::chrono::milliseconds wait);
  /// A monitor command for the server ("(dispfoul 0 0 0)"); false when it is no command.
  bool command(const std::string& text);

  struct Counts {
    std::uint64_t received = 0;  ///< datagrams from the server
    std::uint64_t dropped = 0;   ///< shows dropped for slow browsers
    bool connected = false;      ///< the server answered the dispinit
  };
  Counts counts() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gliders::view
