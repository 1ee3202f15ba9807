// The per-cycle schedule with the real core (init_world, step): which client gets which
// message in a synch-mode cycle, and determinism of the whole sensor output.
#include <gtest/gtest.h>

#include <map>

#include "gliders/sim/sensors.h"
#include "gliders/sim/simulator.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

/// Runs `cycles` synch cycles of a match with 3 + 3 connected players (left 1..3, right 1..3)
/// and an online coach with its eye on; returns every delivery in order.
Deliveries run(int cycles, std::uint64_t seed) {
  World w;
  init_world(w, ServerParams::defaults(), PlayerParams::defaults(), nullptr, seed);
  w.teams[0].name = "LEFT";
  w.teams[1].name = "RIGHT";
  for (int i : {0, 1, 2, 11, 12, 13}) {
    connect_player(w, i, i % kTeamSize == 0, 18.0);
    reset_player_sensors(w, i);
  }
  w.coach_sensors[0].connected = true;
  w.coach_sensors[0].eye_on = true;
  Deliveries all;
  Outbox out;
  for (int c = 0; c < cycles; ++c) {
    // receive phase: every player turns its neck, player l2 says something every cycle
    apply_player_datagram(w, 1, "(turn_neck 10)(say \"hello\")(done)", out);
    for (Delivery& d : route_outbox(w, out)) all.push_back(std::move(d));
    step(w, out);
    for (Delivery& d : route_outbox(w, out)) all.push_back(std::move(d));
    sense_body_phase(w, all);
    synch_visual_phase(w, all);
    coach_visual_phase(w, all);
  }
  return all;
}

TEST(SensorsSchedule, SynchCycleMessages) {
  const Deliveries all = run(6, 42);
  std::map<int, int> sense, see, hear_self, hear_our;
  int coach_see = 0, coach_hear = 0;
  for (const Delivery& d : all) {
    if (d.to == Delivery::To::OnlineCoach) {
      coach_see += d.text.rfind("(see_global ", 0) == 0;
      coach_hear += d.text.find("(p \"LEFT\" 2) \"hello\"") != std::string::npos;
      continue;
    }
    sense[d.index] += d.text.rfind("(sense_body ", 0) == 0;
    see[d.index] += d.text.rfind("(see ", 0) == 0;
    hear_self[d.index] += d.text.find(" self \"hello\"") != std::string::npos;
    hear_our[d.index] += d.text.find(" our 2 \"hello\"") != std::string::npos;
  }
  for (int i : {0, 1, 2, 11, 12, 13}) {
    EXPECT_EQ(sense[i], 6) << i;  // one sense_body per cycle
    EXPECT_EQ(see[i], 3) << i;    // normal view: every second cycle
  }
  EXPECT_EQ(hear_self[1], 6);
  EXPECT_EQ(hear_our[0], 6);      // teammates in range hear it after their next sense_body
  EXPECT_EQ(hear_our[11], 0);     // opponents never get "our"
  EXPECT_EQ(coach_see, 6);
  EXPECT_EQ(coach_hear, 6);
  // Order inside one player's cycle: sense_body, then its hears, then the see.
  std::vector<std::string> p0;
  for (const Delivery& d : all)
    if (d.to == Delivery::To::Player && d.index == 0) p0.push_back(d.text.substr(0, d.text.find(' ', 1)));
  ASSERT_GE(p0.size(), 6u);
  EXPECT_EQ(p0[0], "(sense_body");
  EXPECT_EQ(p0[1], "(hear");
  EXPECT_EQ(p0[2], "(sense_body");
  EXPECT_EQ(p0[3], "(hear");
  EXPECT_EQ(p0[4], "(see");
}

TEST(SensorsSchedule, SameSeedSameMessages) {
  const Deliveries a = run(8, 7), b = run(8, 7);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].text, b[i].text);
  }
}

}  // namespace
}  // namespace gliders::sim
