// The player and the coach under network faults (real time): a missing sense_body, a see
// before its sense_body, commands that the counters show were lost, a lost or refused init, a
// lost time_over, unconfirmed type changes; the UDP runner's init backoff.
#include <gtest/gtest.h>
#include <poll.h>

#include <algorithm>
#include <asio.hpp>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "gliders/agent/brain.h"
#include "gliders/agent/coach_agent.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/udp_runner.h"
#include "gliders/core/angle.h"
#include "gliders/core/player_type.h"

using namespace gliders;
using namespace gliders::agent;

namespace {
class TurnBrain : public Brain {
 public:
  explicit TurnBrain(int* n) : n_(n) {}
  void think(const WorldModel&, CommandSet& out) override {
    ++*n_;
    out.turn(20);
  }

 private:
  int* n_;
};

std::string sense(int t, int turns = 0, int kicks = 0, double speed = 0) {
  return "(sense_body " + std::to_string(t) + " (view_mode high normal) (stamina 8000 1 130600) (speed " +
         std::to_string(speed) + " 0) (head_angle 0) (kick " + std::to_string(kicks) +
         ") (dash 0) (turn " + std::to_string(turns) +
         ") (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) "
         "(expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
         "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))";
}

/// A connected real-time player in play_on at cycle 1 (sense_body at 1000 ms, decided).
struct Playing {
  int thinks = 0;
  PlayerAgent agent;
  std::vector<std::string> out;
  explicit Playing(PlayerConfig cfg = {}) : agent(with_defaults(cfg), std::make_unique<TurnBrain>(&thinks)) {
    agent.on_datagram("(init l 5 play_on)", out);
    agent.on_tick(1000, out);
    agent.on_datagram(sense(1), out);
    agent.on_tick(1041, out);  // no see came: the deadline decides
  }
  static PlayerConfig with_defaults(PlayerConfig c) {
    c.default_say = false;
    return c;
  }
};
}  // namespace

TEST(PlayerFaults, PredictsTheNextCycleWhenItsSenseBodyIsMissingAndActs) {
  Playing p;
  ASSERT_EQ(p.thinks, 1);
  p.out.clear();
  p.agent.on_tick(1100, p.out);
  p.agent.on_tick(1140, p.out);
  EXPECT_EQ(p.thinks, 1);  // not late yet
  p.agent.on_tick(1146, p.out);
  EXPECT_EQ(p.thinks, 2);  // cycle 2 from the prediction
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_TRUE(p.agent.world().predicted_cycle());
  EXPECT_EQ(p.agent.faults().predicted_cycles, 1);
  ASSERT_FALSE(p.out.empty());
  EXPECT_EQ(p.out.back(), "(turn 20)");
  // The late sense_body of cycle 2 replaces the prediction; no second decision.
  p.agent.on_datagram(sense(2, 1), p.out);
  EXPECT_EQ(p.thinks, 2);
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_FALSE(p.agent.world().predicted_cycle());
  EXPECT_EQ(p.agent.faults().late_sense_body, 1);
  // A stale sense_body of an older cycle changes nothing.
  p.agent.on_datagram(sense(1), p.out);
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_EQ(p.agent.faults().late_sense_body, 2);
  // The cycle clock went on by one step: cycle 3 is predicted 100 ms later, not at once.
  p.agent.on_tick(1200, p.out);
  EXPECT_EQ(p.thinks, 2);
  p.agent.on_tick(1246, p.out);
  EXPECT_EQ(p.thinks, 3);
  EXPECT_EQ(p.agent.world().cycle(), 3);
}

TEST(PlayerFaults, StopsPredictingAfterTheLimit) {
  PlayerConfig cfg;
  cfg.rt_max_predicted = 3;
  Playing p(cfg);
  for (std::int64_t t = 1050; t < 3000; t += 10) p.agent.on_tick(t, p.out);
  EXPECT_EQ(p.agent.faults().predicted_cycles, 3);
  EXPECT_EQ(p.agent.world().cycle(), 4);
  EXPECT_EQ(p.thinks, 4);
}

