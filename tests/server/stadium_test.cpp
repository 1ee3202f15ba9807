// Stadium unit tests: init replies and their order, connection errors, reconnect, bye, the
// synch-mode think barrier, auto-mode waits.
#include "gliders/server/stadium.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace gliders::server {
namespace {

StadiumOptions quiet(bool synch = true) {
  StadiumOptions o;
  o.sp.synch_mode = synch;
  o.write_logs = false;
  o.seed = 7;
  return o;
}

std::vector<std::string> texts_to(const std::vector<Datagram>& d, Endpoint ep) {
  std::vector<std::string> out;
  for (const auto& x : d)
    if (x.to == ep) out.push_back(x.text);
  return out;
}

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

/// Ticks, closing every think phase at once (nobody answers).
void run_ticks(Stadium& st, int n) {
  for (int i = 0; i < n; ++i) {
    st.tick();
    if (st.thinking()) st.end_think();
  }
}

std::vector<std::string> connect(Stadium& st, Endpoint ep, const std::string& init, ServerPort port = ServerPort::Player) {
  st.receive(ep, port, false, init);
  st.receive_phase();
  return texts_to(st.take_outgoing(), ep);
}

TEST(StadiumInit, RepliesInOrderV19) {
  Stadium st(quiet());
  auto r = connect(st, 1, "(init TeamA (version 19) (goalie))");
  ASSERT_EQ(r.size(), 1u + 1 + 1 + 18 + 1);
  EXPECT_EQ(r[0], "(init l 1 before_kick_off)");
  EXPECT_TRUE(starts(r[1], "(server_param (audio_cut_dist 50)"));
  EXPECT_TRUE(starts(r[2], "(player_param (allow_mult_default_type 0)"));
  for (int i = 0; i < 18; ++i) EXPECT_TRUE(starts(r[static_cast<std::size_t>(3 + i)], "(player_type (id " + std::to_string(i) + ")"));
  EXPECT_EQ(r.back(), "(ok synch_see)");
  EXPECT_TRUE(st.world().player(0).goalie);
  EXPECT_EQ(st.world().teams[0].name, "TeamA");
  // The second player of the team gets unum 2, a new team the right side.
  EXPECT_EQ(connect(st, 2, "(init TeamA (version 19))").at(0), "(init l 2 before_kick_off)");
  EXPECT_EQ(connect(st, 3, "(init TeamB (version 18))").at(0), "(init r 1 before_kick_off)");
  EXPECT_EQ(st.connected_players(), 3);
  // The first sense_body comes with the next sense phase (a step, then sense_body).
  run_ticks(st, 10);
  auto d = texts_to(st.take_outgoing(), 1);
  ASSERT_GE(d.size(), 2u);
  EXPECT_EQ(d[0], "(think)");  // synch_offset 60 ms comes before the step at 100 ms
  d.erase(d.begin());
  EXPECT_TRUE(starts(d[0], "(sense_body 0 (view_mode high normal)")) << d[0];
}

TEST(StadiumInit, OldProtocolHasNoSynchSeeOk) {
  Stadium st(quiet());
  auto r = connect(st, 1, "(init TeamA (version 15))");
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0], "(init l 1 before_kick_off)");
  EXPECT_EQ(std::count(r.begin(), r.end(), std::string("(ok synch_see)")), 0);
}

