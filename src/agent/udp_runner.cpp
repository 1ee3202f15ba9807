// UDP runner (udp_runner.h) on standalone asio, polling with a short receive timeout.
#include "gliders/agent/udp_runner.h"

#include <poll.h>

#include <algorithm>
#include <array>
#include <asio.hpp>
#include <chrono>
#include <vector>

namespace gliders::agent {

Result<UdpRunStats> run_udp(Client& client, const UdpRunnerOptions& opt, const std::atomic<bool>* stop) {
  using asio::ip::udp;
  using clock = std::chrono::steady_clock;
  UdpRunStats st;
  asio::io_context io;
  asio::error_code ec;
  udp::resolver resolver(io);
  auto results = resolver.resolve(udp::v4(), opt.host, std::to_string(opt.port), ec);
  if (ec || results.empty()) return fail("udp", 0, "cannot resolve " + opt.host + ": " + ec.message());
  udp::endpoint server = *results.begin();
  udp::socket sock(io);
  sock.open(udp::v4(), ec);
  if (ec) return fail("udp", 0, "socket: " + ec.message());
  sock.bind(udp::endpoint(udp::v4(), 0), ec);
  if (ec) return fail("udp", 0, "bind: " + ec.message());

  auto send = [&](const std::string& text) {
    std::string buf = text;
    buf.push_back('\0');
    sock.send_to(asio::buffer(buf), server, 0, ec);
    if (!ec) ++st.sent;
  };

  const auto start = clock::now();
  auto now_ms = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(clock::now() - start).count();
  };
  const std::string init = client.init_message();
  send(init);
  int attempts = 1;
  bool got_reply = false;
  std::int64_t last_rx = 0, last_tick = 0, last_init = 0;
  std::int64_t init_wait = std::max(1, opt.init_retry_ms);
  std::array<char, 16384> buf{};
  std::vector<std::string> out;
  while (!client.finished()) {
    if (stop && stop->load()) {
      send("(bye)");
      st.interrupted = true;
      break;
    }
    pollfd pfd{sock.native_handle(), POLLIN, 0};
    const int r = ::poll(&pfd, 1, opt.tick_ms);
    const std::int64_t t = now_ms();
    if (r > 0 && (pfd.revents & POLLIN)) {
      udp::endpoint from;
      const std::size_t n = sock.receive_from(asio::buffer(buf), from, 0, ec);
      if (!ec) {
        ++st.received;
        last_rx = t;
        if (!got_reply) {
          server = from;  // the per-client port of the server
          got_reply = true;
        }
        std::size_t len = n;
        while (len > 0 && buf[len - 1] == '\0') --len;
        out.clear();
        client.on_datagram(std::string_view(buf.data(), len), out);
        for (const auto& m : out) send(m);
      }
    }
    if (t - last_tick >= opt.tick_ms) {
      last_tick = t;
      out.clear();
      client.on_tick(t, out);
      for (const auto& m : out) send(m);
    }
    if (!got_reply && t - last_init >= init_wait) {
      if (attempts >= opt.init_attempts || t >= opt.silence_timeout_ms) {
        st.timed_out = true;
        st.no_reply = true;
        break;
      }
      last_init = t;
      init_wait = std::min<std::int64_t>(init_wait * 2, std::max(opt.init_retry_ms, opt.init_retry_max_ms));
      ++attempts;
      send(init);
    }
    if (got_reply && t - last_rx > opt.silence_timeout_ms) {
      st.timed_out = true;
      break;
    }
  }
  st.init_attempts = attempts;
  return st;
}

}  // namespace gliders::agent