TEST(PlayerFaults, ASenseBodyBehindThePredictionTakesTheCycleBack) {
  Playing p;
  p.agent.on_tick(1146, p.out);
  p.agent.on_tick(1246, p.out);
  EXPECT_EQ(p.agent.world().cycle(), 3);  // two cycles predicted: the server is slow
  p.agent.on_tick(1260, p.out);
  p.agent.on_datagram(sense(2, 1), p.out);
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_FALSE(p.agent.world().predicted_cycle());
  EXPECT_EQ(p.thinks, 3);
  p.agent.on_tick(1301, p.out);  // a see was due: the deadline decides cycle 2 again, as the server has it
  EXPECT_EQ(p.thinks, 4);
  p.agent.on_tick(1390, p.out);
  EXPECT_EQ(p.agent.world().cycle(), 2);  // the cycle clock restarted at the sense_body
  p.agent.on_tick(1406, p.out);
  EXPECT_EQ(p.agent.world().cycle(), 3);
}

TEST(PlayerFaults, ASeeWithoutItsSenseBodyStartsTheCycle) {
  Playing p;
  p.agent.on_tick(1110, p.out);
  p.agent.on_datagram("(see 2 ((f c) 10 0) ((l r) 40 10))", p.out);
  EXPECT_EQ(p.agent.world().cycle(), 1);  // it waits a little for its sense_body
  p.agent.on_tick(1125, p.out);
  EXPECT_EQ(p.agent.world().cycle(), 1);
  p.agent.on_tick(1131, p.out);
  EXPECT_EQ(p.agent.world().cycle(), 1);  // until the deadline of cycle 2 (due at 1100, + 40 ms)
  p.agent.on_tick(1141, p.out);  // its sense_body is lost: the see starts cycle 2
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_EQ(p.agent.faults().see_started, 1);
  EXPECT_EQ(p.thinks, 2);  // acted at the see
  // No prediction of cycle 3 before it is due.
  p.agent.on_tick(1146, p.out);
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_EQ(p.thinks, 2);
}

TEST(PlayerFaults, ASeeOvertakingItsSenseBodyIsTakenAfterIt) {
  Playing p;
  p.agent.on_tick(1110, p.out);
  p.agent.on_datagram("(see 2 ((f c) 10 0) ((l r) 40 10))", p.out);
  p.agent.on_tick(1120, p.out);
  p.agent.on_datagram(sense(2, 1), p.out);
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_EQ(p.agent.world().last_see_cycle(), 2);
  EXPECT_FALSE(p.agent.world().predicted_cycle());
  EXPECT_EQ(p.agent.faults().see_started, 0);
  EXPECT_EQ(p.agent.faults().late_sense_body, 0);
  EXPECT_EQ(p.thinks, 2);  // at the see, right after the sense_body
}

TEST(PlayerFaults, ASeeOfACycleThatAHearStartedWaitsForItsSenseBody) {
  Playing p;
  p.agent.on_tick(1105, p.out);
  p.agent.on_datagram("(hear 2 30 our 3 \"hello\")", p.out);  // a teammate's say, first under jitter
  EXPECT_EQ(p.agent.world().cycle(), 2);
  EXPECT_TRUE(p.agent.world().predicted_cycle());
  p.agent.on_tick(1110, p.out);
  p.agent.on_datagram("(see 2 ((f c) 10 0) ((l r) 40 10))", p.out);
  EXPECT_EQ(p.thinks, 1);  // not on a predicted self
  p.agent.on_tick(1120, p.out);
  p.agent.on_datagram(sense(2, 1), p.out);
  EXPECT_EQ(p.thinks, 2);  // at its sense_body, with the see
  EXPECT_FALSE(p.agent.world().predicted_cycle());
  EXPECT_EQ(p.agent.world().last_see_cycle(), 2);
  // Its sense_body lost: the see is taken at the cycle's deadline.
  p.agent.on_tick(1205, p.out);
  p.agent.on_datagram("(hear 3 30 our 3 \"hello\")", p.out);
  p.agent.on_datagram("(see 3 ((f c) 10 0) ((l r) 40 10))", p.out);
  p.agent.on_tick(1215, p.out);
  EXPECT_EQ(p.thinks, 2);
  for (std::int64_t t = 1220; t <= 1270; t += 5) p.agent.on_tick(t, p.out);
  EXPECT_EQ(p.thinks, 3);
  EXPECT_EQ(p.agent.world().last_see_cycle(), 3);
}

