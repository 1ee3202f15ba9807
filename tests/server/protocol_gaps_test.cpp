// Protocol details checked against rcssserver 19's sources: (compression N) for players,
// coaches and monitors (remoteclient.cpp, player.cpp, coach.cpp, monitor.cpp), the monitor
// init versions and commands (stadium.cpp parseMonitorInit, monitor.cpp), the third team
// (Stadium::initPlayer) and the online coach's change_player_type (OnlineCoach::
// change_player_type, change_player_type_goalie, Team's type counters).
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gliders/server/compression.h"
#include "gliders/server/stadium.h"
#include "gliders/sim/referee.h"

namespace gliders::server {
namespace {

using sim::PlayMode;

StadiumOptions quiet() {
  StadiumOptions o;
  o.sp.synch_mode = true;
  o.write_logs = false;
  o.seed = 11;
  return o;
}

/// quiet() with the server's coach mode (the trainer and coach-mode monitors may kick off).
StadiumOptions coach_mode() {
  StadiumOptions o = quiet();
  o.sp.coach = true;
  return o;
}

std::vector<Datagram> to(const std::vector<Datagram>& d, Endpoint ep) {
  std::vector<Datagram> out;
  for (const auto& x : d)
    if (x.to == ep) out.push_back(x);
  return out;
}

std::vector<std::string> texts(const std::vector<Datagram>& d) {
  std::vector<std::string> out;
  for (const auto& x : d) out.push_back(x.text);
  return out;
}

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

/// A datagram from `ep` on its shared port (a new client) or its own reply socket.
std::vector<Datagram> say(Stadium& st, Endpoint ep, const std::string& text, ServerPort port = ServerPort::Player,
                          bool own = true) {
  st.receive(ep, port, own, text);
  st.receive_phase();
  return to(st.take_outgoing(), ep);
}

std::vector<std::string> connect(Stadium& st, Endpoint ep, const std::string& init, ServerPort port = ServerPort::Player) {
  return texts(say(st, ep, init, port, false));
}

std::string zipped(const std::string& text, int level = 6) { return compress_datagram(text + '\0', level); }

// ------------------------------------------------------------------ compression

TEST(Compression, DatagramFramingRoundTrips) {
  const std::string text = std::string("(sense_body 12 (view_mode high normal))") + '\0';
  for (int level : {0, 1, 6, 9}) {
    const std::string z = compress_datagram(text, level);
    ASSERT_GE(z.size(), 6u);
    EXPECT_EQ(static_cast<unsigned char>(z[0]), 0x78) << level;  // zlib header, deflate 32K window
    // Z_SYNC_FLUSH without finishing: ends in the empty stored block 00 00 ff ff.
    EXPECT_EQ(z.substr(z.size() - 4), std::string("\x00\x00\xff\xff", 4)) << level;
    auto back = decompress_datagram(z);
    ASSERT_TRUE(back) << level;
    EXPECT_EQ(*back, text);
  }
  const std::string big(20000, 'x');
  auto back = decompress_datagram(compress_datagram(big, 9));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, big);
  EXPECT_FALSE(decompress_datagram("(dash 100)"));  // plain text is not zlib data
  EXPECT_FALSE(decompress_datagram(""));
}

TEST(Compression, PlayerRepliesPlainThenCompressesBothWays) {
  Stadium st(quiet());
  ASSERT_EQ(connect(st, 1, "(init A (version 19))").at(0), "(init l 1 before_kick_off)");
  auto r = say(st, 1, "(compression 6)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(ok compression 6)");
  EXPECT_EQ(r[0].compression, -1);  // sent before the level changes
  // From now on: replies are marked for level 6, and the client's datagrams are inflated.
  r = say(st, 1, zipped("(score)"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(score 0 0 0)");
  EXPECT_EQ(r[0].compression, 6);
  EXPECT_TRUE(say(st, 1, "(score)").empty());  // plain text no longer inflates: dropped
  // A level above 9 is ignored without a reply; level 0 keeps compressing (stored blocks).
  EXPECT_TRUE(say(st, 1, zipped("(compression 10)")).empty());
  r = say(st, 1, zipped("(compression 0)"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(ok compression 0)");
  EXPECT_EQ(r[0].compression, 6);
  r = say(st, 1, zipped("(score)"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].compression, 0);
  // A negative level switches it off; its reply still goes out at the old level.
  r = say(st, 1, zipped("(compression -1)"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(ok compression -1)");
  EXPECT_EQ(r[0].compression, 0);
  r = say(st, 1, "(score)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].compression, -1);
  // In one datagram: the ok plain, the reply to the next command already compressed.
  r = say(st, 1, "(compression 4)(score)");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].compression, -1);
  EXPECT_EQ(r[1].text, "(score 0 0 0)");
  EXPECT_EQ(r[1].compression, 4);
  // Other clients never change.
  connect(st, 2, "(init A (version 19))");
  r = say(st, 2, "(score)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].compression, -1);
}

TEST(Compression, CoachesAndMonitors) {
  Stadium st(coach_mode());
  connect(st, 1, "(init A (version 19))");
  connect(st, 5, "(init A (version 19))", ServerPort::OnlineCoach);
  EXPECT_EQ(texts(say(st, 5, "(compression 10)", ServerPort::OnlineCoach)),
            std::vector<std::string>{"(error illegal_command_form)"});
  auto r = say(st, 5, "(compression 3)", ServerPort::OnlineCoach);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(ok compression 3)");
  EXPECT_EQ(r[0].compression, -1);
  r = say(st, 5, zipped("(team_names)"), ServerPort::OnlineCoach);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(ok team_names (team l A))\n");
  EXPECT_EQ(r[0].compression, 3);

  connect(st, 6, "(init (version 19))", ServerPort::Trainer);
  EXPECT_EQ(texts(say(st, 6, "(compression x)", ServerPort::Trainer)), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(texts(say(st, 6, "(compression 9)", ServerPort::Trainer)), std::vector<std::string>{"(ok compression 9)"});
  EXPECT_EQ(say(st, 6, zipped("(check_ball)"), ServerPort::Trainer).at(0).compression, 9);

  ASSERT_EQ(connect(st, 9, "(dispinit version 5)").size(), 20u);
  r = say(st, 9, "(compression 12)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(msg 0 1 \"(error illegal_command_form)\")");
  r = say(st, 9, "(compression 2)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "(msg 0 1 \"(ok compression 2)\")");
  EXPECT_EQ(r[0].compression, -1);
  st.tick();
  for (int i = 0; i < 9; ++i) {
    st.tick();
    if (st.thinking()) st.end_think();
  }
  auto shows = to(st.take_outgoing(), 9);
  ASSERT_FALSE(shows.empty());
  EXPECT_TRUE(starts(shows[0].text, "(show 0 "));
  EXPECT_EQ(shows[0].compression, 2);
}

TEST(Datagrams, MissingNulIsWarnedAboutOnTheNetwork) {
  StadiumOptions o = quiet();
  o.warn_unterminated = true;  // as the UDP runner sets it
  Stadium st(o);
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init A (version 7))");
  connect(st, 9, "(dispinit version 5)");
  EXPECT_EQ(texts(say(st, 1, std::string("(score)") + '\0')), std::vector<std::string>{"(score 0 0 0)"});
  EXPECT_EQ(texts(say(st, 1, "(score)")),
            (std::vector<std::string>{"(warning message_not_null_terminated)", "(score 0 0 0)"}));
  EXPECT_EQ(texts(say(st, 2, "(score)")), std::vector<std::string>{"(score 0 0 0)"});  // before protocol 8: no warning
  EXPECT_EQ(texts(say(st, 9, "(dispstart)")).at(0), "(msg 0 1 \"(warning message_not_null_terminated)\")");
  EXPECT_EQ(st.world().mode, PlayMode::KickOff_l);  // executed anyway
  // Fast mode (the default) hands over text without NULs and warns nobody.
  Stadium fast(quiet());
  connect(fast, 1, "(init A (version 19))");
  EXPECT_EQ(texts(say(fast, 1, "(score)")), std::vector<std::string>{"(score 0 0 0)"});
}

// ------------------------------------------------------------------ monitors

TEST(Monitor, InitVersions) {
  Stadium st(quiet());
  // Versions unknown to rcssserver get its answer to a version without a serializer.
  for (const char* init : {"(dispinit version 6)", "(dispinit version 0.5)"})
    EXPECT_EQ(connect(st, 3, init), std::vector<std::string>{"(error illegal_client_version)"}) << init;
  // -1 is JSON, over UDP too (rcssserver 19.0.0 accepts it there: "A new (json) monitor
  // connected"): the parameters come as JSON objects.
  const auto json = connect(st, 6, "(dispinit version -1)");
  ASSERT_EQ(json.size(), 20u);
  EXPECT_TRUE(starts(json[0], "{\"server_param\":{")) << json[0];
  EXPECT_TRUE(starts(json[2], "{\"player_type\":{")) << json[2];
  // Binary protocol 1 gets shows only (none before the next step); 2 first its parameter
  // records: dispinfo_t2 PARAM_MODE, PPARAM_MODE, one PT_MODE per type (binary_monitor.h).
  for (const char* init : {"(dispinit)", "(dispinit version 1)"}) EXPECT_TRUE(connect(st, 4, init).empty()) << init;
  st.receive(5, ServerPort::Player, false, "(dispinit version 2)");
  st.receive_phase();
  const auto v2 = to(st.take_outgoing(), 5);
  ASSERT_EQ(v2.size(), 20u);
  for (std::size_t i = 0; i < v2.size(); ++i) {
    EXPECT_TRUE(v2[i].binary);
    ASSERT_EQ(v2[i].text.size(), 2056u);
    EXPECT_EQ(v2[i].text[1], i == 0 ? 8 : i == 1 ? 9 : 7) << i;
  }
  // Not a monitor init at all: the player init parser answers.
  EXPECT_EQ(connect(st, 3, "(dispinit foo)"), std::vector<std::string>{"(error unknown_command)"});
  EXPECT_EQ(connect(st, 3, "(init)"), std::vector<std::string>{"(error unknown_command)"});
  Endpoint ep = 10;
  for (const char* init : {"(dispinit version 3)", "(dispinit version 4)", "(dispinit version 5.5)"}) {
    auto r = connect(st, ++ep, init);
    ASSERT_EQ(r.size(), 20u) << init;
    EXPECT_TRUE(starts(r[0], "(server_param ")) << init;
  }
  StadiumOptions o = quiet();
  o.sp.max_monitors = 1;
  Stadium one(o);
  ASSERT_EQ(connect(one, 1, "(dispinit version 4)").size(), 20u);
  EXPECT_EQ(connect(one, 2, "(dispinit version 4)"), std::vector<std::string>{"(error no_more_monitor)"});
}

struct MonitorGame {
  Stadium st{quiet()};
  MonitorGame() {
    for (Endpoint e = 1; e <= 3; ++e) connect(st, e, "(init A (version 19))");
    for (Endpoint e = 4; e <= 5; ++e) connect(st, e, "(init B (version 19))");
    connect(st, 8, "(dispinit version 5)");
    connect(st, 9, "(dispinit version 3)");
  }
  std::vector<Datagram> cmd(const std::string& text, Endpoint ep = 8) {
    st.receive(ep, ServerPort::Player, true, text);
    st.receive_phase();
    return st.take_outgoing();
  }
};

TEST(Monitor, DispPlayerPlacesWithZeroVelocity) {
  MonitorGame g;
  g.st.world_mut().player(1).vel = {1.0, 2.0};
  EXPECT_TRUE(to(g.cmd("(dispplayer 1 2 -160 80 45)"), 8).empty());
  const sim::Player& p = g.st.world().player(1);
  EXPECT_DOUBLE_EQ(p.pos.x, -10.0);
  EXPECT_DOUBLE_EQ(p.pos.y, 5.0);
  EXPECT_DOUBLE_EQ(p.body, 45.0);
  EXPECT_DOUBLE_EQ(p.vel.x, 0.0);
  EXPECT_DOUBLE_EQ(p.vel.y, 0.0);
  g.cmd("(dispplayer -1 1 320 -16 -90)");
  EXPECT_DOUBLE_EQ(g.st.world().player(sim::kTeamSize).pos.x, 20.0);
  EXPECT_DOUBLE_EQ(g.st.world().player(sim::kTeamSize).body, -90.0);
  // Bad forms answer on this monitor's board only; an unknown side or unum does nothing.
  auto d = g.cmd("(dispplayer 1 2 1.5 0 0)");
  EXPECT_EQ(texts(to(d, 8)), std::vector<std::string>{"(msg 0 1 \"(error illegal_command_form)\")"});
  EXPECT_TRUE(to(d, 9).empty());
  EXPECT_TRUE(to(g.cmd("(dispplayer 0 2 0 0 0)"), 8).empty());
  EXPECT_TRUE(to(g.cmd("(dispplayer 1 12 0 0 0)"), 8).empty());
}

TEST(Monitor, DispFoulFreeKickAndDropBall) {
  MonitorGame g;
  g.st.kick_off();
  g.st.take_outgoing();
  auto d = g.cmd("(dispfoul 160 -320 1)");  // free kick left at (10, -20)
  EXPECT_EQ(g.st.world().mode, PlayMode::FreeKick_l);
  EXPECT_DOUBLE_EQ(g.st.world().ball.pos.x, 10.0);
  EXPECT_DOUBLE_EQ(g.st.world().ball.pos.y, -20.0);
  // Stadium::callFoul's referee message names the other side: foul_r, then the mode.
  const auto heard = texts(to(d, 1));
  ASSERT_GE(heard.size(), 2u);
  EXPECT_EQ(heard[0], "(hear 0 referee foul_r)");
  EXPECT_EQ(heard[1], "(hear 0 referee free_kick_l)");
  g.cmd("(dispfoul 0 0 -1)");
  EXPECT_EQ(g.st.world().mode, PlayMode::FreeKick_r);
  g.cmd("(dispfoul 1600 16000 0)");  // drop ball, truncated to the pitch, then play_on
  EXPECT_EQ(g.st.world().mode, PlayMode::PlayOn);
  EXPECT_DOUBLE_EQ(g.st.world().ball.pos.x, 52.5);
  EXPECT_DOUBLE_EQ(g.st.world().ball.pos.y, 34.0);
  EXPECT_EQ(texts(to(g.cmd("(dispfoul 1 2)"), 8)), std::vector<std::string>{"(msg 0 1 \"(error illegal_command_form)\")"});
}

TEST(Monitor, DispCardAndDiscard) {
  MonitorGame g;
  auto d = g.cmd("(dispcard 1 2 yellow)");
  EXPECT_TRUE(g.st.world().player(1).state & sim::state::kYellowCard);
  EXPECT_EQ(texts(to(d, 1)).at(0), "(hear 0 referee yellow_card_l_2)");
  d = g.cmd("(dispcard 1 2 yellow)");  // the second yellow is a red card
  EXPECT_EQ(texts(to(d, 1)), (std::vector<std::string>{"(hear 0 referee yellow_card_l_2)", "(hear 0 referee red_card_l_2)"}));
  EXPECT_TRUE(g.st.world().player(1).red_card);
  EXPECT_FALSE(g.st.world().player(1).enabled);
  g.cmd("(dispcard -1 1 red)");
  EXPECT_TRUE(g.st.world().player(sim::kTeamSize).red_card);
  EXPECT_EQ(texts(to(g.cmd("(dispcard 1 3 blue)"), 8)), std::vector<std::string>{"(msg 0 1 \"(error illegal_command_form)\")"});
  EXPECT_FALSE(g.st.world().player(2).red_card);
  g.cmd("(dispdiscard 1 3)");
  EXPECT_FALSE(g.st.world().player(2).enabled);
  EXPECT_TRUE(g.st.world().player(2).state & sim::state::kDiscard);
  EXPECT_FALSE(g.st.player_endpoint(2));
  // dispbye and dispstart only as the whole datagram.
  EXPECT_EQ(texts(to(g.cmd("(dispstart now)"), 8)), std::vector<std::string>{"(msg 0 1 \"(error illegal_command_form)\")"});
  EXPECT_EQ(g.st.world().mode, PlayMode::BeforeKickOff);
  g.cmd("(dispstart)");
  EXPECT_EQ(g.st.world().mode, PlayMode::KickOff_l);
  g.cmd("(dispbye)", 9);
  EXPECT_FALSE(g.st.has_client(9));
}

// ------------------------------------------------------------------ teams

TEST(TeamInit, ThirdTeamAndFixedNames) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init B (version 19))");
  EXPECT_EQ(connect(st, 3, "(init C (version 19))"), std::vector<std::string>{"(error no_more_team)"});
  EXPECT_EQ(connect(st, 3, "(init $AB (version 19))"), std::vector<std::string>{"(error illegal_teamname)"});
  EXPECT_EQ(connect(st, 3, "(init A$B (version 19))"),
            std::vector<std::string>{"(error illegal_teamname_or_too_long_teamname)"});
  StadiumOptions o = quiet();
  o.sp.fixed_teamname_l = "Anon1";
  o.sp.fixed_teamname_r = "Anon2";
  Stadium fx(o);
  // The fixed names are what opponents are told; a client may not take one.
  EXPECT_EQ(connect(fx, 1, "(init Anon2 (version 19))"), std::vector<std::string>{"(error conflict_with_fixed_teamname)"});
  EXPECT_EQ(connect(fx, 1, "(init Real (version 19))").at(0), "(init l 1 before_kick_off)");
}

TEST(CoachInit, ScannedAsTheServerDoes) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init B (version 19))");
  EXPECT_EQ(connect(st, 3, "(hello A)", ServerPort::OnlineCoach), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(connect(st, 3, "(init $A)", ServerPort::OnlineCoach), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(connect(st, 3, "(init A Coa$h (version 19))", ServerPort::OnlineCoach),
            std::vector<std::string>{"(error illegal_coachname_or_too_long_coachname)"});
  // The version is checked before the team is looked up.
  EXPECT_EQ(connect(st, 3, "(init Nobody (version 4))", ServerPort::OnlineCoach),
            std::vector<std::string>{"(error illegal_client_version)"});
  EXPECT_EQ(connect(st, 3, "(init Nobody (version 19))", ServerPort::OnlineCoach), std::vector<std::string>{"(error no_such_team)"});
  EXPECT_EQ(connect(st, 3, "(init A (version 20))", ServerPort::OnlineCoach),
            std::vector<std::string>{"(error illegal_client_version)"});
  // A bare "(init B)": the coach-name scan meets ')' and fails.
  EXPECT_EQ(connect(st, 3, "(init B)", ServerPort::OnlineCoach), std::vector<std::string>{"(error illegal_command_form)"});
  // Coach names longer than 15 characters are fine (up to 127). Only an option right after
  // the name is looked at: here it is not (version ...), so the default version 5 holds.
  auto r = connect(st, 3, "(init A ACoachNameOfTwentyFive (other) (version 19))", ServerPort::OnlineCoach);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0], "(init ok)");  // protocol 5: no side in the reply
  r = connect(st, 4, "(init B (version 18))", ServerPort::OnlineCoach);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0], "(init r ok)");
  EXPECT_EQ(connect(st, 5, "(init A (version 1e300))"), std::vector<std::string>{"(error no_more_player_or_goalie_or_illegal_client_version)"});
}

// ------------------------------------------------------------------ change_player_type

struct CoachGame {
  Stadium st{quiet()};
  CoachGame() {
    for (Endpoint e = 1; e <= 4; ++e) connect(st, e, e == 1 ? "(init A (version 19) (goalie))" : "(init A (version 19))");
    for (Endpoint e = 11; e <= 14; ++e) connect(st, e, "(init B (version 19))");
    connect(st, 40, "(init A (version 19))", ServerPort::OnlineCoach);
    connect(st, 41, "(init B (version 19))", ServerPort::OnlineCoach);
  }
  std::vector<std::string> coach(const std::string& text, Endpoint ep = 40) {
    return texts(say(st, ep, text, ServerPort::OnlineCoach));
  }
  std::vector<std::string> one(const std::string& text) {
    auto r = coach(text);
    // The coach's own team notification comes first (broadcastSubstitution), then the ok.
    if (r.size() == 2 && starts(r[1], "(ok ")) return {r[1]};
    return r;
  }
};

TEST(ChangePlayerType, BeforeKickOff) {
  CoachGame g;
  // Broadcast first, then the reply (as in the fixture coach transcript).
  EXPECT_EQ(g.coach("(change_player_type 2 3)"),
            (std::vector<std::string>{"(change_player_type 2 3)", "(ok change_player_type 2 3)"}));
  EXPECT_EQ(g.st.world().player(1).type, 3);
  EXPECT_EQ(g.one("(change_player_type 3 3)"), std::vector<std::string>{"(warning max_of_that_type_on_field)"});
  EXPECT_EQ(g.one("(change_player_type 2 3)"), std::vector<std::string>{"(ok change_player_type 2 3)"});  // its own type
  // rcssserver 19 allows a heterogeneous goalie (the cannot_change_goalie check is gone).
  EXPECT_EQ(g.one("(change_player_type 1 5)"), std::vector<std::string>{"(ok change_player_type 1 5)"});
  EXPECT_EQ(g.one("(change_player_type 2 18)"), std::vector<std::string>{"(error out_of_range_player_type)"});
  EXPECT_EQ(g.one("(change_player_type 2 -1)"), std::vector<std::string>{"(error out_of_range_player_type)"});
  EXPECT_EQ(g.one("(change_player_type 9 4)"), std::vector<std::string>{"(warning no_such_player)"});
  EXPECT_EQ(g.one("(change_player_type 2)"), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(g.one("(change_player_type 2 x)"), std::vector<std::string>{"(error illegal_command_form)"});
  // The other team's coach counts its own types.
  EXPECT_EQ(g.coach("(change_player_type 2 3)", 41),
            (std::vector<std::string>{"(change_player_type 2 3)", "(ok change_player_type 2 3)"}));
  // Opponents learn the unum only.
  g.st.receive(40, ServerPort::OnlineCoach, true, "(change_player_type 3 7)");
  g.st.receive_phase();
  const auto d = g.st.take_outgoing();
  EXPECT_EQ(texts(to(d, 2)), std::vector<std::string>{"(change_player_type 3 7)"});
  EXPECT_EQ(texts(to(d, 11)), std::vector<std::string>{"(change_player_type 3)"});
  g.st.world_mut().mode = PlayMode::PlayOn;
  EXPECT_EQ(g.one("(change_player_type 4 6)"), std::vector<std::string>{"(warning cannot_sub_while_playon)"});
}

TEST(ChangePlayerType, AfterKickOffLimits) {
  CoachGame g;
  g.st.kick_off();  // types 0 (goalie), 1, 2, 3 are assigned and counted as used
  g.st.take_outgoing();
  ASSERT_EQ(g.st.world().player(1).type, 1);
  g.st.world_mut().time = 20;  // a stoppage after play: kick_off_l, time > 0
  EXPECT_EQ(g.one("(change_player_type 4 1)"), std::vector<std::string>{"(warning no_left_of_that_type)"});
  EXPECT_EQ(g.one("(change_player_type 4 9)"), std::vector<std::string>{"(ok change_player_type 4 9)"});
  EXPECT_EQ(g.one("(change_player_type 3 9)"), std::vector<std::string>{"(warning no_left_of_that_type)"});
  // Leaving a type does not give it back (ptypeUsedCount never decreases).
  EXPECT_EQ(g.one("(change_player_type 4 10)"), std::vector<std::string>{"(ok change_player_type 4 10)"});
  EXPECT_EQ(g.one("(change_player_type 2 9)"), std::vector<std::string>{"(warning no_left_of_that_type)"});
  EXPECT_EQ(g.one("(change_player_type 2 11)"), std::vector<std::string>{"(ok change_player_type 2 11)"});
  EXPECT_EQ(g.st.world().teams[0].subs_used, 3);
  EXPECT_EQ(g.one("(change_player_type 3 12)"), std::vector<std::string>{"(warning no_subs_left)"});
  // The other team still has its substitutions.
  EXPECT_EQ(texts(say(g.st, 41, "(change_player_type 2 12)", ServerPort::OnlineCoach)).back(),
            "(ok change_player_type 2 12)");
  // After normal and extra time: penalty shoot-outs.
  const auto& sp = g.st.world().sp;
  g.st.world_mut().time = sp.nr_normal_halfs * sim::referee::half_time_cycles(sp) +
                          sp.nr_extra_halfs * sim::referee::extra_half_time_cycles(sp);
  EXPECT_EQ(texts(say(g.st, 41, "(change_player_type 3 13)", ServerPort::OnlineCoach)),
            std::vector<std::string>{"(warning cannot_sub_while_penalty_shootouts)"});
}

TEST(ChangePlayerType, ToGoalie) {
  CoachGame g;
  EXPECT_EQ(g.coach("(change_player_type 2 goalie)"), std::vector<std::string>{"(error goalie_already_exists)"});
  // Team B has no goalie: v16+ players of both teams, the coaches and monitors are told.
  connect(g.st, 9, "(dispinit version 5)");
  auto r = texts(say(g.st, 41, "(change_player_type 3 goalie)", ServerPort::OnlineCoach));
  EXPECT_EQ(r, (std::vector<std::string>{"(change_player_type r 3 goalie)", "(ok change_player_type 3 goalie)"}));
  EXPECT_TRUE(g.st.world().player(sim::kTeamSize + 2).goalie);
  EXPECT_EQ(g.coach("(change_player_type 4 goalie)", 41), std::vector<std::string>{"(error goalie_already_exists)"});
  EXPECT_EQ(g.coach("(change_player_type 9 goalie)", 40), std::vector<std::string>{"(error goalie_already_exists)"});
  g.st.world_mut().mode = PlayMode::PlayOn;
  EXPECT_EQ(g.coach("(change_player_type 2 goalie)"), std::vector<std::string>{"(warning cannot_change_goalie_while_playon)"});
  g.st.world_mut().mode = PlayMode::PenaltyReady_l;
  EXPECT_EQ(g.coach("(change_player_type 2 goalie)"),
            std::vector<std::string>{"(warning cannot_change_goalie_while_penalty_taken)"});
}

TEST(ChangePlayerType, GoalieNoticeReachesPlayersAndMonitors) {
  CoachGame g;
  connect(g.st, 9, "(dispinit version 5)");
  g.st.receive(41, ServerPort::OnlineCoach, true, "(change_player_type 2 goalie)");
  g.st.receive_phase();
  const auto d = g.st.take_outgoing();
  EXPECT_EQ(texts(to(d, 1)), std::vector<std::string>{"(change_player_type r 2 goalie)"});
  EXPECT_EQ(texts(to(d, 12)), std::vector<std::string>{"(change_player_type r 2 goalie)"});
  EXPECT_EQ(texts(to(d, 40)), std::vector<std::string>{"(change_player_type r 2 goalie)"});
  EXPECT_EQ(texts(to(d, 9)), std::vector<std::string>{"(msg 0 1 \"(change_player_type r 2 goalie)\")"});
}

TEST(ChangePlayerType, TrainerBroadcastsFirstAndCountsAfterKickOff) {
  Stadium st(coach_mode());
  connect(st, 1, "(init A (version 19))");
  connect(st, 6, "(init (version 19))", ServerPort::Trainer);
  auto d = say(st, 6, "(change_player_type A 1 4)", ServerPort::Trainer);
  EXPECT_EQ(texts(d), std::vector<std::string>{"(ok change_player_type A 1 4)"});
  st.receive(6, ServerPort::Trainer, true, "(change_player_type A 1 5)");
  st.receive_phase();
  const auto all = st.take_outgoing();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].text, "(change_player_type 1 5)");  // to the player, before the trainer's ok
  EXPECT_EQ(all[1].text, "(ok change_player_type A 1 5)");
  EXPECT_EQ(texts(say(st, 6, "(change_player_type A 1 goalie)", ServerPort::Trainer)),
            std::vector<std::string>{"(error illegal_command_form)"});
}

// ------------------------------------------------------------------ coach odds and ends

std::string tile(int w, int h) {
  std::string t = "\"" + std::to_string(w) + " " + std::to_string(h) + " 2 1\" \"a c #000000\" \"b c #ffffff\"";
  for (int r = 0; r < h; ++r) t += " \"" + std::string(static_cast<std::size_t>(w), r % 2 ? 'a' : 'b') + "\"";
  return t;
}

TEST(OnlineCoach, TeamGraphic) {
  CoachGame g;
  EXPECT_EQ(g.coach("(team_graphic (3 4 " + tile(8, 8) + "))"), std::vector<std::string>{"(ok team_graphic 3 4)"});
  EXPECT_EQ(g.coach("(team_graphic (40 4 " + tile(8, 8) + "))"),
            (std::vector<std::string>{"(warning invalid_tile_location)", "(ok team_graphic 40 4)"}));
  EXPECT_EQ(g.coach("(team_graphic (1 1 " + tile(4, 8) + "))"), std::vector<std::string>{"(warning invalid_tile_size)"});
  EXPECT_EQ(g.coach("(team_graphic (1 1 \"8 8 2 1\" \"a c #000000\"))"), std::vector<std::string>{"(error invalid_xpm_data)"});
  EXPECT_EQ(g.coach("(team_graphic x)"), std::vector<std::string>{"(error illegal_command_form)"});
  g.st.kick_off();
  g.st.take_outgoing();
  EXPECT_EQ(g.coach("(team_graphic (3 4 " + tile(8, 8) + "))"), std::vector<std::string>{"(warning only_before_kick_off)"});
}

TEST(Trainer, MoveForms) {
  Stadium st(coach_mode());
  connect(st, 1, "(init A (version 19))");
  connect(st, 6, "(init (version 19))", ServerPort::Trainer);
  auto cmd = [&](const std::string& t) { return texts(say(st, 6, t, ServerPort::Trainer)); };
  // Coach::parse_move: fewer than two numbers is an object error, four a form error; an
  // unknown team still gets the ok (movePlayer just finds nobody).
  EXPECT_EQ(cmd("(move (ball) 1)"), std::vector<std::string>{"(error illegal_object_form)"});
  EXPECT_EQ(cmd("(move (ball) 1 2 3 4)"), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(cmd("(move (player Z 1) 1 2)"), std::vector<std::string>{"(ok move)"});
  EXPECT_EQ(cmd("(move (player A 12) 1 2)"), std::vector<std::string>{"(error illegal_object_form)"});
  EXPECT_EQ(cmd("(move (player A 1) 7 8 30 0.5 0)"), std::vector<std::string>{"(ok move)"});
  EXPECT_DOUBLE_EQ(st.world().player(0).pos.x, 7.0);
  EXPECT_DOUBLE_EQ(st.world().player(0).vel.x, 0.5);
}

TEST(Trainer, UnknownAddressOnTheCoachPort) {
  // Without coach mode: only the error, nothing is executed.
  Stadium off(quiet());
  connect(off, 1, "(init A (version 19))");
  EXPECT_EQ(connect(off, 6, "(start)", ServerPort::Trainer),
            std::vector<std::string>{"(error connected_offline_coach_without_coach_mode)"});
  EXPECT_EQ(off.world().mode, PlayMode::BeforeKickOff);
  // Coach mode: a command before any init kicks off and is executed without a reply.
  Stadium st(coach_mode());
  connect(st, 1, "(init A (version 19))");
  EXPECT_TRUE(connect(st, 6, "(move (ball) 5 -5)", ServerPort::Trainer).empty());
  EXPECT_EQ(st.world().mode, PlayMode::KickOff_l);
  EXPECT_DOUBLE_EQ(st.world().ball.pos.x, 5.0);
  EXPECT_EQ(connect(st, 6, "()", ServerPort::Trainer), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(connect(st, 6, "(init (version 0.5))", ServerPort::Trainer), std::vector<std::string>{"(error illegal_command_form)"});
  EXPECT_EQ(connect(st, 6, "(init)", ServerPort::Trainer).at(0), "(init ok)");
  EXPECT_EQ(connect(st, 7, "(move (ball) 1 1)", ServerPort::Trainer),
            std::vector<std::string>{"(error already_have_offline_coach)"});
}

TEST(Monitor, CoachModeCommands) {
  Stadium st(coach_mode());
  connect(st, 1, "(init A (version 19))");
  connect(st, 9, "(dispinit version 5)");
  auto cmd = [&](const std::string& t) { return texts(say(st, 9, t)); };
  EXPECT_EQ(cmd("(move (ball) 3 4)"), std::vector<std::string>{"(msg 0 1 \"(ok move)\")"});
  EXPECT_DOUBLE_EQ(st.world().ball.pos.x, 3.0);
  EXPECT_EQ(cmd("(change_mode play_on)"), std::vector<std::string>{"(msg 0 1 \"(ok change_mode)\")"});
  EXPECT_EQ(st.world().mode, PlayMode::PlayOn);
  EXPECT_EQ(cmd("(change_mode nonsense)"), std::vector<std::string>{"(msg 0 1 \"(error illegal_mode)\")"});
  EXPECT_EQ(cmd("(recover)"), std::vector<std::string>{"(msg 0 1 \"(ok recover)\")"});
  EXPECT_EQ(cmd("(check_ball)"), std::vector<std::string>{"(msg 0 1 \"(ok check_ball 0 in_field)\")"});
  EXPECT_EQ(cmd("(look)"), std::vector<std::string>{"(msg 0 1 \"(error illegal_command_form)\")"});
  // Without coach mode these are errors.
  Stadium plain(quiet());
  connect(plain, 9, "(dispinit version 5)");
  EXPECT_EQ(texts(say(plain, 9, "(move (ball) 3 4)")), std::vector<std::string>{"(msg 0 1 \"(error illegal_command_form)\")"});
}

// ------------------------------------------------------------------ against the fixtures

struct TranscriptLine {
  bool c2s = false;
  std::string text;
};

std::vector<TranscriptLine> read_transcript(const std::string& path) {
  std::vector<TranscriptLine> out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return out;
  std::string line;
  char buf[65536];
  while (gzgets(f, buf, sizeof buf)) {
    line += buf;
    if (line.empty() || line.back() != '\n') continue;
    line.pop_back();
    const auto a = line.find('\t');
    const auto b = a == std::string::npos ? a : line.find('\t', a + 1);
    if (b != std::string::npos) out.push_back({line.compare(a + 1, 3, "C2S") == 0, line.substr(b + 1)});
    line.clear();
  }
  gzclose(f);
  return out;
}

TEST(Fixtures, CoachChangePlayerTypeRepliesAsTheRealServer) {
  const auto tr = read_transcript(std::string(GLIDERS_FIXTURES) + "/transcripts/coach.txt.gz");
  ASSERT_FALSE(tr.empty()) << "fixture missing";
  std::vector<std::string> commands, expected;
  for (const auto& l : tr) {
    if (l.c2s && starts(l.text, "(change_player_type ")) commands.push_back(l.text);
    if (!l.c2s && !commands.empty() && starts(l.text, "(see_global")) break;
    if (!l.c2s && (starts(l.text, "(change_player_type ") || starts(l.text, "(ok change_player_type "))) expected.push_back(l.text);
  }
  ASSERT_EQ(commands.size(), 11u);
  ASSERT_EQ(expected.size(), 22u);
  Stadium st(quiet());
  for (Endpoint e = 1; e <= 11; ++e)
    connect(st, e, e == 1 ? "(init HELIOS_A (version 18) (goalie))" : "(init HELIOS_A (version 18))");
  for (Endpoint e = 12; e <= 22; ++e)
    connect(st, e, e == 12 ? "(init HELIOS_B (version 18) (goalie))" : "(init HELIOS_B (version 18))");
  connect(st, 40, "(init HELIOS_A (version 18))", ServerPort::OnlineCoach);
  for (const auto& c : commands) st.receive(40, ServerPort::OnlineCoach, true, c);
  st.receive_phase();
  EXPECT_EQ(texts(to(st.take_outgoing(), 40)), expected);
}

TEST(Fixtures, PlayerClangRangeReachesItsCoach) {
  // coach.txt: a player declaring (clang (ver 7 8)) after the coach connected.
  Stadium st(quiet());
  connect(st, 1, "(init HELIOS_A (version 18) (goalie))");
  connect(st, 2, "(init HELIOS_B (version 18))");
  connect(st, 40, "(init HELIOS_A (version 18))", ServerPort::OnlineCoach);
  connect(st, 41, "(init HELIOS_B (version 18))", ServerPort::OnlineCoach);
  connect(st, 9, "(init HELIOS_A (version 18))");
  st.receive(9, ServerPort::Player, true, "(ear (off opp))(clang (ver 7 8))");
  st.receive(1, ServerPort::Player, true, "(clang (ver 7 8))");
  st.receive_phase();
  const auto d = st.take_outgoing();
  EXPECT_EQ(texts(to(d, 9)), std::vector<std::string>{"(ok clang (ver 7 8))"});
  auto coach = texts(to(d, 40));
  std::sort(coach.begin(), coach.end());  // the receive order of two players is shuffled
  EXPECT_EQ(coach, (std::vector<std::string>{"(clang (ver (p \"HELIOS_A\" 1 goalie) 7 8))",
                                             "(clang (ver (p \"HELIOS_A\" 2) 7 8))"}));
  EXPECT_TRUE(to(d, 41).empty());  // only the player's own coach
}

// ------------------------------------------------------------------ online coach datagrams
// Recorded from the real rcssserver 19.0.0 (a player and the online coach of team A connected,
// each datagram sent alone, replies collected for 0.5 s): "(team_names)(eye on)" ->
// "(ok team_names (team l A))\n"; "(eye on)(team_names)" -> "(ok eye on)"; "(eye off)
// (team_names)" -> "(ok eye off)". The server runs the first command of the datagram only.
TEST(OnlineCoach, RunsOnlyTheFirstCommandOfADatagram) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19))");
  connect(st, 5, "(init A (version 19))", ServerPort::OnlineCoach);
  EXPECT_EQ(texts(say(st, 5, "(team_names)(eye on)", ServerPort::OnlineCoach)),
            std::vector<std::string>{"(ok team_names (team l A))\n"});
  EXPECT_EQ(texts(say(st, 5, "(eye on)(team_names)", ServerPort::OnlineCoach)), std::vector<std::string>{"(ok eye on)"});
  EXPECT_EQ(texts(say(st, 5, "(eye off) (team_names)", ServerPort::OnlineCoach)),
            std::vector<std::string>{"(ok eye off)"});
  // A single command is unaffected.
  EXPECT_EQ(texts(say(st, 5, "(team_names)", ServerPort::OnlineCoach)),
            std::vector<std::string>{"(ok team_names (team l A))\n"});
}

}  // namespace
}  // namespace gliders::server

