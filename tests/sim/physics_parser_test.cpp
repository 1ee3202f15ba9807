// Parser of player datagrams (spec §4.1).
#include <gtest/gtest.h>

#include <rapidcheck/gtest.h>

#include "gliders/sim/commands.h"

using namespace gliders::sim;

namespace {

ParsedDatagram P(std::string_view s) { return parse_player_commands(s); }

TEST(PhysicsParser, SeveralCommandsInOneDatagram) {
  auto d = P("(dash 70.784 75)(turn_neck -90)(attentionto our 8)(done)");
  ASSERT_FALSE(d.syntax_error);
  ASSERT_EQ(d.commands.size(), 4u);
  const auto& dash = std::get<DashCmd>(d.commands[0]);
  EXPECT_TRUE(dash.legacy);
  EXPECT_DOUBLE_EQ(dash.left->power, 70.784);
  EXPECT_DOUBLE_EQ(dash.right->dir, 75.0);
  EXPECT_DOUBLE_EQ(std::get<TurnNeckCmd>(d.commands[1]).moment, -90.0);
  const auto& at = std::get<AttentionToCmd>(d.commands[2]);
  EXPECT_EQ(at.team, TeamRef::Our);
  EXPECT_EQ(at.unum, 8);
  EXPECT_TRUE(std::holds_alternative<DoneCmd>(d.commands[3]));
}

TEST(PhysicsParser, DashForms) {
  auto a = P("(dash 80)");
  ASSERT_EQ(a.commands.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<DashCmd>(a.commands[0]).left->dir, 0.0);
  auto b = P("(dash (l 50 10) (r 60 -20))");
  ASSERT_FALSE(b.syntax_error);
  const auto& d = std::get<DashCmd>(b.commands[0]);
  EXPECT_FALSE(d.legacy);
  EXPECT_DOUBLE_EQ(d.left->power, 50);
  EXPECT_DOUBLE_EQ(d.right->dir, -20);
  auto c = P("(dash (r 60 -20))");
  ASSERT_FALSE(c.syntax_error);
  EXPECT_FALSE(std::get<DashCmd>(c.commands[0]).left.has_value());
  EXPECT_TRUE(P("(dash (l 1 2) (l 3 4))").syntax_error);
  EXPECT_TRUE(P("(dash)").syntax_error);
}

TEST(PhysicsParser, NumbersFollowTheServerLexer) {
  EXPECT_DOUBLE_EQ(std::get<TurnCmd>(P("(turn -.5)").commands[0]).moment, -0.5);
  EXPECT_DOUBLE_EQ(std::get<TurnCmd>(P("(turn 1.5e1)").commands[0]).moment, 15.0);
  EXPECT_DOUBLE_EQ(std::get<TurnCmd>(P("(turn +7)").commands[0]).moment, 7.0);
  EXPECT_TRUE(P("(turn 1.)").syntax_error);  // digits are required after the point
  EXPECT_TRUE(P("(turn abc)").syntax_error);
  EXPECT_TRUE(P("(turn 5x)").syntax_error);
}

TEST(PhysicsParser, SyntaxErrorKeepsTheCommandsBefore) {
  auto d = P("(turn 30)(bogus 1)(dash 10)");
  EXPECT_TRUE(d.syntax_error);
  ASSERT_EQ(d.commands.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(d.commands[0]));
  EXPECT_TRUE(P("(move (1 2))").syntax_error);  // only (move X Y)
  EXPECT_TRUE(P("(kick 10)").syntax_error);
}

TEST(PhysicsParser, SayQuotedAndUnquoted) {
  auto q = P("(say \"R0BJiMIx)9\")(turn 1)");
  ASSERT_EQ(q.commands.size(), 2u);
  EXPECT_EQ(std::get<SayCmd>(q.commands[0]).text, "R0BJiMIx)9");
  // The unquoted form runs to the last ')' of the datagram and swallows later commands.
  auto u = P("(say hi)(turn 30)");
  ASSERT_EQ(u.commands.size(), 1u);
  EXPECT_EQ(std::get<SayCmd>(u.commands[0]).text, "hi)(turn 30");
  EXPECT_FALSE(std::get<SayCmd>(u.commands[0]).quoted);
}

TEST(PhysicsParser, OtherCommands) {
  auto d = P("(change_view wide high)(change_view narrow)(pointto off)(pointto 10 -30)"
             "(tackle 50 on)(tackle -20)(catch 45)(move -10 5.5)(ear (off opp))(ear (on l partial))"
             "(ear (on))(clang (ver 7 8))(attentionto off)(attentionto HELIOS 3)(compression 3)"
             "(synch_see)(gaussian_see)(sense_body)(score)(bye)(long_kick 1 2)(change_focus 5 10)");
  ASSERT_FALSE(d.syntax_error) << d.error_offset;
  ASSERT_EQ(d.commands.size(), 22u);
  EXPECT_EQ(std::get<ChangeViewCmd>(d.commands[0]).width, ViewWidthArg::Wide);
  EXPECT_FALSE(std::get<ChangeViewCmd>(d.commands[1]).quality.has_value());
  EXPECT_TRUE(std::get<PointToCmd>(d.commands[2]).off);
  EXPECT_TRUE(std::get<TackleCmd>(d.commands[4]).foul);
  EXPECT_FALSE(std::get<TackleCmd>(d.commands[5]).foul);
  EXPECT_DOUBLE_EQ(std::get<MoveCmd>(d.commands[7]).y, 5.5);
  const auto& ear = std::get<EarCmd>(d.commands[8]);
  EXPECT_FALSE(ear.on);
  EXPECT_EQ(ear.team, TeamRef::Opp);
  EXPECT_EQ(ear.mode, EarMode::Both);
  EXPECT_EQ(std::get<EarCmd>(d.commands[9]).mode, EarMode::Partial);
  EXPECT_EQ(std::get<ClangCmd>(d.commands[11]).max, 8);
  const auto& at = std::get<AttentionToCmd>(d.commands[13]);
  EXPECT_EQ(at.team, TeamRef::Name);
  EXPECT_EQ(at.team_name, "HELIOS");
  EXPECT_EQ(command_name(d.commands[21]), "change_focus");
}

TEST(PhysicsParser, TrailingNulAndWhitespace) {
  auto d = P(std::string_view(" (turn 1)\n\t(done) \0\0", 20));
  EXPECT_FALSE(d.syntax_error);
  EXPECT_EQ(d.commands.size(), 2u);
}

RC_GTEST_PROP(PhysicsParser, NeverCrashesAndStopsAtErrors, (std::string s)) {
  auto d = parse_player_commands(s);
  if (d.syntax_error) RC_ASSERT(d.error_offset <= s.size());
}

RC_GTEST_PROP(PhysicsParser, TurnRoundTrips, (int m)) {
  auto d = parse_player_commands("(turn " + std::to_string(m) + ")");
  RC_ASSERT(!d.syntax_error);
  RC_ASSERT(std::get<TurnCmd>(d.commands.at(0)).moment == static_cast<double>(m));
}

}  // namespace
