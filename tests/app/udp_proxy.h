#pragma once
// A recording UDP proxy for end-to-end tests: it stands between soccer-server clients and a
// server (ours or the real rcssserver) and keeps every datagram of every client, so that a test
// can see exactly what a server sent to clients it does not control (helios-base) or does not
// trust to report it (ours). Each listening port `listen_base + k` forwards to
// `server_base + k`; a client's first datagram goes there, later ones to the address the
// server's last answer came from (the per-client socket of the rcssserver protocol). Clients
// only ever see the proxy's listening port. Loopback only; one thread; stopped by stop() or
// the destructor.
#include <netinet/in.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace e2e {

struct ProxyDatagram {
  std::int64_t ms = 0;        ///< since the proxy started
  bool to_client = false;     ///< S2C (true) or C2S
  std::string text;           ///< trailing NULs stripped
};

struct ProxySession {
  int port_offset = 0;        ///< which listening port (0 = players, 2 = online coach)
  int client_port = 0;        ///< the client's own UDP port
  std::vector<ProxyDatagram> datagrams;
};

class UdpProxy {
 public:
  /// Binds 127.0.0.1:listen_base+k for each k of `offsets`; false (and `error()`) if one is taken.
  UdpProxy(int listen_base, int server_base, std::vector<int> offsets = {0, 2});
  ~UdpProxy();
  UdpProxy(const UdpProxy&) = delete;
  UdpProxy& operator=(const UdpProxy&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  void stop();
  /// A copy of every session so far, in order of the clients' first datagram.
  std::vector<ProxySession> sessions() const;
  /// Writes one session as the fixtures' transcript lines: "<ms>\t<C2S|S2C>\t<message>".
  static std::string transcript(const ProxySession& s);

 private:
  struct Link {
    std::size_t listener = 0;  ///< index into listeners_
    sockaddr_in client{};
    int upstream_fd = -1;
    sockaddr_in server{};
    std::size_t session = 0;
  };
  void run();
  void from_client(std::size_t listener);
  void from_server(std::size_t link);
  std::int64_t now_ms() const;

  int server_base_ = 0;
  std::vector<int> offsets_;
  std::vector<int> listeners_;
  std::vector<Link> links_;
  std::vector<ProxySession> sessions_;
  mutable std::mutex mu_;
  std::atomic<bool> stop_{false};
  std::string error_;
  std::int64_t t0_ = 0;
  std::thread thread_;
};

/// The server's error and warning replies in a session, each with the client's datagram before
/// it and the last referee message: "(error unknown_command) after (dash 100) (last referee ...)".
std::vector<std::string> error_replies(const ProxySession& s);

}  // namespace e2e
