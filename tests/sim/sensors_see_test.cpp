// see (§8.3): exact transcript messages regenerated from the logged state, and hand-built
// situations for visibility, quantisation, information levels, flags and lines.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gliders/sim/sensor_conformance.h"
#include "gliders/sim/sensors.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

using test::basic_world;
using test::put;

const log::Game& game() {
  static const std::unique_ptr<log::Game> g = [] {
    auto r = log::read_rcg(test::game_rcg());
    return r ? std::make_unique<log::Game>(std::move(*r)) : std::make_unique<log::Game>();
  }();
  return *g;
}

std::string see_from_log(int cycle, int stoppage, int player_index) {
  const long f = test::frame_index(game(), cycle, stoppage);
  if (f < 0) return "no frame";
  World w = world_from_rcg(game(), static_cast<std::size_t>(f));
  return see_message(w, player_index);
}

// The recorded messages below involve no random decision (every object nearer than 20 m or
// close), so the logged state reproduces them byte for byte.
TEST(SensorsSee, TranscriptMessagesFromTheLoggedState) {
  ASSERT_FALSE(game().frames.empty());
  EXPECT_EQ(see_from_log(329, 0, 3),  // player04.txt
            "(see 329 ((f t l 30) 12.8 -7 -0 0.9) ((b) 5 20 0 -2.8) ((p \"HELIOS_B\" 10) 5 28 -0 -1.7 -68 -158) "
            "((l t) 7.3 -80))");
  EXPECT_EQ(see_from_log(379, 2, 3), "(see 379 ((f l t 20) 6.7 14 -0 -0) ((P) 0.7 71) ((l l) 1.4 87))");
  EXPECT_EQ(see_from_log(144, 0, 5),  // player06.txt
            "(see 144 ((f g l t) 9.9 1 -0 0.1) ((f l 0) 16.3 -26 -0 0) ((f l t 10) 15.3 11 -0 0.1) "
            "((p \"HELIOS_A\" 1 goalie) 9 -3 -0 0.1 -172 98) ((l l) 9.9 88))");
}

TEST(SensorsSee, HandBuiltSceneNormalView) {
  World w = basic_world();
  w.time = 5;
  put(w, 0, {-10, 0});
  Player& mate = put(w, 1, {-5, 5}, 90.0);
  (void)mate;
  w.ball.pos = {-8, 0};
  w.ball.vel = {0.5, 0};
  const std::string s = see_message(w, 0);
  EXPECT_EQ(s.rfind("(see 5 ", 0), 0u);
  EXPECT_NE(s.find(" ((f c) 10 0 0 0)"), std::string::npos) << s;
  EXPECT_NE(s.find(" ((b) 2 0 0.48 0)"), std::string::npos) << s;   // 2 * Quantize(0.25, 0.02)
  EXPECT_NE(s.find(" ((p \"HELIOS_A\" 2) 7.4 45 0 0 90 90)"), std::string::npos) << s;
  EXPECT_EQ(s.find("(f l 0)"), std::string::npos);  // behind
  EXPECT_TRUE(s.ends_with(" ((l r) 62.8 90))")) << s;  // the one line seen from inside
}

TEST(SensorsSee, CloseObjectsAndViewWidth) {
  World w = basic_world();
  put(w, 0, {-10, 0}, 0.0);
  w.ball.pos = {-12, 0};  // behind, 2 m
  put(w, 1, {-10, 2.5}, 0.0);  // 90 degrees to the right, 2.5 m
  put(w, 2, {-5, 5});          // 45 degrees, 7.07 m
  std::string s = see_message(w, 0);
  EXPECT_NE(s.find(" ((B) 2 180)"), std::string::npos) << s;
  EXPECT_NE(s.find(" ((P) 2.5 90)"), std::string::npos) << s;
  EXPECT_NE(s.find("(p \"HELIOS_A\" 3) 7.4 45"), std::string::npos) << s;
  w.player(0).view_width = ViewWidth::Narrow;  // +-30 degrees: the mate at 45 disappears
  s = see_message(w, 0);
  EXPECT_EQ(s.find("HELIOS_A\" 3"), std::string::npos) << s;
  w.player(0).view_width = ViewWidth::Wide;  // +-90, strict: exactly 90 stays a close object
  s = see_message(w, 0);
  EXPECT_NE(s.find(" ((P) 2.5 90)"), std::string::npos) << s;
  w.player(1).pos = {-9.9, 2.5};
  s = see_message(w, 0);
  EXPECT_NE(s.find("((p \"HELIOS_A\" 2) 2.5 88"), std::string::npos) << s;
}

TEST(SensorsSee, FlagsNamesAndFarPlayers) {
  World w = basic_world();
  w.sp.fixed_teamname_r = "FIXED";
  put(w, 0, {-10, 0});
  Player& kicker = put(w, 1, {-5, 5}, 90.0);
  kicker.state |= state::kKick;
  Player& keeper = put(w, 11, {40, 0}, 180.0);
  keeper.goalie = true;
  Player& tackler = put(w, 12, {-6, -3}, 0.0, 0.0);
  tackler.tackle_cycles = 5;
  tackler.state |= state::kKick;  // tackling wins
  const std::string s = see_message(w, 0);
  EXPECT_NE(s.find(" ((p \"HELIOS_A\" 2) 7.4 45 0 0 90 90 k)"), std::string::npos) << s;
  EXPECT_NE(s.find(" ((p \"FIXED\") 49.4 0)"), std::string::npos) << s;  // beyond 40 m: no unum
  EXPECT_NE(s.find(" ((p \"FIXED\" 2) 5 -37 0 0 0 0 t)"), std::string::npos) << s;
  // The right team sees its own name and the goalie suffix.
  w.player(11).pos = {-3, -3};
  w.player(1).enabled = false;
  const std::string r = see_message(w, 12);
  EXPECT_NE(r.find("(p \"HELIOS_B\" 1 goalie)"), std::string::npos) << r;
  EXPECT_EQ(r.find("HELIOS_A\" 2"), std::string::npos) << r;  // disabled players are not seen
}

