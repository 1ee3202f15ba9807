// Damaged and unusual input: truncated or corrupt logs give an Error with the byte offset and
// keep what was read before it; unknown records are skipped with a warning.
#include <gtest/gtest.h>

#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "test_util.h"

namespace gliders::log {
namespace {

// The offset of the start of line `n` (0-based) of `text`.
std::size_t line_start(const std::string& text, std::size_t n) {
  std::size_t p = 0;
  for (std::size_t i = 0; i < n; ++i) p = text.find('\n', p) + 1;
  return p;
}

TEST(RcgErrors, TextCutInsideAShowKeepsTheFramesBefore) {
  const std::string text = read_plain(fixture("rcg/v6-text-short.rcg.gz"));
  // Line 30 is a show record (header, 2 param lines, 18 types, playmode, team, shows...).
  const std::size_t start = line_start(text, 30);
  ASSERT_EQ(text.compare(start, 6, "(show "), 0);
  const std::string cut = text.substr(0, start + 200);
  const ReadOutcome r = read_rcg_partial(cut, "cut.rcg");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->where, "cut.rcg");
  EXPECT_GE(r.error->offset, start);
  EXPECT_LE(r.error->offset, cut.size());
  EXPECT_NE(r.error->what.find("truncated"), std::string::npos) << r.error->what;
  EXPECT_EQ(r.game.frames.size(), 30u - 23u);  // shows on lines 23..29
  EXPECT_FALSE(read_rcg_memory(cut));
}

TEST(RcgErrors, CorruptShowNamesItsLine) {
  std::string text = read_plain(fixture("rcg/v6-text-short.rcg.gz"));
  const std::size_t start = line_start(text, 40);
  const std::size_t b = text.find("((b)", start);
  text.replace(b, 4, "((q)");
  const ReadOutcome r = read_rcg_partial(text, "bad.rcg");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, start);
  EXPECT_NE(r.error->what.find("ball"), std::string::npos) << r.error->what;
  EXPECT_EQ(r.game.frames.size(), 40u - 23u);
}

TEST(RcgErrors, TruncatedGzipKeepsWhatInflated) {
  const std::string gz = read_bytes(fixture("rcg/v6-text-short.rcg.gz"));
  const std::string cut = gz.substr(0, gz.size() / 2);
  const ReadOutcome r = read_rcg_partial(cut, "half.rcg.gz");
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->what.find("gzip"), std::string::npos) << r.error->what;
  EXPECT_GT(r.game.frames.size(), 50u);
  EXPECT_LT(r.game.frames.size(), 259u);
}

TEST(RcgErrors, BinaryV3CutInsideAShow) {
  const std::string data = read_plain(fixture("rcg/v3-binary-short.rcg.gz"));
  // Header 4, server_param 2+396, player_param 2+132, 18 × (2+88) player types, playmode 3,
  // team 38, then shows of 2+1428 bytes.
  const std::size_t first_show = 4 + 398 + 134 + 18 * 90 + 3 + 38;
  ASSERT_EQ(data.substr(first_show, 2), std::string("\x00\x01", 2));
  const std::size_t second = first_show + 1430;
  const ReadOutcome r = read_rcg_partial(data.substr(0, second + 100), "v3cut");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, second);
  EXPECT_EQ(r.game.frames.size(), 1u);
  EXPECT_EQ(r.game.player_types.size(), 18u);
  ASSERT_TRUE(r.game.server_param);
  EXPECT_EQ(r.game.server_param->number("goal_width").value_or(0), 14.02);  // 918814 / 65536 printed to 6 digits
  EXPECT_EQ(r.game.server_param->number("half_time").value_or(0), 20);
  ASSERT_TRUE(r.game.player_param);
  EXPECT_EQ(r.game.player_param->number("random_seed").value_or(0), 1797218602);  // README's hetero seed for v3
}

TEST(RcgErrors, BinaryV1CutInsideARecord) {
  const std::string data = read_plain(fixture("rcg/v1-binary-short.rcg.gz"));
  const ReadOutcome r = read_rcg_partial(data.substr(0, 2052 * 5 + 7), "v1cut");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, 2052u * 5);
  EXPECT_FALSE(r.game.frames.empty());
}

TEST(RcgErrors, JsonCutKeepsRecordsBefore) {
  const std::string data = read_plain(fixture("rcg/json-short.rcg.gz"));
  const std::size_t start = line_start(data, 40);
  const ReadOutcome r = read_rcg_partial(data.substr(0, start + 500), "cut.json");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, start);
  EXPECT_EQ(r.game.json_version, "19.0.0");
  EXPECT_EQ(r.game.player_types.size(), 18u);
  EXPECT_GT(r.game.frames.size(), 5u);
}

