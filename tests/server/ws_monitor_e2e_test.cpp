// The WebSocket monitor port (rcssserver 20's server::ws_port) of the UDP runner, end to end on
// 127.0.0.1 with a Boost.Beast client: the JSON monitor protocol, a referee command, refused
// upgrades (path, origin), and a browser that never reads (frames dropped, the game goes on).
// asio's inlined scheduler code trips -Wnull-dereference under -O3 (not our code).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "gliders/server/udp.h"
#include "udp_test_support.h"

namespace gliders::server {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;

// A server without players: auto mode kicks off after connect_wait; in synch mode the game runs
// as fast as the loop turns (time_over after two short halves), in real time at 10 cycles/s
// (so that a command reaches it before the game is over).
UdpServerConfig ws_config(int half_time, bool synch) {
  UdpServerConfig cfg = testing::loopback_server_config(true, 5);
  cfg.stadium.sp.synch_mode = synch;
  ServerParams& sp = cfg.stadium.sp;
  sp.half_time = half_time;
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = false;
  sp.connect_wait = 20;
  sp.kick_off_wait = 5;
  sp.game_over_wait = 5;
  sp.game_logging = false;
  sp.text_logging = false;
  cfg.stadium.write_logs = false;
  cfg.ws_port = 0;
  cfg.ws_allowed_origins = {"http://allowed.example"};
  return cfg;
}

struct RunningServer {
  UdpServer srv;
  std::thread thread;
  explicit RunningServer(UdpServerConfig cfg) : srv(std::move(cfg)) {}
  bool start() {
    if (!srv.bind()) return false;
    thread = std::thread([this] { (void)srv.run(); });
    return true;
  }
  ~RunningServer() {
    srv.request_stop();
    if (thread.joinable()) thread.join();
  }
};

struct WsClient {
  net::io_context io;
  websocket::stream<tcp::socket> ws{io};
  std::string protocol;  ///< Sec-WebSocket-Protocol of the server's answer
  beast::error_code connect(int port, const std::string& path, const std::string& origin = "",
                            std::optional<int> receive_buffer = std::nullopt, const std::string& subprotocol = "") {
    beast::error_code ec;
    ws.next_layer().open(tcp::v4(), ec);
    if (receive_buffer) ws.next_layer().set_option(net::socket_base::receive_buffer_size(*receive_buffer), ec);
    ws.next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)), ec);
    if (ec) return ec;
    ws.set_option(websocket::stream_base::decorator([origin, subprotocol](websocket::request_type& req) {
      if (!origin.empty()) req.set(beast::http::field::origin, origin);
      if (!subprotocol.empty()) req.set(beast::http::field::sec_websocket_protocol, subprotocol);
    }));
    websocket::response_type res;
    ws.handshake(res, std::string("127.0.0.1:").append(std::to_string(port)), path, ec);
    protocol = std::string(res[beast::http::field::sec_websocket_protocol]);
    return ec;
  }
  std::string read() {
    beast::flat_buffer b;
    beast::error_code ec;
    ws.read(b, ec);
    if (ec) return {};
    return beast::buffers_to_string(b.data());
  }
  void write(const std::string& text) { ws.write(net::buffer(text)); }
  /// The next message, or nothing within `wait` (the stream is unusable after that).
  std::optional<std::string> read_for(std::chrono::milliseconds wait) {
    beast::flat_buffer b;
    bool done = false;
    beast::error_code ec;
    ws.async_read(b, [&](beast::error_code e, std::size_t) {
      ec = e;
      done = true;
    });
    io.restart();
    io.run_for(wait);
    if (!done) {
      beast::error_code ignored;
      ws.next_layer().close(ignored);
      io.restart();
      io.run();
      return std::nullopt;
    }
    if (ec) return std::nullopt;
    return beast::buffers_to_string(b.data());
  }
};

