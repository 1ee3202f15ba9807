// sense_body (§8.2) and fullstate (§8.5) text.
#include <gtest/gtest.h>

#include "gliders/sim/sensors.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

using test::basic_world;
using test::put;

TEST(SensorsBody, InitialSenseBodyIsTheTranscriptText) {
  World w = basic_world();
  put(w, 4, {-15.0, -37.0});
  // player05.txt, first sense_body: every value at its connection default.
  EXPECT_EQ(sense_body_message(w, 4),
            "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
            "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
            "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
            "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
            "(focus_point 0 0))");
}

TEST(SensorsBody, Cycle100OfPlayer5FromTheLoggedState) {
  // State of (l 5) in show 100 of the transcript game; expected text = player05.txt's
  // sense_body 100.
  World w = basic_world();
  w.time = 100;
  Player& p = put(w, 4, {-27.6275, 7.6782}, 179.129, 89.0);
  p.vel = {-0.2045, -0.0008};
  p.stamina = 7821.68;
  p.effort = 0.934754;
  p.capacity = 126049;
  p.counters.dash = 59;
  p.counters.turn = 217;
  p.counters.move = 1;
  p.counters.turn_neck = 277;
  p.counters.change_view = 10;
  p.counters.say = 15;
  p.counters.attentionto = 130;
  p.attention_side = kLeft;
  p.attention_unum = 4;
  EXPECT_EQ(sense_body_message(w, 4),
            "(sense_body 100 (view_mode high normal) (stamina 7821.68 0.934754 126049) (speed 0.2 -87) "
            "(head_angle 89) (kick 0) (dash 59) (turn 217) (say 15) (turn_neck 277) (catch 0) (move 1) "
            "(change_view 10) (change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) "
            "(focus (target l 4) (count 130)) (tackle (expires 0) (count 0)) (collision none) "
            "(foul (charged 0) (card none)) (focus_point 0 0))");
}

TEST(SensorsBody, SpeedDirectionIsTruncatedAndRelativeToTheHead) {
  World w = basic_world();
  Player& p = put(w, 0, {0, 0}, 10.0, 20.0);
  p.vel = {0.0, 0.5};  // direction 90: 90 - 30 = 60.4 - 0.4, never above 60
  EXPECT_NE(sense_body_message(w, 0).find("(speed 0.5 5"), std::string::npos);
  p.vel = Vec2::polar(0.5, 30.0 + 60.4);
  EXPECT_NE(sense_body_message(w, 0).find("(speed 0.5 60)"), std::string::npos);
  p.vel = Vec2::polar(0.5, 30.0 + 45.9);  // 45.9 truncates to 45
  EXPECT_NE(sense_body_message(w, 0).find("(speed 0.5 45)"), std::string::npos);
  p.vel = Vec2::polar(0.5, 30.0 - 45.9);  // -45.9 truncates towards zero: -45
  EXPECT_NE(sense_body_message(w, 0).find("(speed 0.5 -45)"), std::string::npos);
  p.neck = -37.8;  // head angle truncated
  EXPECT_NE(sense_body_message(w, 0).find("(head_angle -37)"), std::string::npos);
}

TEST(SensorsBody, RightTeamPlayerAtRestReportsMinus180) {
  World w = basic_world();
  put(w, 12, {10, 0}, 180.0);
  EXPECT_NE(sense_body_message(w, 12).find("(speed 0 -180)"), std::string::npos);
}

TEST(SensorsBody, ArmFocusTackleCollisionFoulAndFocusPoint) {
  World w = basic_world();
  w.time = 7;
  Player& p = put(w, 2, {0, 0}, 0.0, 0.0);
  p.arm_timer = 3;  // pointing since 3 cycles: 2 until movable, 17 until it expires
  p.arm_target = {10.04, 10.0};
  p.counters.pointto = 2;
  p.tackle_cycles = 6;
  p.counters.tackle = 1;
  p.collided_ball = true;
  p.collided_post = true;
  p.foul_cycles = 3;
  p.yellow_cards = 1;
  p.focus_dist = 12.5;
  p.focus_dir = -20.25;
  p.counters.change_focus = 4;
  const std::string s = sense_body_message(w, 2);
  // target: distance 14.17.. rounded to 0.1, direction 44.88.. rounded to 0.1 then truncated
  EXPECT_NE(s.find("(arm (movable 2) (expires 17) (target 14.2 44) (count 2))"), std::string::npos) << s;
  EXPECT_NE(s.find("(tackle (expires 6) (count 1))"), std::string::npos);
  EXPECT_NE(s.find("(collision (ball) (post))"), std::string::npos);
  EXPECT_NE(s.find("(foul (charged 3) (card yellow))"), std::string::npos);
  EXPECT_NE(s.find("(change_focus 4)"), std::string::npos);
  EXPECT_NE(s.find("(focus_point 12.5 -20.25))"), std::string::npos);
  p.red_card = true;
  EXPECT_NE(sense_body_message(w, 2).find("(card red)"), std::string::npos);
}