namespace gliders::server {
namespace {

// ------------------------------------------------------------------ referee hear stamps
// Recorded (shared/fixtures/transcripts, player 2): the free kick that ends a foul stoppage is
// called at 66,31 and heard as "(hear 66 referee free_kick_r)", though the clock then moves
// to 67; likewise "(hear 379 ...)" and "(hear 404 ...)". The stamp is the call's cycle.
TEST(RefereeHear, TheCallThatEndsAStoppageIsStampedWithItsCycle) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init B (version 19))");
  st.kick_off();
  sim::World& W = st.world_mut();
  W.time = 66;
  W.mode = PlayMode::FoulCharge_l;
  W.referee.after_foul_time = 30;  // the next step ends the stoppage
  st.take_outgoing();
  std::vector<std::string> heard;
  for (int t = 0; t < 200 && W.mode == PlayMode::FoulCharge_l; ++t) {
    st.tick();
    if (st.thinking()) st.end_think();
  }
  ASSERT_EQ(W.mode, PlayMode::FreeKick_r);
  EXPECT_EQ(W.time, 67);
  for (const auto& d : to(st.take_outgoing(), 1))
    if (starts(d.text, "(hear ")) heard.push_back(d.text);
  EXPECT_EQ(heard, std::vector<std::string>{"(hear 66 referee free_kick_r)"});
}

}  // namespace
}  // namespace gliders::server

