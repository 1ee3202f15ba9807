// Coach visual information (§8.6): see_global / look, from the coach transcript.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "gliders/sim/sensors.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

using test::basic_world;
using test::put;

/// Builds the World a see_global line describes (numbers as printed).
World world_from_see_global(const std::string& msg) {
  World w = basic_world();
  std::sscanf(msg.c_str(), "(see_global %d", &w.time);
  const std::size_t b = msg.find("((b) ");
  std::sscanf(msg.c_str() + b, "((b) %lf %lf %lf %lf", &w.ball.pos.x, &w.ball.pos.y, &w.ball.vel.x, &w.ball.vel.y);
  std::size_t at = 0;
  while ((at = msg.find("((p \"", at)) != std::string::npos) {
    const std::size_t q = msg.find('"', at + 5);
    const std::string team = msg.substr(at + 5, q - at - 5);
    int unum = 0;
    std::sscanf(msg.c_str() + q + 1, " %d", &unum);
    const std::size_t close = msg.find(')', q);
    const bool goalie = msg.compare(close - 6, 6, "goalie") == 0;
    double x, y, vx, vy, body, neck;
    std::sscanf(msg.c_str() + close + 1, " %lf %lf %lf %lf %lf %lf", &x, &y, &vx, &vy, &body, &neck);
    const int index = player_index(team == "HELIOS_A" ? kLeft : kRight, unum);
    Player& p = put(w, index, {x, y}, body, neck);
    p.vel = {vx, vy};
    p.goalie = goalie;
    // flags after the six numbers: t / k / f, then r / y
    const std::size_t end = msg.find(')', close + 1);
    const std::string tail = msg.substr(close + 1, end - close - 1);
    for (std::size_t k = 1; k < tail.size(); ++k) {
      if (tail[k - 1] != ' ' || (k + 1 < tail.size() && tail[k + 1] != ' ')) continue;
      if (tail[k] == 't') p.tackle_cycles = 1;
      if (tail[k] == 'k') p.state |= state::kKick;
      if (tail[k] == 'f') p.foul_cycles = 1;
      if (tail[k] == 'y') p.yellow_cards = 1;
      if (tail[k] == 'r') p.red_card = true;
    }
    at = close;
  }
  return w;
}

TEST(SensorsCoach, SeeGlobalOfTheTranscriptRoundTrips) {
  const std::vector<std::string> msgs = test::server_messages("coach.txt.gz");
  int checked = 0;
  for (const std::string& m : msgs) {
    if (m.rfind("(see_global ", 0) != 0) continue;
    int t = 0;
    std::sscanf(m.c_str(), "(see_global %d", &t);
    if (t != 0 && t != 100 && t != 250 && t != 499) continue;
    const World w = world_from_see_global(m);
    EXPECT_EQ(see_global_message(w, 0), m);
    ++checked;
  }
  EXPECT_GT(checked, 4);
}

TEST(SensorsCoach, RoundingFlagsNamesAndLook) {
  World w = basic_world();
  w.time = 9;
  w.sp.fixed_teamname_l = "FIXL";
  Player& a = put(w, 0, {-50.25, 1.5}, 46.5, -89.5);  // rint half-even: 46, -90
  a.goalie = true;
  a.state |= state::kKick;
  a.yellow_cards = 1;
  Player& b = put(w, 12, {3, 4}, 180.0, 0.0);
  b.arm_timer = 0;
  b.arm_target = {3, 14};  // pointing at 90
  b.foul_cycles = 2;       // " f" is not shown while pointing
  Player& c = put(w, 13, {5, 5}, -10.4, 3.6);
  c.tackle_cycles = 3;
  c.red_card = true;
  EXPECT_EQ(see_global_message(w, 1),
            "(see_global 9 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"FIXL\" 1 goalie) -50.25 1.5 0 0 46 -90 k y) "
            "((p \"HELIOS_B\" 2) 3 4 0 0 180 0 90) ((p \"HELIOS_B\" 3) 5 5 0 0 -10 4 t r))");
  EXPECT_EQ(see_global_message(w, 0, true),
            "(ok look 9 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"HELIOS_A\" 1 goalie) -50.25 1.5 0 0 46 -90) "
            "((p \"HELIOS_B\" 2) 3 4 0 0 180 0 90) ((p \"HELIOS_B\" 3) 5 5 0 0 -10 4 t))");
  b.arm_timer = 20;
  EXPECT_NE(see_global_message(w, 0).find("((p \"HELIOS_B\" 2) 3 4 0 0 180 0 f)"), std::string::npos);
}

TEST(SensorsCoach, CoachVisualPhaseNeedsTheEye) {
  World w = basic_world();
  Deliveries out;
  w.coach_sensors[0].connected = true;
  coach_visual_phase(w, out);
  EXPECT_TRUE(out.empty());
  w.coach_sensors[0].eye_on = true;
  coach_visual_phase(w, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].to, Delivery::To::OnlineCoach);
  EXPECT_EQ(out[0].text.rfind("(see_global 0 ", 0), 0u);
}

}  // namespace
}  // namespace gliders::sim
