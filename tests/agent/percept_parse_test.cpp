#include <gtest/gtest.h>

#include <map>

#include "gliders/agent/percept.h"
#include "transcript.h"

using namespace gliders;
using namespace gliders::agent;
using gliders::agent::fixtures::fixture;
using gliders::agent::fixtures::read_transcript;

TEST(PerceptParse, EveryServerMessageOfTheTranscriptsParses) {
  const ServerParams sp = ServerParams::defaults();
  std::size_t total = 0;
  std::map<PerceptKind, int> kinds;
  for (const auto& name : fixtures::transcript_names()) {
    auto lines = read_transcript(fixture("transcripts/" + name));
    ASSERT_GT(lines.size(), 3000u) << name;
    for (const auto& d : lines) {
      if (!d.s2c) continue;
      ++total;
      auto p = parse_percept(d.text, sp);
      ASSERT_TRUE(p.has_value()) << name << ": " << p.error().to_string() << "\n" << d.text.substr(0, 300);
      ++kinds[p->kind];
    }
  }
  EXPECT_GT(total, 35000u);  // 35141 S2C datagrams in the 12 transcripts
  for (PerceptKind k : {PerceptKind::Init, PerceptKind::ServerParam, PerceptKind::PlayerParam,
                        PerceptKind::PlayerType, PerceptKind::SenseBody, PerceptKind::See,
                        PerceptKind::SeeGlobal, PerceptKind::Hear, PerceptKind::ChangePlayerType,
                        PerceptKind::Think, PerceptKind::Ok, PerceptKind::Clang})
    EXPECT_GT(kinds[k], 0) << static_cast<int>(k);
}

TEST(PerceptParse, SenseBodyFields) {
  auto sb = parse_sense_body(
      "(sense_body 42 (view_mode high wide) (stamina 7012.5 0.98 129000) (speed 0.43 -17) "
      "(head_angle 35) (kick 3) (dash 20) (turn 7) (say 2) (turn_neck 9) (catch 1) (move 4) "
      "(change_view 5) (change_focus 6) (arm (movable 2) (expires 14) (target 10.3 -20) (count 8)) "
      "(focus (target r 7) (count 11)) (tackle (expires 9) (count 12)) "
      "(collision (ball) (post)) (foul (charged 3) (card yellow)) (focus_point 4.5 -12.25))");
  ASSERT_TRUE(sb.has_value()) << sb.error().to_string();
  EXPECT_EQ(sb->time, 42);
  EXPECT_EQ(sb->view_width, ViewWidth::Wide);
  EXPECT_DOUBLE_EQ(sb->stamina, 7012.5);
  EXPECT_DOUBLE_EQ(sb->effort, 0.98);
  EXPECT_DOUBLE_EQ(sb->capacity, 129000);
  EXPECT_DOUBLE_EQ(sb->speed, 0.43);
  EXPECT_DOUBLE_EQ(sb->speed_dir, -17);
  EXPECT_DOUBLE_EQ(sb->head_angle, 35);
  EXPECT_EQ(sb->kick, 3);
  EXPECT_EQ(sb->dash, 20);
  EXPECT_EQ(sb->turn, 7);
  EXPECT_EQ(sb->say, 2);
  EXPECT_EQ(sb->turn_neck, 9);
  EXPECT_EQ(sb->catch_, 1);
  EXPECT_EQ(sb->move, 4);
  EXPECT_EQ(sb->change_view, 5);
  EXPECT_EQ(sb->change_focus, 6);
  EXPECT_EQ(sb->arm_movable, 2);
  EXPECT_EQ(sb->arm_expires, 14);
  EXPECT_DOUBLE_EQ(sb->arm_target_dist, 10.3);
  EXPECT_EQ(sb->arm_count, 8);
  ASSERT_TRUE(sb->focus_side.has_value());
  EXPECT_EQ(*sb->focus_side, Side::Right);
  EXPECT_EQ(sb->focus_unum, 7);
  EXPECT_EQ(sb->focus_count, 11);
  EXPECT_EQ(sb->tackle_expires, 9);
  EXPECT_EQ(sb->tackle_count, 12);
  EXPECT_TRUE(sb->collision_ball);
  EXPECT_FALSE(sb->collision_player);
  EXPECT_TRUE(sb->collision_post);
  EXPECT_EQ(sb->foul_charged, 3);
  EXPECT_EQ(sb->card, Card::Yellow);
  EXPECT_DOUBLE_EQ(sb->focus_point_dir, -12.25);
}

