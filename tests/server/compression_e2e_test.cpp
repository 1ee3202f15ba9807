// (compression N) over real UDP on 127.0.0.1: the UDP runner (in-process thread, ephemeral
// ports, real-time timer) and one player socket. The ok comes plain, then every datagram is a
// zlib stream that inflates to the text plus its NUL; the client's own datagrams must then be
// compressed too, and (compression -1) switches back to plain text.
// asio's inlined scheduler code trips -Wnull-dereference under -O3 (not our code).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <gtest/gtest.h>
#include <poll.h>

#include <asio.hpp>
#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "gliders/server/compression.h"
#include "gliders/server/udp.h"
#include "udp_test_support.h"

namespace gliders::server {
namespace {

using asio::ip::udp;
using Clock = std::chrono::steady_clock;

struct Peer {
  asio::io_context io;
  udp::socket sock{io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)};
  udp::endpoint server;
  std::vector<char> buf = std::vector<char>(65536);

  void send(const std::string& bytes) {
    asio::error_code ec;
    sock.send_to(asio::buffer(bytes), server, 0, ec);
  }
  /// The next datagram (raw bytes) within `ms`, nullopt on timeout.
  std::optional<std::string> next(int ms) {
    const auto end = Clock::now() + std::chrono::milliseconds(ms);
    sock.non_blocking(true);
    while (Clock::now() < end) {
      pollfd p{sock.native_handle(), POLLIN, 0};
      ::poll(&p, 1, 10);
      udp::endpoint from;
      asio::error_code ec;
      const std::size_t n = sock.receive_from(asio::buffer(buf), from, 0, ec);
      if (ec) continue;
      server = from;  // replies come from the client's own socket
      return std::string(buf.data(), n);
    }
    return std::nullopt;
  }
};

bool plain(const std::string& d) { return !d.empty() && d.back() == '\0' && d.front() == '('; }

TEST(CompressionE2E, PlayerSwitchesOnAndOff) {
  UdpServerConfig cfg = testing::loopback_server_config(false, 3);
  cfg.stadium.write_logs = false;
  UdpServer srv(cfg);
  ASSERT_TRUE(srv.bind());
  std::thread server_thread([&] { (void)srv.run(); });
  struct Stop {
    UdpServer& s;
    std::thread& t;
    ~Stop() {
      s.request_stop();
      t.join();
    }
  } stop{srv, server_thread};

  Peer peer;
  peer.server = udp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(srv.ports().player));
  peer.send(std::string("(init Zip (version 19))") + '\0');
  auto first = peer.next(3000);
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, std::string("(init l 1 before_kick_off)") + '\0');

  peer.send(std::string("(compression 6)") + '\0');
  bool ok_seen = false;
  for (int i = 0; i < 200 && !ok_seen; ++i) {
    auto d = peer.next(2000);
    ASSERT_TRUE(d) << "no (ok compression 6)";
    ASSERT_TRUE(plain(*d)) << "compressed before the ok";
    ok_seen = *d == std::string("(ok compression 6)") + '\0';
  }
  ASSERT_TRUE(ok_seen);
  // Everything after the ok is compressed: a sense_body within a few cycles.
  bool sense_seen = false;
  for (int i = 0; i < 5 && !sense_seen; ++i) {
    auto d = peer.next(2000);
    ASSERT_TRUE(d);
    ASSERT_EQ(static_cast<unsigned char>(d->at(0)), 0x78) << "not a zlib stream";
    auto text = decompress_datagram(*d);
    ASSERT_TRUE(text);
    ASSERT_FALSE(text->empty());
    EXPECT_EQ(text->back(), '\0');
    sense_seen = text->rfind("(sense_body ", 0) == 0;
  }
  EXPECT_TRUE(sense_seen);

  // Plain commands are now dropped; a compressed one is executed.
  peer.send(compress_datagram(std::string("(compression -1)") + '\0', 6));
  bool off_ok = false;
  for (int i = 0; i < 20 && !off_ok; ++i) {
    auto d = peer.next(2000);
    ASSERT_TRUE(d);
    ASSERT_FALSE(plain(*d)) << "plain before the ok";
    auto text = decompress_datagram(*d);
    ASSERT_TRUE(text);
    off_ok = *text == std::string("(ok compression -1)") + '\0';  // still at the old level
  }
  ASSERT_TRUE(off_ok);
  auto after = peer.next(2000);
  ASSERT_TRUE(after);
  EXPECT_TRUE(plain(*after)) << "still compressed after (compression -1)";
}

}  // namespace
}  // namespace gliders::server
