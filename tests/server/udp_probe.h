#pragma once
// A bare UDP client of the rcssserver protocol for end-to-end tests on 127.0.0.1: the first
// datagram goes to the given port, later ones to wherever the server answered from (as a
// player's or a coach's do).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace gliders::server::testing {

class UdpProbe {
 public:
  explicit UdpProbe(int port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    to_.sin_family = AF_INET;
    to_.sin_port = htons(static_cast<std::uint16_t>(port));
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~UdpProbe() { ::close(fd_); }
  UdpProbe(const UdpProbe&) = delete;
  UdpProbe& operator=(const UdpProbe&) = delete;

  void send(const std::string& text) {
    const std::string d = text + '\0';
    ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  }

  /// The next datagram (trailing NULs stripped) before `end`, nullopt when none came.
  std::optional<std::string> receive(std::chrono::steady_clock::time_point end) {
    char buf[65536];
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n <= 0) continue;
      to_ = from;
      std::string t(buf, static_cast<std::size_t>(n));
      while (!t.empty() && t.back() == '\0') t.pop_back();
      return t;
    }
    return std::nullopt;
  }

  /// The first datagram that starts with `prefix`, within `wait`.
  std::optional<std::string> wait_for(const std::string& prefix, std::chrono::milliseconds wait) {
    const auto end = std::chrono::steady_clock::now() + wait;
    while (auto t = receive(end))
      if (t->rfind(prefix, 0) == 0) return t;
    return std::nullopt;
  }

  /// Every datagram that arrives within `ms`, minus those starting with one of `skip`.
  std::vector<std::string> replies(int ms, std::initializer_list<const char*> skip = {}) {
    std::vector<std::string> out;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (auto t = receive(end)) {
      bool skipped = false;
      for (const char* s : skip) skipped = skipped || t->rfind(s, 0) == 0;
      if (!skipped && !t->empty()) out.push_back(*t);
    }
    return out;
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

}  // namespace gliders::server::testing