TEST(PerceptParse, SeeObjectsFromTheTranscript) {
  // First full see of player 5 (recorded), with the ball added at the end of the day's messages.
  auto see = parse_see(
      "(see 0 ((f c) 40 68) ((f c t) 15.3 11 0 0) ((F) 2.1 170) ((b) 40.4 68 -0.8 1.2) "
      "((p \"HELIOS_A\" 4) 3 0 0 0 0 0) ((p \"HELIOS_B\" 1 goalie) 12.2 -5 0.5 -0.3 45 60 -10 k) "
      "((p \"HELIOS_B\") 44.7 -20) ((p) 60 3) ((P) 3 180) ((l t) 10.5 -38))");
  ASSERT_TRUE(see.has_value()) << see.error().to_string();
  EXPECT_EQ(see->time, 0);
  ASSERT_EQ(see->landmarks.size(), 3u);
  EXPECT_EQ(see->landmarks[0].name, "f c");
  EXPECT_FALSE(see->landmarks[0].dist_chg.has_value());
  EXPECT_EQ(see->landmarks[1].name, "f c t");
  EXPECT_DOUBLE_EQ(see->landmarks[1].dist, 15.3);
  EXPECT_DOUBLE_EQ(see->landmarks[1].dir, 11);
  EXPECT_TRUE(see->landmarks[1].dist_chg.has_value());
  EXPECT_TRUE(see->landmarks[2].close_only);
  ASSERT_TRUE(see->ball.has_value());
  EXPECT_DOUBLE_EQ(see->ball->dist, 40.4);
  EXPECT_DOUBLE_EQ(*see->ball->dir_chg, 1.2);
  ASSERT_EQ(see->players.size(), 5u);
  EXPECT_EQ(see->players[0].team, "HELIOS_A");
  EXPECT_EQ(see->players[0].unum, 4);
  const auto& g = see->players[1];
  EXPECT_TRUE(g.goalie);
  EXPECT_EQ(g.unum, 1);
  EXPECT_DOUBLE_EQ(*g.body_dir, 45);
  EXPECT_DOUBLE_EQ(*g.head_dir, 60);
  EXPECT_DOUBLE_EQ(*g.pointto_dir, -10);
  EXPECT_TRUE(g.kicking);
  EXPECT_EQ(see->players[2].unum, 0);
  EXPECT_EQ(see->players[2].team, "HELIOS_B");
  EXPECT_TRUE(see->players[3].team.empty());
  EXPECT_TRUE(see->players[4].close_only);
  ASSERT_EQ(see->lines.size(), 1u);
  EXPECT_EQ(see->lines[0].id, LineId::Top);
  EXPECT_DOUBLE_EQ(see->lines[0].dir, -38);
}

TEST(PerceptParse, HearForms) {
  auto a = parse_hear("(hear 3 -104 our 3 \"RBWadbfvdW\")");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->sender, HearSender::Teammate);
  EXPECT_EQ(a->unum, 3);
  EXPECT_DOUBLE_EQ(*a->dir, -104);
  EXPECT_EQ(a->message, "RBWadbfvdW");
  auto s = parse_hear("(hear 5 self \"PowPs8\")");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->sender, HearSender::Self);
  EXPECT_EQ(s->message, "PowPs8");
  auto r = parse_hear("(hear 66 referee foul_charge_l)");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->sender, HearSender::Referee);
  EXPECT_EQ(r->message, "foul_charge_l");
  auto c = parse_hear("(hear 66 online_coach_left (freeform \"(pt ---------F-)\"))");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->sender, HearSender::OnlineCoach);
  EXPECT_EQ(c->coach_side, Side::Left);
  EXPECT_EQ(c->message, "(freeform \"(pt ---------F-)\")");
  auto o = parse_hear("(hear 7 12 opp \"xyz\")");
  ASSERT_TRUE(o);
  EXPECT_EQ(o->sender, HearSender::Opponent);
  EXPECT_EQ(o->message, "xyz");
  auto partial = parse_hear("(hear 7 our 4)");
  ASSERT_TRUE(partial);
  EXPECT_TRUE(partial->partial);
  EXPECT_EQ(partial->unum, 4);
  auto coach = parse_hear("(hear 0 (p \"HELIOS_B\" 1 goalie) \"PajQs9\")");
  ASSERT_TRUE(coach);
  EXPECT_EQ(coach->sender, HearSender::Player);
  EXPECT_EQ(coach->team, "HELIOS_B");
  EXPECT_TRUE(coach->goalie);
  EXPECT_EQ(coach->message, "PajQs9");
  EXPECT_FALSE(parse_hear("(hear x y)").has_value());
}

