// hear (§8.4): say buffering and delivery, capacity, ear, focus, referee and coach messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "gliders/sim/sensor_conformance.h"
#include "gliders/sim/sensors.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

using test::basic_world;
using test::put;

std::vector<std::string> texts(const Deliveries& d) {
  std::vector<std::string> out;
  for (const Delivery& x : d) out.push_back(x.text);
  return out;
}

TEST(SensorsHear, TranscriptTeammateAndSelfMessages) {
  // player02 says "Peq2s9" in the think phase of cycle 1; player05 hears it after sense_body 2
  // as (hear 2 -103 our 2 "Peq2s9"), player02 itself as (hear 2 self "Peq2s9").
  auto g = log::read_rcg(test::game_rcg());
  ASSERT_TRUE(g.has_value());
  const long f1 = test::frame_index(*g, 1), f2 = test::frame_index(*g, 2);
  ASSERT_GE(f1, 0);
  ASSERT_GE(f2, 0);
  World w = world_from_rcg(*g, static_cast<std::size_t>(f1));
  for (int i = 0; i < kNumPlayers; ++i) reset_player_sensors(w, i);
  player_say(w, 1, "Peq2s9");
  // the step: positions of cycle 2, buffers kept
  const World after = world_from_rcg(*g, static_cast<std::size_t>(f2));
  w.time = after.time;
  w.players = after.players;
  EXPECT_EQ(deliver_hears(w, 4), std::vector<std::string>{"(hear 2 -103 our 2 \"Peq2s9\")"});
  EXPECT_EQ(deliver_hears(w, 1), std::vector<std::string>{"(hear 2 self \"Peq2s9\")"});
  EXPECT_TRUE(deliver_hears(w, 4).empty());  // delivered once
}

TEST(SensorsHear, OnlineCoachesHearEverySayAtOnce) {
  World w = basic_world();
  w.time = 100;
  w.coach_sensors[0].connected = true;
  w.coach_sensors[1].connected = true;
  w.sp.fixed_teamname_r = "FIX";
  put(w, 12, {0, 0});
  const Deliveries d = player_say(w, 12, "R7oqnO/62.");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].to, Delivery::To::OnlineCoach);
  EXPECT_EQ(d[0].text, "(hear 100 (p \"FIX\" 2) \"R7oqnO/62.\")");  // coach transcript form
  EXPECT_EQ(d[1].text, "(hear 100 (p \"HELIOS_B\" 2) \"R7oqnO/62.\")");
  EXPECT_EQ(w.player(12).counters.say, 1);
  // Longer than say_msg_size: dropped, not counted.
  EXPECT_TRUE(player_say(w, 12, "01234567890").empty());
  EXPECT_EQ(w.player(12).counters.say, 1);
}

TEST(SensorsHear, CapacityDistanceEarAndPartial) {
  World w = basic_world();
  w.time = 10;
  put(w, 0, {0, 0}, 90.0);                 // listener, body 90
  put(w, 1, {10, 0});                      // teammate 2, at -90 from the body
  put(w, 2, {0, 10});                      // teammate 3, straight ahead
  put(w, 3, {60, 0});                      // teammate 4, beyond audio_cut_dist
  put(w, 11, {-10, 0});                    // opponent 1
  player_say(w, 1, "a");
  player_say(w, 2, "b");
  player_say(w, 3, "c");
  player_say(w, 11, "d");
  std::vector<std::string> got = deliver_hears(w, 0);
  // one full teammate message (capacity 1), the other teammate dropped (partial off), the
  // opponent's in full (its own capacity), the far teammate never queued.
  ASSERT_EQ(got.size(), 2u);
  const auto n2 = std::count(got.begin(), got.end(), "(hear 10 -90 our 2 \"a\")");
  const auto n3 = std::count(got.begin(), got.end(), "(hear 10 0 our 3 \"b\")");
  EXPECT_EQ(n2 + n3, 1) << got[0] << got[1];
  EXPECT_EQ(std::count(got.begin(), got.end(), "(hear 10 90 opp \"d\")"), 1);
  // Partial hearing: the second teammate message comes as (hear T our U).
  set_ear(w, 0, true, 0, false, true);
  refill_hear_capacity(w);
  player_say(w, 1, "a");
  player_say(w, 2, "b");
  got = deliver_hears(w, 0);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE((got[0].find("our") != std::string::npos && got[1].rfind("(hear 10 our ", 0) == 0)) << got[0] << got[1];
  // Ear off for the opponents: nothing queued from them.
  set_ear(w, 0, false, 1, true, true);
  refill_hear_capacity(w);
  player_say(w, 11, "d");
  EXPECT_TRUE(deliver_hears(w, 0).empty());
}