TEST(PlayerFaults, CountsTurnsThatTheServerDidNotExecuteAndDoesNotApplyThem) {
  Playing p;  // decided (turn 20) in cycle 1
  const double body = p.agent.world().self().body;
  p.agent.on_datagram(sense(2, 0), p.out);  // turn counter unchanged: the turn was lost
  EXPECT_EQ(p.agent.world().lost_commands().turn, 1);
  EXPECT_DOUBLE_EQ(p.agent.world().self().body, body);
  p.agent.on_tick(1141, p.out);  // decides (turn 20) in cycle 2
  p.agent.on_datagram(sense(3, 1), p.out);
  EXPECT_EQ(p.agent.world().lost_commands().turn, 1);  // executed
  EXPECT_NEAR(p.agent.world().self().body, body + 20.0, 1e-9);
}

namespace {
/// Dashes, turns the neck, narrows the view, shifts the focus and says something, every cycle.
class BusyBrain : public Brain {
 public:
  void think(const WorldModel&, CommandSet& out) override {
    out.dash(80, 30);
    out.turn_neck(15);
    out.change_view(ViewWidth::Narrow);
    out.change_focus(1, 5);
    out.say("hi");
  }
};
}  // namespace

// A lost datagram loses its cycle's body command: the once-per-cycle commands go again in a
// datagram of their own (the server ignores the copy when the first arrived). Not the say
// (heard twice) nor change_focus (relative); not a command sent late in its cycle (its copy
// could be executed in the next one); never in synch mode.
TEST(PlayerFaults, RepeatsTheOncePerCycleCommandsInADatagramOfTheirOwn) {
  const std::string full = "(dash 80 30)(turn_neck 15)(change_view narrow)(change_focus 1 5)(say \"hi\")";
  const std::string copy = "(dash 80 30)(turn_neck 15)(change_view narrow)";
  for (int repeat : {0, 1, 2}) {
    SCOPED_TRACE(repeat);
    PlayerConfig cfg;
    cfg.default_say = false;
    cfg.rt_repeat = repeat;
    PlayerAgent agent(cfg, std::make_unique<BusyBrain>());
    std::vector<std::string> out;
    agent.on_datagram("(init l 5 play_on)", out);
    agent.on_tick(1000, out);
    agent.on_datagram(sense(1), out);
    agent.on_tick(1010, out);
    out.clear();
    agent.on_datagram("(see 1 ((f c) 10 0) ((l r) 40 10))", out);  // decided 10 ms after the sense_body
    ASSERT_EQ(out.size(), 1u + static_cast<std::size_t>(repeat));
    EXPECT_EQ(out[0], full);
    for (int i = 1; i <= repeat; ++i) EXPECT_EQ(out[static_cast<std::size_t>(i)], copy);
    EXPECT_EQ(agent.faults().repeated, repeat);
    // Cycle 2 (no see due with a normal view): decided at its sense_body, repeated.
    agent.on_tick(1100, out);
    out.clear();
    agent.on_datagram(sense(2), out);
    EXPECT_EQ(out.size(), 1u + static_cast<std::size_t>(repeat));
    // Cycle 3 decided at its deadline (its see did not come), 41 ms after its sense_body: no copy.
    agent.on_tick(1200, out);
    agent.on_datagram(sense(3), out);
    out.clear();
    agent.on_tick(1241, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], full);
    // Nor in a predicted cycle (acted on rt_late_ms after it was due).
    out.clear();
    agent.on_tick(1346, out);
    ASSERT_TRUE(agent.world().predicted_cycle());
    EXPECT_EQ(out.size(), 1u);
    EXPECT_EQ(agent.faults().repeated, 2 * repeat);
  }
  // Synch mode: one datagram with (done).
  PlayerConfig cfg;
  cfg.default_say = false;
  PlayerAgent agent(cfg, std::make_unique<BusyBrain>());
  std::vector<std::string> out;
  agent.on_datagram("(init l 5 play_on)", out);
  agent.on_datagram(sense(1), out);
  out.clear();
  agent.on_datagram("(think)", out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], full + "(done)");
  EXPECT_EQ(agent.faults().repeated, 0);
}

TEST(PlayerFaults, ALostKickKeepsTheBallEstimate) {
  WorldModel wm;
  wm.set_identity(Side::Left, 5, false, "T");
  wm.set_play_mode("play_on");
  SenseBody sb;
  sb.time = 1;
  wm.update_sense_body(sb);
  CommandSet kick;
  kick.kick(50, 0);
  wm.update_after_commands(kick);
  sb.time = 2;
  wm.update_sense_body(sb);  // kick counter still 0
  EXPECT_EQ(wm.lost_commands().kick, 1);
  wm.update_after_commands(kick);
  sb.time = 3;
  sb.kick = 1;
  wm.update_sense_body(sb);
  EXPECT_EQ(wm.lost_commands().kick, 1);
  EXPECT_EQ(wm.lost_commands().total(), 1);
}

