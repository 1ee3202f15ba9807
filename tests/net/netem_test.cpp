// The fault-injecting proxy (net/netem.h) between test sockets on 127.0.0.1 and a tiny server
// that answers each client from a per-client socket, as rcssserver does.
#include <gtest/gtest.h>
#include <poll.h>

#include <asio.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "gliders/net/netem.h"

using namespace gliders;
using namespace gliders::net;
using asio::ip::udp;
using Clock = std::chrono::steady_clock;

namespace {
const auto kLocal = asio::ip::make_address("127.0.0.1");

/// Receives one datagram within `ms`, or nullopt.
std::optional<std::string> recv_within(udp::socket& s, udp::endpoint& from, int ms) {
  pollfd p{s.native_handle(), POLLIN, 0};
  if (::poll(&p, 1, ms) <= 0) return std::nullopt;
  std::array<char, 4096> buf{};
  asio::error_code ec;
  const std::size_t n = s.receive_from(asio::buffer(buf), from, 0, ec);
  if (ec) return std::nullopt;
  return std::string(buf.data(), n);
}

/// A server on its own thread: the first datagram of a client arrives on `main`; it answers
/// "ack TEXT" from a socket of that client's own, where the client's later datagrams must go.
class EchoServer {
 public:
  EchoServer() : main_(io_, udp::endpoint(kLocal, 0)) { thread_ = std::thread([this] { loop(); }); }
  ~EchoServer() {
    stop_ = true;
    thread_.join();
  }
  int port() const { return main_.local_endpoint().port(); }
  std::int64_t on_main() const { return on_main_; }
  std::int64_t on_own() const { return on_own_; }
  std::int64_t total() const { return on_main_ + on_own_; }
  /// Distinct client addresses seen.
  std::size_t clients() const { return clients_; }
  std::vector<std::int64_t> arrival_ms() {
    std::lock_guard<std::mutex> l(m_);
    return arrival_ms_;
  }

 private:
  void loop() {
    while (!stop_) {
      std::vector<pollfd> fds{{main_.native_handle(), POLLIN, 0}};
      std::vector<udp::socket*> socks;
      for (auto& [ep, s] : own_) {
        fds.push_back({s->native_handle(), POLLIN, 0});
        socks.push_back(s.get());
      }
      if (::poll(fds.data(), fds.size(), 10) <= 0) continue;
      if (fds[0].revents & POLLIN) {
        udp::endpoint from;
        std::array<char, 4096> buf{};
        const std::size_t n = main_.receive_from(asio::buffer(buf), from);
        ++on_main_;
        note();
        auto& s = own_[from];
        if (!s) s = std::make_unique<udp::socket>(io_, udp::endpoint(kLocal, 0));
        clients_ = own_.size();
        s->send_to(asio::buffer("ack " + std::string(buf.data(), n)), from);
      }
      for (std::size_t i = 0; i < socks.size(); ++i) {
        udp::socket* s = socks[i];
        if (fds[i + 1].revents & POLLIN) {
          udp::endpoint from;
          std::array<char, 4096> buf{};
          const std::size_t n = s->receive_from(asio::buffer(buf), from);
          ++on_own_;
          note();
          s->send_to(asio::buffer("ack " + std::string(buf.data(), n)), from);
        }
      }
    }
  }
  void note() {
    std::lock_guard<std::mutex> l(m_);
    arrival_ms_.push_back(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now().time_since_epoch()).count());
  }
  asio::io_context io_;
  udp::socket main_;
  std::map<udp::endpoint, std::unique_ptr<udp::socket>> own_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> on_main_{0}, on_own_{0};
  std::atomic<std::size_t> clients_{0};
  std::mutex m_;
  std::vector<std::int64_t> arrival_ms_;
  std::thread thread_;
};

/// A proxy in front of `server`, running on its own thread until destroyed.
class Proxy {
 public:
  Proxy(NetemConfig cfg, int server_port) {
    cfg.ports = {{.listen = 0, .upstream = server_port}};
    netem_ = std::make_unique<Netem>(std::move(cfg));
    auto r = netem_->bind();
    EXPECT_TRUE(r.has_value()) << r.error().to_string();
    thread_ = std::thread([this] { netem_->run(std::chrono::seconds(60)); });
  }
  ~Proxy() {
    netem_->stop();
    thread_.join();
  }
  udp::endpoint endpoint() const { return {kLocal, static_cast<unsigned short>(netem_->listen_ports().at(0))}; }
  NetemStats stats() const { return netem_->stats(); }

