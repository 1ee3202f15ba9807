// PlayerAgent / CoachAgent timing and protocol, CommandSet, say protocol, game modes.
#include <gtest/gtest.h>

#include <random>

#include "gliders/agent/brain.h"
#include "gliders/agent/coach_agent.h"
#include "gliders/agent/player_agent.h"
#include "gliders/core/player_type.h"
#include "transcript.h"

using namespace gliders;
using namespace gliders::agent;
using namespace gliders::agent::fixtures;

namespace {
class CountingBrain : public Brain {
 public:
  explicit CountingBrain(int* n) : n_(n) {}
  void think(const WorldModel& w, CommandSet& out) override {
    ++*n_;
    out.turn(10);
    out.turn_neck(w.self().neck > 0 ? -5 : 5);
  }

 private:
  int* n_;
};

std::string sense(int t, const char* view = "normal") {
  return "(sense_body " + std::to_string(t) + " (view_mode high " + view +
         ") (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) (say 0) "
         "(turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) "
         "(expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
         "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))";
}
}  // namespace

TEST(PlayerAgentTest, AnswersEveryThinkOfTheRecordedGameWithDone) {
  int n = 0;
  PlayerConfig cfg;
  cfg.team = "HELIOS_A";
  PlayerAgent a(cfg, std::make_unique<CountingBrain>(&n));
  EXPECT_EQ(a.init_message(), "(init HELIOS_A (version 19))");
  int thinks = 0;
  for (const auto& d : read_transcript(fixture("transcripts/player07.txt.gz"))) {
    if (!d.s2c) continue;
    if (a.finished()) break;  // after time_over
    std::vector<std::string> out;
    a.on_datagram(d.text, out);
    if (d.text == "(think)") {
      ++thinks;
      ASSERT_EQ(out.size(), 1u);
      EXPECT_TRUE(out[0].ends_with("(done)")) << out[0];
      EXPECT_TRUE(out[0].starts_with("(turn 10)")) << out[0];
    }
  }
  EXPECT_GT(thinks, 500);
  EXPECT_EQ(n, thinks);  // one decision per think, none before it in synch mode
  EXPECT_TRUE(a.synch_mode());
  EXPECT_EQ(a.world().self().unum, 7);
  EXPECT_EQ(a.stats().parse_failures, 0);
  EXPECT_EQ(a.stats().errors, 0);
  EXPECT_TRUE(a.finished());  // time_over at cycle 500
}

TEST(PlayerAgentTest, RealTimeDecidesAfterSeeOrWhenNoSeeIsDueOrAtTheDeadline) {
  int n = 0;
  PlayerConfig cfg;
  cfg.team = "T";
  cfg.goalie = true;
  cfg.rt_deadline_ms = 40;
  PlayerAgent a(cfg, std::make_unique<CountingBrain>(&n));
  EXPECT_EQ(a.init_message(), "(init T (version 19) (goalie))");
  std::vector<std::string> out;
  a.on_datagram("(init l 1 before_kick_off)", out);
  ASSERT_EQ(out.size(), 1u);  // clang setup
  out.clear();
  // cycle 1: sense_body, then see -> one decision at the see
  a.on_tick(100, out);
  a.on_datagram(sense(1), out);
  EXPECT_EQ(n, 0);
  a.on_datagram("(see 1 ((f c) 10 0) ((l r) 40 10))", out);
  EXPECT_EQ(n, 1);
  // the commands, then their once-per-cycle part again (rt_repeat, against a lost datagram)
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].ends_with("(done)"));
  EXPECT_TRUE(out[0].starts_with(out[1])) << out[0] << " / " << out[1];
  EXPECT_EQ(out[1].find("(say"), std::string::npos) << out[1];
  // cycle 2: normal view sees every 2nd cycle -> decide right at the sense_body
  out.clear();
  a.on_tick(200, out);
  a.on_datagram(sense(2), out);
  EXPECT_EQ(n, 2);
  // cycle 3: a see is due but does not come: the tick deadline decides
  out.clear();
  a.on_tick(300, out);
  a.on_datagram(sense(3), out);
  EXPECT_EQ(n, 2);
  a.on_tick(320, out);
  EXPECT_EQ(n, 2);
  a.on_tick(341, out);
  EXPECT_EQ(n, 3);
  a.on_tick(400, out);
  EXPECT_EQ(n, 3);  // once per cycle
  a.on_datagram("(see 3 ((f c) 10 0) ((l r) 40 10))", out);
  EXPECT_EQ(n, 3);
  a.on_datagram("(hear 3 referee time_over)", out);
  EXPECT_TRUE(a.finished());
  EXPECT_EQ(out.back(), "(bye)");
}