TEST(PlayerFaults, ARefusedInitEndsWithAClearReason) {
  int n = 0;
  PlayerAgent a(PlayerConfig{}, std::make_unique<TurnBrain>(&n));
  std::vector<std::string> out;
  a.on_datagram("(error no_more_team_or_player_or_goalie)", out);
  EXPECT_TRUE(a.finished());
  EXPECT_NE(a.failure().find("refused the init: no_more_team_or_player_or_goalie"), std::string::npos) << a.failure();
}

TEST(PlayerFaults, ALostInitReplyEndsInsteadOfPlayingBlind) {
  int n = 0;
  PlayerConfig cfg;
  cfg.init_lost_after = 10;
  PlayerAgent a(cfg, std::make_unique<TurnBrain>(&n));
  std::vector<std::string> out;
  for (int t = 0; t < 9; ++t) a.on_datagram(sense(0), out);
  EXPECT_FALSE(a.finished());
  a.on_datagram(sense(0), out);
  EXPECT_TRUE(a.finished());
  EXPECT_NE(a.failure().find("reply to our init was lost"), std::string::npos) << a.failure();
  EXPECT_EQ(n, 0);
  // The refusal of a resent init: the server has us, its reply is late. Wait for it.
  PlayerAgent b(cfg, std::make_unique<TurnBrain>(&n));
  b.on_datagram("(error only_init_allowed_on_init_port)", out);
  EXPECT_FALSE(b.finished());
  out.clear();
  b.on_datagram("(init r 7 before_kick_off)", out);
  EXPECT_TRUE(b.connected());
  EXPECT_EQ(b.world().self().unum, 7);
}

// The first see of helios-base's player 2, recorded from rcssserver 19 (fixtures/transcripts),
// standing where the server put it: (-6, -37), facing 0.
constexpr const char* kFirstSeeOfLeft2 =
    "(see 0 ((f c t) 6.7 27 0 0) ((f r t) 58.6 3) ((f r b) 91.8 51) ((f g r b) 73 37) ((g r) 69.4 32) ((f g r t) 66 27) "
    "((f p r b) 70.8 54) ((f p r c) 55.7 41) ((f p r t) 45.2 22) ((f t 0) 6.3 -18 0 0) ((f t r 10) 16.1 -7 0 0) "
    "((f t r 20) 26 -4 0 0) ((f t r 30) 36.2 -3) ((f t r 40) 46.1 -2) ((f t r 50) 56.3 -2) ((f b r 40) 89.1 59) "
    "((f b r 50) 94.6 54) ((f r 0) 73.7 30) ((f r t 10) 68.7 23) ((f r t 20) 66 15) ((f r t 30) 64.1 6) "
    "((f r b 10) 79 37) ((f r b 20) 85.6 42) ((f r b 30) 92.8 47) ((P) 3 180))";

/// " ((NAME) DIST DIR)": a flag as a see shows it, rounded as the server rounds.
std::string seen_flag(const std::string& name, double dist, double dir) {
  return fmt::format(" (({}) {} {})", name, std::round(dist * 10) / 10, std::lround(dir));
}

