// Writing back what was read: the text rcg and the rcl must come out byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/log/rcl.h"
#include "test_util.h"

namespace gliders::log {
namespace {

// The first differing line, for a readable failure.
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  if (i == a.size() && i == b.size()) return "identical";
  const std::size_t ls = a.rfind('\n', i == 0 ? 0 : i - 1);
  const std::size_t from = ls == std::string::npos ? 0 : ls + 1;
  return "at byte " + std::to_string(i) + ":\n  want: " + a.substr(from, std::min<std::size_t>(300, a.size() - from)) +
         "\n  got:  " + b.substr(from, std::min<std::size_t>(300, b.size() - from));
}

// The byte-for-byte write-back of every text fixture (v4, v5, v6, the full matches) is checked in
// rcg_test.cpp together with the counts, so that each big fixture is read once.

TEST(RcgWriter, GzipFileReadsBackEqual) {
  auto g = read_rcg(fixture("rcg/v6-text-short.rcg.gz"));
  ASSERT_TRUE(g);
  const std::string out = ::testing::TempDir() + "/gliders_writer_test.rcg.gz";
  ASSERT_TRUE(write_rcg(*g, out, true));
  const std::string bytes = read_bytes(out);
  ASSERT_GE(bytes.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1f);
  auto back = read_rcg(out);
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(back->frames, g->frames);
  EXPECT_EQ(back->playmodes, g->playmodes);
  EXPECT_EQ(back->teams, g->teams);
  EXPECT_EQ(back->msgs, g->msgs);
  std::remove(out.c_str());
}

// A game built in memory with no recorded order (as the simulator makes it) is written in the
// server's record order.
TEST(RcgWriter, DefaultOrderForBuiltGames) {
  Game g;
  g.server_param = ParamRecord{"", {{"goal_width", "14.02"}, {"coach_msg_file", "\"\""}}};
  PlayModeRecord pm;
  pm.cycle = 1;
  pm.name = "kick_off_l";
  g.playmodes.push_back(pm);
  TeamRecord t;
  t.cycle = 1;
  t.name_l = "A";
  t.name_r = "B";
  g.teams.push_back(t);
  Frame f;
  f.cycle = 1;
  for (std::size_t i = 0; i < 22; ++i) {
    f.players[i].side = i < 11 ? 'l' : 'r';
    f.players[i].unum = static_cast<int>(i % 11) + 1;
  }
  f.players[0].state = 0x9;
  f.players[0].x = -0.0;
  f.players[0].body = 12.3456;
  g.frames.push_back(f);
  f.cycle = 2;
  g.frames.push_back(f);
  MsgRecord m;
  m.cycle = 2;
  m.text = "(result 1 A_0-vs-B_0)";
  g.msgs.push_back(m);
  t.cycle = 2;
  g.teams.push_back(t);
  const std::string s = write_rcg_v6_text(g);
  const std::string want_start = "ULG6\n(server_param (goal_width 14.02)(coach_msg_file \"\"))\n(playmode 1 kick_off_l)\n(team 1 A B 0 0)\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x9 -0 0 0 0 12.3456 0 (v h 90) (fp 0 0) (s 0 0 0 -1) (c 0 0 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0 ";
  EXPECT_EQ(s.substr(0, want_start.size()), want_start);
  const std::string want_end = ")\n(msg 2 1 \"(result 1 A_0-vs-B_0)\")\n(team 2 A B 0 0)\n";
  ASSERT_GE(s.size(), want_end.size());
  EXPECT_EQ(s.substr(s.size() - want_end.size()), want_end);
  // and it reads back
  auto back = read_rcg_memory(s);
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(back->frames.size(), 2u);
  EXPECT_EQ(back->frames[1].stoppage, 0);
  EXPECT_TRUE(std::signbit(back->frames[0].players[0].x));
}

class RclRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RclRoundTrip, WritesBackByteForByte) {
  const std::string path = fixture(GetParam());
  const std::string original = read_plain(path);
  auto r = read_rcl_memory(original, path);
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_TRUE(r->warnings.empty());
  const std::string written = write_rcl_text(*r);
  EXPECT_TRUE(written == original) << first_difference(original, written);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, RclRoundTrip,
                         ::testing::Values("rcg/v6-text-short.rcl.gz", "rcg/v6-servergzip-short.rcl.gz",
                                           "physics/20261214033454-HELIOS_L_0-vs-HELIOS_R_6.rcl.gz"));