TEST(PlayerAgentTest, RefusedInitFinishes) {
  int n = 0;
  PlayerAgent a(PlayerConfig{}, std::make_unique<CountingBrain>(&n));
  std::vector<std::string> out;
  a.on_datagram("(error no_more_team_or_player_or_goalie)", out);
  EXPECT_TRUE(a.finished());
  EXPECT_EQ(a.stats().errors, 1);
}

TEST(CommandSetTest, RendersOneBodyCommandAndTheOthers) {
  CommandSet c;
  EXPECT_TRUE(c.empty());
  EXPECT_EQ(c.render(), "");
  EXPECT_TRUE(c.dash(100, 0));
  EXPECT_FALSE(c.kick(50.123456, -30));  // replaces the dash
  c.turn_neck(-0.00001);
  c.change_view(ViewWidth::Wide);
  c.pointto(10.5, 20);
  c.attentionto(true, 7);
  EXPECT_TRUE(c.say("b12AZ"));
  EXPECT_FALSE(c.say("01234567890"));  // 11 chars
  EXPECT_FALSE(c.say("a\"b"));
  EXPECT_EQ(c.render(),
            "(kick 50.1235 -30)(turn_neck 0)(change_view wide)(pointto 10.5 20)(attentionto our 7)(say \"b12AZ\")");
  CommandSet m;
  m.move({-10, 5.25});
  m.tackle(30, true);
  EXPECT_EQ(m.render(), "(tackle 30 on)");
  CommandSet d;
  d.dash(-40, 90);
  d.pointto_off();
  d.attentionto_off();
  d.change_focus(2, -5);
  EXPECT_EQ(d.render(), "(dash -40 90)(change_focus 2 -5)(pointto off)(attentionto off)");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1e-7), "0");
  EXPECT_EQ(format_number(-12.5), "-12.5");
}

TEST(SayProtocolTest, RoundTripWithinTheResolution) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-57.5, 57.5), y(-39, 39), v(-3, 3);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p{x(rng), y(rng)}, vel{v(rng), v(rng)};
    const std::string b = say::encode_ball(p, vel);
    ASSERT_EQ(b.size(), 8u);
    CommandSet c;
    ASSERT_TRUE(c.say(b)) << b;
    auto d = say::decode(b);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].kind, say::Decoded::Kind::Ball);
    EXPECT_LE(d[0].pos.dist(p), say::kBallPosResolution);
    EXPECT_LE(d[0].vel.dist(vel), say::kVelResolution);
    const int unum = 1 + i % 11;
    const std::string two = say::encode_self(p) + say::encode_player(i % 2 == 0, unum, vel * 10.0);
    ASSERT_LE(two.size(), 11u);
    auto e = say::decode(two);
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0].kind, say::Decoded::Kind::Self);
    EXPECT_LE(e[0].pos.dist(p), say::kPlayerPosResolution);
    EXPECT_EQ(e[1].unum, unum);
    EXPECT_EQ(e[1].teammate, i % 2 == 0);
  }
  EXPECT_TRUE(say::decode("PajQs9").empty());     // someone else's protocol
  EXPECT_TRUE(say::decode("b12").empty());
  EXPECT_TRUE(say::decode("t0AAAA").empty());     // unum 0
}