TEST(SensorsSee, PointingPlayersShowAPointDirection) {
  World w = basic_world();
  put(w, 0, {-10, 0});
  Player& p = put(w, 1, {-5, 0}, 0.0);
  p.arm_timer = 0;
  p.arm_target = {-5, 10};  // pointing at 90 degrees (absolute)
  const std::string s = see_message(w, 0);
  // near the observer the noise is at least 1.25 degrees: 90 +- a few
  const std::size_t at = s.find("((p \"HELIOS_A\" 2) 5 0 0 0 0 0 ");
  ASSERT_NE(at, std::string::npos) << s;
  const int pdir = std::atoi(s.c_str() + at + 30);
  EXPECT_NEAR(pdir, 90, 8);
}

TEST(SensorsSee, LinesOutsideThePitch) {
  World w = basic_world();
  put(w, 0, {-55, 0}, 0.0);
  const std::string s = see_message(w, 0);
  EXPECT_TRUE(s.ends_with(" ((l l) 2.5 90) ((l r) 107.8 90))")) << s;  // two lines from outside
  w.player(0).body = 180.0;  // looking away from the left line (outward normal is 0 there)
  const std::string t = see_message(w, 0);
  EXPECT_EQ(t.find("(l l)"), std::string::npos) << t;
}

TEST(SensorsSee, InformationLevelIsRandomBetween20And40Metres) {
  World w = basic_world();
  put(w, 0, {-30.0, 0.0});  // (f c) at 30 m straight ahead: p(no change) = (30 - 20) / 20
  int without_change = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const std::string s = see_message(w, 0);
    if (s.find("((f c) 30 0)") != std::string::npos) ++without_change;
  }
  EXPECT_GT(without_change, n * 0.4);
  EXPECT_LT(without_change, n * 0.6);
  // Same seed, same text.
  World a = w, b = w;
  a.rng_sensor = Rng(99);
  b.rng_sensor = Rng(99);
  EXPECT_EQ(see_message(a, 0), see_message(b, 0));
}

TEST(SensorsSee, GaussianDistancesAreNotQuantised) {
  World w = basic_world();
  Player& p = put(w, 0, {-10, 0});
  p.gaussian_see = true;
  int off_grid = 0;
  for (int i = 0; i < 20; ++i) {
    const std::string s = see_message(w, 0);
    const std::size_t at = s.find("((f c) ");
    ASSERT_NE(at, std::string::npos);
    const double d = std::atof(s.c_str() + at + 7);
    EXPECT_NEAR(d, 10.0, 1.0);
    if (std::fabs(d * 10.0 - std::rint(d * 10.0)) > 1e-6) ++off_grid;
  }
  EXPECT_GT(off_grid, 10);
}

TEST(SensorsSee, VisualSchedule) {
  World w = basic_world();
  put(w, 0, {0, 0});
  Deliveries out;
  // normal synch view: every second call, the first at the second call
  EXPECT_FALSE(visual_tick(w, 0, out));
  EXPECT_TRUE(visual_tick(w, 0, out));
  EXPECT_FALSE(visual_tick(w, 0, out));
  EXPECT_TRUE(visual_tick(w, 0, out));
  EXPECT_EQ(out.size(), 2u);
  w.player(0).view_width = ViewWidth::Narrow;
  EXPECT_TRUE(visual_tick(w, 0, out));
  EXPECT_TRUE(visual_tick(w, 0, out));
  w.player(0).view_width = ViewWidth::Wide;
  EXPECT_FALSE(visual_tick(w, 0, out));
  EXPECT_FALSE(visual_tick(w, 0, out));
  EXPECT_TRUE(visual_tick(w, 0, out));
  // A change of width keeps the counter: normal after one call -> the next call sees.
  w.player(0).view_width = ViewWidth::Normal;
  EXPECT_FALSE(visual_tick(w, 0, out));
  w.player(0).view_width = ViewWidth::Narrow;
  EXPECT_TRUE(visual_tick(w, 0, out));
  EXPECT_EQ(view_angle_deg(w, w.player(0)), 60.0);
  // Without synch see: ticks of 37.5 ms, normal every 4, low quality halves.
  w.player(0).synch_see = false;
  w.player(0).view_width = ViewWidth::Normal;
  EXPECT_EQ(visual_interval(w.player(0)), 4);
  EXPECT_EQ(view_angle_deg(w, w.player(0)), 90.0);
  w.player(0).view_quality = ViewQuality::Low;
  EXPECT_EQ(visual_interval(w.player(0)), 2);
  w.player(0).view_width = ViewWidth::Wide;
  EXPECT_EQ(visual_interval(w.player(0)), 4);
}

TEST(SensorsSee, LowQualityHasNoDistances) {
  World w = basic_world();
  Player& p = put(w, 0, {-10, 0});
  p.synch_see = false;
  p.view_quality = ViewQuality::Low;
  put(w, 1, {-5, 3}, 90.0);
  const std::string s = see_message(w, 0);
  EXPECT_NE(s.find(" ((f c) 0)"), std::string::npos) << s;
  EXPECT_NE(s.find(" ((p \"HELIOS_A\" 2) 31)"), std::string::npos) << s;
}

}  // namespace
}  // namespace gliders::sim