TEST(StadiumInit, Errors) {
  Stadium st(quiet());
  EXPECT_EQ(connect(st, 1, "(init A (version 19) (goalie))").at(0), "(init l 1 before_kick_off)");
  EXPECT_EQ(connect(st, 2, "(init A (version 19) (goalie))"),
            std::vector<std::string>{"(error no_more_player_or_goalie_or_illegal_client_version)"});
  EXPECT_EQ(connect(st, 3, "(init B (version 2))"),
            std::vector<std::string>{"(error no_more_player_or_goalie_or_illegal_client_version)"});
  EXPECT_EQ(connect(st, 4, "(init B (version 19))").at(0), "(init r 1 before_kick_off)");
  // A third team name: Stadium::initPlayer answers "(error no_more_team)".
  EXPECT_EQ(connect(st, 5, "(init C (version 19))"), std::vector<std::string>{"(error no_more_team)"});
  EXPECT_EQ(connect(st, 6, "(init ThisNameIsTooLong1 (version 19))"),
            std::vector<std::string>{"(error illegal_teamname_or_too_long_teamname)"});
  EXPECT_EQ(connect(st, 7, "(init A (versio 19))"), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(connect(st, 8, "(dash 100)"), std::vector<std::string>{"(error unknown_command)"});
  // A known client on the shared port.
  EXPECT_EQ(connect(st, 1, "(dash 100)"), std::vector<std::string>{"(error only_init_allowed_on_init_port)"});
  // Fill team A: 10 more players then one too many.
  for (Endpoint e = 10; e < 20; ++e) EXPECT_EQ(connect(st, e, "(init A (version 19))").size(), 22u);
  EXPECT_EQ(connect(st, 30, "(init A (version 19))"),
            std::vector<std::string>{"(error no_more_player_or_goalie_or_illegal_client_version)"});
  EXPECT_EQ(st.connected_players(), 12);
  // Online coach: unknown team, then a good one, then a second one.
  EXPECT_EQ(connect(st, 40, "(init Nobody (version 19))", ServerPort::OnlineCoach),
            std::vector<std::string>{"(error no_such_team)"});
  auto c = connect(st, 41, "(init A (version 19))", ServerPort::OnlineCoach);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0], "(init l ok)");
  EXPECT_EQ(connect(st, 42, "(init A (version 19))", ServerPort::OnlineCoach),
            std::vector<std::string>{"(error already_have_coach)"});
  // Trainer without coach mode.
  EXPECT_EQ(connect(st, 50, "(init (version 19))", ServerPort::Trainer),
            std::vector<std::string>{"(error connected_offline_coach_without_coach_mode)"});
}

TEST(StadiumInit, ReconnectAndBye) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init A (version 19))");
  EXPECT_EQ(connect(st, 3, "(reconnect A 5)"), std::vector<std::string>{"(error no_such_team_or_player)"});
  EXPECT_EQ(connect(st, 3, "(reconnect Z 1)"), std::vector<std::string>{"(error no_such_team_or_player)"});
  auto r = connect(st, 3, "(reconnect A 2)");
  ASSERT_GE(r.size(), 21u);
  EXPECT_EQ(r[0], "(reconnect l before_kick_off)");
  EXPECT_EQ(st.player_endpoint(1), std::optional<Endpoint>(3));
  EXPECT_FALSE(st.has_client(2));
  // bye on the own socket: the slot is disabled and the client removed.
  st.receive(3, ServerPort::Player, true, "(bye)");
  st.receive_phase();
  EXPECT_FALSE(st.has_client(3));
  EXPECT_FALSE(st.world().player(1).enabled);
  EXPECT_EQ(st.connected_players(), 1);
}

TEST(StadiumSynch, ThinkBarrier) {
  Stadium st(quiet(true));
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init B (version 19))");
  int ticks = 0;
  while (!st.thinking() && ticks < 100) {
    st.tick();
    ++ticks;
  }
  ASSERT_TRUE(st.thinking());
  EXPECT_EQ(st.now_ms() % 100, 60);  // synch_offset
  auto out = st.take_outgoing();
  EXPECT_EQ(texts_to(out, 1).back(), "(think)");
  EXPECT_EQ(texts_to(out, 2).back(), "(think)");
  EXPECT_FALSE(st.barrier_met());
  st.receive(1, ServerPort::Player, true, "(turn 10)(done)");
  st.receive_phase();
  EXPECT_FALSE(st.barrier_met());
  // While thinking, the clock does not move.
  const auto t = st.now_ms();
  st.tick();
  EXPECT_EQ(st.now_ms(), t);
  st.receive(2, ServerPort::Player, true, "(done)");
  st.receive_phase();
  EXPECT_TRUE(st.barrier_met());
  st.end_think();
  EXPECT_FALSE(st.thinking());
  EXPECT_EQ(st.missed_cycles(), 0);
  // Next think: player 2 never answers -> timeout counts a missed cycle.
  while (!st.thinking()) st.tick();
  st.receive(1, ServerPort::Player, true, "(done)");
  st.receive_phase();
  EXPECT_FALSE(st.barrier_met());
  st.end_think(true);
  EXPECT_EQ(st.missed_cycles(), 1);
}

TEST(StadiumSynch, RealTimeModeReceivesEveryTick) {
  Stadium st(quiet(false));
  st.receive(1, ServerPort::Player, false, "(init A (version 19))");
  st.tick();  // the receive action runs every recv_step = 10 ms
  auto r = texts_to(st.take_outgoing(), 1);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0], "(init l 1 before_kick_off)");
  for (int i = 0; i < 30; ++i) st.tick();
  EXPECT_FALSE(st.thinking());
}