TEST(PlayerFaults, ReadsSideAndNumberFromWhereTheServerPutANewPlayer) {
  auto see = [](const std::string& text) {
    auto p = parse_percept(text, ServerParams{});
    EXPECT_TRUE(p && p->kind == PerceptKind::See) << text;
    return p ? p->see : See{};
  };
  const auto left2 = initial_place_from_see(see(kFirstSeeOfLeft2));
  ASSERT_TRUE(left2);
  EXPECT_EQ(left2->side, Side::Left);
  EXPECT_EQ(left2->unum, 2);
  EXPECT_NEAR(left2->pos.x, -6.0, 0.5);
  EXPECT_NEAR(left2->pos.y, -37.0, 0.5);
  // The same place seen by a right-team player: the right team's player 2 stands at (6, -37)
  // facing 180; its see of each flag is the left one's see of the flag mirrored in x.
  // Built from the flags' true places, rounded as the server rounds.
  std::string right = "(see 0";
  const std::vector<std::pair<std::string, Vec2>> flags = {
      {"f c t", {0, -34}}, {"f l t", {-52.5, -34}}, {"f t l 10", {-10, -39}}, {"f t l 20", {-20, -39}},
      {"f p l t", {-36, -20.16}}, {"f g l t", {-52.5, -7.01}}};
  for (const auto& [name, at] : flags) {
    const Vec2 rel = at - Vec2{6, -37};
    const double dir = normalize_deg(rel.th() - 180.0);
    right += seen_flag(name, rel.r(), dir);
  }
  right += ")";
  const auto right2 = initial_place_from_see(see(right));
  ASSERT_TRUE(right2) << right;
  EXPECT_EQ(right2->side, Side::Right);
  EXPECT_EQ(right2->unum, 2);
  // Recorded from rcssserver 19 (a raw client): the right team's player 1 at (3, -37) faces +x.
  const auto right1 = initial_place_from_see(see(
      "(see 0 ((f r t) 49.4 3) ((f r b) 86.5 55) ((f g r b) 66 42) ((g r) 61.6 37) ((f g r t) 58 31) "
      "((f p r c) 49.4 48) ((f p r t) 37 27) ((f t r 10) 7.3 -16 0 0) ((f t r 20) 17.1 -7 0 0) "
      "((f t r 30) 27.1 -4 0 0) ((f t r 40) 37 -3 0 0) ((f t r 50) 47 -2) ((f b r 50) 89.1 58) ((f r 0) 66 34) "
      "((f r t 10) 60.9 26) ((f r t 20) 56.8 17) ((f r t 30) 55.1 7) ((f r b 10) 72.2 41) ((f r b 20) 79 46) "
      "((f r b 30) 86.5 51))"));
  ASSERT_TRUE(right1);
  EXPECT_EQ(right1->side, Side::Right);
  EXPECT_EQ(right1->unum, 1);
  // A player that has moved (the same player a few cycles later, after its move to (-10, -5)
  // in the formation) does not fit.
  std::string moved = "(see 5";
  for (const auto& [name, at] : flags) {
    const Vec2 rel = at - Vec2{-10, -5};
    moved += seen_flag(name, rel.r(), rel.th());
  }
  moved += ")";
  EXPECT_FALSE(initial_place_from_see(see(moved)));
  EXPECT_FALSE(initial_place_from_see(see("(see 0 ((f c t) 6.7 27 0 0))")));  // too few flags
}

TEST(PlayerFaults, ALostInitReplyIsRecoveredFromTheFirstSee) {
  int n = 0;
  PlayerAgent a(PlayerConfig{}, std::make_unique<TurnBrain>(&n));
  std::vector<std::string> out;
  a.on_datagram(sense(0), out);
  EXPECT_FALSE(a.connected());
  a.on_datagram(kFirstSeeOfLeft2, out);
  ASSERT_TRUE(a.connected());
  EXPECT_TRUE(a.init_reply_lost());
  EXPECT_EQ(a.world().our_side(), Side::Left);
  EXPECT_EQ(a.world().self().unum, 2);
  EXPECT_NE(std::find(out.begin(), out.end(), "(clang (ver 7 8))"), out.end());
  // A late reply is the truth.
  a.on_datagram("(init l 3 before_kick_off)", out);
  EXPECT_EQ(a.world().self().unum, 3);
  EXPECT_EQ(a.faults().init_place_wrong, 1);
  EXPECT_FALSE(a.finished());
}

TEST(PlayerFaults, EndsAfterTheRegulationTimeWhenTheServerFallsSilent) {
  Playing p;
  const int end = p.agent.world().sp().half_time_cycles() * p.agent.world().sp().nr_normal_halfs;
  p.agent.on_tick(2000, p.out);
  p.agent.on_datagram(sense(end - 4), p.out);
  p.agent.on_tick(3500, p.out);  // silent, but the game is not over: go on (predicting)
  EXPECT_FALSE(p.agent.finished());
  p.agent.on_tick(4000, p.out);
  p.agent.on_datagram(sense(end), p.out);
  p.agent.on_tick(4900, p.out);
  EXPECT_FALSE(p.agent.finished());
  p.agent.on_tick(5001, p.out);
  EXPECT_TRUE(p.agent.finished());
  EXPECT_TRUE(p.agent.ended_without_time_over());
  EXPECT_EQ(p.out.back(), "(bye)");
}

