// Team graphics end to end on 127.0.0.1: the UDP runner with its WebSocket monitor port, a
// player and its online coach over UDP, a text monitor over UDP and a JSON monitor over
// WebSocket (plain and with our batched framing). The coach's tile reaches every monitor in
// rcssserver's format and the game log. (The comparison with the real server on the same scene
// is tests/app/real_server_e2e_test.cpp.)
// asio's inlined scheduler code trips -Wnull-dereference under -O3 (not our code).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "gliders/server/udp.h"
#include "udp_probe.h"
#include "udp_test_support.h"

namespace gliders::server {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

using Udp = testing::UdpProbe;

struct WsMonitor {
  net::io_context io;
  websocket::stream<tcp::socket> ws{io};
  bool connect(int port, const std::string& subprotocol = "") {
    beast::error_code ec;
    ws.next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)), ec);
    if (ec) return false;
    ws.set_option(websocket::stream_base::decorator([subprotocol](websocket::request_type& req) {
      if (!subprotocol.empty()) req.set(beast::http::field::sec_websocket_protocol, subprotocol);
    }));
    ws.handshake("127.0.0.1:" + std::to_string(port), "/monitor", ec);
    if (ec) return false;
    ws.write(net::buffer(std::string("(dispinit version -1)")));
    return true;
  }
  /// The first monitor message (a batched WebSocket message is split at its newlines) that
  /// starts with `prefix`, within `wait`.
  std::optional<std::string> wait_for(const std::string& prefix, std::chrono::milliseconds wait) {
    const auto end = Clock::now() + wait;
    ws.next_layer().non_blocking(false);
    while (Clock::now() < end) {
      beast::flat_buffer b;
      beast::error_code ec;
      ws.read(b, ec);  // shows come every 100 ms, so this returns soon
      if (ec) return std::nullopt;
      const std::string all = beast::buffers_to_string(b.data());
      std::size_t at = 0;
      while (at <= all.size()) {
        const std::size_t nl = std::min(all.find('\n', at), all.size());
        const std::string one = all.substr(at, nl - at);
        if (one.rfind(prefix, 0) == 0) return one;
        at = nl + 1;
      }
    }
    return std::nullopt;
  }
};

const std::string kTile =
    "\"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\" \"abababab\" \"babababa\" \"abababab\" \"babababa\" \"abababab\" "
    "\"babababa\" \"abababab\" \"babababa\"";

TEST(TeamGraphicE2E, ACoachsTileReachesUdpAndWebSocketMonitorsAndTheLog) {
  const auto dir = std::filesystem::temp_directory_path() / ("gliders-tiles-e2e-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  UdpServerConfig cfg = testing::loopback_server_config(false, 3);
  ServerParams& sp = cfg.stadium.sp;
  sp.game_log_dir = dir.string();
  sp.game_log_fixed = true;
  sp.game_log_fixed_name = "tiles";
  sp.text_logging = false;
  cfg.ws_port = 0;
  UdpServer srv(cfg);
  ASSERT_TRUE(srv.bind());
  std::thread loop([&] { (void)srv.run(); });
  const UdpPorts ports = srv.ports();

  Udp monitor(ports.player);
  monitor.send("(dispinit version 5)");
  ASSERT_TRUE(monitor.wait_for("(server_param ", std::chrono::seconds(5)));
  WsMonitor plain, batched;
  ASSERT_TRUE(plain.connect(ports.ws));
  ASSERT_TRUE(batched.connect(ports.ws, "gliders.batch.v1"));  // our page's framing (ws_gateway.h)
  ASSERT_TRUE(plain.wait_for("{\"show\"", std::chrono::seconds(5)));
  Udp player(ports.player);
  player.send("(init TG (version 19))");
  ASSERT_TRUE(player.wait_for("(init l 1 before_kick_off)", std::chrono::seconds(5)));
  Udp coach(ports.online_coach);
  coach.send("(init TG (version 19))");
  ASSERT_TRUE(coach.wait_for("(init l ok)", std::chrono::seconds(5)));

  coach.send("(team_graphic (3 4 " + kTile + "))");
  EXPECT_TRUE(coach.wait_for("(ok team_graphic 3 4)", std::chrono::seconds(5)));
  const std::string board = "(team_graphic_l (3 4 " + kTile + ")";
  const auto udp_tile = monitor.wait_for("(msg 0 1 \"(team_graphic_l ", std::chrono::seconds(5));
  ASSERT_TRUE(udp_tile);
  EXPECT_EQ(*udp_tile, "(msg 0 1 \"" + board + "\")");
  for (WsMonitor* ws : {&plain, &batched}) {
    const auto json_tile = ws->wait_for("{\"team_graphic\"", std::chrono::seconds(5));
    ASSERT_TRUE(json_tile);
    const auto j = nlohmann::json::parse(*json_tile);
    EXPECT_EQ(j["team_graphic"]["side"], "l");
    EXPECT_EQ(j["team_graphic"]["x"], 3);
    EXPECT_EQ(j["team_graphic"]["y"], 4);
    ASSERT_EQ(j["team_graphic"]["xpm"].size(), 11u);
    EXPECT_EQ(j["team_graphic"]["xpm"][0], "8 8 2 1");
    EXPECT_EQ(j["team_graphic"]["xpm"][4], "babababa");
  }
  // After the kick-off the coach is refused.
  monitor.send("(dispstart)");
  ASSERT_TRUE(player.wait_for("(hear 0 referee kick_off_l)", std::chrono::seconds(5)));
  coach.send("(team_graphic (4 4 " + kTile + "))");
  EXPECT_TRUE(coach.wait_for("(warning only_before_kick_off)", std::chrono::seconds(5)));

  srv.request_stop();
  loop.join();
  std::ifstream in(dir / "tiles.rcg");
  std::vector<std::string> tiles;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("(msg ", 0) == 0 && line.find("team_graphic") != std::string::npos) tiles.push_back(line);
  EXPECT_EQ(tiles, std::vector<std::string>{"(msg 0 1 \"" + board + "\")"});
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

}  // namespace
}  // namespace gliders::server