TEST(SensorsHear, AttentionChoosesTheFocusedSpeaker) {
  World w = basic_world();
  put(w, 0, {0, 0});
  for (int i = 1; i <= 5; ++i) put(w, i, {static_cast<double>(i), 1});
  w.player(0).attention_side = kLeft;
  w.player(0).attention_unum = 5;
  for (int trial = 0; trial < 20; ++trial) {
    refill_hear_capacity(w);
    for (int i = 1; i <= 5; ++i) {
      std::string m = "m";
      m += static_cast<char>('0' + unum_of_index(i));
      player_say(w, i, m);
    }
    const std::vector<std::string> got = deliver_hears(w, 0);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_NE(got[0].find("our 5 \"m5\""), std::string::npos) << got[0];
  }
}

TEST(SensorsHear, RefereeCoachAndOrder) {
  World w = basic_world();
  w.time = 0;
  put(w, 0, {0, 0});
  put(w, 11, {1, 0});
  w.coach_sensors[0].connected = true;
  const Deliveries r = referee_say(w, "kick_off_l");
  ASSERT_EQ(r.size(), 3u);
  for (const Delivery& d : r) EXPECT_EQ(d.text, "(hear 0 referee kick_off_l)");
  w.player(0).clang_min = 7;
  w.player(0).clang_max = 8;
  w.player(11).clang_max = 8;
  const Deliveries c = online_coach_message(w, 0, "(freeform \"(pt -P--C------)\")", 146);
  ASSERT_EQ(c.size(), 1u);  // own team only
  EXPECT_EQ(c[0].text, "(hear 146 online_coach_left (freeform \"(pt -P--C------)\"))");
  EXPECT_EQ(online_coach_message(w, 0, "(x)", 146, 9)[0].text, "(hear 146 online_coach_left (unsupported_clang))");
  // Offline coach say: buffered; delivered before self and players' messages.
  offline_coach_say(w, "hello");
  player_say(w, 0, "me");
  player_say(w, 11, "op");
  w.time = 1;
  EXPECT_EQ(deliver_hears(w, 0), (std::vector<std::string>{"(hear 1 coach \"hello\")", "(hear 1 self \"me\")",
                                                          "(hear 1 0 opp \"op\")"}));
}

TEST(SensorsHear, SensePhaseOrderAndCollisionReset) {
  World w = basic_world();
  w.time = 3;
  put(w, 0, {0, 0});
  put(w, 1, {5, 0});
  w.player(0).collided_player = true;
  player_say(w, 1, "x");
  Deliveries out;
  sense_body_phase(w, out);
  ASSERT_EQ(out.size(), 4u);  // two sense_bodies, then the hears
  EXPECT_EQ(out[0].text.rfind("(sense_body 3 ", 0), 0u);
  EXPECT_EQ(out[1].text.rfind("(sense_body 3 ", 0), 0u);
  const std::string& first0 = out[0].index == 0 ? out[0].text : out[1].text;
  EXPECT_NE(first0.find("(collision (player))"), std::string::npos);
  EXPECT_FALSE(w.player(0).collided_player);
  EXPECT_EQ(texts({out[2], out[3]}), (std::vector<std::string>{"(hear 3 0 our 2 \"x\")", "(hear 3 self \"x\")"}));
}

}  // namespace
}  // namespace gliders::sim

namespace gliders::sim {
namespace {

TEST(SensorsHear, RouteOutboxFromTheCommandCode) {
  World w = test::basic_world();
  w.time = 4;
  test::put(w, 0, {0, 0});
  test::put(w, 1, {3, 0});
  w.coach_sensors[1].connected = true;
  Outbox out;
  apply_player_datagram(w, 1, "(say hi)", out);
  out.referee.push_back({4, 0, "play_on"});
  out.sense_body_requests.push_back(0);
  const Deliveries d = route_outbox(w, out);
  EXPECT_TRUE(out.says.empty());
  EXPECT_TRUE(out.referee.empty());
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[0].text, "(hear 4 referee play_on)");  // players 0, 1, the coach
  EXPECT_EQ(d[2].to, Delivery::To::OnlineCoach);
  EXPECT_EQ(d[3].text, "(hear 4 (p \"HELIOS_A\" 2) \"hi\")");
  EXPECT_EQ(d[4].text.rfind("(sense_body 4 ", 0), 0u);
  EXPECT_EQ(w.player(1).counters.say, 1);  // counted once, by the command code
  w.time = 5;
  EXPECT_EQ(deliver_hears(w, 0), std::vector<std::string>{"(hear 5 0 our 2 \"hi\")"});
}

}  // namespace
}  // namespace gliders::sim