TEST(PerceptParse, InitChangeTypeAndGlobal) {
  auto i = parse_init("(init r 7 before_kick_off)");
  ASSERT_TRUE(i);
  EXPECT_EQ(i->side, Side::Right);
  EXPECT_EQ(i->unum, 7);
  EXPECT_EQ(i->play_mode, "before_kick_off");
  auto ic = parse_init("(init l ok)");
  ASSERT_TRUE(ic);
  EXPECT_TRUE(ic->coach);
  auto c1 = parse_change_player_type("(change_player_type 11 7)");
  ASSERT_TRUE(c1);
  EXPECT_EQ(c1->unum, 11);
  EXPECT_EQ(c1->type.value_or(-1), 7);
  auto c2 = parse_change_player_type("(change_player_type 4)");
  ASSERT_TRUE(c2);
  EXPECT_FALSE(c2->type.has_value());
  auto g = parse_see_global(
      "(see_global 12 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 1.5 -2 0.3 0.1) "
      "((p \"HELIOS_A\" 1 goalie) -49 0 0 0 47 0) ((p \"HELIOS_B\" 9) 10 -3.5 0.2 0 -170 30 t y))");
  ASSERT_TRUE(g) << g.error().to_string();
  EXPECT_EQ(g->time, 12);
  EXPECT_DOUBLE_EQ(g->ball_pos.x, 1.5);
  EXPECT_DOUBLE_EQ(g->ball_vel.y, 0.1);
  ASSERT_EQ(g->players.size(), 2u);
  EXPECT_TRUE(g->players[0].goalie);
  EXPECT_DOUBLE_EQ(g->players[0].body, 47);
  EXPECT_EQ(g->players[1].team, "HELIOS_B");
  EXPECT_TRUE(g->players[1].tackling);
  EXPECT_EQ(g->players[1].card, Card::Yellow);
  auto fs = parse_fullstate(
      "(fullstate 5 (pmode play_on) (vmode high normal) (count 0 1 2 3 4 5 6 7 8) "
      "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 1 0) ((b) 0 0 0 0) "
      "((p l 1 g 3) -50 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) "
      "((p r 2 5) 10 5 0.1 0 180 -30 (focus_point 0 0) (stamina 7000 0.9 1 120000) k))");
  ASSERT_TRUE(fs) << fs.error().to_string();
  EXPECT_EQ(fs->play_mode, "play_on");
  EXPECT_EQ(fs->score_our, 1);
  ASSERT_EQ(fs->players.size(), 2u);
  EXPECT_TRUE(fs->players[0].goalie);
  EXPECT_EQ(fs->players[0].type, 3);
  EXPECT_EQ(fs->players[1].side, Side::Right);
  EXPECT_EQ(fs->players[1].type, 5);
  EXPECT_DOUBLE_EQ(fs->players[1].stamina, 7000);
  EXPECT_TRUE(fs->players[1].kicking);
}

TEST(PerceptParse, BadInputIsAnErrorNotACrash) {
  const ServerParams sp = ServerParams::defaults();
  for (const char* t : {"", "(", "(see", "(see x)", "(see 1 (1 2))", "(sense_body)", "(bogus 1)",
                        "(init x)", "(hear)", "(change_player_type x)", "(see 1 ((zz) 1 2))"})
    EXPECT_FALSE(parse_percept(t, sp).has_value()) << t;
}