namespace gliders::server {
namespace {

// Recorded from the real rcssserver 19.0.0 (tests/app/real_server_e2e_test.cpp runs the same
// datagrams on both servers): three players of A (unum 1 the goalie) and A's online coach,
// before the kick-off. A player counts under a type only once substituted, so the goalie's
// change to type 0 is refused while unum 2 holds type 0 and accepted once it moved on.
TEST(OnlineCoach, GoalieTypeChangeRepliesAsRecorded) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19) (goalie))");
  connect(st, 2, "(init A (version 19))");
  connect(st, 3, "(init A (version 19))");
  connect(st, 5, "(init A (version 19))", ServerPort::OnlineCoach);
  const std::vector<std::pair<std::string, std::string>> recorded = {
      {"(change_player_type 2 0)", "(ok change_player_type 2 0)"},
      {"(change_player_type 1 0)", "(warning max_of_that_type_on_field)"},
      {"(change_player_type 2 3)", "(ok change_player_type 2 3)"},
      {"(change_player_type 1 0)", "(ok change_player_type 1 0)"},
      {"(change_player_type 1 0)", "(ok change_player_type 1 0)"},
      {"(change_player_type 3 3)", "(warning max_of_that_type_on_field)"},
      {"(change_player_type 1 5)", "(ok change_player_type 1 5)"},
      {"(change_player_type 1 goalie)", "(error goalie_already_exists)"}};
  for (const auto& [cmd, reply] : recorded) {
    std::vector<std::string> got;
    for (const auto& t : texts(say(st, 5, cmd, ServerPort::OnlineCoach)))
      if (!starts(t, "(change_player_type ")) got.push_back(t);  // the broadcast of a change
    EXPECT_EQ(got, std::vector<std::string>{reply}) << cmd;
  }
}

}  // namespace
}  // namespace gliders::server