 private:
  std::unique_ptr<Netem> netem_;
  std::thread thread_;
};

/// Waits (bounded) until `done()` holds.
template <class F>
bool eventually(F done, int ms = 5000) {
  const auto end = Clock::now() + std::chrono::milliseconds(ms);
  while (Clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

/// Sends `n` datagrams through the proxy from one client, the first to the proxy's port, the
/// rest to wherever the replies come from (the proxy's port too); returns the replies received.
/// With `wait_first`, as a protocol client, it waits for the first reply before going on.
int exchange(const udp::endpoint& proxy, int n, bool wait_first = false, int spacing_us = 200) {
  asio::io_context io;
  udp::socket c(io, udp::endpoint(kLocal, 0));
  int replies = 0;
  for (int i = 0; i < n; ++i) {
    std::string text = "m";  // not "m" + to_string: g++ 12's -Wrestrict false positive
    text += std::to_string(i);
    c.send_to(asio::buffer(text), proxy);
    if (i == 0 && wait_first) {
      udp::endpoint from;
      if (recv_within(c, from, 2000)) ++replies;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(spacing_us));
    udp::endpoint from;
    while (recv_within(c, from, 0)) ++replies;
  }
  udp::endpoint from;
  while (recv_within(c, from, 300)) ++replies;
  return replies;
}
}  // namespace

TEST(Netem, DelayIsDrawnWithinDelayPlusMinusJitter) {
  const Faults f{.loss = 0, .duplicate = 0, .delay_ms = 20, .jitter_ms = 10};
  EXPECT_EQ(draw_delay_ms(f, 0.0), 10);
  EXPECT_EQ(draw_delay_ms(f, 0.5), 20);
  EXPECT_EQ(draw_delay_ms(f, 0.999999), 30);
  EXPECT_EQ(draw_delay_ms({.loss = 0, .duplicate = 0, .delay_ms = 5, .jitter_ms = 10}, 0.0), 0);  // never negative
}

TEST(Netem, LossRateIsWithinTheBinomialBoundAndRepeatsForASeed) {
  constexpr int kN = 1500;
  constexpr double kP = 0.2;
  std::int64_t dropped_first = -1;
  for (int run = 0; run < 2; ++run) {
    EchoServer server;
    NetemConfig cfg;
    cfg.up.loss = kP;
    cfg.seed = 17;
    Proxy proxy(cfg, server.port());
    const int replies = exchange(proxy.endpoint(), kN);
    ASSERT_TRUE(eventually([&] { return proxy.stats().up.delivered == server.total(); }));
    const NetemStats s = proxy.stats();
    EXPECT_EQ(s.up.received, kN);
    EXPECT_EQ(s.up.delivered, kN - s.up.dropped);
    EXPECT_EQ(server.total(), kN - s.up.dropped);
    EXPECT_EQ(replies, server.total());  // nothing lost downstream
    // 5 standard deviations of Binomial(1500, 0.2): 400 +- 77.
    const double sd = std::sqrt(kN * kP * (1 - kP));
    EXPECT_NEAR(static_cast<double>(s.up.dropped), kN * kP, 5 * sd);
    if (run == 0) dropped_first = s.up.dropped;
    else EXPECT_EQ(s.up.dropped, dropped_first);  // same seed, same datagrams: same drops
  }
}

TEST(Netem, SparesTheFirstDatagramsOfEachClient) {
  EchoServer server;
  NetemConfig cfg;
  cfg.up.loss = 1.0;
  cfg.down.loss = 1.0;
  cfg.spare_first = 1;
  Proxy proxy(cfg, server.port());
  EXPECT_EQ(exchange(proxy.endpoint(), 20), 1);  // the first datagram and its reply
  EXPECT_EQ(exchange(proxy.endpoint(), 20), 1);  // a second client is spared too
  EXPECT_EQ(server.total(), 2);
  EXPECT_EQ(proxy.stats().up.dropped, 38);
}

TEST(Netem, DropsTheFirstDatagramsOfEachClientInOneDirection) {
  EchoServer server;
  NetemConfig cfg;
  cfg.drop_first_down = 2;  // no loss otherwise: only the first two replies of each client go
  Proxy proxy(cfg, server.port());
  EXPECT_EQ(exchange(proxy.endpoint(), 10), 8);
  EXPECT_EQ(exchange(proxy.endpoint(), 10), 8);  // per client
  EXPECT_EQ(server.total(), 20);
  EXPECT_EQ(proxy.stats().down.dropped, 4);
  EXPECT_EQ(proxy.stats().up.dropped, 0);
  NetemConfig up;
  up.drop_first_up = 1;  // a lost init: the server never hears the first datagram
  Proxy proxy_up(up, server.port());
  EXPECT_EQ(exchange(proxy_up.endpoint(), 5), 4);
  EXPECT_EQ(server.total(), 24);
  EXPECT_EQ(proxy_up.stats().up.dropped, 1);
}

TEST(Netem, DuplicatesWithinTheBinomialBound) {
  constexpr int kN = 1000;
  EchoServer server;
  NetemConfig cfg;
  cfg.down.duplicate = 0.3;
  Proxy proxy(cfg, server.port());
  const int replies = exchange(proxy.endpoint(), kN);
  const NetemStats s = proxy.stats();
  EXPECT_EQ(server.total(), kN);
  EXPECT_EQ(s.down.received, kN);
  EXPECT_EQ(replies, kN + s.down.duplicated);
  EXPECT_NEAR(static_cast<double>(s.down.duplicated), kN * 0.3, 5 * std::sqrt(kN * 0.3 * 0.7));
}

TEST(Netem, DelaysEveryDatagramAndLogsTheDraw) {
  EchoServer server;
  NetemConfig cfg;
  cfg.up.delay_ms = 40;
  cfg.up.jitter_ms = 10;
  cfg.log_path = (std::filesystem::temp_directory_path() / ("netem_delay_" + std::to_string(::getpid()) + ".log")).string();
  {
    Proxy proxy(cfg, server.port());
    asio::io_context io;
    udp::socket c(io, udp::endpoint(kLocal, 0));
    for (int i = 0; i < 20; ++i) {
      const auto sent = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now().time_since_epoch()).count();
      c.send_to(asio::buffer(fmt::format("d{}", i)), proxy.endpoint());
      udp::endpoint from;
      ASSERT_TRUE(recv_within(c, from, 2000)) << "datagram " << i;
      // Lower bound only (a loaded machine may add time, never remove it).
      EXPECT_GE(server.arrival_ms().back() - sent, 30) << "datagram " << i;
    }
  }
  std::ifstream log(cfg.log_path);
  std::string line;
  int passes = 0;
  while (std::getline(log, line)) {
    std::istringstream in(line);
    std::string t, dir, client, action;
    int delay = -1;
    in >> t >> dir >> client >> action >> delay;
    if (dir != "up") continue;
    EXPECT_EQ(action, "pass");
    EXPECT_GE(delay, 30);
    EXPECT_LE(delay, 50);
    ++passes;
  }
  EXPECT_EQ(passes, 20);
  std::filesystem::remove(cfg.log_path);
}