TEST(RcgErrors, NotALog) {
  const ReadOutcome r = read_rcg_partial("hello world", "x");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, 0u);
  EXPECT_FALSE(read_rcg("/nonexistent/dir/x.rcg"));
}

const char* kTiny =
    "ULG6\n"
    "(playmode 1 kick_off_l)\n"
    "(team 1 A B 0 0)\n"
    "(frobnicate 1 2 3)\n"
    "(msg 1 1 \"(hello \"world\") (x)\")\n"
    "(msg 1 2 \"\")\n";

TEST(RcgText, UnknownRecordIsAWarningAndQuotedMessagesSurvive) {
  auto g = read_rcg_memory(kTiny, "tiny");
  ASSERT_TRUE(g) << g.error().to_string();
  ASSERT_EQ(g->warnings.size(), 1u);
  EXPECT_NE(g->warnings[0].find("frobnicate"), std::string::npos);
  ASSERT_EQ(g->msgs.size(), 2u);
  EXPECT_EQ(g->msgs[0].text, "(hello \"world\") (x)");
  EXPECT_EQ(g->msgs[1].board, 2);
  EXPECT_EQ(g->msgs[1].text, "");
  // Written back without the unknown line.
  std::string want = kTiny;
  want.erase(want.find("(frobnicate"), std::string("(frobnicate 1 2 3)\n").size());
  EXPECT_EQ(write_rcg_v6_text(*g), want);
}

TEST(RcgText, RepeatedCyclesAreCountedAsStoppages) {
  auto g = read_rcg(fixture("rcg/v6-text-short.rcg.gz"));
  ASSERT_TRUE(g);
  // The first foul of this game: foul_charge_r at 90 gives 31 shows of cycle 90 (README).
  int n90 = 0, max_stop = -1;
  for (const Frame& f : g->frames)
    if (f.cycle == 90) {
      EXPECT_EQ(f.stoppage, n90);
      ++n90;
      max_stop = f.stoppage;
    }
  EXPECT_EQ(n90, 31);
  EXPECT_EQ(max_stop, 30);
  // Play mode in force: foul_charge_r from the stoppage's first record.
  for (const Frame& f : g->frames) {
    if (f.cycle == 90 && f.stoppage > 0) {
      EXPECT_EQ(playmode_name(f.playmode), "foul_charge_r");
    }
  }
}

TEST(RcgText, FieldsOfAKnownRecord) {
  auto g = read_rcg(fixture("rcg/v6-text-short.rcg.gz"));
  ASSERT_TRUE(g);
  // (show 2 ... ((l 1) 0 0x9 -49.333 0.2168 -0.0495 0.0327 149.407 -90 (v h 180) (fp 0 0)
  //  (s 8000 1 1 130546) (f l 2) (c 0 2 169 0 1 172 1 1 0 0 2 0)) ((l 2) 4 0x1 ...
  const Frame& f = g->frames.at(1);
  const Player& p = f.player('l', 1);
  EXPECT_EQ(f.cycle, 2);
  EXPECT_EQ(p.state, 0x9u);
  EXPECT_DOUBLE_EQ(p.x, -49.333);
  EXPECT_DOUBLE_EQ(p.vy, 0.0327);
  EXPECT_DOUBLE_EQ(p.body, 149.407);
  EXPECT_DOUBLE_EQ(p.neck, -90);
  EXPECT_EQ(p.view_quality, 'h');
  EXPECT_DOUBLE_EQ(p.view_width, 180);
  EXPECT_TRUE(p.has_focus_point);
  EXPECT_DOUBLE_EQ(p.capacity, 130546);
  EXPECT_EQ(p.focus_side, 'l');
  EXPECT_EQ(p.focus_unum, 2);
  EXPECT_EQ(p.counters.dash, 2);
  EXPECT_EQ(p.counters.turn_neck, 172);
  EXPECT_EQ(p.counters.attentionto, 2);
  EXPECT_EQ(f.player('l', 2).type, 4);
  EXPECT_EQ(f.player('l', 2).focus_side, 0);
  ASSERT_TRUE(g->server_param);
  EXPECT_EQ(*g->server_param->find("coach_msg_file"), "\"\"");
  EXPECT_EQ(g->server_param->number("half_time").value_or(0), 10);
  EXPECT_EQ(g->player_types.size(), 18u);
}

}  // namespace
}  // namespace gliders::log