TEST(PlayerFaults, InfersAPlayOnWhoseRefereeMessageWasLost) {
  Playing p;  // play_on
  p.agent.on_datagram("(hear 1 referee kick_in_l)", p.out);
  EXPECT_EQ(p.agent.world().game_mode().type, PlayModeType::KickIn);
  p.agent.on_datagram(sense(2), p.out);
  // The ball seen moving fast (distance change -1.5 m/cycle, straight at us): kicked, so play_on.
  p.agent.on_datagram("(see 2 ((f c) 10 0) ((l r) 40 10) ((b) 8 0 -1.5 0))", p.out);
  EXPECT_EQ(p.agent.world().game_mode().type, PlayModeType::PlayOn);
  EXPECT_EQ(p.agent.world().inferred_modes(), 1);
}

TEST(PlayerFaults, InfersTheRestartOfAStoppageWhoseClockRunsAgain) {
  Playing p;
  p.agent.on_datagram("(hear 1 referee goal_r_1)", p.out);
  p.agent.on_datagram(sense(1), p.out);  // the clock stands
  EXPECT_EQ(p.agent.world().game_mode().type, PlayModeType::AfterGoal);
  p.agent.on_datagram(sense(2), p.out);  // it runs: the kick-off came (we are left: ours)
  EXPECT_EQ(p.agent.world().game_mode().type, PlayModeType::KickOff);
  EXPECT_TRUE(p.agent.world().game_mode().our_set_play());
  EXPECT_EQ(p.agent.world().inferred_modes(), 1);
}

TEST(PlayerFaults, ASecondHalfKickOffWaitsWhileTheClockStands) {
  Playing p;
  p.agent.on_datagram("(hear 300 referee before_kick_off)", p.out);  // before the sense_body of 300
  p.agent.on_datagram(sense(300), p.out);
  p.agent.on_datagram(sense(300), p.out);
  EXPECT_EQ(p.agent.world().game_mode().type, PlayModeType::BeforeKickOff);
  p.agent.on_datagram(sense(301), p.out);  // its kick_off_r was lost
  EXPECT_EQ(p.agent.world().game_mode().type, PlayModeType::PlayOn);
}

TEST(PlayerFaults, EndsWhenTheClockStandsAfterTheRegulationTime) {
  Playing p;
  const int end = p.agent.world().sp().half_time_cycles() * p.agent.world().sp().nr_normal_halfs;
  for (int i = 0; i < 10; ++i) p.agent.on_datagram(sense(end), p.out);  // time_over lost
  EXPECT_FALSE(p.agent.finished());
  p.agent.on_datagram(sense(end), p.out);
  EXPECT_TRUE(p.agent.finished());
  EXPECT_TRUE(p.agent.ended_without_time_over());
  // Sense_bodys lost at the end: the gaps would predict cycles past the end (the model's clock
  // running on), but the standing clock of the sense_bodys that come still ends the game.
  Playing r;
  std::int64_t t = 1100;
  for (int i = 0; i < 11 && !r.agent.finished(); ++i, t += 250) {
    for (std::int64_t k = t; k < t + 250; k += 10) r.agent.on_tick(k, r.out);  // 250 ms: one lost
    r.agent.on_datagram(sense(end), r.out);
  }
  EXPECT_TRUE(r.agent.finished());
  EXPECT_TRUE(r.agent.ended_without_time_over());
  // Before an extra time the referee says before_kick_off: the clock stands, the game goes on.
  Playing q;
  q.agent.on_datagram("(hear " + std::to_string(end) + " referee before_kick_off)", q.out);
  for (int i = 0; i < 30; ++i) q.agent.on_datagram(sense(end), q.out);
  EXPECT_FALSE(q.agent.finished());
}