TEST(SensorsBody, OlderProtocolsDropTheLaterParts) {
  World w = basic_world();
  Player& p = put(w, 0, {0, 0});
  p.version = 13;
  std::string s = sense_body_message(w, 0);
  EXPECT_NE(s.find("(stamina 8000 1 130600)"), std::string::npos);
  EXPECT_NE(s.find("(collision none))"), std::string::npos);  // last item for v13
  EXPECT_EQ(s.find("change_focus"), std::string::npos);
  EXPECT_EQ(s.find("foul"), std::string::npos);
  EXPECT_EQ(s.find("focus_point"), std::string::npos);
  p.version = 12;
  s = sense_body_message(w, 0);
  EXPECT_NE(s.find("(stamina 8000 1)"), std::string::npos);
  p.version = 7.5;
  s = sense_body_message(w, 0);
  EXPECT_EQ(s, "(sense_body 0 (view_mode high normal) (stamina 8000 1) (speed 0 0) (head_angle 0) (kick 0) "
               "(dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
  EXPECT_TRUE(sensors_support_player_protocol(18));
  EXPECT_TRUE(sensors_support_player_protocol(19));
  EXPECT_FALSE(sensors_support_player_protocol(6));
  EXPECT_FALSE(sensors_support_player_protocol(20));
}

TEST(SensorsBody, ViewModeNames) {
  World w = basic_world();
  Player& p = put(w, 0, {0, 0});
  p.view_width = ViewWidth::Narrow;
  EXPECT_NE(sense_body_message(w, 0).find("(view_mode high narrow)"), std::string::npos);
  p.view_width = ViewWidth::Wide;
  p.view_quality = ViewQuality::Low;
  EXPECT_NE(sense_body_message(w, 0).find("(view_mode low wide)"), std::string::npos);
}

TEST(SensorsBody, FullstateLayout) {
  World w = basic_world();
  w.time = 42;
  w.mode = PlayMode::PlayOn;
  w.teams[0].score = 1;
  w.teams[1].score = 2;
  w.ball.pos = {1.5, -2.25};
  w.ball.vel = {0.1, 0};
  Player& a = put(w, 0, {-50, 0}, 0.0, 10.0);
  a.goalie = true;
  a.state |= state::kKick;
  Player& b = put(w, 13, {3, 4}, 180.0, -90.0);
  b.type = 5;
  b.yellow_cards = 1;
  b.stamina = 7000.5;
  b.effort = 0.9;
  b.recovery = 0.95;
  b.capacity = 120000;
  const std::string s = fullstate_message(w, 13);
  EXPECT_EQ(s,
            "(fullstate 42 (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) "
            "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 2 1) ((b) 1.5 -2.25 0.1 0) "
            "((p l 1 g 0) -50 0 0 0 0 10 (focus_point 0 0) (stamina 8000 1 1 130600) k) "
            "((p r 3 5) 3 4 0 0 180 -90 (focus_point 0 0) (stamina 7000.5 0.9 0.95 120000) y))");
  w.mode = PlayMode::FreeKick_l;
  w.ball_catcher = 0;
  EXPECT_NE(fullstate_message(w, 13).find("(pmode goalie_catch_ball_l)"), std::string::npos);
}

TEST(SensorsBody, NumberPrinting) {
  EXPECT_EQ(fmt_num(-0.0), "-0");
  EXPECT_EQ(fmt_num(0.00001), "1e-05");
  EXPECT_EQ(fmt_num(125.0959), "125.096");
  EXPECT_EQ(fmt_num(130600), "130600");
  EXPECT_EQ(quantize(2.5, 1.0), 2.0);  // half-even
  EXPECT_EQ(quantize(3.5, 1.0), 4.0);
  EXPECT_EQ(quantize(7.0, 0.0), 7.0);  // q < 1e-10: unchanged
  EXPECT_TRUE(std::signbit(quantize(-0.02, 0.1)));
}

}  // namespace
}  // namespace gliders::sim