TEST(WsMonitorE2E, JsonProtocolAndADropBall) {
  RunningServer s(ws_config(20, false));
  ASSERT_TRUE(s.start());
  const int port = s.srv.ports().ws;
  ASSERT_GT(port, 0);
  WsClient c;
  ASSERT_FALSE(c.connect(port, "/monitor", "http://allowed.example"));
  c.write("(dispinit version -1)");
  // server_param, player_param, the player types, then a show every step.
  const json sp = json::parse(c.read());
  ASSERT_TRUE(sp.contains("server_param")) << sp.dump().substr(0, 200);
  EXPECT_EQ(sp["server_param"]["synch_mode"], false);  // a JSON boolean, not 0/1
  EXPECT_EQ(sp["server_param"]["half_time"], 20);
  EXPECT_TRUE(json::parse(c.read()).contains("player_param"));
  for (int i = 0; i < 18; ++i) {
    const json t = json::parse(c.read());
    ASSERT_TRUE(t.contains("player_type"));
    EXPECT_EQ(t["player_type"]["id"], i);
  }
  bool dropped = false, ball_there = false;
  int last_time = -1;
  for (int n = 0; n < 2000 && !ball_there; ++n) {
    const std::string text = c.read();
    ASSERT_FALSE(text.empty()) << "connection lost";
    const json m = json::parse(text);
    if (!m.contains("show")) continue;
    const json& show = m["show"];
    ASSERT_EQ(show["players"].size(), 22u);
    EXPECT_TRUE(show["team"]["l"]["name"].is_null());
    const int time = show["time"];
    EXPECT_GE(time, last_time);
    last_time = time;
    if (!dropped && time >= 5 && show["mode"] == "play_on") {
      c.write("(dispfoul 160 -80 0)");  // drop ball at (10, -5): in play at once
      dropped = true;
    } else if (dropped && show["ball"]["x"] == 10 && show["ball"]["y"] == -5) {
      ball_there = true;
      EXPECT_EQ(show["mode"], "play_on");
    }
  }
  EXPECT_TRUE(ball_there) << "the drop ball never showed";
  // A command that is not one: the refusal is a JSON board message.
  c.write("(dispfoo)");
  bool refused = false;
  for (int n = 0; n < 500 && !refused; ++n) {
    const json m = json::parse(c.read());
    refused = m.contains("msg") && m["msg"]["message"] == "(error illegal_command_form)";
  }
  EXPECT_TRUE(refused);
}

TEST(WsMonitorE2E, RefusesOtherPathsOriginsAndPlayers) {
  RunningServer s(ws_config(20, false));
  ASSERT_TRUE(s.start());
  const int port = s.srv.ports().ws;
  {
    WsClient c;
    EXPECT_TRUE(c.connect(port, "/player", "http://allowed.example")) << "only /monitor";
  }
  {
    WsClient c;
    EXPECT_TRUE(c.connect(port, "/monitor", "http://evil.example")) << "origin not in ws_allowed_origins";
  }
  WsClient c;
  ASSERT_FALSE(c.connect(port, "/monitor")) << "no Origin header: not a browser, accepted";
  c.write("(init Sneaky (version 19))");
  EXPECT_EQ(c.read(), "(error unknown_command)");
  c.write("(dispinit version 2)");
  EXPECT_EQ(c.read(), "(error illegal_client_version)");
  c.write("(dispinit version 5)");  // the text protocol works here too
  EXPECT_TRUE(c.read().starts_with("(server_param "));
}

// A browser that connects (with `subprotocol`) and never reads again: the game must still reach
// its end, and the server drops shows for it. 800 cycles in all, as fast as it goes: its shows
// (about 300 KB without players) must be well over what the kernel's buffers and the 64 KB queue
// take, or nothing needs dropping.
void slow_browser_loses_frames_not_the_server(const std::string& subprotocol) {
  RunningServer s(ws_config(40, true));
  ASSERT_TRUE(s.start());
  const int port = s.srv.ports().ws;
  WsClient slow;
  ASSERT_FALSE(slow.connect(port, "/monitor", "", 4096, subprotocol));
  slow.write("(dispinit version -1)");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!s.srv.stadium().finished() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(s.srv.stadium().finished()) << "the server was held up by a monitor that does not read";
  EXPECT_GT(s.srv.ws_dropped_shows(), 0u);
}