TEST(CoachFaults, CountsMissedSeeGlobalsAndEndsAfterASilentEnd) {
  CoachConfig cfg;
  cfg.assign_types = false;
  CoachAgent c(cfg);
  std::vector<std::string> out;
  c.on_tick(0, out);
  c.on_datagram("(init l ok)", out);
  c.on_datagram("(see_global 5 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 0 0 0 0))", out);
  c.on_datagram("(see_global 9 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 0 0 0 0))", out);
  EXPECT_EQ(c.missed_see_globals(), 3);
  EXPECT_EQ(c.last_see().time, 9);
  // A see_global overtaken on the way by a newer one is ignored, not taken back in time.
  c.on_datagram("(see_global 8 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 10 0 0 0))", out);
  EXPECT_EQ(c.last_see().time, 9);
  EXPECT_EQ(c.stale_see_globals(), 1);
  c.on_datagram("(see_global 10 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 0 0 0 0))", out);
  EXPECT_EQ(c.missed_see_globals(), 3);
  EXPECT_EQ(c.last_see().time, 10);
  c.on_tick(5000, out);
  EXPECT_FALSE(c.finished());  // silent, but long before the end
  c.on_datagram("(see_global 6000 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 0 0 0 0))", out);
  c.on_tick(5900, out);
  EXPECT_FALSE(c.finished());
  c.on_tick(6001, out);
  EXPECT_TRUE(c.finished());
  EXPECT_TRUE(c.ended_without_time_over());
}

TEST(CoachFaults, SendsAgainTheTypeChangesThatTheServerDidNotConfirm) {
  const ServerParams sp = ServerParams::defaults();
  const PlayerParams pp = PlayerParams::defaults();
  CoachConfig cfg;
  cfg.team = "T";
  cfg.confirm_wait_cycles = 3;
  CoachAgent c(cfg);
  std::vector<std::string> out;
  c.on_datagram("(init l ok)", out);
  for (const auto& t : generate_player_types(sp, pp, 7)) c.on_datagram(player_type_message(t), out);
  std::string players;
  for (int u = 1; u <= 11; ++u) players += " ((p \"T\" " + std::to_string(u) + ") -10 0 0 0 0 0)";
  const std::string see = "(see_global 0 ((b) 0 0 0 0)" + players + ")";
  out.clear();
  c.on_datagram(see, out);
  ASSERT_TRUE(c.types_assigned());
  const std::size_t sent = out.size();
  ASSERT_GT(sent, 1u);
  // The server confirms the first change only; the others are sent again after 3 see_globals.
  int unum = 0, type = 0;
  ASSERT_EQ(std::sscanf(out[0].c_str(), "(change_player_type %d %d)", &unum, &type), 2);
  c.on_datagram("(ok change_player_type " + std::to_string(unum) + " " + std::to_string(type) + ")", out);
  out.clear();
  for (int i = 0; i < 3; ++i) c.on_datagram(see, out);
  EXPECT_EQ(out.size(), sent - 1);
  EXPECT_EQ(c.type_changes_resent(), static_cast<int>(sent - 1));
  for (const auto& m : out) EXPECT_NE(m, "(change_player_type " + std::to_string(unum) + " " + std::to_string(type) + ")");
  // At most three rounds, and never after the kick-off.
  for (int i = 0; i < 30; ++i) c.on_datagram(see, out);
  EXPECT_EQ(c.type_changes_resent(), static_cast<int>(3 * (sent - 1)));
}

TEST(UdpRunnerFaults, ResendsTheInitWithBackoffThenGivesUp) {
  using asio::ip::udp;
  asio::io_context io;
  udp::socket silent(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  int n = 0;
  PlayerAgent agent(PlayerConfig{}, std::make_unique<TurnBrain>(&n));
  UdpRunnerOptions opt;
  opt.port = silent.local_endpoint().port();
  opt.init_retry_ms = 40;
  opt.init_retry_max_ms = 1000;
  opt.init_attempts = 4;
  Result<UdpRunStats> r;
  std::thread t([&] { r = run_udp(agent, opt); });
  std::vector<std::chrono::steady_clock::time_point> at;
  for (int i = 0; i < 4; ++i) {
    pollfd pf{silent.native_handle(), POLLIN, 0};
    if (::poll(&pf, 1, 3000) <= 0) break;
    std::array<char, 256> buf{};
    udp::endpoint from;
    silent.receive_from(asio::buffer(buf), from);
    at.push_back(std::chrono::steady_clock::now());
  }
  t.join();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->no_reply);
  EXPECT_EQ(r->init_attempts, 4);
  ASSERT_EQ(at.size(), 4u);
  // Waits of 40, 80, 160 ms: each gap at least 3/4 of its wait (receipt times are noisy).
  const auto ms = [](auto d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); };
  EXPECT_GE(ms(at[1] - at[0]), 30);
  EXPECT_GE(ms(at[2] - at[1]), 60);
  EXPECT_GE(ms(at[3] - at[2]), 120);
}
