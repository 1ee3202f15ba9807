#pragma once
// Drives one gliders::Client over UDP against any rcssserver-protocol server (ours or the real
// rcssserver): the init goes to host:port, every later datagram to the address the first
// answer came from (the server's per-client socket). Datagrams are sent NUL-terminated and
// received ones have their trailing NULs stripped. on_tick() is called about every tick_ms.
#include <atomic>
#include <cstdint>
#include <string>

#include "gliders/core/client.h"
#include "gliders/core/error.h"

namespace gliders::agent {

struct UdpRunnerOptions {
  std::string host = "127.0.0.1";
  int port = 6000;
  int tick_ms = 10;
  int silence_timeout_ms = 5000;  ///< give up when the server is silent this long
  /// While nothing came back the init is sent again, first after init_retry_ms, then after
  /// twice the previous wait (at most init_retry_max_ms), init_attempts times in all and never
  /// after silence_timeout_ms: a lost init costs a retry, a missing server a bounded wait.
  int init_retry_ms = 500;
  int init_retry_max_ms = 2000;
  int init_attempts = 8;
};

struct UdpRunStats {
  std::int64_t received = 0, sent = 0;
  bool timed_out = false;    ///< stopped because the server went silent (or never answered)
  bool no_reply = false;     ///< ... and it never answered the init
  int init_attempts = 0;     ///< inits sent
  bool interrupted = false;  ///< stopped by `stop`
};

/// Runs until the client is finished, the server is silent for silence_timeout_ms, or `stop`
/// becomes true (then "(bye)" is sent). Errors: bad host, socket failures.
Result<UdpRunStats> run_udp(Client& client, const UdpRunnerOptions& options,
                            const std::atomic<bool>* stop = nullptr);

}  // namespace gliders::agent