TEST(WsMonitorE2E, ASlowBrowserLosesFramesNotTheServer) { slow_browser_loses_frames_not_the_server(""); }

// Our player's framing: the messages of the plain protocol, in order, several to a WebSocket
// message when the game runs fast; a plain monitor on the same server gets them one by one.
TEST(WsMonitorE2E, BatchedConnectionGetsTheMessagesJoined) {
  RunningServer s(ws_config(5, true));  // 100 cycles, as fast as it goes
  ASSERT_TRUE(s.start());
  const int port = s.srv.ports().ws;
  WsClient batched, plain;
  ASSERT_FALSE(batched.connect(port, "/monitor", "", std::nullopt, "other, gliders.batch.v1"));
  EXPECT_EQ(batched.protocol, "gliders.batch.v1");
  ASSERT_FALSE(plain.connect(port, "/monitor"));
  EXPECT_EQ(plain.protocol, "");
  batched.write("(dispinit version -1)");
  plain.write("(dispinit version -1)");
  // Reads until the game is over and nothing more comes, splitting batched messages. The game
  // runs much faster than a client reads, so both lose shows (not the same ones).
  struct Got {
    std::vector<std::string> parts, not_shows;
    std::size_t joined = 0;  ///< WebSocket messages that held more than one part
    int last_time = -1;
    std::string error;
  };
  const auto collect = [&s](WsClient& c) {
    Got g;
    int& last_time = g.last_time;
    for (;;) {
      const auto got = c.read_for(std::chrono::milliseconds(s.srv.stadium().finished() ? 1000 : 10000));
      if (!got) break;
      const std::string& text = *got;
      std::size_t from = 0, in_this = 0;
      for (;;) {
        const std::size_t nl = text.find('\n', from);
        g.parts.push_back(text.substr(from, nl == std::string::npos ? std::string::npos : nl - from));
        ++in_this;
        const json m = json::parse(g.parts.back(), nullptr, false);  // each part one whole message
        if (m.is_discarded()) g.error = "not JSON: " + g.parts.back().substr(0, 80);
        if (m.contains("show")) {
          const int time = m["show"]["time"];
          if (time < last_time) g.error = "show times went back";
          last_time = time;
        } else {
          g.not_shows.push_back(g.parts.back());
        }
        if (nl == std::string::npos) break;
        from = nl + 1;
      }
      if (in_this > 1) ++g.joined;
    }
    return g;
  };
  Got from_plain;
  std::thread plain_reader([&] { from_plain = collect(plain); });
  const Got from_batched = collect(batched);
  plain_reader.join();
  ASSERT_EQ(from_batched.error, "");
  ASSERT_EQ(from_plain.error, "");
  EXPECT_TRUE(json::parse(from_batched.parts[0]).contains("server_param"));
  EXPECT_TRUE(json::parse(from_batched.parts[1]).contains("player_param"));
  EXPECT_GT(from_batched.joined, 0u) << "a fast game should put several shows into one message";
  EXPECT_EQ(from_plain.joined, 0u);
  EXPECT_GT(from_batched.parts.size(), 40u);
  EXPECT_EQ(from_batched.not_shows, from_plain.not_shows) << "both framings carry the same messages but shows";
  EXPECT_GT(from_batched.last_time, 0);
}

TEST(WsMonitorE2E, ASlowBatchedBrowserLosesFramesNotTheServer) {
  slow_browser_loses_frames_not_the_server("gliders.batch.v1");
}

}  // namespace
}  // namespace gliders::server