TEST(Netem, FollowsTheServersPerClientPortAndKeepsClientsApart) {
  EchoServer server;
  Proxy proxy(NetemConfig{}, server.port());
  EXPECT_EQ(exchange(proxy.endpoint(), 10, true), 10);
  EXPECT_EQ(exchange(proxy.endpoint(), 10, true), 10);
  // Each client's first datagram on the server's port, the rest on its own reply socket.
  EXPECT_EQ(server.on_main(), 2);
  EXPECT_EQ(server.on_own(), 18);
  EXPECT_EQ(server.clients(), 2u);  // one upstream address per client
  const NetemStats s = proxy.stats();
  EXPECT_EQ(s.clients, 2);
  EXPECT_EQ(s.followed, 2);
}

TEST(Netem, RefusesABadAddressAndAnEmptyPortList) {
  NetemConfig cfg;
  cfg.ports = {{.listen = 0, .upstream = 6000}};
  cfg.listen_address = "not-an-address";
  EXPECT_FALSE(Netem(cfg).bind().has_value());
  NetemConfig none;
  EXPECT_FALSE(Netem(none).bind().has_value());
}

TEST(NetemTranscript, LineIsTheFixturesFormatWithEscapesAndNoTrailingNuls) {
  EXPECT_EQ(transcript_line(589, true, std::string_view("(init A (version 18))\0", 22)),
            "589\tC2S\t(init A (version 18))\n");
  EXPECT_EQ(transcript_line(7, false, std::string_view("a\\b\nc\rd\0e\0\0", 12)), "7\tS2C\ta\\\\b\\nc\\rd\\0e\n");
}

