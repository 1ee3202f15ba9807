// `gliders view --live`: the relay as a UDP monitor of our server (in-process, 127.0.0.1, a
// synch-mode game without players), its JSON messages, a referee command back, the event
// stream over HTTP; and the text-to-JSON conversion on its own.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "gliders/server/udp.h"
#include "gliders/view/live.h"
#include "gliders/view/server.h"
#include "tmpdir.h"

namespace gliders::view {
namespace {

using nlohmann::json;

TEST(MonitorTextToJson, EveryKind) {
  const json sp = json::parse(monitor_text_to_json("(server_param (half_time 20)(synch_mode 1))"));
  EXPECT_EQ(sp["server_param"]["half_time"], 20);
  EXPECT_EQ(sp["server_param"]["synch_mode"], true);
  const json pt = json::parse(monitor_text_to_json("(player_type (id 2)(player_speed_max 1.1))"));
  EXPECT_EQ(pt["player_type"]["id"], 2);
  const json m = json::parse(monitor_text_to_json("(msg 12 1 \"(referee drop_ball)\")"));
  EXPECT_EQ(m["msg"]["time"], 12);
  EXPECT_EQ(m["msg"]["message"], "(referee drop_ball)");
  const json g = json::parse(monitor_text_to_json("(msg 0 1 \"(team_graphic_l (31 7 \"8 8 1 1\" \"  c None\" \"        \"))\")"));
  EXPECT_EQ(g["team_graphic"]["side"], "l");
  EXPECT_EQ(g["team_graphic"]["x"], 31);
  EXPECT_EQ(g["team_graphic"]["y"], 7);
  EXPECT_EQ(g["team_graphic"]["xpm"].size(), 3u);
  EXPECT_EQ(g["team_graphic"]["xpm"][0], "8 8 1 1");
  EXPECT_EQ(monitor_text_to_json("(error no_more_monitor)"), "(error no_more_monitor)");
  // Repeated shows of one cycle (a stoppage) are numbered as "stime".
  std::string show = "(show 7 (pm 3) (tm A B 0 0) ((b) 1 2 0 0)";
  for (int i = 0; i < 22; ++i) {
    show += i < 11 ? " ((l " : " ((r ";
    show += std::to_string(i % 11 + 1);
    show += ") 0 0x1 -10 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))";
  }
  show += ")";
  ShowCounter counter;
  const json first = json::parse(monitor_text_to_json(show, &counter));
  const json again = json::parse(monitor_text_to_json(show, &counter));
  EXPECT_EQ(first["show"]["time"], 7);
  EXPECT_FALSE(first["show"].contains("stime"));
  EXPECT_EQ(again["show"]["stime"], 1);
  EXPECT_EQ(again["show"]["ball"]["y"], 2);
  EXPECT_EQ(monitor_text_to_json("(show 1 (pm 3) ((b) 0"), "");
}

server::UdpServerConfig game(int half_time) {
  server::UdpServerConfig cfg;
  cfg.address = "127.0.0.1";
  ServerParams& sp = cfg.stadium.sp;
  sp.port = sp.coach_port = sp.olcoach_port = 0;
  // Real time: a game without players in synch mode could end before a command gets there.
  sp.synch_mode = false;
  sp.auto_mode = true;
  sp.half_time = half_time;
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = false;
  sp.connect_wait = 20;
  sp.kick_off_wait = 5;
  sp.game_over_wait = 5;
  sp.send_comms = true;
  cfg.stadium.write_logs = false;
  return cfg;
}

TEST(LiveRelay, RelaysOurServerAndSendsRefereeCommands) {
  server::UdpServer srv(game(30));
  ASSERT_TRUE(srv.bind());
  std::thread st([&] { (void)srv.run(); });
  LiveRelay relay({"127.0.0.1", srv.ports().player, 5, 100000});
  ASSERT_TRUE(relay.start());
  auto sub = relay.subscribe();
  bool params = false, dropped = false, called = false, placed = false;
  int types = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!placed && std::chrono::steady_clock::now() < deadline) {
    for (const std::string& text : relay.next(*sub, std::chrono::milliseconds(200))) {
      const json m = json::parse(text, nullptr, false);
      ASSERT_FALSE(m.is_discarded()) << text.substr(0, 200);
      if (m.contains("server_param")) params = m["server_param"]["half_time"] == 30;
      if (m.contains("player_type")) ++types;
      if (m.contains("msg") && m["msg"]["message"] == "(referee drop_ball)") called = true;
      if (!m.contains("show")) continue;
      const json& s = m["show"];
      ASSERT_EQ(s["players"].size(), 22u);
      if (!dropped && s["time"] >= 5 && s["mode"] == "play_on") {
        ASSERT_TRUE(relay.command("(dispfoul 160 -80 0)"));
        dropped = true;
      } else if (dropped && called && s["ball"]["x"] == 10 && s["ball"]["y"] == -5) {
        placed = true;
      }
    }
  }
  EXPECT_TRUE(params);
  EXPECT_EQ(types, 18);
  EXPECT_TRUE(called) << "no (referee drop_ball) from the server";
  EXPECT_TRUE(placed) << "the ball never showed at (10, -5)";
  EXPECT_TRUE(relay.counts().connected);
  EXPECT_FALSE(relay.command("(dispinit version 5)"));
  EXPECT_FALSE(relay.command("dispstart"));
  // A browser that joins later gets the parameters first.
  auto late = relay.subscribe();
  const auto first = relay.next(*late, std::chrono::milliseconds(100));
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(first.front().starts_with("{\"server_param\""));
  relay.stop();
  srv.request_stop();
  st.join();
}

TEST(LiveRelay, EventStreamAndCommandRoutes) {
  server::UdpServer srv(game(30));
  ASSERT_TRUE(srv.bind());
  std::thread st([&] { (void)srv.run(); });
  LiveRelay relay({"127.0.0.1", srv.ports().player, 5, 256});
  ASSERT_TRUE(relay.start());
  test::TempDir dir;
  dir.write("web/index.html", "<!doctype html>");
  ServerOptions o;
  o.root = dir.path();
  o.web_dir = dir.path() / "web";
  o.cache_dir = dir.path() / "cache";
  o.port = 0;
  o.live = &relay;
  Server http(o, [](const fs::path&, const fs::path&) -> Result<void> { return {}; });
  auto port = http.bind();
  ASSERT_TRUE(port);
  std::thread ht([&] { (void)http.run(); });
  httplib::Client c("127.0.0.1", *port);
  c.set_read_timeout(10);
  auto bad = c.Post("/api/live/command", "hello", "text/plain");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  auto ok = c.Post("/api/live/command", "(dispstart)", "text/plain");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 204);
  std::string got;
  int shows = 0;
  httplib::Client events("127.0.0.1", *port);
  events.set_read_timeout(10);
  (void)events.Get("/api/live/events", [&](const char* data, std::size_t n) {
    got.append(data, n);
    for (std::size_t p = got.find("data: {\"show\""); p != std::string::npos; p = got.find("data: {\"show\"", p + 1)) ++shows;
    if (shows < 5) {
      shows = 0;
      return true;
    }
    return false;  // enough: close the stream
  });
  EXPECT_GE(shows, 5);
  EXPECT_NE(got.find("data: {\"server_param\""), std::string::npos);
  relay.stop();
  http.stop();
  ht.join();
  srv.request_stop();
  st.join();
}

}  // namespace
}  // namespace gliders::view