namespace gliders::server {
namespace {

// Recorded from the real rcssserver 19.0.0: a right player (B 1, A 1 connected first, default
// options) faces +x before the kick-off, like the left team: its first see shows the right
// flags. The spec (§0, "initial body direction is π") says otherwise; the recording wins.
TEST(RightTeam, FacesPlusXBeforeTheKickOffAsRecorded) {
  Stadium st(quiet());
  connect(st, 1, "(init A (version 19))");
  connect(st, 2, "(init B (version 19))");
  std::string see;
  for (int t = 0; t < 300 && see.empty(); ++t) {
    st.tick();
    if (st.thinking()) st.end_think();
    for (const auto& d : to(st.take_outgoing(), 2))
      if (starts(d.text, "(see ")) see = d.text;
  }
  // Objects between flag_chg_far_length and flag_chg_too_far_length carry the change values
  // by a random draw: compared without them.
  const auto without_changes = [](const std::string& text) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
      const std::size_t name_end = text.find(") ", i);
      if (name_end == std::string::npos) {
        out += text.substr(i);
        break;
      }
      const std::size_t close = text.find(')', name_end + 1);
      out += text.substr(i, name_end + 1 - i);
      std::string nums = text.substr(name_end + 1, close - name_end - 1);  // " d dir [dchg dirchg]"
      int fields = 0;
      std::size_t cut = nums.size();
      for (std::size_t k = 0; k < nums.size(); ++k)
        if (nums[k] == ' ' && ++fields == 3) cut = k;
      out += nums.substr(0, cut) + ")";
      i = close + 1;
    }
    return out;
  };
  const std::string recorded =
      "(see 0 ((f r t) 49.4 3) ((f r b) 86.5 55) ((f g r b) 66 42) ((g r) 61.6 37) ((f g r t) 58 31) ((f p r c) 49.4 48) ((f p r t) 37 27) ((f t r 10) 7.3 -16 0 0) ((f t r 20) 17.1 -7 0 0) ((f t r 30) 27.1 -4) ((f t r 40) 37 -3) ((f t r 50) 47 -2) ((f b r 50) 89.1 58) ((f r 0) 66 34) ((f r t 10) 60.9 26) ((f r t 20) 56.8 17) ((f r t 30) 55.1 7) ((f r b 10) 72.2 41) ((f r b 20) 79 46) ((f r b 30) 86.5 51))";
  EXPECT_EQ(without_changes(see), without_changes(recorded)) << see;
}

}  // namespace
}  // namespace gliders::server