TEST(Rcl, CountsAndGrouping) {
  // transcripts README: 19667 lines (19649 Recv, 18 referee).
  auto r = read_rcl(fixture("transcripts/20261214033839-HELIOS_A_0-vs-HELIOS_B_0.rcl.gz"));
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->lines.size(), 19667u);
  std::size_t recv = 0, ref = 0;
  for (const RclLine& l : r->lines) {
    recv += l.kind == RclLine::Kind::Recv;
    ref += l.kind == RclLine::Kind::Referee;
  }
  EXPECT_EQ(recv, 19649u);
  EXPECT_EQ(ref, 18u);
  EXPECT_EQ(r->team_l, "HELIOS_A");
  EXPECT_EQ(r->team_r, "HELIOS_B");
  const auto steps = r->steps();
  // The referee lines of the README: foul_charge_l at 66, half_time and before_kick_off at 250.
  bool foul66 = false, half250 = false;
  for (const RclStep& s : steps) {
    for (const std::string& m : s.referee) {
      foul66 = foul66 || (s.cycle == 66 && m == "foul_charge_l");
      half250 = half250 || (s.cycle == 250 && s.stoppage == 0 && m == "half_time");
    }
  }
  EXPECT_TRUE(foul66);
  EXPECT_TRUE(half250);
  // Steps are in file order and grouped: no two consecutive steps share a time.
  for (std::size_t i = 1; i < steps.size(); ++i)
    ASSERT_FALSE(steps[i].cycle == steps[i - 1].cycle && steps[i].stoppage == steps[i - 1].stoppage);
  // Player commands end up split: every entry is one parenthesised command.
  std::size_t commands = 0;
  for (const RclStep& s : steps)
    for (const auto& p : s.player)
      for (const std::string& c : p) {
        ASSERT_TRUE(c.size() >= 2 && c.front() == '(' && c.back() == ')') << c;
        ++commands;
      }
  EXPECT_GT(commands, recv);
}

TEST(Rcl, SplitCommands) {
  EXPECT_EQ(split_commands("(dash 70.784 75)(turn_neck -90)(done)"),
            (std::vector<std::string_view>{"(dash 70.784 75)", "(turn_neck -90)", "(done)"}));
  EXPECT_EQ(split_commands("(say \"a)(b\")(done)"), (std::vector<std::string_view>{"(say \"a)(b\")", "(done)"}));
  EXPECT_EQ(split_commands("(init T (version 18) (goalie))"),
            (std::vector<std::string_view>{"(init T (version 18) (goalie))"}));
  EXPECT_EQ(split_commands("(turn 3"), (std::vector<std::string_view>{"(turn 3"}));
  EXPECT_TRUE(split_commands("").empty());
}

TEST(Rcl, SenderNames) {
  auto r = read_rcl_memory("0,1\tRecv MY_TEAM_X_10: (turn 1)\n0,2\tRecv MY_TEAM_X_Coach: (eye on)\n3,0\tRecv Coach: (start)\n"
                           "4,0\t(referee play_on)\n");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->lines.size(), 4u);
  EXPECT_EQ(r->lines[0].team, "MY_TEAM_X");
  EXPECT_EQ(r->lines[0].unum, 10);
  EXPECT_TRUE(r->lines[1].coach);
  EXPECT_EQ(r->lines[1].team, "MY_TEAM_X");
  EXPECT_TRUE(r->lines[2].coach);
  EXPECT_EQ(r->lines[2].team, "");
  EXPECT_EQ(r->lines[3].kind, RclLine::Kind::Referee);
  EXPECT_EQ(r->lines[3].message, "play_on");
  EXPECT_EQ(r->lines[3].cycle, 4);
}

TEST(Rcl, BadLineGivesOffsetAndKeepsPrefix) {
  auto r = read_rcl_partial("0,1\tRecv A_1: (turn 1)\nbroken line\n");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, 23u);
  EXPECT_EQ(r.rcl.lines.size(), 1u);
}

}  // namespace
}  // namespace gliders::log
