#include "udp_proxy.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace e2e {

namespace {

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

int bound_socket(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return -1;
  const sockaddr_in a = loopback(port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool same(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_port == b.sin_port && a.sin_addr.s_addr == b.sin_addr.s_addr;
}

std::string stripped(const char* data, std::size_t n) {
  while (n > 0 && data[n - 1] == '\0') --n;
  return std::string(data, n);
}

}  // namespace

UdpProxy::UdpProxy(int listen_base, int server_base, std::vector<int> offsets)
    : server_base_(server_base), offsets_(std::move(offsets)) {
  t0_ = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  for (int k : offsets_) {
    const int fd = bound_socket(listen_base + k);
    if (fd < 0) {
      error_ = "cannot bind 127.0.0.1:" + std::to_string(listen_base + k) + ": " + std::strerror(errno);
      for (int f : listeners_) ::close(f);
      listeners_.clear();
      return;
    }
    listeners_.push_back(fd);
  }
  thread_ = std::thread([this] { run(); });
}

UdpProxy::~UdpProxy() {
  stop();
  for (int f : listeners_) ::close(f);
  for (const Link& l : links_) ::close(l.upstream_fd);
}

void UdpProxy::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

std::int64_t UdpProxy::now_ms() const {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
             .count() -
         t0_;
}

void UdpProxy::run() {
  std::vector<pollfd> fds;
  while (!stop_.load()) {
    fds.clear();
    for (int f : listeners_) fds.push_back({f, POLLIN, 0});
    for (const Link& l : links_) fds.push_back({l.upstream_fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), 50) <= 0) continue;
    // Links may grow while serving listeners: index by position, not by pointer.
    const std::size_t nl = listeners_.size(), nk = fds.size() - nl;
    for (std::size_t i = 0; i < nl; ++i)
      if (fds[i].revents & POLLIN) from_client(i);
    for (std::size_t i = 0; i < nk; ++i)
      if (fds[nl + i].revents & POLLIN) from_server(i);
  }
}

void UdpProxy::from_client(std::size_t listener) {
  char buf[65536];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = ::recvfrom(listeners_[listener], buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) return;
  std::size_t k = 0;
  while (k < links_.size() && !(links_[k].listener == listener && same(links_[k].client, from))) ++k;
  if (k == links_.size()) {
    Link l;
    l.listener = listener;
    l.client = from;
    l.upstream_fd = bound_socket(0);
    if (l.upstream_fd < 0) return;
    l.server = loopback(server_base_ + offsets_[listener]);
    std::lock_guard<std::mutex> g(mu_);
    l.session = sessions_.size();
    sessions_.push_back({offsets_[listener], ntohs(from.sin_port), {}});
    links_.push_back(l);
  }
  const Link& l = links_[k];
  {
    std::lock_guard<std::mutex> g(mu_);
    sessions_[l.session].datagrams.push_back({now_ms(), false, stripped(buf, static_cast<std::size_t>(n))});
  }
  ::sendto(l.upstream_fd, buf, static_cast<std::size_t>(n), 0, reinterpret_cast<const sockaddr*>(&l.server),
           sizeof l.server);
}

void UdpProxy::from_server(std::size_t link) {
  char buf[65536];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  Link& l = links_[link];
  const ssize_t n = ::recvfrom(l.upstream_fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) return;
  l.server = from;  // the server's per-client socket from now on
  {
    std::lock_guard<std::mutex> g(mu_);
    sessions_[l.session].datagrams.push_back({now_ms(), true, stripped(buf, static_cast<std::size_t>(n))});
  }
  ::sendto(listeners_[l.listener], buf, static_cast<std::size_t>(n), 0,
           reinterpret_cast<const sockaddr*>(&l.client), sizeof l.client);
}

std::vector<ProxySession> UdpProxy::sessions() const {
  std::lock_guard<std::mutex> g(mu_);
  return sessions_;
}

std::string UdpProxy::transcript(const ProxySession& s) {
  std::string out;
  for (const auto& d : s.datagrams) {
    out += std::to_string(d.ms);
    out += d.to_client ? "\tS2C\t" : "\tC2S\t";
    for (char c : d.text) {
      switch (c) {
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\0': out += "\\0"; break;
        default: out += c;
      }
    }
    out += '\n';
  }
  return out;
}

std::vector<std::string> error_replies(const ProxySession& s) {
  std::vector<std::string> out;
  std::string last_sent, last_referee;
  for (const auto& d : s.datagrams) {
    if (!d.to_client) {
      last_sent = d.text;
      continue;
    }
    if (d.text.rfind("(hear ", 0) == 0 && d.text.find(" referee ") != std::string::npos) last_referee = d.text;
    if (d.text.rfind("(error", 0) == 0 || d.text.rfind("(warning", 0) == 0)
      out.push_back(d.text + " after " + last_sent.substr(0, 120) + " (last referee message: " + last_referee + ")");
  }
  return out;
}

}  // namespace e2e
