// End to end over UDP on 127.0.0.1: the UDP runner (in-process, ephemeral ports, synch mode,
// short halves) with 22 scripted players and 2 coaches, each on its own UDP socket, played to
// time_over; then the rcg and rcl are checked.
// asio's inlined scheduler code trips -Wnull-dereference under -O3 (not our code).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <gtest/gtest.h>
#include <poll.h>

#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "gliders/log/rcg.h"
#include "gliders/log/rcl.h"
#include "gliders/server/udp.h"
#include "scripted_clients.h"
#include "udp_test_support.h"

namespace gliders::server {
namespace {

using asio::ip::udp;
namespace fs = std::filesystem;

struct UdpClient {
  std::unique_ptr<Client> client;
  std::unique_ptr<udp::socket> sock;
  udp::endpoint server;   ///< the shared port, then the reply socket's address
  bool got_reply = false;
  int received = 0;
};

TEST(UdpE2E, SynchMatchToTimeOver) {
  const fs::path dir = fs::temp_directory_path() / ("gliders_udp_e2e_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);

  UdpServerConfig cfg = testing::loopback_server_config(true, 9);
  ServerParams& sp = cfg.stadium.sp;
  sp.half_time = 3;  // 30 cycles per half
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = false;
  sp.kick_off_wait = 5;
  sp.connect_wait = 3000;
  sp.game_over_wait = 3;
  sp.game_log_dir = dir.string();
  sp.text_log_dir = dir.string();
  cfg.think_timeout_ms = 2000;
  UdpServer srv(cfg);
  ASSERT_TRUE(srv.bind());
  const UdpPorts ports = srv.ports();
  ASSERT_GT(ports.player, 0);

  Result<LogPaths> result = tl::unexpected(Error{"", 0, "not run"});
  std::thread server_thread([&] { result = srv.run(); });

  asio::io_context io;
  std::vector<UdpClient> clients;
  for (auto& c : testing::scripted_match_clients("UdpL", "UdpR")) {
    UdpClient u;
    u.sock = std::make_unique<udp::socket>(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    u.sock->non_blocking(true);
    const int port = c->port() == ServerPort::OnlineCoach ? ports.online_coach : ports.player;
    u.server = udp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port));
    u.client = std::move(c);
    clients.push_back(std::move(u));
  }
  auto send = [](UdpClient& u, std::string text) {
    text.push_back('\0');
    asio::error_code ec;
    u.sock->send_to(asio::buffer(text), u.server, 0, ec);
  };
  // Players first; the coaches once their team exists.
  for (auto& u : clients)
    if (u.client->port() == ServerPort::Player) send(u, u.client->init_message());

  std::vector<char> buf(65536);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool coaches_sent = false;
  int players_inited = 0;
  std::vector<std::string> out;
  while (std::chrono::steady_clock::now() < deadline) {
    std::vector<pollfd> fds;
    for (auto& u : clients) fds.push_back({u.sock->native_handle(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 20);
    for (auto& u : clients) {
      for (;;) {
        udp::endpoint from;
        asio::error_code ec;
        const std::size_t n = u.sock->receive_from(asio::buffer(buf), from, 0, ec);
        if (ec) break;
        std::string_view text(buf.data(), n);
        if (!text.empty() && text.back() == '\0') text.remove_suffix(1);
        if (!u.got_reply) {
          u.got_reply = true;
          u.server = from;  // later datagrams go to the client's own reply socket
          if (u.client->port() == ServerPort::Player) ++players_inited;
        }
        ++u.received;
        out.clear();
        u.client->on_datagram(text, out);
        for (auto& a : out) send(u, a);
      }
    }
    if (!coaches_sent && players_inited == 22) {
      coaches_sent = true;
      for (auto& u : clients)
        if (u.client->port() == ServerPort::OnlineCoach) send(u, u.client->init_message());
    }
    if (srv.stadium().finished()) break;
  }
  const bool finished_in_time = std::chrono::steady_clock::now() < deadline;
  if (!finished_in_time) srv.request_stop();
  server_thread.join();
  ASSERT_TRUE(finished_in_time) << "the match did not end within 60 s";
  ASSERT_TRUE(result) << result.error().to_string();
  for (auto& u : clients) EXPECT_TRUE(u.got_reply);
  for (auto& u : clients) EXPECT_GT(u.received, 60);  // a sense_body / see_global at least every cycle

  auto game = log::read_rcg(result->rcg);
  ASSERT_TRUE(game) << game.error().to_string();
  EXPECT_EQ(game->team_l(), "UdpL");
  EXPECT_EQ(game->team_r(), "UdpR");
  ASSERT_FALSE(game->frames.empty());
  EXPECT_EQ(game->frames.back().cycle, 60);
  EXPECT_EQ(game->playmodes.back().name, "time_over");
  for (const auto& p : game->frames.back().players) EXPECT_TRUE(p.connected());
  auto rcl = log::read_rcl(result->rcl);
  ASSERT_TRUE(rcl) << rcl.error().to_string();
  int coach_inits = 0, player_lines = 0;
  for (const auto& l : rcl->lines) {
    if (l.kind == log::RclLine::Kind::Recv && l.coach && l.message.rfind("(init", 0) == 0) ++coach_inits;
    if (l.kind == log::RclLine::Kind::Recv && !l.coach) ++player_lines;
  }
  EXPECT_EQ(coach_inits, 2);
  EXPECT_GT(player_lines, 22 * 60);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gliders::server
