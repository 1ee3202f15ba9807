// Init replies (§8.7) and change_player_type notifications (§8.8).
#include <gtest/gtest.h>

#include <algorithm>

#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/sim/sensors.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

using test::basic_world;
using test::put;

/// A World with the parameters and types the transcript's parameter messages carry.
World world_from_params(const std::vector<std::string>& msgs) {
  World w = basic_world();
  for (const std::string& m : msgs) {
    if (m.rfind("(server_param ", 0) == 0) {
      if (auto sp = parse_server_param_message(m)) w.sp = *sp;
    } else if (m.rfind("(player_param ", 0) == 0) {
      if (auto pp = parse_player_param_message(m)) w.pp = *pp;
    } else if (m.rfind("(player_type ", 0) == 0) {
      if (auto t = parse_player_type_message(m, w.sp)) w.types[static_cast<std::size_t>(t->id)] = *t;
    }
  }
  return w;
}

TEST(SensorsInit, PlayerInitRepliesAreTheTranscriptMessages) {
  const std::vector<std::string> msgs = test::server_messages("player05.txt.gz");
  ASSERT_GE(msgs.size(), 22u);
  const std::vector<std::string> expected(msgs.begin(), msgs.begin() + 22);  // init .. (ok synch_see)
  World w = world_from_params(expected);
  for (int u = 1; u <= 5; ++u) put(w, u - 1, parking_position(u - 1));
  w.player(0).goalie = true;
  EXPECT_EQ(player_init_replies(w, 4), expected);
  // reconnect form and a right-team player
  put(w, 11, {0, 0});
  const auto r = player_init_replies(w, 11, true);
  EXPECT_EQ(r.front(), "(reconnect r before_kick_off)");
  EXPECT_EQ(r.back(), "(ok synch_see)");
}

TEST(SensorsInit, ChangePlayerTypeForTeammatesAndOpponents) {
  World w = basic_world();
  put(w, 2, {0, 0}).type = 5;   // l3 type 5
  put(w, 13, {1, 0}).type = 7;  // r3 type 7
  w.coach_sensors[1].connected = true;
  const Deliveries d = change_player_type_notifications(w, 2);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].text, "(change_player_type 3 5)");  // teammate (itself)
  EXPECT_EQ(d[1].text, "(change_player_type 3)");    // opponent
  EXPECT_EQ(d[2].to, Delivery::To::OnlineCoach);
  EXPECT_EQ(d[2].text, "(change_player_type 3)");
  // Init replies of a player connecting later list the non-default slots, own team with type.
  const auto init = player_init_replies(w, 13);
  EXPECT_EQ(init.front(), "(init r 3 before_kick_off)");
  EXPECT_NE(std::find(init.begin(), init.end(), "(change_player_type 3)"), init.end());
  EXPECT_NE(std::find(init.begin(), init.end(), "(change_player_type 3 7)"), init.end());
}

TEST(SensorsInit, OnlineCoachInitReplies) {
  const std::vector<std::string> msgs = test::server_messages("coach.txt.gz");
  ASSERT_GE(msgs.size(), 29u);
  World w = world_from_params(msgs);
  w.coach_sensors[0].connected = true;
  for (int u : {8, 2, 5, 7, 4, 6, 1, 3}) {  // the players that had sent (clang (ver 7 8))
    Player& p = put(w, u - 1, parking_position(u - 1));
    p.goalie = u == 1;
    p.clang_min = 7;
    p.clang_max = 8;
  }
  put(w, 8, parking_position(8));  // unum 9 connected, no clang yet
  const auto r = online_coach_init_replies(w, 0);
  ASSERT_EQ(r.size(), 29u);
  // init, parameters and types exactly; the server lists the clang lines in an order of its
  // own (not slot order): compare them as a set.
  EXPECT_EQ(std::vector<std::string>(r.begin(), r.begin() + 21), std::vector<std::string>(msgs.begin(), msgs.begin() + 21));
  std::vector<std::string> got(r.begin() + 21, r.end()), want(msgs.begin() + 21, msgs.begin() + 29);
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace gliders::sim