TEST(StadiumAuto, ConnectWaitThenKickOff) {
  StadiumOptions o = quiet(true);
  o.sp.auto_mode = true;
  o.sp.connect_wait = 5;
  Stadium st(o);
  connect(st, 1, "(init A (version 19))");
  int steps = 0;
  while (st.world().mode == sim::PlayMode::BeforeKickOff && steps < 50) {
    st.tick();
    if (st.thinking()) st.end_think();
    if (st.now_ms() % 100 == 0) ++steps;
  }
  EXPECT_EQ(st.world().mode, sim::PlayMode::KickOff_l);
  EXPECT_GE(steps, 5);
  EXPECT_LE(steps, 7);
  bool heard = false;
  for (const auto& s : texts_to(st.take_outgoing(), 1)) heard |= s == "(hear 0 referee kick_off_l)";
  EXPECT_TRUE(heard);
}

TEST(StadiumAuto, KickOffWaitWhenFull) {
  StadiumOptions o = quiet(true);
  o.sp.auto_mode = true;
  o.sp.kick_off_wait = 3;
  o.sp.connect_wait = 1000;
  Stadium st(o);
  for (Endpoint e = 1; e <= 22; ++e) connect(st, e, e <= 11 ? "(init A (version 19))" : "(init B (version 19))");
  ASSERT_EQ(st.connected_players(), 22);
  int steps = 0;
  while (st.world().mode == sim::PlayMode::BeforeKickOff && steps < 50) {
    st.tick();
    if (st.thinking()) st.end_think();
    if (st.now_ms() % 100 == 0) ++steps;
  }
  EXPECT_EQ(st.world().mode, sim::PlayMode::KickOff_l);
  EXPECT_LE(steps, 5);
}

TEST(StadiumMonitor, ParamsThenShows) {
  Stadium st(quiet(true));
  auto r = connect(st, 9, "(dispinit version 3)");
  ASSERT_EQ(r.size(), 20u);
  EXPECT_TRUE(starts(r[0], "(server_param "));
  EXPECT_NE(r[0].find("(max_monitors "), std::string::npos);  // all parameters, as in the rcg
  run_ticks(st, 10);
  auto d = texts_to(st.take_outgoing(), 9);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(starts(d[0], "(show 0 (pm 1) (tm null null 0 0) ((b) 0 0 0 0) ((l 1) 0 0 ")) << d[0].substr(0, 120);
}

}  // namespace
}  // namespace gliders::server

namespace gliders::server {
namespace {

TEST(StadiumTrainer, CoachModeCommands) {
  StadiumOptions o = quiet(true);
  o.sp.coach = true;
  Stadium st(o);
  connect(st, 1, "(init A (version 19))");
  auto r = connect(st, 5, "(init (version 19))", ServerPort::Trainer);
  ASSERT_GE(r.size(), 21u);
  EXPECT_EQ(r[0], "(init ok)");
  EXPECT_EQ(connect(st, 6, "(init (version 19))", ServerPort::Trainer),
            std::vector<std::string>{"(error already_have_offline_coach)"});
  auto cmd = [&](const std::string& text) {
    st.receive(5, ServerPort::Trainer, true, text);
    st.receive_phase();
    return texts_to(st.take_outgoing(), 5);
  };
  EXPECT_EQ(cmd("(move (ball) 10 -5)"), std::vector<std::string>{"(ok move)"});
  EXPECT_DOUBLE_EQ(st.world().ball.pos.x, 10.0);
  EXPECT_DOUBLE_EQ(st.world().ball.pos.y, -5.0);
  EXPECT_EQ(cmd("(move (ball) 1 2 3 4)"), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(cmd("(move (player A 1) -20 3 90)"), std::vector<std::string>{"(ok move)"});
  EXPECT_DOUBLE_EQ(st.world().player(0).pos.x, -20.0);
  EXPECT_EQ(cmd("(change_mode play_on)"), std::vector<std::string>{"(ok change_mode)"});
  EXPECT_EQ(st.world().mode, sim::PlayMode::PlayOn);
  EXPECT_EQ(cmd("(change_mode no_such_mode)"), std::vector<std::string>{"(error illegal_mode)"});
  EXPECT_EQ(cmd("(team_names)"), std::vector<std::string>{"(ok team_names (team l A))\n"});
  EXPECT_EQ(cmd("(eye on)"), std::vector<std::string>{"(ok eye on)"});
  EXPECT_EQ(cmd("(recover)"), std::vector<std::string>{"(ok recover)\n"});
  auto look = cmd("(look)");
  ASSERT_EQ(look.size(), 1u);
  EXPECT_TRUE(starts(look[0], "(ok look "));
  EXPECT_EQ(cmd("(frobnicate)"), std::vector<std::string>{"(error unknown_command)"});
}

}  // namespace
}  // namespace gliders::server
