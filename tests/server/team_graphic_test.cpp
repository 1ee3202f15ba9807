// Team graphics (server/team_graphic.h): the coach command as rcssserver 19 scans it, and the
// relay of the tiles to text, JSON and binary monitors and into the game log. The expected
// texts are those recorded from the real server (scripts/record_team_graphics.py; the e2e test
// tests/app/real_server_e2e_test.cpp compares the two servers on the same scene).
#include "gliders/server/team_graphic.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gliders/server/stadium.h"

namespace gliders::server {
namespace {

namespace tg = team_graphic;
using sim::PlayMode;

std::string rows(int n = 8, const std::string& row = "abababab") {
  std::string s;
  for (int i = 0; i < n; ++i) s += " \"" + row + "\"";
  return s;
}
std::string tile(const std::string& colour = "#ff0000") {
  return "\"8 8 2 1\" \"a c " + colour + "\" \"b c #0000ff\"" + rows();
}
std::string command(int x, int y, const std::string& xpm) {
  return "(team_graphic (" + std::to_string(x) + " " + std::to_string(y) + " " + xpm + "))";
}
std::vector<std::string> replies(const std::string& cmd, bool before_kick_off = true) {
  return tg::handle_command(cmd, before_kick_off).replies;
}
using Replies = std::vector<std::string>;

// ------------------------------------------------------------------ the command

TEST(TeamGraphicCommand, RepliesAsTheRealServer) {
  EXPECT_EQ(replies(command(3, 4, tile())), Replies{"(ok team_graphic 3 4)"});
  // A location outside 32 x 8 is only warned about; %u reads "-1" as 2^32 - 1.
  EXPECT_EQ(replies(command(40, 4, tile())), (Replies{"(warning invalid_tile_location)", "(ok team_graphic 40 4)"}));
  EXPECT_EQ(replies(command(-1, 2, tile())),
            (Replies{"(warning invalid_tile_location)", "(ok team_graphic 4294967295 2)"}));
  EXPECT_EQ(replies("(team_graphic (1 1 \"4 8 2 1\" \"a c #f00\" \"b c #00f\"" + rows(8, "abab") + "))"),
            Replies{"(warning invalid_tile_size)"});
  EXPECT_EQ(replies("(team_graphic (1 1 \"8 8 2 1\" \"a c #000000\"))"), Replies{"(error invalid_xpm_data)"});
  EXPECT_EQ(replies("(team_graphic)"), Replies{"(error illegal_command_form)"});
  EXPECT_EQ(replies("(team_graphic 1 2)"), Replies{"(error illegal_command_form)"});
  EXPECT_EQ(replies(command(3, 4, tile()), false), Replies{"(warning only_before_kick_off)"});
  // The location check comes before the XPM's.
  EXPECT_EQ(replies("(team_graphic (99 0 \"8 8\"))"),
            (Replies{"(warning invalid_tile_location)", "(error invalid_xpm_data)"}));
}

TEST(TeamGraphicCommand, ScansTheTextAsSscanfDoes) {
  // No space needed around the numbers' parentheses and quotes; anything after the rows, and a
  // missing closing parenthesis, are ignored.
  EXPECT_EQ(replies("(team_graphic(12 0 " + tile() + "))"), Replies{"(ok team_graphic 12 0)"});
  EXPECT_EQ(replies("(team_graphic ( 13 0 " + tile() + "))"), Replies{"(ok team_graphic 13 0)"});
  EXPECT_EQ(replies("(team_graphic (14 0" + tile() + "))"), Replies{"(ok team_graphic 14 0)"});
  EXPECT_EQ(replies("(team_graphic (15 0 a " + tile() + "))"), Replies{"(ok team_graphic 15 0)"});
  EXPECT_EQ(replies("(team_graphic (8 0 " + tile() + " \"extra\")"), Replies{"(ok team_graphic 8 0)"});
  EXPECT_EQ(replies("(team_graphic (17 1 " + tile() + ") junk)"), Replies{"(ok team_graphic 17 1)"});
  EXPECT_EQ(replies("(team_graphic (5 0 \"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\"\"abababab\"" + rows(7) + "))"),
            Replies{"(ok team_graphic 5 0)"});
  // The header is exactly four integers; zero colours is an XPM too.
  EXPECT_EQ(replies("(team_graphic (7 7 \"8 8 2 1 0 0\" \"a c #f00\" \"b c #00f\"" + rows() + "))"),
            Replies{"(error invalid_xpm_data)"});
  EXPECT_EQ(replies("(team_graphic (10 0 \"8 8 0 1\"" + rows() + "))"), Replies{"(ok team_graphic 10 0)"});
  // Empty lines, short rows, missing rows.
  EXPECT_EQ(replies("(team_graphic (9 0 \"8 8 2 1\" \"\" \"b c #00f\"" + rows() + "))"),
            Replies{"(error invalid_xpm_data)"});
  EXPECT_EQ(replies("(team_graphic (16 0 \"8 8 2 1\" \"a c #f00\" \"b c #00f\"" + rows(3) + "))"),
            Replies{"(error invalid_xpm_data)"});
  EXPECT_EQ(replies("(team_graphic (16 0 \"8 8 2 1\" \"a c #f00\" \"b c #00f\"" + rows(8, "abababa") + "))"),
            Replies{"(error invalid_xpm_data)"});
  EXPECT_EQ(replies("(team_graphic (6 0 \"8 8 2 1\" \"a c \\\"x\" \"b c #0000ff\"" + rows() + "))"),
            Replies{"(error invalid_xpm_data)"});
  // Where rcssserver 19 aborts (1 + NCOLORS + H < 0: vector::reserve throws), an error.
  EXPECT_EQ(replies("(team_graphic (11 2 \"8 -8 2 1\" \"a c #f00\" \"b c #00f\"))"), Replies{"(error invalid_xpm_data)"});
  // A huge colour count is refused without reading a line that often.
  EXPECT_EQ(replies("(team_graphic (0 0 \"8 8 2000000000 1\" \"abcdef))"), Replies{"(error invalid_xpm_data)"});
}

TEST(TeamGraphicCommand, NormalisesTheHeaderAndTabs) {
  auto x = tg::parse_xpm("(team_graphic (2 0 \"  8\t8 2 +1 \" \"a\tc #ff0000\" \"b c #0000ff\" \"ab\tbabab\"" + rows(7) + "))");
  ASSERT_TRUE(x);
  EXPECT_EQ(x->lines.size(), 11u);
  EXPECT_EQ(x->lines[0], "8 8 2 1");
  EXPECT_EQ(x->lines[1], "a c #ff0000");
  EXPECT_EQ(x->lines[3], "ab babab");
  // Newlines and carriage returns stay (the game log turns newlines into spaces).
  auto y = tg::parse_xpm("\"8 8 2 1\" \"a\nc #f00\" \"b\rc #00f\"" + rows());
  ASSERT_TRUE(y);
  EXPECT_EQ(y->lines[1], "a\nc #f00");
  EXPECT_EQ(y->lines[2], "b\rc #00f");
}

TEST(TeamGraphicCommand, BoardTextAndJsonAsTheRealServerSendsThem) {
  const auto o = tg::handle_command(command(3, 4, tile()), true);
  ASSERT_TRUE(o.at);
  // One closing parenthesis: rcssserver's serializer leaves the outer list open.
  EXPECT_EQ(tg::board_text('l', *o.at, o.xpm),
            "(team_graphic_l (3 4 \"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\" \"abababab\" \"abababab\" \"abababab\" "
            "\"abababab\" \"abababab\" \"abababab\" \"abababab\" \"abababab\")");
  EXPECT_EQ(tg::json_message('r', *o.at, o.xpm),
            "{\"team_graphic\":{\"side\":\"r\",\"x\":3,\"y\":4,\"xpm\":[\"8 8 2 1\",\"a c #ff0000\",\"b c #0000ff\","
            "\"abababab\",\"abababab\",\"abababab\",\"abababab\",\"abababab\",\"abababab\",\"abababab\",\"abababab\"]}}");
  // Control characters are escaped (valid JSON; the real server writes them raw).
  const auto nl = tg::parse_xpm("\"8 8 2 1\" \"a\nc #f00\" \"b c #00f\"" + rows());
  ASSERT_TRUE(nl);
  const auto j = nlohmann::json::parse(tg::json_message('l', {1, 0}, *nl));
  EXPECT_EQ(j["team_graphic"]["xpm"][1], "a\nc #f00");
}

TEST(TeamGraphicStore, DueTilesLeftFirstDescendingWithinTheBudget) {
  tg::Store s;
  const auto x = tg::parse_xpm(tile());
  ASSERT_TRUE(x);
  for (std::uint32_t i = 0; i < 20; ++i) {
    s.add(0, {i, 3}, *x);
    s.add(1, {i, 3}, *x);
  }
  tg::Store::Sent sent;
  const auto first = s.take_due(sent, 32);
  ASSERT_EQ(first.size(), 32u);
  EXPECT_EQ(first[0], (std::pair<int, tg::Location>{0, {19, 3}}));
  EXPECT_EQ(first[19], (std::pair<int, tg::Location>{0, {0, 3}}));
  EXPECT_EQ(first[20], (std::pair<int, tg::Location>{1, {19, 3}}));
  EXPECT_EQ(first[31], (std::pair<int, tg::Location>{1, {8, 3}}));
  const auto second = s.take_due(sent, 32);
  ASSERT_EQ(second.size(), 8u);
  EXPECT_EQ(second[0], (std::pair<int, tg::Location>{1, {7, 3}}));
  EXPECT_TRUE(s.take_due(sent, 32).empty());
  // A replaced tile is not due again; a new location is.
  s.add(0, {5, 3}, *x);
  EXPECT_TRUE(s.take_due(sent, 8).empty());
  s.add(0, {31, 7}, *x);
  EXPECT_EQ(s.take_due(sent, 8), (std::vector<std::pair<int, tg::Location>>{{0, {31, 7}}}));
}

// ------------------------------------------------------------------ the relay (Stadium)

std::vector<Datagram> to(const std::vector<Datagram>& d, Endpoint ep) {
  std::vector<Datagram> out;
  for (const auto& x : d)
    if (x.to == ep) out.push_back(x);
  return out;
}

struct Game {
  std::filesystem::path dir;
  Stadium st;
  static StadiumOptions options(const std::filesystem::path& dir) {
    StadiumOptions o;
    o.sp.synch_mode = false;
    o.seed = 5;
    o.sp.game_log_dir = dir.string();
    o.sp.text_logging = false;
    o.sp.game_log_fixed = true;
    o.sp.game_log_fixed_name = "tiles";
    return o;
  }
  explicit Game(const std::string& name)
      : dir(std::filesystem::temp_directory_path() / ("gliders-tiles-" + name + "-" + std::to_string(::getpid()))),
        st(options(dir)) {
    say(1, "(init A (version 19))", ServerPort::Player, false);
    say(11, "(init B (version 19))", ServerPort::Player, false);
    say(40, "(init A (version 19))", ServerPort::OnlineCoach, false);
    say(41, "(init B (version 19))", ServerPort::OnlineCoach, false);
  }
  ~Game() {
    st.close();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::vector<Datagram> say(Endpoint ep, const std::string& text, ServerPort port, bool own = true) {
    st.receive(ep, port, own, text);
    st.receive_phase();
    return to(st.take_outgoing(), ep);
  }
  std::vector<std::string> coach(const std::string& text, Endpoint ep = 40) {
    std::vector<std::string> r;
    for (auto& d : say(ep, text, ServerPort::OnlineCoach)) r.push_back(d.text);
    return r;
  }
  void monitor(Endpoint ep, const std::string& init) { say(ep, init, ServerPort::Player, false); }
  /// Ticks up to the next step; what each endpoint got meanwhile.
  std::vector<Datagram> step() {
    std::vector<Datagram> all;
    for (int i = 0; i < 10; ++i) {
      st.tick();
      for (auto& d : st.take_outgoing()) all.push_back(std::move(d));
    }
    return all;
  }
  std::vector<std::string> rcg_msgs() {
    st.close();
    std::ifstream in(dir / "tiles.rcg");
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
      if (line.rfind("(msg ", 0) == 0) out.push_back(line);
    return out;
  }
};

std::vector<std::string> texts_after_show(const std::vector<Datagram>& d) {
  std::vector<std::string> out;
  for (const auto& x : d)
    if (x.text.rfind("(show ", 0) != 0 && x.text.rfind("{\"show\"", 0) != 0 && !(x.binary && x.text[1] == 1))
      out.push_back(x.text);
  return out;
}

TEST(TeamGraphicRelay, EveryKindOfMonitorGetsTheTileAfterItsShow) {
  Game g("kinds");
  g.monitor(60, "(dispinit version 5)");
  g.monitor(61, "(dispinit version -1)");
  g.monitor(62, "(dispinit version 2)");
  EXPECT_EQ(g.coach(command(3, 4, tile())), Replies{"(ok team_graphic 3 4)"});
  const auto got = g.step();
  const auto text = to(got, 60);
  ASSERT_EQ(text.size(), 2u);
  EXPECT_EQ(text[0].text.rfind("(show 0 ", 0), 0u);
  EXPECT_EQ(text[1].text,
            "(msg 0 1 \"(team_graphic_l (3 4 \"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\" \"abababab\" \"abababab\" "
            "\"abababab\" \"abababab\" \"abababab\" \"abababab\" \"abababab\" \"abababab\")\")");
  const auto json = to(got, 61);
  ASSERT_EQ(json.size(), 2u);
  const auto j = nlohmann::json::parse(json[1].text);
  EXPECT_EQ(j["team_graphic"]["side"], "l");
  EXPECT_EQ(j["team_graphic"]["x"], 3);
  EXPECT_EQ(j["team_graphic"]["xpm"].size(), 11u);
  const auto bin = to(got, 62);
  ASSERT_EQ(bin.size(), 2u);
  ASSERT_TRUE(bin[1].binary);
  EXPECT_EQ(bin[1].text[1], 2);  // MSG_MODE
  EXPECT_NE(bin[1].text.find("(team_graphic_l (3 4 \"8 8 2 1\""), std::string::npos);
  // Sent once: the next step brings the show alone.
  EXPECT_EQ(to(g.step(), 60).size(), 1u);
  // The game log has the tile at once, as a board message of cycle 0.
  const auto msgs = g.rcg_msgs();
  ASSERT_GE(msgs.size(), 1u);
  EXPECT_EQ(msgs[0], "(msg 0 1 \"(team_graphic_l (3 4 \"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\" \"abababab\" "
                     "\"abababab\" \"abababab\" \"abababab\" \"abababab\" \"abababab\" \"abababab\" \"abababab\")\")");
}

TEST(TeamGraphicRelay, BudgetPerStepSidesAndReplacements) {
  Game g("budget");
  for (int i = 0; i < 20; ++i) {
    ASSERT_EQ(g.coach(command(i, 3, tile("#ff0000")), 40).size(), 1u);
    ASSERT_EQ(g.coach(command(i, 3, tile("#00ff00")), 41).size(), 1u);
  }
  g.monitor(60, "(dispinit version 5)");
  const auto first = texts_after_show(to(g.step(), 60));
  std::vector<std::string> params;
  std::vector<std::string> tiles;
  for (const auto& t : first) (t.rfind("(msg ", 0) == 0 ? tiles : params).push_back(t);
  ASSERT_EQ(tiles.size(), 32u);  // before the kick-off: 32 a step, left first, descending
  EXPECT_EQ(tiles[0].substr(0, 35), "(msg 0 1 \"(team_graphic_l (19 3 \"8 ");
  EXPECT_EQ(tiles[19].substr(0, 34), "(msg 0 1 \"(team_graphic_l (0 3 \"8 ");
  EXPECT_EQ(tiles[20].substr(0, 35), "(msg 0 1 \"(team_graphic_r (19 3 \"8 ");
  EXPECT_NE(tiles[20].find("#00ff00"), std::string::npos);
  const auto second = texts_after_show(to(g.step(), 60));
  ASSERT_EQ(second.size(), 8u);
  EXPECT_EQ(second[0].substr(0, 34), "(msg 0 1 \"(team_graphic_r (7 3 \"8 ");
  // A replacement goes to the log and to monitors that had not had its location yet.
  EXPECT_EQ(g.coach(command(5, 3, tile("#123456"))), Replies{"(ok team_graphic 5 3)"});
  EXPECT_TRUE(texts_after_show(to(g.step(), 60)).empty());
  g.monitor(61, "(dispinit version 5)");
  auto late = texts_after_show(to(g.step(), 61));
  for (auto& t : texts_after_show(to(g.step(), 61))) late.push_back(std::move(t));
  bool replaced = false;
  for (const auto& t : late)
    if (t.find("team_graphic_l (5 3 ") != std::string::npos) replaced = t.find("#123456") != std::string::npos;
  EXPECT_TRUE(replaced);
  // After the kick-off: 8 a step, and no more tiles accepted.
  g.st.kick_off();
  g.st.take_outgoing();
  EXPECT_EQ(g.coach(command(9, 5, tile())), Replies{"(warning only_before_kick_off)"});
  g.monitor(62, "(dispinit version 5)");
  std::size_t tiles_late = 0;
  for (const auto& t : texts_after_show(to(g.step(), 62))) tiles_late += t.rfind("(msg ", 0) == 0;
  EXPECT_EQ(tiles_late, 8u);
  const auto msgs = g.rcg_msgs();
  ASSERT_GE(msgs.size(), 41u);  // 40 tiles + the replacement, in the order accepted
  EXPECT_EQ(msgs[0].substr(0, 34), "(msg 0 1 \"(team_graphic_l (0 3 \"8 ");
  EXPECT_EQ(msgs[1].substr(0, 34), "(msg 0 1 \"(team_graphic_r (0 3 \"8 ");
  EXPECT_NE(msgs[40].find("(5 3 \"8 8 2 1\" \"a c #123456\""), std::string::npos);
}

TEST(TeamGraphicRelay, TheLogTurnsNewlinesIntoSpaces) {
  Game g("newline");
  EXPECT_EQ(g.coach("(team_graphic (1 0 \"8 8 2 1\" \"a\nc #ff0000\" \"b c #0000ff\"" + rows() + "))"),
            Replies{"(ok team_graphic 1 0)"});
  g.monitor(60, "(dispinit version 5)");
  const auto sent = texts_after_show(to(g.step(), 60));
  ASSERT_FALSE(sent.empty());
  EXPECT_NE(sent.back().find("\"a\nc #ff0000\""), std::string::npos);  // monitors get it raw
  const auto msgs = g.rcg_msgs();
  ASSERT_EQ(msgs.size(), 2u);  // the tile and the result
  EXPECT_NE(msgs[0].find("\"a c #ff0000\""), std::string::npos);
}

}  // namespace
}  // namespace gliders::server
