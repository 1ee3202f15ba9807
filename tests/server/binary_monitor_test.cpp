// Binary monitors (protocols 1 and 2) against a recording of the real rcssserver 19.0.0
// (tests/data/binary-monitor, made by scripts/record_binary_monitor.py with player::random_seed=42):
// the same scene played on our Stadium must give the same records, byte for byte wherever the
// real server defines the bytes (it leaves struct padding, spare members, the rest of the
// union and the last byte of a message's buffer uninitialised).
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gliders/server/binary_monitor.h"
#include "gliders/server/stadium.h"
#include "binary_monitor_support.h"

namespace gliders::server {
namespace {

using namespace std::string_literals;
using binary_monitor_test::defined;
using binary_monitor_test::expect_same;
using binary_monitor_test::Record;

std::vector<std::string> binary_to(Stadium& st, Endpoint ep) {
  std::vector<std::string> out;
  for (auto& d : st.take_outgoing())
    if (d.to == ep) {
      EXPECT_TRUE(d.binary);
      out.push_back(std::move(d.text));
    }
  return out;
}

TEST(BinaryMonitor, SceneMatchesTheRealServersRecords) {
  const auto rec = binary_monitor_test::read_recording(std::string(GLIDERS_TEST_DATA) + "/binary-monitor/rcssserver-19-scene.bin.gz");
  ASSERT_EQ(rec.size(), 34u) << "recording missing or changed";
  // The recording: v1 shows and one msg, then v2's params, 18 types, shows and one msg.
  std::map<std::pair<int, int>, std::vector<const Record*>> real;
  for (const auto& r : rec) real[{r.protocol, r.mode()}].push_back(&r);
  ASSERT_EQ((real[{2, 7}].size()), 18u);

  StadiumOptions o;
  o.write_logs = false;
  o.pp.random_seed = 42;
  Stadium st(o);
  const std::vector<std::pair<std::string, std::string>> scene = {
      {"(init A (version 19) (goalie))", "(move -50 0)"},
      {"(init A (version 19))", "(move -10 5)"},
      {"(init B (version 19))", "(move -20 -7)(change_view wide high)"}};
  Endpoint ep = 1;
  for (const auto& [init, cmd] : scene) {
    st.receive(ep, ServerPort::Player, false, init);
    st.receive_phase();
    st.receive(ep, ServerPort::Player, true, cmd);
    st.receive_phase();
    ++ep;
  }
  st.take_outgoing();
  const auto next_show = [&st](Endpoint m) {
    for (int t = 0; t < 20; ++t) {
      st.tick();
      for (auto& b : binary_to(st, m))
        if (b.size() >= 2 && b[1] == 1) return b;
    }
    return std::string();
  };

  st.receive(20, ServerPort::Player, false, "(dispinit)");
  st.receive_phase();
  EXPECT_TRUE(binary_to(st, 20).empty());
  expect_same(*real[{1, 1}].at(0), next_show(20), "v1 show");
  st.receive(20, ServerPort::Player, true, "(dispfoul 1 2)");
  st.receive_phase();
  auto msg = binary_to(st, 20);
  ASSERT_EQ(msg.size(), 1u);
  expect_same(*real[{1, 2}].at(0), msg[0], "v1 msg");

  st.receive(21, ServerPort::Player, false, "(dispinit version 2)");
  st.receive_phase();
  const auto init = binary_to(st, 21);
  ASSERT_EQ(init.size(), 20u);
  expect_same(*real[{2, 8}].at(0), init[0], "server_params_t");
  expect_same(*real[{2, 9}].at(0), init[1], "player_params_t");
  for (std::size_t k = 0; k < 18; ++k) expect_same(*real[{2, 7}].at(k), init[2 + k], "player_type_t " + std::to_string(k));
  expect_same(*real[{2, 1}].at(0), next_show(21), "v2 show");
  st.receive(21, ServerPort::Player, true, "(dispfoul 1 2)");
  st.receive_phase();
  msg = binary_to(st, 21);
  ASSERT_EQ(msg.size(), 1u);
  expect_same(*real[{2, 2}].at(0), msg[0], "v2 msg");
}

TEST(BinaryMonitor, RecordsHaveTheStructSizesAndScales) {
  log::Frame f;
  f.ball.x = 1.25;
  f.players[0].state = 0x9;
  f.players[0].unum = 1;
  f.players[0].x = -50.0;
  f.players[0].body = 45.0;
  f.cycle = 77;
  log::TeamRecord t;
  t.name_l = "LEFT";
  t.name_r = "null";
  t.score_l = 3;
  const std::string v1 = binary_monitor::show_v1(f, 2, t);
  ASSERT_EQ(v1.size(), binary_monitor::kDispInfoV1Size);
  EXPECT_EQ(v1.substr(0, 3), std::string("\0\1\2", 3));  // SHOW_MODE, play mode
  EXPECT_EQ(v1.substr(4, 5), "LEFT\0"s.substr(0, 5));
  EXPECT_EQ(v1[22], '\0');                                // "null" is an empty name
  EXPECT_EQ(v1.substr(48, 2), std::string("\0\x14", 2));  // ball x 1.25 * 16 = 20
  EXPECT_EQ(v1.substr(52, 2), std::string("\0\x09", 2));  // player 1 state
  EXPECT_EQ(v1.substr(58, 2), std::string("\0\x2d", 2));  // body 45 degrees
  EXPECT_EQ(v1.substr(316, 2), std::string("\0\x4d", 2)); // time 77
  const std::string v2 = binary_monitor::show_v2(f, 2, t);
  ASSERT_EQ(v2.size(), binary_monitor::kDispInfoV2Size);
  EXPECT_EQ(v2.substr(44, 4), std::string("\0\x01\x40\0", 4));  // ball x 1.25 * 65536
  const std::string long_text(3000, 'x');
  const std::string m = binary_monitor::msg_v1(1, long_text);
  ASSERT_EQ(m.size(), binary_monitor::kDispInfoV1Size);
  EXPECT_EQ(m[2051], '\0');  // truncated to 2047 characters, NUL-terminated
  EXPECT_EQ(m[2050], 'x');
}

}  // namespace
}  // namespace gliders::server
