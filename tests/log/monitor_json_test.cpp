// The JSON monitor protocol (rcssserver 20) from the log model, and text monitor shows read back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gliders/log/monitor_json.h"
#include "gliders/log/rcg_writer.h"
#include "test_util.h"

namespace gliders::log {
namespace {

using nlohmann::json;

Frame fixture_frame(std::size_t i) {
  auto g = read_rcg(fixture("rcg/v6-text-short.rcg.gz"));
  EXPECT_TRUE(g);
  return g->frames.at(i);
}

TEST(MonitorJson, ShowHasEveryFieldOfTheProtocol) {
  Frame f = fixture_frame(40);
  f.stoppage = 2;
  f.players[3].pointing = true;
  f.players[3].point_x = 1.5;
  f.players[3].point_y = -2;
  TeamRecord t;
  t.name_l = "Left";
  t.name_r = "null";
  t.score_l = 2;
  const json j = json::parse(monitor_show_json(f, "play_on", t));
  const json& s = j.at("show");
  EXPECT_EQ(s["time"], f.cycle);
  EXPECT_EQ(s["stime"], 2);
  EXPECT_EQ(s["mode"], "play_on");
  EXPECT_EQ(s["team"]["l"]["name"], "Left");
  EXPECT_TRUE(s["team"]["r"]["name"].is_null());
  EXPECT_EQ(s["team"]["l"]["score"], 2);
  EXPECT_DOUBLE_EQ(s["ball"]["x"].get<double>(), f.ball.x);
  ASSERT_EQ(s["players"].size(), 22u);
  const json& p = s["players"][3];
  EXPECT_EQ(p["side"], "l");
  EXPECT_EQ(p["unum"], 4);
  EXPECT_DOUBLE_EQ(p["x"].get<double>(), f.players[3].x);
  EXPECT_DOUBLE_EQ(p["body"].get<double>(), f.players[3].body);
  EXPECT_EQ(p["px"], 1.5);
  EXPECT_EQ(p["vq"], std::string(1, f.players[3].view_quality));
  EXPECT_FALSE(s["players"][4].contains("px"));
  for (const char* key : {"type", "state", "vx", "vy", "neck", "vw", "fdist", "fdir", "stamina", "effort", "recovery", "capacity"})
    EXPECT_TRUE(p.contains(key)) << key;
}

TEST(MonitorJson, MessagesAndParameters) {
  const json m = json::parse(monitor_msg_json(7, 0, 1, "(say \"a\\b\")"));
  EXPECT_EQ(m["msg"]["time"], 7);
  EXPECT_FALSE(m["msg"].contains("stime"));
  EXPECT_EQ(m["msg"]["message"], "(say \"a\\b\")");
  const json sp = json::parse(server_param_json(ServerParams::defaults()));
  EXPECT_EQ(sp["server_param"]["half_time"], 300);
  EXPECT_EQ(sp["server_param"]["synch_mode"], false);
  EXPECT_EQ(sp["server_param"]["ball_decay"], 0.94);
  EXPECT_EQ(sp["server_param"]["game_log_dir"], "./");
  EXPECT_EQ(sp["server_param"].size(), ServerParams::table().size());
  auto pt = param_message_json("(player_type (id 3)(player_speed_max 1.05)(name \"x y\"))");
  ASSERT_TRUE(pt) << pt.error().to_string();
  const json t = json::parse(*pt);
  EXPECT_EQ(t["player_type"]["id"], 3);
  EXPECT_EQ(t["player_type"]["player_speed_max"], 1.05);
  EXPECT_EQ(t["player_type"]["name"], "x y");
  EXPECT_FALSE(param_message_json("(player_type (id))"));
  EXPECT_FALSE(param_message_json("(a"));
}

TEST(MonitorJson, TextMonitorShowReadBack) {
  const Frame f = fixture_frame(50);
  std::string text = format_show(f, 6);
  text.insert(text.find(" ((b)"), " (pm 3) (tm Alpha Beta 1 2)");
  auto s = parse_monitor_show(text);
  ASSERT_TRUE(s) << s.error().to_string();
  EXPECT_EQ(s->mode, 3);
  EXPECT_EQ(s->teams.name_l, "Alpha");
  EXPECT_EQ(s->teams.score_r, 2);
  EXPECT_FALSE(s->teams.has_penalties);
  EXPECT_EQ(s->frame.cycle, f.cycle);
  EXPECT_EQ(s->frame.ball, f.ball);
  EXPECT_EQ(s->frame.players, f.players);
  // With penalties, and a v4-style show (no fp, 11 counters) as protocol 3 sends.
  std::string v4 = format_show(f, 4);
  v4.insert(v4.find(" ((b)"), " (pm 44) (tm A B 0 0 3 1 2 2)");
  auto p = parse_monitor_show(v4);
  ASSERT_TRUE(p) << p.error().to_string();
  EXPECT_TRUE(p->teams.has_penalties);
  EXPECT_EQ(p->teams.pen_miss_r, 2);
  EXPECT_FALSE(parse_monitor_show("(see 0)"));
  EXPECT_FALSE(parse_monitor_show("(show 1 (pm 3) ((b) 0 0"));
}

TEST(MonitorJson, ParamMessageWithBytesThatAreNotUtf8) {
  // found by monitor_fuzz: the message comes from the wire, and nlohmann's dump threw on 0xFF
  auto pt = param_message_json("(player_type (id 10)(name \"a\xff\"))");
  ASSERT_TRUE(pt.has_value());
  EXPECT_NE(pt->find("\"id\":10"), std::string::npos) << *pt;
}

}  // namespace
}  // namespace gliders::log