TEST(GameModeTest, KickerFollowsTheSuffixMeaning) {
  EXPECT_EQ(parse_game_mode("kick_off_l", Side::Left).kicker(), Team::Ours);
  EXPECT_EQ(parse_game_mode("kick_off_l", Side::Right).kicker(), Team::Theirs);
  EXPECT_EQ(parse_game_mode("foul_charge_l", Side::Left).kicker(), Team::Theirs);
  EXPECT_EQ(parse_game_mode("offside_r", Side::Left).kicker(), Team::Ours);
  EXPECT_EQ(parse_game_mode("goal_kick_r", Side::Right).type, PlayModeType::GoalKick);
  EXPECT_EQ(parse_game_mode("goal_l_2", Side::Left).type, PlayModeType::AfterGoal);
  EXPECT_EQ(parse_game_mode("goal_l_2", Side::Left).kicker(), Team::Theirs);
  EXPECT_EQ(parse_game_mode("play_on", Side::Left).kicker(), Team::Neutral);
  EXPECT_EQ(parse_game_mode("yellow_card_l_5", Side::Left).type, PlayModeType::Other);
  EXPECT_TRUE(parse_game_mode("penalty_setup_r", Side::Left).is_penalty());
  WorldModel wm;
  wm.set_identity(Side::Right, 3, false, "x");
  wm.set_play_mode("goal_r_1");
  EXPECT_EQ(wm.our_score(), 1);
  wm.set_play_mode("yellow_card_r_3");  // not a mode: ignored
  EXPECT_EQ(wm.game_mode().type, PlayModeType::AfterGoal);
}

TEST(CoachTest, TypeChoiceRespectsPtMaxAndPutsFastTypesForward) {
  const ServerParams sp = ServerParams::defaults();
  PlayerParams pp = PlayerParams::defaults();
  for (std::uint32_t seed : {1u, 42u, 1003u}) {
    const auto types = generate_player_types(sp, pp, seed);
    const auto chosen = choose_player_types(types, sp, pp);
    EXPECT_EQ(chosen[1], 0);
    std::vector<int> count(types.size(), 0);
    for (int u = 1; u <= 11; ++u) ++count[static_cast<std::size_t>(chosen[static_cast<std::size_t>(u)])];
    for (int c : count) EXPECT_LE(c, pp.pt_max);
    // the forwards are on average at least as fast as the defenders
    auto mean_speed = [&](std::initializer_list<int> us) {
      double sum = 0.0;
      for (int u : us) sum += types[static_cast<std::size_t>(chosen[static_cast<std::size_t>(u)])].real_speed_max(sp);
      return sum / static_cast<double>(us.size());
    };
    EXPECT_GE(mean_speed({9, 10, 11}), mean_speed({2, 3, 4, 5}));
  }
  CoachConfig cc;
  cc.team = "T";
  CoachAgent coach(cc);
  EXPECT_EQ(coach.init_message(), "(init T (version 19))");
  std::vector<std::string> out;
  coach.on_datagram("(init l ok)", out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "(eye on)");
  out.clear();
  coach.on_datagram("(think)", out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "(done)");
}

// The real server refuses a freeform say that arrives in play_on; a set piece turns into play_on
// as soon as its taker kicks, within the same receive phase. The coach speaks only when no kick
// can do that this cycle (seen on the real server: one (error cannot_say_freeform_while_playon)
// a game, after a say in a kick_in).
TEST(CoachTest, FreeformOnlyWhenNoKickCanStartPlayThisCycle) {
  GlobalState see;
  see.ball_pos = {10.0, 34.0};
  GlobalPlayer taker;
  taker.pos = {10.5, 33.6};
  GlobalPlayer far;
  far.pos = {-20.0, 0.0};
  see.players = {far};
  // Kicks are void in these modes, or (goal kick) the mode changes only in the step.
  for (const char* m : {"before_kick_off", "goal_l", "foul_charge_r", "offside_l", "back_pass_r", "free_kick_fault_l",
                        "catch_fault_r", "goal_kick_l"}) {
    EXPECT_TRUE(freeform_cannot_meet_play_on(m, see)) << m;
    see.players = {far, taker};
    EXPECT_TRUE(freeform_cannot_meet_play_on(m, see)) << m;
    see.players = {far};
  }
  // A set piece: safe while nobody is within reach of the ball, not once the taker is there.
  for (const char* m : {"kick_in_l", "corner_kick_r", "free_kick_l", "indirect_free_kick_r", "kick_off_l"}) {
    see.players = {far};
    EXPECT_TRUE(freeform_cannot_meet_play_on(m, see)) << m;
    see.players = {far, taker};
    EXPECT_FALSE(freeform_cannot_meet_play_on(m, see)) << m;
  }
  // Play on, drop ball (it becomes play_on at once), and anything unknown: never.
  see.players = {far};
  for (const char* m : {"play_on", "drop_ball", "", "something_new"}) EXPECT_FALSE(freeform_cannot_meet_play_on(m, see)) << m;
}