TEST(NetemTranscript, NameFollowsTheServersInitReply) {
  EXPECT_EQ(transcript_name("(init T (version 18) (goalie))", "(init l 1 before_kick_off)"), "player01-goalie.txt");
  EXPECT_EQ(transcript_name("(init T (version 18))", "(init l 7 before_kick_off)"), "player07.txt");
  EXPECT_EQ(transcript_name("(init T (version 18))", "(init r 11 play_on)"), "player11-r.txt");
  EXPECT_EQ(transcript_name("(reconnect T 4)", "(reconnect r 4 play_on)"), "player04-r.txt");
  EXPECT_EQ(transcript_name("(init T (version 18))", "(init l ok)"), "coach.txt");
  EXPECT_EQ(transcript_name("(init T (version 18))", "(init r ok)"), "coach-r.txt");
  EXPECT_EQ(transcript_name("(init (version 18))", "(init ok)"), "trainer.txt");
  EXPECT_EQ(transcript_name("(dispinit version 5)", "(server_param (goal_width 14.02))"), "monitor.txt");
  EXPECT_EQ(transcript_name("(init T (version 99))", "(error illegal_client_version)"), "client.txt");
  EXPECT_EQ(transcript_name("(init T)", ""), "client.txt");
}

namespace {
/// A server that answers its first datagram as rcssserver answers a player init, then echoes.
class InitServer {
 public:
  InitServer() : main_(io_, udp::endpoint(kLocal, 0)) { thread_ = std::thread([this] { loop(); }); }
  ~InitServer() {
    stop_ = true;
    thread_.join();
  }
  int port() const { return main_.local_endpoint().port(); }

 private:
  void loop() {
    int next_unum = 1;
    while (!stop_) {
      udp::endpoint from;
      auto got = recv_within(main_, from, 10);
      if (!got) continue;
      std::string reply;
      if (got->starts_with("(init")) {
        reply = fmt::format("(init l {} before_kick_off)", next_unum++);
        reply.push_back('\0');
      } else {
        reply = fmt::format("echo {}", *got);
      }
      main_.send_to(asio::buffer(reply), from);
    }
  }
  asio::io_context io_;
  udp::socket main_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(NetemTranscript, WritesOneFilePerClientNamedByItsInitReply) {
  const auto dir = std::filesystem::temp_directory_path() / ("netem_transcripts_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  InitServer server;
  NetemConfig cfg;
  cfg.transcript_dir = dir.string();
  {
    Proxy proxy(cfg, server.port());
    asio::io_context io;
    for (const char* init : {"(init T (version 18) (goalie))", "(init T (version 18))"}) {
      udp::socket c(io, udp::endpoint(kLocal, 0));
      c.send_to(asio::buffer(std::string(init) + '\0'), proxy.endpoint());
      udp::endpoint from;
      ASSERT_TRUE(recv_within(c, from, 2000));
      c.send_to(asio::buffer(std::string("(turn 10)(done)")), proxy.endpoint());
      ASSERT_TRUE(recv_within(c, from, 2000));
    }
  }
  const std::string goalie = slurp(dir / "player01-goalie.txt");
  const std::string player = slurp(dir / "player02.txt");
  // Without the ms column: the four datagrams in order, the NUL of the reply stripped.
  std::istringstream lines(goalie);
  std::vector<std::string> rest;
  for (std::string line; std::getline(lines, line);) {
    const auto tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    EXPECT_GE(std::stol(line.substr(0, tab)), 0) << line;
    rest.push_back(line.substr(tab + 1));
  }
  const std::vector<std::string> expected = {"C2S\t(init T (version 18) (goalie))", "S2C\t(init l 1 before_kick_off)",
                                             "C2S\t(turn 10)(done)", "S2C\techo (turn 10)(done)"};
  EXPECT_EQ(rest, expected) << goalie;
  EXPECT_NE(player.find("S2C\t(init l 2 before_kick_off)\n"), std::string::npos) << player;
  std::filesystem::remove_all(dir);
}

TEST(NetemTranscript, RefusesATranscriptDirectoryThatCannotBeMade) {
  NetemConfig cfg;
  cfg.ports = {{.listen = 0, .upstream = 6000}};
  cfg.transcript_dir = "/proc/no-such-dir/transcripts";
  auto r = Netem(cfg).bind();
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().to_string().find("transcript"), std::string::npos);
}
